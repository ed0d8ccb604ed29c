// Chapter 08's FXAA: the GPU pass against its CPU twin on a picture with edges of every
// orientation, a hard diagonal edge's staircase measured against the edge's exact coverage
// (lower after FXAA), and a flat region, even one with texture below the contrast threshold,
// left exactly as it was.
#include <gtest/gtest.h>

#include <cmath>

#include "fxaa.h"
#include "ray_caster_cpu.h"
#include "support/gl_environment.h"

using namespace going3d;
using sf::gl::Field;
using sf::gl::FieldSpec;

namespace {

Picture runFxaa(const Picture& in) {
  sf::test::context();
  static const sf::gl::ShaderLibrary shaders = sf::gl::ShaderLibrary::reference();
  Fxaa fxaa(shaders);
  Field colour(FieldSpec{in.width, in.height, 1, 4, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "test picture"});
  colour.upload(in.rgba);
  Field target(FieldSpec{in.width, in.height, 1, 4, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "test fxaa"});
  target.bindAsTarget();
  fxaa.draw(colour);
  Picture out(in.width, in.height);
  out.rgba = target.download();
  return out;
}

// The line y = y0 + slope x across the picture: above it white, below it a dark blue.
const Eigen::Vector4f kAbove(1, 1, 1, 1), kBelow(0.05f, 0.1f, 0.3f, 1);
constexpr float kSlope = 0.37f, kY0 = 9.3f;

// Each pixel coloured by whether its centre is above the line: the staircase.
Picture hardEdge(int w, int h) {
  Picture p(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) p.set(x, y, (y + 0.5f) > kY0 + kSlope * (x + 0.5f) ? kAbove : kBelow);
  return p;
}

// The share of pixel (x, y) above the line, by 64 x 64 subsamples: what a perfectly
// anti-aliased picture would show.
double coverage(int x, int y) {
  const int k = 64;
  int above = 0;
  for (int b = 0; b < k; ++b)
    for (int a = 0; a < k; ++a) above += (y + (b + 0.5) / k) > kY0 + kSlope * (x + (a + 0.5) / k);
  return double(above) / (k * k);
}

// The staircase measure: the mean |luma - the exact coverage's luma| over the pixels whose
// centre is within two pixels (vertically) of the line: those the edge crosses and their
// neighbours above and below.
double staircase(const Picture& p) {
  double sum = 0;
  int count = 0;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      if (std::abs((y + 0.5) - (kY0 + kSlope * (x + 0.5))) >= 2) continue;
      const double exact = luma(kBelow) + coverage(x, y) * (luma(kAbove) - luma(kBelow));
      sum += std::abs(luma(p.at(x, y)) - exact), ++count;
    }
  return sum / count;
}

}  // namespace

// The twin: every pixel. Both follow the same steps in fp32; the arithmetic differs by a few ulps
// (mix against a + f (b - a), fused multiply-adds): 1e-5 on colours of order 1. A branch on an
// exact tie (the orientation's two sums equal, as a picture of three flat colours gives) could go
// either way on either side, so each region here is shaded (its colour varies with the position)
// and no comparison is a tie.
TEST(FxaaTwin, MatchesEveryPixel) {
  const int w = 48, h = 40;
  Picture in(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float shade = 0.9f + 0.1f * std::sin(0.31f * x + 0.17f * y);
      Eigen::Vector4f c = (y + 0.5f) > kY0 + kSlope * (x + 0.5f) ? kAbove : kBelow;
      const float r = std::hypot(x + 0.5f - 30, y + 0.5f - 26);
      if (r < 7.5f) c = Eigen::Vector4f(0.9f, 0.2f, 0.1f, 0.5f);  // a disk: edges at every angle
      if (x > 6 && x < 14 && y > 2 && y < 30) c = Eigen::Vector4f(0.2f, 0.8f, 0.3f, 1);  // a bar: straight edges
      in.set(x, y, Eigen::Vector4f(c.x() * shade, c.y() * shade, c.z() * shade, c.w()));
    }
  const Picture gpu = runFxaa(in), cpu = fxaa(in);
  int changed = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      EXPECT_LT((gpu.at(x, y) - cpu.at(x, y)).cwiseAbs().maxCoeff(), 1e-5)
          << "pixel (" << x << ", " << y << "): GPU " << gpu.at(x, y).transpose() << ", CPU " << cpu.at(x, y).transpose();
      if ((cpu.at(x, y) - in.at(x, y)).cwiseAbs().maxCoeff() > 1e-3f) ++changed;
    }
  EXPECT_GT(changed, 40) << "FXAA must have changed the pixels along the edges";
}

// The hard edge's staircase falls: FXAA moves each pixel along the edge towards the coverage the
// line gives it. "Lowers" is asked with a margin (at least half of it gone) so that a blur by
// chance does not pass for it.
TEST(FxaaIndependent, LowersAHardEdgesStaircase) {
  const int w = 64, h = 48;
  const Picture hard = hardEdge(w, h);
  const double before = staircase(hard);
  const double afterGpu = staircase(runFxaa(hard)), afterCpu = staircase(fxaa(hard));
  EXPECT_LT(afterGpu, 0.5 * before) << "staircase before " << before << ", after " << afterGpu;
  EXPECT_LT(afterCpu, 0.5 * before) << "staircase before " << before << ", after " << afterCpu;
}

// Flat: one colour everywhere, and a grey with a texture whose luma range (0.02) is below the
// contrast threshold max(kFxaaContrastMin, kFxaaContrast * luma): both come out exactly as they went in.
TEST(FxaaIndependent, LeavesAFlatRegionUnchanged) {
  const int w = 32, h = 24;
  const Picture flat(w, h, Eigen::Vector4f(0.3f, 0.5f, 0.7f, 1));
  Picture textured(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float g = 0.5f + 0.01f * std::sin(1.7f * x + 0.4f * y * y);
      textured.set(x, y, Eigen::Vector4f(g, g, g, 1));
    }
  for (const Picture* in : {&flat, static_cast<const Picture*>(&textured)}) {
    const Picture gpu = runFxaa(*in), cpu = fxaa(*in);
    EXPECT_EQ(gpu.rgba, in->rgba) << "the GPU pass changed a flat region";
    EXPECT_EQ(cpu.rgba, in->rgba) << "the twin changed a flat region";
  }
}
