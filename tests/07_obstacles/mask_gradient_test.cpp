// The mask's gradient against what a distance field's gradient is: a unit vector, pointing away
// from the nearest surface, wherever the nearest surface point is unique (everywhere but the
// medial axis). The mask's phi is the GPU's jump flood of a solid disc's picture; its gradient is
// taken by centred differences, either the mask's own (obstacle_gradient = analytic, where every
// other shape gives its closed form) or the field's (fd, the "obstacle gradient" pass). The
// consumers (the boundaries, the push-out) normalise it, so a scale error would stay invisible to
// them, and the twin makes the same differences: this is the check that it is a distance's
// gradient at all.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "obstacle_field.h"
#include "obstacles_cpu.h"
#include "support/gl_environment.h"

using namespace obstacles;

TEST(MaskGradient, IsAUnitVectorAwayFromTheDiscOffItsCentre) {
  sf::test::context();
  constexpr int n = 64;
  constexpr float cx = 0.45f, cy = 0.55f, radius = 0.2f;
  Shape disc;
  disc.kind = Kind::Mask;
  disc.mask = Grid::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) disc.mask(j, i) = std::hypot((i + 0.5f) / n - cx, (j + 0.5f) / n - cy) < radius ? 1.0f : 0.0f;
  for (GradientMode mode : {GradientMode::Analytic, GradientMode::FiniteDifference}) {
  SCOPED_TRACE(mode == GradientMode::Analytic ? "the mask's own differences (analytic)" : "the field's differences (fd)");
  ObstacleField field(sf::gl::ShaderLibrary::reference(), {disc}, n, mode, 1.0f, 1.5f);
  field.update(0);
  const Field f = field.download();

  // The cells where the disc's distance is smooth over the differences' reach: more than 3 cells
  // from its centre and from its surface (the flood's distance is to the pixelated edge, whose
  // steps the differences see within a cell or two of it), and 3 cells inside the box.
  double worstLength = 0, worstAngle = 0, meanLength = 0;
  int cells = 0;
  for (int j = 3; j < n - 3; ++j)
    for (int i = 3; i < n - 3; ++i) {
      const double x = (i + 0.5) / n - cx, y = (j + 0.5) / n - cy, r = std::hypot(x, y);
      if (r * n < 3 || std::abs(r - radius) * n < 3) continue;
      const double gx = f.gradX(j, i), gy = f.gradY(j, i), length = std::hypot(gx, gy);
      // outwards from the centre both inside (towards the surface, phi rising) and outside
      const double cosine = (gx * x + gy * y) / (length * r);
      worstLength = std::max(worstLength, std::abs(length - 1));
      meanLength += length;
      worstAngle = std::max(worstAngle, std::acos(std::min(1.0, cosine)));
      ++cells;
    }
  ASSERT_GT(cells, n * n / 2);
  meanLength /= cells;
  std::printf("%d cells: |grad phi| %.4f on average, within %.3f of 1 everywhere; direction within %.1f degrees of radial\n",
              cells, meanLength, worstLength, worstAngle * 180 / M_PI);
  // The flood measures to the nearest cell centre across the edge, a distance off by up to half a
  // cell's diagonal and changing by steps: its differences over two cells are a unit length on
  // average within 3 %, and everywhere within 30 % of it and 25 degrees of the radial direction.
  EXPECT_NEAR(meanLength, 1.0, 0.03) << "the mask's gradient is not a distance's gradient on average";
  EXPECT_LT(worstLength, 0.3) << "the mask's gradient is not a distance's gradient (a unit vector)";
  EXPECT_LT(worstAngle, 25 * M_PI / 180) << "the mask's gradient does not point away from the disc";
  }
}
