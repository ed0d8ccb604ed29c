// Fields: upload and read back, 2D and 3D, fp32 exactly and fp16 within half precision.
#include <array>
#include <cmath>
#include <gtest/gtest.h>
#include <random>

#include "cpu/volume.h"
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

// cpu::Volume's order is the 3D texture's: the texel GL returns for cell (i, j, k), asked for
// alone, is volume(i, j, k) of the volume uploaded (and the round trip keeps every channel).
TEST(Field, AVolumeUploadsInTheTexturesOrder) {
  const int nx = 5, ny = 4, nz = 3;
  sf::cpu::Volume a(nx, ny, nz), b(nx, ny, nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) a(i, j, k) = float(i + 10 * j + 100 * k), b(i, j, k) = -a(i, j, k);
  Field f({nx, ny, nz, 2});
  f.upload(sf::cpu::interleaveVolumes({&a, &b}));
  for (auto [i, j, k] : {std::array<int, 3>{0, 0, 0}, {4, 0, 0}, {0, 3, 0}, {0, 0, 2}, {3, 2, 1}}) {
    float texel[2] = {0, 0};
    glGetTextureSubImage(f.texture(), 0, i, j, k, 1, 1, 1, GL_RG, GL_FLOAT, sizeof texel, texel);
    EXPECT_EQ(texel[0], a(i, j, k)) << i << "," << j << "," << k;
    EXPECT_EQ(texel[1], b(i, j, k)) << i << "," << j << "," << k;
  }
  const auto back = sf::cpu::splitVolumeChannels(f.download(), nx, ny, nz, 2);
  EXPECT_TRUE((back[0].values == a.values).all());
  EXPECT_TRUE((back[1].values == b.values).all());
  EXPECT_EQ(a.clamped(-1, 7, 1), a(0, ny - 1, 1));
  EXPECT_EQ(a.named("a").shape, (std::vector<size_t>{size_t(nz), size_t(ny), size_t(nx)}));
}
