// Chapter 08's liquid picture with its solids (the terrain and the stone of obstacles_3d.h, drawn
// from their signed distances beside the liquid's iso-surface): the GPU against castLiquid for a
// handful of rays of a scene with all three; a stone with no liquid shows its disc where the
// camera's projection puts it (every pixel's ray built here from the inverse of the projection and
// view matrices and met with the sphere in closed form), shaded by its closed-form normal; and a
// pool over a flat terrain hides the part of the terrain behind its surface, the terrain showing
// beside it in its own colour.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "ray_caster.h"
#include "ray_caster_cpu.h"
#include "render_bench.h"
#include "support/gl_environment.h"
#include "volume_view.h"

using namespace going3d;
using sf::cpu::Volume;
using sf::gl::Field;
using sf::gl::FieldSpec;

namespace {

// The GPU's liquid picture of `v` with the shapes of `obstacles` at t = 0, w x h pixels.
Picture render(const Volume& v, const Obstacles3& obstacles, const OrbitCamera& camera, const RenderSettings& settings, int w, int h) {
  sf::test::context();
  static const sf::gl::ShaderLibrary shaders = sf::gl::ShaderLibrary::reference();
  RayCaster caster(shaders, Look::Liquid);
  Field volume(FieldSpec{v.nx, v.ny, v.nz, 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "test density"});
  volume.upload(std::vector<float>(v.values.data(), v.values.data() + v.values.size()));
  Field target(FieldSpec{w, h, 1, 4, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "test picture"});
  Frame frame;
  frame.volume = &volume;
  frame.camera = camera;
  frame.settings = settings;
  frame.target = &target;
  frame.solids = [&obstacles](const sf::gl::Program& p) { bindSolids(p, obstacles, 0); };
  caster.draw(frame);
  Picture p(w, h);
  p.rgba = target.download();
  return p;
}

Obstacles3 stoneAlone(float x, float y, float z, float radius) {
  Obstacles3 o;
  o.stone = true;
  o.ball.x = x, o.ball.y = y, o.ball.z = z, o.ball.radius = radius;
  return o;
}

// A ray built from the camera's matrices alone: pixel (px, py)'s centre unprojected through the
// inverse of projection x view at the near and far planes (OpenGL's clip cube, z = -1 and +1).
Ray unprojected(const OrbitCamera& camera, float px, float py, int w, int h) {
  const Eigen::Matrix4f inverse = (camera.projection(float(w) / float(h)) * camera.view()).inverse();
  const float nx = 2 * px / float(w) - 1, ny = 2 * py / float(h) - 1;
  const Eigen::Vector4f nearH = inverse * Eigen::Vector4f(nx, ny, -1, 1), farH = inverse * Eigen::Vector4f(nx, ny, 1, 1);
  const Eigen::Vector3f nearP = nearH.head<3>() / nearH.w(), farP = farH.head<3>() / farH.w();
  return Ray{nearP, (farP - nearP).normalized()};
}

}  // namespace

// The twins: the liquid's picture with a terrain of two bumps and a stone standing in the pool
// (scene poolWithDrop of the bench), every seventh pixel against castLiquid with solidsOf's
// shapes; the same formulas in fp32 as the liquid's own twin test, so the same 1e-4.
TEST(RenderSolidsTwin, LiquidTerrainAndStoneMatchForAHandfulOfRays) {
  const Volume v = poolWithDrop(16);
  Obstacles3 o = stoneAlone(0.3f, 0.42f, 0.65f, 0.15f);
  o.terrain = true;
  o.ground.base = 0.12f;
  o.ground.bumps = {Bump3{0.7f, 0.3f, 0.25f, 0.15f}, Bump3{0.2f, 0.25f, 0.15f, 0.1f}};
  OrbitCamera camera;
  camera.distance = 1.6f;
  RenderSettings s;
  const int w = 56, h = 42;
  const Picture gpu = render(v, o, camera, s, w, h);
  const Solids solids = solidsOf(o, 0), terrainOnly{solids.terrain, {}}, stoneOnly{{}, solids.stone};
  int liquid = 0, terrain = 0, stone = 0;
  for (int y = 1; y < h; y += 3)
    for (int x = 2; x < w; x += 4) {
      const Ray ray = camera.rayThrough(x + 0.5f, y + 0.5f, w, h);
      const Eigen::Vector4f cpu = castLiquid(v, ray, s, solids);
      EXPECT_LT((gpu.at(x, y) - cpu).cwiseAbs().maxCoeff(), 1e-4) << "pixel (" << x << ", " << y << "): GPU "
                                                                 << gpu.at(x, y).transpose() << ", CPU " << cpu.transpose();
      // what the ray ends on: the shape without which its pixel would change
      if (cpu.w() == 0) continue;
      if (cpu == castLiquid(v, ray, s)) ++liquid;
      if (cpu != castLiquid(v, ray, s, stoneOnly)) ++terrain;
      if (cpu != castLiquid(v, ray, s, terrainOnly)) ++stone;
    }
  EXPECT_GE(liquid, 5) << "rays that end on the liquid";
  EXPECT_GE(terrain, 5) << "rays that end on the terrain";
  EXPECT_GE(stone, 5) << "rays that end on the stone";
}

// The stone alone (no liquid: a zero density) off the cube's centre, from the default camera
// brought closer.
// Every pixel's ray is built from the inverse of the camera's projection and view, and met with
// the sphere |x - c| = r in closed form: at distance d_perp from the centre its chord inside is
// 2 sqrt(r^2 - d_perp^2). The march samples the ray every h <= sqrt(3) / steps (the cube's
// diagonal cut into steps), so a chord longer than that holds a sample: the pixel must show the
// stone; a ray with d_perp > r never enters it: the pixel must show the background (only the
// grazing rays between may go either way). Where the ray meets the sphere well inside its disc
// (d_perp < 0.8 r) the colour is the stone's under the closed-form normal (x - c) / r; the
// bisection places the hit within h / 2^(bisections + 1) along the ray, which moves the normal by
// less than that over r cos(angle) (at most a few 1e-3 here), so 0.01.
TEST(RenderSolidsIndependent, StoneShowsItsDiscWhereTheProjectionPutsIt) {
  const float r = 0.18f;
  const Eigen::Vector3f c(0.62f, 0.45f, 0.38f);
  const Obstacles3 o = stoneAlone(c.x(), c.y(), c.z(), r);
  OrbitCamera camera;
  camera.distance = 1.5f;
  const RenderSettings s;
  const int w = 96, h = 72;
  const Picture gpu = render(Volume(16, 16, 16), o, camera, s, w, h);
  const float hMax = std::sqrt(3.0f) / float(s.steps);
  int hits = 0, misses = 0, shaded = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Ray ray = unprojected(camera, x + 0.5f, y + 0.5f, w, h);
      const Eigen::Vector3f oc = ray.origin - c;
      const float b = oc.dot(ray.direction), dPerp2 = oc.squaredNorm() - b * b;
      const Eigen::Vector4f got = gpu.at(x, y);
      if (dPerp2 > r * r) {
        EXPECT_EQ(got.w(), 0) << "pixel (" << x << ", " << y << ") is off the stone's disc";
        ++misses;
        continue;
      }
      if (2 * std::sqrt(r * r - dPerp2) <= hMax) continue;  // grazing: either
      EXPECT_EQ(got.w(), 1) << "pixel (" << x << ", " << y << ") is on the stone's disc";
      ++hits;
      if (dPerp2 < 0.64f * r * r) {
        const float t = -b - std::sqrt(r * r - dPerp2);
        const Eigen::Vector3f n = (ray.at(t) - c) / r;
        const Eigen::Vector3f expected =
            s.stoneColour.cwiseProduct(Eigen::Vector3f::Constant(s.ambient) + std::max(n.dot(s.lightDirection()), 0.0f) * s.lightColour);
        EXPECT_LT((got.head<3>() - expected).cwiseAbs().maxCoeff(), 0.01) << "pixel (" << x << ", " << y << "): GPU " << got.transpose()
                                                                          << ", expected " << expected.transpose();
        ++shaded;
      }
    }
  // The centre's own pixel, through the projection: on the disc.
  const Eigen::Vector4f clip = camera.projection(float(w) / float(h)) * camera.view() * Eigen::Vector4f(c.x(), c.y(), c.z(), 1);
  const int cx = int((clip.x() / clip.w() + 1) / 2 * w), cy = int((clip.y() / clip.w() + 1) / 2 * h);
  ASSERT_TRUE(cx >= 0 && cx < w && cy >= 0 && cy < h);
  EXPECT_EQ(gpu.at(cx, cy).w(), 1) << "the pixel the stone's centre projects to";
  EXPECT_GE(hits, 200) << "the disc covers a good part of the picture";
  EXPECT_GE(misses, w * h / 2);
  EXPECT_GE(shaded, 100);
}

// A pool over a flat terrain y = 0.2: the density 0.5 + 4 (0.4 - y) where x < 0.5 (its surface
// the plane y = 0.4, its normal (0, 1, 0) away from the cut at x = 0.5), none beyond. Seen from
// above at an angle, a ray that meets the plane y = 0.4 two cells or more on the pool's side of
// the cut ends on the liquid: its colour is the flat pool's (the model of ray_caster_cpu.h with n
// = (0, 1, 0), as in render_raycast_test.cpp) and not the terrain it would otherwise hit below; a
// ray that stays two cells or more beyond the cut down to the terrain ends on it, in the terrain's
// colour under n = (0, 1, 0). With the pool emptied, the first rays show the terrain too.
TEST(RenderSolidsIndependent, PoolHidesTheTerrainBehindIt) {
  const int n = 16;
  const Volume pool = sf::cpu::sampledAtCentres(n, [](float x, float y, float) { return x < 0.5f ? 0.5f + 4 * (0.4f - y) : 0.0f; });
  Obstacles3 o;
  o.terrain = true;
  o.ground.base = 0.2f;
  OrbitCamera camera;
  camera.yawDegrees = 90, camera.pitchDegrees = 40, camera.distance = 1.7f;  // from +x, the cut across the view
  const RenderSettings s;
  const int w = 64, h = 48;
  const Picture gpu = render(pool, o, camera, s, w, h), dry = render(Volume(n, n, n), o, camera, s, w, h);
  const Eigen::Vector3f up(0, 1, 0), l = s.lightDirection();
  const Eigen::Vector3f terrain = s.terrainColour.cwiseProduct(Eigen::Vector3f::Constant(s.ambient) + std::max(up.dot(l), 0.0f) * s.lightColour);
  const float margin = 2.0f / n;
  int hidden = 0, shown = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Ray ray = camera.rayThrough(x + 0.5f, y + 0.5f, w, h);
      if (ray.direction.y() >= 0) continue;
      float t0, t1;
      if (!enterCube(ray, &t0, &t1) || ray.at(t0).y() < 0.45f) continue;  // it enters above the pool
      const Eigen::Vector3f surface = ray.at((0.4f - ray.origin.y()) / ray.direction.y());
      const Eigen::Vector3f ground = ray.at((0.2f - ray.origin.y()) / ray.direction.y());
      auto awayFromWalls = [margin](const Eigen::Vector3f& p) { return p.x() > margin && p.x() < 1 - margin && p.z() > margin && p.z() < 1 - margin; };
      if (!awayFromWalls(surface)) continue;
      const Eigen::Vector4f got = gpu.at(x, y);
      if (surface.x() < 0.5f - margin) {
        const float facing = -ray.direction.y();
        const Eigen::Vector3f base = s.liquidColour.cwiseProduct(Eigen::Vector3f::Constant(s.ambient) + std::max(up.dot(l), 0.0f) * s.lightColour);
        const float fresnel = s.fresnelF0 + (1 - s.fresnelF0) * std::pow(1 - facing, 5.0f);
        const Eigen::Vector3f sky = s.horizon + std::clamp(facing, 0.0f, 1.0f) * (s.zenith - s.horizon);
        const Eigen::Vector3f liquid = base + fresnel * (sky - base);
        EXPECT_LT((got.head<3>() - liquid).cwiseAbs().maxCoeff(), 1e-4) << "pixel (" << x << ", " << y << "): GPU " << got.transpose()
                                                                       << ", the liquid " << liquid.transpose();
        if (awayFromWalls(ground)) {
          EXPECT_LT((dry.at(x, y).head<3>() - terrain).cwiseAbs().maxCoeff(), 1e-5) << "pixel (" << x << ", " << y << ") without the pool";
        }
        ++hidden;
      } else if (surface.x() > 0.5f + margin && ground.x() > 0.5f + margin && awayFromWalls(ground)) {
        EXPECT_LT((got.head<3>() - terrain).cwiseAbs().maxCoeff(), 1e-5) << "pixel (" << x << ", " << y << "): GPU " << got.transpose()
                                                                        << ", the terrain " << terrain.transpose();
        ++shown;
      }
      EXPECT_EQ(got.w(), 1);
    }
  EXPECT_GE(hidden, 30) << "pixels where the pool hides the terrain";
  EXPECT_GE(shown, 30) << "pixels where the terrain shows beside the pool";
}
