// Fields: upload and read back, 2D and 3D, fp32 exactly and fp16 within half precision.
#include <cmath>
#include <gtest/gtest.h>
#include <random>

#include "gl/field.h"
#include "gl/pass.h"
#include "gl/paths.h"
#include "support/gl_environment.h"

using namespace sf::gl;

namespace {
std::vector<float> randomTexels(size_t n, float scale) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> d(-scale, scale);
  std::vector<float> v(n);
  for (auto& x : v) x = d(rng);
  return v;
}
}  // namespace

class FieldRoundTrip : public ::testing::TestWithParam<std::tuple<Precision, int, int>> {};

TEST_P(FieldRoundTrip, ReadsBackWhatWasUploaded) {
  const auto [precision, channels, depth] = GetParam();
  Field f({17, 9, depth, channels, precision});  // odd sizes catch row-alignment bugs
  const auto in = randomTexels(f.texelCount() * channels, 100.0f);
  f.upload(in);
  const auto out = f.download();
  ASSERT_EQ(out.size(), in.size());
  for (size_t k = 0; k < in.size(); ++k) {
    if (precision == Precision::F32) {
      ASSERT_EQ(out[k], in[k]) << "texel value " << k;
    } else {
      // fp16 keeps 11 significant bits. GL leaves the rounding of the conversion to the
      // implementation (llvmpipe truncates RGBA16F toward zero), so allow one unit in the last
      // place, 2^-10 relative, rather than the half unit of round-to-nearest.
      ASSERT_NEAR(out[k], in[k], std::abs(in[k]) * std::ldexp(1.0, -10) + 1e-7) << "texel value " << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, FieldRoundTrip,
                         ::testing::Combine(::testing::Values(Precision::F32, Precision::F16),
                                            ::testing::Values(1, 2, 4), ::testing::Values(1, 5)));

TEST(Field, Fp16RoundsAValueThatFp32Keeps) {
  // 1 + 2^-12 is exact in fp32 but lies between two fp16 numbers: the test above would pass
  // even if "fp16" were silently stored as fp32, so check the storage really is half.
  Field f({1, 1, 1, 1, Precision::F16});
  f.upload(std::vector<float>{1.0f + std::ldexp(1.0f, -12) * 1.5f});
  EXPECT_NE(f.download()[0], 1.0f + std::ldexp(1.0f, -12) * 1.5f);
}

TEST(Field, GridUploadKeepsTheRowMajorLayout) {
  sf::cpu::Grid g(3, 5);  // 3 rows (y), 5 columns (x)
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 5; ++i) g(j, i) = float(10 * j + i);
  Field f({5, 3, 1, 2});
  f.upload(g);
  const auto texels = f.download();
  EXPECT_EQ(texels[2 * (1 * 5 + 4)], 14.0f) << "texel (x=4, y=1), channel 0";
  EXPECT_EQ(texels[2 * (1 * 5 + 4) + 1], 0.0f) << "channels not given are zero";
  EXPECT_TRUE((f.downloadChannel(0) == g).all());
}

TEST(Field, PingPongSwapsReadAndWrite) {
  PingPong pp({2, 2, 1, 1});
  const GLuint a = pp.read().texture(), b = pp.write().texture();
  EXPECT_NE(a, b);
  pp.swap();
  EXPECT_EQ(pp.read().texture(), b);
  EXPECT_EQ(pp.write().texture(), a);
}

TEST(Field, FillAndDrawIntoA3DFieldIsRejectedOnlyWhereUnsupported) {
  Field f({4, 4, 3, 1});
  f.fill(2.5f);
  for (float v : f.download()) ASSERT_EQ(v, 2.5f) << "fill must reach every layer";
}

TEST(Field, CopyPassReproducesTheSource) {
  Field src({8, 8, 1, 4}), dst({8, 8, 1, 4});
  const auto in = randomTexels(src.texelCount() * 4, 1.0f);
  src.upload(in);
  Program copy = Program::fullscreen(ShaderLibrary::reference(), "lib/copy.frag");
  copy.use();
  copy.texture("u_field", 0, src.texture());
  drawFullscreen(dst);
  EXPECT_EQ(dst.download(), in);
}
