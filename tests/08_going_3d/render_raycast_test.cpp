// Chapter 08's ray caster: both looks on the GPU against their CPU twins for a handful of rays,
// the smoke's light volume against its twin, and the independent answers: the transmittance
// through a uniform cube along an axis is exp(-sigma rho L), towards the light as towards the eye
// (the light volume and the far side's darker smoke in closed form); the picture lit through the
// light volume stays within a bound of the light march from every sample it replaced; the march
// stops at the first sample below kOpaque; a sphere's silhouette has
// the radius the camera's geometry gives, within a pixel, centred; and 64 steps stay within a
// bound derived from the quadrature against 1024 on an analytic profile; a flat pool is shaded
// with the normal its plane has.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "ray_caster.h"
#include "ray_caster_cpu.h"
#include "render_bench.h"
#include "support/gl_environment.h"

using namespace going3d;
using sf::cpu::Volume;
using sf::gl::Field;
using sf::gl::FieldSpec;

namespace {

constexpr double kPi = 3.14159265358979;

// The volume in channel `channel` of an RGBA 3D field (the other channels hold decoys), so that
// the caster's channel is tested too.
Field upload(const Volume& v, int channel = 2) {
  Volume decoy(v.nx, v.ny, v.nz, 7.0f);
  std::vector<const Volume*> channels(4, &decoy);
  channels[channel] = &v;
  Field f(FieldSpec{v.nx, v.ny, v.nz, 4, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "test density"});
  f.upload(sf::cpu::interleaveVolumes(channels));
  return f;
}

// The GPU's picture of `v` from `camera` with `settings`, w x h pixels.
Picture render(Look look, const Volume& v, const OrbitCamera& camera, const RenderSettings& settings, int w, int h) {
  sf::test::context();
  static const sf::gl::ShaderLibrary shaders = sf::gl::ShaderLibrary::reference();
  RayCaster caster(shaders, look);
  const Field volume = upload(v);
  Field target(FieldSpec{w, h, 1, 4, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "test picture"});
  Frame frame;
  frame.volume = &volume;
  frame.channel = 2;
  frame.camera = camera;
  frame.settings = settings;
  frame.target = &target;
  caster.draw(frame);
  Picture p(w, h);
  p.rgba = target.download();
  return p;
}

// The GPU's light volume of `v` (the pass "light volume (smoke)") with `settings`, read back.
Volume lightOnGpu(const Volume& v, const RenderSettings& settings) {
  sf::test::context();
  static const sf::gl::ShaderLibrary shaders = sf::gl::ShaderLibrary::reference();
  RayCaster caster(shaders, Look::Smoke);
  const Field volume = upload(v);
  Field target(FieldSpec{4, 4, 1, 4, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "test picture"});
  Frame frame;
  frame.volume = &volume;
  frame.channel = 2;
  frame.settings = settings;
  frame.target = &target;
  caster.drawLight(frame);
  return caster.downloadLight();
}

using Method = RenderSettings::LightMethod;
const char* nameOf(Method m) { return m == Method::Sweep ? "sweep" : "march"; }

OrbitCamera alongMinusZ(float distance = 2.5f) {
  OrbitCamera c;
  c.yawDegrees = 0, c.pitchDegrees = 0, c.distance = distance;
  return c;
}

// A lopsided smoke (no symmetry a march in the wrong order or a shifted sample could hide behind).
Volume lopsidedSmoke(int n) {
  return sf::cpu::sampledAtCentres(n, [](float x, float y, float z) {
    return 1.5f * std::exp(-((x - 0.35f) * (x - 0.35f) + (y - 0.55f) * (y - 0.55f) + (z - 0.7f) * (z - 0.7f)) / 0.02f) +
           0.6f * std::exp(-((x - 0.65f) * (x - 0.65f) + (y - 0.4f) * (y - 0.4f) + (z - 0.3f) * (z - 0.3f)) / 0.04f) + 0.2f * x;
  });
}

}  // namespace

// The twins: the GPU's pixel and castSmoke / castLiquid's ray through the same pixel centre.
// Both compute in fp32 from the same formulas and trilinear samples; what differs is the order
// of floating-point operations (mix against a + f (b - a), fused multiply-adds), a few ulps on
// each of the at most a few thousand operations a ray takes, so 1e-4 on colours of order 1.
TEST(RayCasterTwin, SmokeMatchesForAHandfulOfRays) {
  const Volume v = lopsidedSmoke(16);
  OrbitCamera camera;  // the default view, from above at an angle
  RenderSettings s;
  s.steps = 48;
  s.sigma = 6;
  const int w = 40, h = 30;
  const Picture gpu = render(Look::Smoke, v, camera, s, w, h);
  int seen = 0;
  for (int y = 2; y < h; y += 5)
    for (int x = 3; x < w; x += 7) {
      const Eigen::Vector4f cpu = castSmoke(v, camera.rayThrough(x + 0.5f, y + 0.5f, w, h), s);
      EXPECT_LT((gpu.at(x, y) - cpu).cwiseAbs().maxCoeff(), 1e-4) << "pixel (" << x << ", " << y << "): GPU "
                                                                 << gpu.at(x, y).transpose() << ", CPU " << cpu.transpose();
      if (cpu.w() > 0.05f) ++seen;
    }
  EXPECT_GE(seen, 10) << "most of the rays must cross smoke for the comparison to mean something";
}

// The light volume: every cell's march to the light on the GPU against lightVolume's, the same
// formulas in fp32 (a sum of at most light_steps trilinear samples under one exp), so 1e-5 on
// transmittances of order 1. The light comes from the side and above at an angle, so no axis of
// the march can be swapped or dropped unseen, and the smoke is lopsided.
// Both ways of making it: the march, and the sweep (a product of at most n factors, each one
// exp and a bilinear blend of the layer before), whose layers here run across x, and, for a
// light from above and behind, across y from its top: the same 1e-5.
TEST(RayCasterTwin, LightVolumeMatchesItsTwin) {
  const Volume v = lopsidedSmoke(16);
  for (Method method : {Method::March, Method::Sweep})
    for (const Eigen::Vector3f& light : {Eigen::Vector3f(0.7f, 0.5f, -0.3f), Eigen::Vector3f(-0.3f, 0.8f, -0.5f)}) {
      RenderSettings s;
      s.sigma = 6;
      s.towardsLight = light;
      s.lightMethod = method;
      const Volume gpu = lightOnGpu(v, s), cpu = lightVolume(v, s);
      double largest = 0, darkest = 1;
      for (Eigen::Index k = 0; k < cpu.values.size(); ++k) {
        largest = std::max(largest, std::abs(double(gpu.values[k]) - cpu.values[k]));
        darkest = std::min(darkest, double(cpu.values[k]));
      }
      EXPECT_LT(largest, 1e-5) << "the light volume on the GPU against its twin, " << nameOf(method) << ", light " << light.transpose();
      EXPECT_LT(darkest, 0.5) << "some cells must lie in the smoke's shadow for the comparison to mean something";
    }
}

TEST(RayCasterTwin, LiquidMatchesForAHandfulOfRays) {
  const Volume v = poolWithDrop(16);
  OrbitCamera camera;
  camera.distance = 1.4f;  // the cube fills the picture
  RenderSettings s;
  const int w = 40, h = 30;
  const Picture gpu = render(Look::Liquid, v, camera, s, w, h);
  int hits = 0, misses = 0;
  for (int y = 2; y < h; y += 5)
    for (int x = 3; x < w; x += 7) {
      const Eigen::Vector4f cpu = castLiquid(v, camera.rayThrough(x + 0.5f, y + 0.5f, w, h), s);
      EXPECT_LT((gpu.at(x, y) - cpu).cwiseAbs().maxCoeff(), 1e-4) << "pixel (" << x << ", " << y << "): GPU "
                                                                 << gpu.at(x, y).transpose() << ", CPU " << cpu.transpose();
      (cpu.w() > 0 ? hits : misses) += 1;
    }
  EXPECT_GE(hits, 8) << "rays that reach the surface";
  EXPECT_GE(misses, 2) << "rays that miss it";
}

// The Beer-Lambert law: through a uniform density rho the transmittance over a length L is
// exp(-sigma rho L) exactly, and the march reproduces it exactly (each step's exp(-sigma rho h)
// multiplies up to it), whatever its steps. With no shadows (light_steps = 0) the emitted colour
// is the constant e = smokeColour (ambient + lightColour), and front-to-back compositing sums it
// to e (1 - T) over the background's T b. Along -z through the middle, L = 1; for rays that go
// in through the face z = 1 and out through z = 0, L = 1 / |d_z|.
TEST(RayCasterIndependent, UniformCubeTransmittanceIsBeerLambert) {
  const float rho = 0.75f, sigma = 2.0f;
  const Volume v(12, 12, 12, rho);
  OrbitCamera camera = alongMinusZ(4);
  camera.fovDegrees = 20;  // most of the picture sees both z faces
  RenderSettings s;
  s.sigma = sigma, s.lightSteps = 0, s.steps = 37;
  const int w = 16, h = 12;
  const Picture gpu = render(Look::Smoke, v, camera, s, w, h);
  const Eigen::Vector3f e = s.smokeColour.cwiseProduct(Eigen::Vector3f::Constant(s.ambient) + s.lightColour);
  int checked = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Ray ray = camera.rayThrough(x + 0.5f, y + 0.5f, w, h);
      const float tIn = (1 - ray.origin.z()) / ray.direction.z(), tOut = (0 - ray.origin.z()) / ray.direction.z();
      const Eigen::Vector3f in = ray.at(tIn), out = ray.at(tOut);
      if (in.head<2>().minCoeff() < 0 || in.head<2>().maxCoeff() > 1 || out.head<2>().minCoeff() < 0 || out.head<2>().maxCoeff() > 1)
        continue;  // the ray leaves through a side face
      const double L = 1 / std::abs(double(ray.direction.z()));
      const double T = std::exp(-sigma * rho * L);
      for (const Eigen::Vector4f& got : {gpu.at(x, y), castSmoke(v, ray, s)}) {
        EXPECT_NEAR(1 - got.w(), T, 2e-6) << "pixel (" << x << ", " << y << "), L = " << L;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], e[c] * (1 - T) + T * s.background[c], 2e-6);
      }
      ++checked;
    }
  EXPECT_GE(checked, 40) << "the rays through both z faces";
  // And along the axis itself, L = 1: the middle four pixels are within 1e-3 of it.
  EXPECT_NEAR(1 - gpu.at(w / 2, h / 2).w(), std::exp(-sigma * rho), 2e-3);
}

// The light volume through a uniform cube lit along +x: from the centre of cell i the light
// crosses L = 1 - x_i of density rho to the face x = 1, so T_light = exp(-sigma rho (1 - x_i)),
// the midpoint sum exact on a uniform density whatever the light's steps, at every cell alike
// across y and z. The sweep's layers run across x: each reads the layer before at a cell centre
// (the bilinear blend exact there) and multiplies by exp(-sigma rho dx), the first exp(-sigma
// rho dx / 2), so it too is exact, up to the rounding of its n products. By the march and the
// sweep, on the GPU and its twin.
TEST(RayCasterIndependent, UniformCubeLitAlongXHasBeerLambertLight) {
  const float rho = 0.75f, sigma = 2.0f;
  const int n = 12;
  const Volume v(n, n, n, rho);
  for (Method method : {Method::March, Method::Sweep}) {
    RenderSettings s;
    s.sigma = sigma, s.lightSteps = 7, s.lightMethod = method;
    s.towardsLight = Eigen::Vector3f(1, 0, 0);
    const Volume gpu = lightOnGpu(v, s), cpu = lightVolume(v, s);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const double expected = std::exp(-sigma * rho * (1 - (i + 0.5) / n));
          EXPECT_NEAR(gpu(i, j, k), expected, 2e-6) << nameOf(method) << ", GPU, cell (" << i << ", " << j << ", " << k << ")";
          EXPECT_NEAR(cpu(i, j, k), expected, 2e-6) << nameOf(method) << ", CPU, cell (" << i << ", " << j << ", " << k << ")";
        }
  }
}

// The sweep across the axes: a uniform cube lit from (0.5, 0.85, -0.3), its layers across y from
// the top. The exact light at a cell is T*(x) = exp(-sigma rho L(x)), L the chord from x to the
// cube's exit towards the light (the slab test, here in double); the march from every cell is
// exact on it (a uniform density), so T* is also the full march's. The sweep's midpoint sample of
// a uniform density is exact too, so it errs only where it blends the layer before between its
// cell centres:
//   T(x) - T*(x) = exp(-sigma rho s) (B[T - T*](y) + B[T*](y) - T*(y)),
// B the bilinear blend, a convex combination that makes no error larger: each layer adds the
// blend's error on the exact light, second order (h^2 / 8 |T*''|) where T* is smooth, first
// order (h / 4 |jump of dT*/da|) on the planes where the exit changes faces, which contain the
// light's direction, so that the error gathers along them, smoothed as it goes (the sweep is a
// numerical diffusion of the shadow). The band stated for this cube (16^3, sigma rho = 1.5, an
// optical depth up to 2.3 along the light): 0.1 at any cell, 0.03 RMS over the cells, on the GPU
// and its twin; both keep the light's order (a cell's light no more than its neighbour's nearer
// the light along y, up to 1e-5).
TEST(RayCasterIndependent, UniformCubeLitAcrossTheAxesStaysWithinTheSweepsBand) {
  const float rho = 0.75f, sigma = 2.0f;
  const int n = 16;
  const Volume v(n, n, n, rho);
  RenderSettings s;
  s.sigma = sigma, s.lightMethod = Method::Sweep;
  s.towardsLight = Eigen::Vector3f(0.5f, 0.85f, -0.3f);
  const Eigen::Vector3d l = s.lightDirection().cast<double>();
  ASSERT_EQ(sweepAxes(s.lightDirection())[2], 1) << "the layers run across y";
  auto exact = [&](int i, int j, int k) {
    const Eigen::Vector3d x((i + 0.5) / n, (j + 0.5) / n, (k + 0.5) / n);
    double chord = 1e30;
    for (int a = 0; a < 3; ++a) chord = std::min(chord, ((l[a] > 0 ? 1.0 : 0.0) - x[a]) / l[a]);
    return std::exp(-double(sigma) * rho * chord);
  };
  const Volume gpu = lightOnGpu(v, s), cpu = lightVolume(v, s);
  for (const Volume* got : {&gpu, &cpu}) {
    const char* which = got == &gpu ? "GPU" : "CPU";
    double largest = 0, sum = 0;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const double d = std::abs(double((*got)(i, j, k)) - exact(i, j, k));
          largest = std::max(largest, d), sum += d * d;
          if (j + 1 < n) {
            EXPECT_LE((*got)(i, j, k), (*got)(i, j + 1, k) + 1e-5) << which << ", cell (" << i << ", " << j << ", " << k << ")";
          }
        }
    EXPECT_LT(largest, 0.1) << which << ": the largest error against exp(-sigma rho L)";
    EXPECT_LT(std::sqrt(sum / (n * n * n)), 0.03) << which << ": the RMS error";
    EXPECT_GT(largest, 1e-4) << which << ": the blend errs somewhere (else the test compares the sweep with itself)";
  }
}

// The smoke lit from one side is darker on the far side by the closed-form amount. The same cube
// lit along +x, seen along -z by rays at the height of cell centres x_i: the light volume is read
// at its own centres in x and is uniform in y and z, so each sample emits e_i = smokeColour
// (ambient + lightColour exp(-sigma rho (1 - x_i))), and front-to-back compositing sums them to
// e_i (1 - T) + T background with T = exp(-sigma rho) (the uniform cube's test): the colour falls
// from the lit face to the far one as exp(-sigma rho (1 - x_i)) does.
TEST(RayCasterIndependent, SmokeLitFromOneSideIsDarkerOnTheFarSide) {
  const float rho = 0.75f, sigma = 2.0f;
  const int n = 12;
  const Volume v(n, n, n, rho);
  RenderSettings s;
  s.sigma = sigma, s.lightSteps = 7, s.steps = 40;
  s.towardsLight = Eigen::Vector3f(1, 0, 0);
  const Volume light = lightVolume(v, s);
  const double T = std::exp(-sigma * rho);
  double nearSide = 0, farSide = 0;
  for (int i = 0; i < n; ++i) {
    const float x = (i + 0.5f) / n;
    const Ray ray{Eigen::Vector3f(x, 0.37f, 3), Eigen::Vector3f(0, 0, -1)};
    const Eigen::Vector4f got = castSmoke(v, light, ray, s);
    const double lit = std::exp(-sigma * rho * (1 - x));
    for (int c = 0; c < 3; ++c) {
      const double e = s.smokeColour[c] * (s.ambient + s.lightColour[c] * lit);
      EXPECT_NEAR(got[c], e * (1 - T) + T * s.background[c], 2e-6) << "column x = " << x << ", channel " << c;
    }
    EXPECT_NEAR(1 - got.w(), T, 2e-6);
    if (i == 0) farSide = got.x();
    if (i == n - 1) nearSide = got.x();
  }
  EXPECT_NEAR(nearSide - farSide,
              s.smokeColour.x() * s.lightColour.x() * (1 - T) * (std::exp(-sigma * rho * 0.5 / n) - std::exp(-sigma * rho * (1 - 0.5 / n))), 4e-6);
}

// The light volume against the light march from every sample it replaced, on the bench's puff
// (smokePuff, 32^3, the default light and light_steps). The two differ only in T_light at a
// sample x: the march from x itself against the trilinear blend of the marches from the eight
// cell centres around it. The opacity does not depend on the light, so both marches take the same
// samples with the same weights w_i = T_i alpha_i (the transmittance in front times the sample's
// absorption); sample i's emitted colour differs by smokeColour lightColour |dT_light(x_i)|, so
// per pixel |d rgb| <= max_c (smokeColour lightColour)_c sum_i w_i |dT_light(x_i)|. The test
// computes that bound for every pixel from the CPU's marches along the picture's own rays, holds
// the GPU's picture to it (plus the twins' 1e-4), and states the tolerance the bound itself must
// keep: 0.01 in any channel at any pixel, 0.001 in RMS over the picture.
TEST(RayCasterIndependent, LightVolumePictureStaysWithinBoundOfTheLightMarch) {
  const Volume v = smokePuff(32);
  const OrbitCamera camera;
  RenderSettings s;
  const int w = 48, h = 36;
  const Picture gpu = render(Look::Smoke, v, camera, s, w, h);
  const Volume light = lightVolume(v, s);
  const double brightest = s.smokeColour.cwiseProduct(s.lightColour).maxCoeff();
  double largest = 0, sum = 0;
  int seen = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Ray ray = camera.rayThrough(x + 0.5f, y + 0.5f, w, h);
      double weighted = 0;  // sum_i w_i |dT_light(x_i)|
      float t0, t1;
      if (enterCube(ray, &t0, &t1)) {
        const float step = (t1 - t0) / float(s.steps);
        double T = 1;
        for (int i = 0; i < s.steps && T >= kOpaque; ++i) {
          const Eigen::Vector3f p = ray.at(t0 + (float(i) + 0.5f) * step);
          const double alpha = 1 - std::exp(-s.sigma * std::max(double(sampleAt(v, p)), 0.0) * step);
          weighted += T * alpha * std::abs(double(sampleAt(light, p)) - lightMarch(v, p, s));
          T *= 1 - alpha;
        }
      }
      const double bound = brightest * weighted + 1e-4;
      EXPECT_LT(bound, 0.01) << "pixel (" << x << ", " << y << "): the stated tolerance";
      const Eigen::Vector4f marched = castSmokeLitByMarch(v, ray, s);
      const Eigen::Vector4f got = gpu.at(x, y);
      const double d = (got.head<3>() - marched.head<3>()).cwiseAbs().maxCoeff();
      EXPECT_LE(d, bound) << "pixel (" << x << ", " << y << "): light volume " << got.transpose() << ", light march " << marched.transpose();
      EXPECT_NEAR(got.w(), marched.w(), 1e-4) << "pixel (" << x << ", " << y << "): the opacity does not depend on the light";
      largest = std::max(largest, d), sum += d * d;
      if (marched.w() > 0.05f) ++seen;
    }
  EXPECT_LT(std::sqrt(sum / (w * h)), 0.001) << "RMS over the picture";
  EXPECT_GE(seen, w * h / 10) << "the puff must fill a part of the picture";
  EXPECT_GT(largest, 1e-4) << "the two lights differ somewhere (else the test compares one with itself)";
}

// Early termination: with sigma rho h = -ln 0.4 each step leaves 0.4 of the transmittance, 0.4,
// 0.16, ...; the first below kOpaque = 1/256 is 0.4^7 (0.4^6 is 5 % above it), and there the
// march stops: the opacity is 1 - 0.4^7, not the 1 - 0.4^64 the whole chord would give. A ray a
// little off the axis has a chord L = 1 / |d_z| and steps of L / 64: it stops after 7 steps too,
// at T = 0.4^(7 L).
TEST(RayCasterIndependent, TheMarchStopsAtTheFirstSampleBelowOpaque) {
  RenderSettings s;
  s.steps = 64, s.lightSteps = 0;
  s.sigma = float(-64 * std::log(0.4));  // h = 1/64 along the axis, rho = 1
  const Volume v(8, 8, 8, 1.0f);
  const OrbitCamera camera = alongMinusZ();
  const Ray axis{camera.eye(), Eigen::Vector3f(0, 0, -1)};
  EXPECT_NEAR(castSmoke(v, axis, s).w(), 1 - std::pow(0.4, 7), 1e-6);
  const Picture gpu = render(Look::Smoke, v, camera, s, 8, 8);
  const double L = 1 / std::abs(double(camera.rayThrough(4.5f, 4.5f, 8, 8).direction.z()));
  EXPECT_NEAR(1 - gpu.at(4, 4).w(), std::pow(0.4, 7 * L), 1e-6) << "the march went on past T < 1/256 (or stopped early)";
}

// A sphere of radius R at the cube's centre, seen from distance d along -z: its silhouette is the
// cone of half-angle asin(R / d), a circle of radius tan(asin(R / d)) / tan(fov / 2) * h / 2
// pixels about the picture's centre. The density rho = 0.5 + 4 (R^2 - r^2) crosses the level
// 0.5 at r = R; trilinear interpolation of r^2 errs by at most 3 dx^2 / 4 (a quarter cell^2 per
// axis), moving the surface by 3 dx^2 / (4 * 8 R) domain units, far below a pixel. The
// silhouette's area in pixels gives its radius; the hit pixels' centroid its centre (the
// picture, the grid and the sampling are all mirror symmetric about it).
TEST(RayCasterIndependent, SphereSilhouetteRadiusWithinAPixel) {
  const float R = 0.3f;
  const Volume v = sf::cpu::sampledAtCentres(32, [R](float x, float y, float z) {
    return 0.5f + 4 * (R * R - ((x - 0.5f) * (x - 0.5f) + (y - 0.5f) * (y - 0.5f) + (z - 0.5f) * (z - 0.5f)));
  });
  OrbitCamera camera = alongMinusZ(2.2f);
  camera.fovDegrees = 40;
  const int w = 96, h = 80;
  const Picture gpu = render(Look::Liquid, v, camera, RenderSettings(), w, h);
  double hits = 0, sx = 0, sy = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (gpu.at(x, y).w() > 0.5f) hits += 1, sx += x + 0.5, sy += y + 0.5;
  const double tanHalf = std::tan(camera.fovDegrees / 2 * kPi / 180);
  const double expected = std::tan(std::asin(R / camera.distance)) / tanHalf * h / 2;
  EXPECT_NEAR(std::sqrt(hits / kPi), expected, 1.0) << "silhouette radius in pixels";
  EXPECT_NEAR(sx / hits, w / 2.0, 0.25) << "centred across";
  EXPECT_NEAR(sy / hits, h / 2.0, 0.25) << "centred up";
}

// A flat pool, rho = 0.5 + 4 (0.4 - y): the level 0.5 is the plane y = 0.4, and the density's
// gradient is (0, -4, 0) everywhere (trilinear interpolation and centred differences are exact for
// a linear field, up to the walls' clamp, which the hits stay away from), so the normal is
// n = (0, 1, 0) at every hit. Each ray that enters the cube above the pool and crosses the plane
// inside the cube (two cells from the walls) then shows the model of ray_caster_cpu.h with that n, computed here: a diffuse
// term n.l, Schlick's fresnel with cos = n.(-d), and the sky seen along reflect(d, n) = (d_x,
// -d_y, d_z).
TEST(RayCasterIndependent, FlatPoolIsShadedWithAnUpwardNormal) {
  const Volume v = sf::cpu::sampledAtCentres(16, [](float, float y, float) { return 0.5f + 4 * (0.4f - y); });
  OrbitCamera camera;
  camera.yawDegrees = 20, camera.pitchDegrees = 35, camera.distance = 1.6f;
  const RenderSettings s;
  const int w = 32, h = 24;
  const Picture gpu = render(Look::Liquid, v, camera, s, w, h);
  const Eigen::Vector3f n(0, 1, 0), l = s.lightDirection();
  int checked = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Ray ray = camera.rayThrough(x + 0.5f, y + 0.5f, w, h);
      if (ray.direction.y() >= 0) continue;
      float t0, t1;
      if (!enterCube(ray, &t0, &t1) || ray.at(t0).y() < 0.45f) continue;  // it enters above the pool
      const Eigen::Vector3f surface = ray.at((0.4f - ray.origin.y()) / ray.direction.y());
      const float margin = 2.0f / 16;  // two cells from the side walls
      if (surface.x() < margin || surface.x() > 1 - margin || surface.z() < margin || surface.z() > 1 - margin) continue;
      const Eigen::Vector3f base = s.liquidColour.cwiseProduct(Eigen::Vector3f::Constant(s.ambient) + std::max(n.dot(l), 0.0f) * s.lightColour);
      const float facing = -ray.direction.y();
      const float fresnel = s.fresnelF0 + (1 - s.fresnelF0) * std::pow(1 - facing, 5.0f);
      const float reflectedUp = std::clamp(-ray.direction.y(), 0.0f, 1.0f);
      const Eigen::Vector3f sky = s.horizon + reflectedUp * (s.zenith - s.horizon);
      const Eigen::Vector3f expected = base + fresnel * (sky - base);
      const Eigen::Vector4f got = gpu.at(x, y);
      EXPECT_EQ(got.w(), 1) << "pixel (" << x << ", " << y << ") misses the pool";
      EXPECT_LT((got.head<3>() - expected).cwiseAbs().maxCoeff(), 1e-4) << "pixel (" << x << ", " << y << "): GPU "
                                                                       << got.transpose() << ", expected " << expected.transpose();
      ++checked;
    }
  EXPECT_GE(checked, 30);
}

// 64 steps against 1024 on rho(z) = 0.5 + a cos(pi z), seen along -z without shadows. Both march
// the same trilinear interpolant g of the cell values (linear in z between cell centres, flat in
// the half cells at the walls); each sums sigma g at the midpoints of N steps of h = chord / N,
// the midpoint rule. Its error on one step is |int (g(t) - g(m) - g'(m)(t - m)) dt| <= V h^2 / 4,
// V the variation of g' over the step, so over the chord |tau_N - tau| <= sigma V_chord h^2 / 4.
// Along the ray g' = (dz/dt) rho_I'(z) with |dz/dt| <= 1, and the interpolant's slopes are
// f'(xi_k) at points xi_k between the cell centres (the mean value theorem), so
// V <= 2 max|f'| + int_0^1 |f''| = 2 pi a + pi^2 a (2 / pi) = 4 pi a. The transmittance
// exp(-tau) is 1-Lipschitz for tau >= 0 and the colour is e + T (b - e) (the uniform cube's
// test), so per pixel
//   |T_64 - T_1024| <= sigma pi a (h_64^2 + h_1024^2),  |rgb_64 - rgb_1024| <= |b - e| that.
// (fp32 rounding adds a few 1e-6.)
TEST(RayCasterIndependent, SixtyFourStepsWithinTheirQuadratureBound) {
  const float a = 0.4f, sigma = 2.0f;
  const Volume v = sf::cpu::sampledAtCentres(32, [a](float, float, float z) { return 0.5f + a * std::cos(float(kPi) * z); });
  const OrbitCamera camera = alongMinusZ(2.2f);
  RenderSettings s;
  s.sigma = sigma, s.lightSteps = 0;
  const int w = 24, h = 18;
  s.steps = 64;
  const Picture coarse = render(Look::Smoke, v, camera, s, w, h);
  s.steps = 1024;
  const Picture fine = render(Look::Smoke, v, camera, s, w, h);
  const Eigen::Vector3f e = s.smokeColour.cwiseProduct(Eigen::Vector3f::Constant(s.ambient) + s.lightColour);
  int crossing = 0;
  double largest = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float t0, t1;
      if (!enterCube(camera.rayThrough(x + 0.5f, y + 0.5f, w, h), &t0, &t1)) continue;
      const double chord = t1 - t0, h64 = chord / 64, h1024 = chord / 1024;
      const double bound = sigma * kPi * a * (h64 * h64 + h1024 * h1024) + 5e-6;
      const double dT = std::abs(double(coarse.at(x, y).w()) - fine.at(x, y).w());
      EXPECT_LE(dT, bound) << "pixel (" << x << ", " << y << ")";
      for (int c = 0; c < 3; ++c)
        EXPECT_LE(std::abs(double(coarse.at(x, y)[c]) - fine.at(x, y)[c]), std::abs(s.background[c] - e[c]) * (bound - 5e-6) + 5e-6);
      largest = std::max(largest, dT);
      ++crossing;
    }
  EXPECT_GE(crossing, w * h / 4);
  EXPECT_GT(largest, 0) << "the two marches differ somewhere (else the test compares one with itself)";
}
