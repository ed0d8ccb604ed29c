// Chapter 08's stone picked and dragged in the 3D view (volume_view.h): the picking ray's hit on
// a sphere in closed form; the ray through the point the camera's matrices project the stone's
// centre to passes through that centre and meets the stone at |eye - c| - r; and a drag from
// there leaves the stone's centre under the mouse: where the ray through the brush's new point,
// unprojected here through the inverse of the camera's matrices, meets the horizontal plane
// through the centre. And the stroke is its press's (Liquid3D::mouse): pressed on empty space it
// turns the camera even across the stone, pressed on the stone it drags it.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "camera.h"
#include "liquid_fixture.h"
#include "support/gl_environment.h"
#include "volume_view.h"

using namespace going3d;

namespace {

constexpr int kWidth = 1024, kHeight = 768;

// The brush (the window's: x across the picture in [0, 1], y up in the same unit) at the pixel
// the camera's projection and view matrices send the point p to.
sf::app::Brush brushAt(const OrbitCamera& camera, const Eigen::Vector3f& p) {
  const Eigen::Vector4f clip = camera.projection(float(kWidth) / kHeight) * camera.view() * Eigen::Vector4f(p.x(), p.y(), p.z(), 1);
  sf::app::Brush b;
  b.x = (clip.x() / clip.w() + 1) / 2;
  b.y = (clip.y() / clip.w() + 1) / 2 * kHeight / kWidth;
  return b;
}

// The ray through the brush's point from the inverse of projection x view (near to far plane).
Ray unprojected(const OrbitCamera& camera, const sf::app::Brush& b) {
  const Eigen::Matrix4f inverse = (camera.projection(float(kWidth) / kHeight) * camera.view()).inverse();
  const float nx = 2 * b.x - 1, ny = 2 * b.y * kWidth / kHeight - 1;
  const Eigen::Vector4f nearH = inverse * Eigen::Vector4f(nx, ny, -1, 1), farH = inverse * Eigen::Vector4f(nx, ny, 1, 1);
  const Eigen::Vector3f nearP = nearH.head<3>() / nearH.w(), farP = farH.head<3>() / farH.w();
  return Ray{nearP, (farP - nearP).normalized()};
}

Obstacles3 stoneAt(const Eigen::Vector3f& c, float radius) {
  Obstacles3 o;
  o.stone = true;
  o.ball.x = c.x(), o.ball.y = c.y(), o.ball.z = c.z(), o.ball.radius = radius;
  return o;
}

}  // namespace

// Along -z from z = 3 at a sideways offset b from the centre of a sphere of radius r at z = 0.5,
// the ray meets it at t = 2.5 - sqrt(r^2 - b^2), and misses it for b > r; from the centre it
// leaves at t = r; a sphere behind the ray is not met.
TEST(StonePicking, RayMeetsASphereWhereTheClosedFormSays) {
  const Eigen::Vector3f c(0.5f, 0.5f, 0.5f);
  const float r = 0.2f;
  float t = 0;
  for (float b : {0.0f, 0.12f, 0.19f}) {
    ASSERT_TRUE(hitSphere(Ray{Eigen::Vector3f(0.5f + b, 0.5f, 3), Eigen::Vector3f(0, 0, -1)}, c, r, &t)) << "offset " << b;
    EXPECT_NEAR(t, 2.5 - std::sqrt(double(r) * r - double(b) * b), 1e-5) << "offset " << b;
  }
  EXPECT_FALSE(hitSphere(Ray{Eigen::Vector3f(0.5f, 0.71f, 3), Eigen::Vector3f(0, 0, -1)}, c, r, &t)) << "off the disc";
  ASSERT_TRUE(hitSphere(Ray{c, Eigen::Vector3f(0, 1, 0)}, c, r, &t));
  EXPECT_NEAR(t, r, 1e-6) << "from the centre: where the ray leaves";
  EXPECT_FALSE(hitSphere(Ray{Eigen::Vector3f(0.5f, 0.5f, 3), Eigen::Vector3f(0, 0, 1)}, c, r, &t)) << "behind the ray";
}

// The brush at the pixel the stone's centre projects to: the orbit camera's ray through it (the
// ray caster's own, rayThrough) passes through the centre and meets the stone at |eye - c| - r;
// a brush at a point projected from just beyond the stone's rim, seen face on, misses it.
TEST(StonePicking, TheRayThroughTheProjectedCentreMeetsTheStone) {
  OrbitCamera camera;
  camera.yawDegrees = -25, camera.pitchDegrees = 30;
  const Eigen::Vector3f c(0.6f, 0.35f, 0.45f);
  const float r = 0.12f;
  const Ray ray = brushRay(camera, brushAt(camera, c), kWidth, kHeight);
  const Eigen::Vector3f toCentre = c - ray.origin;
  EXPECT_LT((toCentre - toCentre.dot(ray.direction) * ray.direction).norm(), 1e-4) << "the ray passes through the centre";
  float t = 0;
  ASSERT_TRUE(hitSphere(ray, c, r, &t));
  EXPECT_NEAR(t, (camera.eye() - c).norm() - r, 1e-4);
  const Eigen::Vector3f beyondRim = c + 1.05f * r * camera.right();  // across the line of sight
  EXPECT_FALSE(hitSphere(brushRay(camera, brushAt(camera, beyondRim), kWidth, kHeight), c, r, &t));
}

// A drag that starts on the stone's projected centre and moves the brush by (0.03, 0.02): the
// stone's centre goes to where the unprojected ray through the brush's new point meets the plane
// y = c_y (its height unchanged), so it stays under the mouse; a drag that starts off the stone
// moves nothing.
TEST(StonePicking, DraggingKeepsTheStoneUnderTheMouse) {
  sf::test::context();
  static const sf::gl::ShaderLibrary shaders = sf::gl::ShaderLibrary::reference();
  const Eigen::Vector3f c(0.5f, 0.4f, 0.5f);
  ObstacleField3d field(shaders, stoneAt(c, 0.15f), 16, 1.0f, 1.5f);
  const OrbitCamera camera;
  sf::app::Brush brush = brushAt(camera, c);
  brush.dx = 0.03f, brush.dy = 0.02f;
  brush.x += brush.dx, brush.y += brush.dy;
  ASSERT_TRUE(dragStoneInView(field, camera, kWidth, kHeight, brush, 0.01, 1000)) << "the stroke starts on the stone";
  const Ray to = unprojected(camera, brush);
  const Eigen::Vector3f expected = to.at((c.y() - to.origin.y()) / to.direction.y());
  const Vec3 moved = stoneCentre(field.obstacles().ball, field.time());
  EXPECT_NEAR(moved.x, expected.x(), 1e-4);
  EXPECT_NEAR(moved.y, c.y(), 1e-6) << "the stone moves in the horizontal plane";
  EXPECT_NEAR(moved.z, expected.z(), 1e-4);
  EXPECT_GT(std::hypot(moved.x - c.x(), moved.z - c.z()), 0.02) << "it moved";

  sf::app::Brush off = brushAt(camera, Eigen::Vector3f(0.1f, 0.9f, 0.1f));
  off.dx = 0.03f, off.x += off.dx;
  EXPECT_FALSE(dragStoneInView(field, camera, kWidth, kHeight, off, 0.01, 1000)) << "a stroke off the stone";
  const Vec3 still = stoneCentre(field.obstacles().ball, field.time());
  EXPECT_EQ(still.x, moved.x);
  EXPECT_EQ(still.z, moved.z);
}

// Synthetic strokes as the window makes them (Brush::begins on the press, then the motion since
// the last brush), on the liquid in the 3D view with kObstacleScene's draggable stone. Each move
// puts the brush a hair (0.002 of the width) beyond where the stone's centre projects through the
// camera as it then is, so that the ray through its previous point passes through the stone: a
// stroke pressed on empty space that runs over the stone turns the camera and leaves the stone
// where it was; one pressed on the stone drags it and leaves the camera.
TEST(StonePicking, AStrokeDoesWhatItsPressHit) {
  using sf::test::ch08::kObstacleScene;
  using sf::test::ch08::LiquidFixture;
  using sf::test::ch08::poolScene;
  LiquidFixture f(poolScene(0.3) + kObstacleScene, {"obstacles=true", "particles=500", "view=3d"});
  auto sim = f.make();
  ASSERT_EQ(sim->pictureWidth(), kWidth);
  ASSERT_EQ(sim->pictureHeight(), kHeight);
  ObstacleField3d& field = *sim->obstacleField();
  auto centre = [&] {
    const Vec3 c = stoneCentre(field.obstacles().ball, field.time());
    return Eigen::Vector3f(c.x, c.y, c.z);
  };
  // Presses at `press`, then `moves` brushes over the stone's centre.
  auto stroke = [&](sf::app::Brush press, int moves) {
    press.begins = true;
    sim->mouse(f.params, press);
    sf::app::Brush last = press;
    for (int m = 0; m < moves; ++m) {
      sf::app::Brush b = brushAt(cameraFrom(f.params), centre());
      b.x += 0.002f;
      b.dx = b.x - last.x, b.dy = b.y - last.y;
      sim->mouse(f.params, b);
      last = b;
    }
  };

  const Eigen::Vector3f before = centre();
  const double yaw = f.params.number("camera_yaw"), pitch = f.params.number("camera_pitch");
  const sf::app::Brush empty = brushAt(cameraFrom(f.params), Eigen::Vector3f(0.1f, 0.95f, 0.1f));
  ASSERT_FALSE(stoneUnderBrush(field, cameraFrom(f.params), kWidth, kHeight, empty)) << "the first press is on empty space";
  stroke(empty, 6);
  EXPECT_EQ(centre(), before) << "a stroke pressed on empty space moves no stone, whatever it passes over";
  EXPECT_NE(f.params.number("camera_yaw"), yaw) << "it turns the camera";
  EXPECT_NE(f.params.number("camera_pitch"), pitch);

  const sf::app::Brush onStone = brushAt(cameraFrom(f.params), centre());
  ASSERT_TRUE(stoneUnderBrush(field, cameraFrom(f.params), kWidth, kHeight, onStone)) << "the second press is on the stone";
  const double turned = f.params.number("camera_yaw");
  stroke(onStone, 6);
  EXPECT_GT((centre() - before).norm(), 1e-3) << "a stroke pressed on the stone drags it";
  EXPECT_EQ(f.params.number("camera_yaw"), turned) << "and leaves the camera";
}
