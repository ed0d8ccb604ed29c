// The display pass every chapter draws with (lib/display.frag through gl::drawColormap): a value
// below the range shows the colormap's bottom colour, above it the top colour, and a value that
// is not a number at all — NaN, +inf or -inf — shows magenta, so that a blow-up cannot pass for
// a field that merely saturates.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gl/canvas.h"
#include "gl/field.h"
#include "gl/pass.h"
#include "support/gl_environment.h"

namespace {

struct Rgb {
  int r, g, b;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};
std::ostream& operator<<(std::ostream& out, const Rgb& c) { return out << "(" << c.r << ", " << c.g << ", " << c.b << ")"; }

}  // namespace

TEST(Display, NonFiniteValuesShowMagentaAndFiniteOnesSaturate) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // One row of seven cells: below the range, its bottom, its top, above it, then NaN, +inf, -inf.
  const std::vector<float> values = {-7.0f, 0.0f, 1.0f, 50.0f, nan, inf, -inf};
  const int n = int(values.size());
  sf::gl::Field field({n, 1, 1, 1, sf::gl::Precision::F32});
  field.upload(values);
  const auto display = sf::gl::Program::fullscreen(sf::gl::ShaderLibrary::reference(), "lib/display.frag");

  // One pixel per cell; the grey colormap (1) from 0 (black) to 1 (white).
  sf::gl::Canvas canvas(n, 1);
  canvas.bind();
  sf::gl::drawColormap(display, field, 0, 0.0f, 1.0f, 1);
  const std::vector<std::uint8_t> px = canvas.read();
  auto at = [&](int x) { return Rgb{px[4 * x], px[4 * x + 1], px[4 * x + 2]}; };

  const Rgb black{0, 0, 0}, white{255, 255, 255}, magenta{255, 0, 255};
  EXPECT_EQ(at(0), black) << "a value below the range saturates at the bottom colour";
  EXPECT_EQ(at(1), black) << "the bottom of the range";
  EXPECT_EQ(at(2), white) << "the top of the range";
  EXPECT_EQ(at(3), white) << "a value above the range saturates at the top colour";
  EXPECT_EQ(at(4), magenta) << "NaN";
  EXPECT_EQ(at(5), magenta) << "+inf must be marked, not shown as a large value";
  EXPECT_EQ(at(6), magenta) << "-inf must be marked, not shown as a small value";
}
