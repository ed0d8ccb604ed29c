// Chapter 08's orbit camera: its eye where yaw, pitch and distance put it, the ray through a pixel
// landing back on that pixel through the view and projection matrices, and the mouse's drags
// written into the parameters within their ranges.
#include <gtest/gtest.h>

#include <cmath>

#include "camera.h"

using namespace going3d;

namespace {

// Where a point lands in a width x height picture through projection * view, in pixels from the
// bottom-left corner.
Eigen::Vector2f pixelOf(const OrbitCamera& c, const Eigen::Vector3f& x, int width, int height) {
  const Eigen::Vector4f clip = c.projection(float(width) / float(height)) * c.view() * Eigen::Vector4f(x.x(), x.y(), x.z(), 1);
  const Eigen::Vector2f ndc = clip.head<2>() / clip.w();
  return {(ndc.x() + 1) * 0.5f * width, (ndc.y() + 1) * 0.5f * height};
}

}  // namespace

TEST(OrbitCamera, EyeFollowsYawPitchAndDistance) {
  OrbitCamera c;
  c.yawDegrees = 0, c.pitchDegrees = 0, c.distance = 2;
  EXPECT_NEAR((c.eye() - Eigen::Vector3f(0.5f, 0.5f, 2.5f)).norm(), 0, 1e-6) << "yaw 0, pitch 0: on the +z side";
  c.yawDegrees = 90;
  EXPECT_NEAR((c.eye() - Eigen::Vector3f(2.5f, 0.5f, 0.5f)).norm(), 0, 1e-6) << "yaw 90: turned towards +x";
  c.yawDegrees = 0, c.pitchDegrees = 30;
  EXPECT_NEAR((c.eye() - Eigen::Vector3f(0.5f, 0.5f + 2 * 0.5f, 0.5f + 2 * std::sqrt(3.0f) / 2)).norm(), 0, 1e-6);
  EXPECT_NEAR((c.eye() - c.target).norm(), 2, 1e-6);
  EXPECT_NEAR(c.forward().dot(c.right()), 0, 1e-6);
  EXPECT_NEAR(c.forward().dot(c.up()), 0, 1e-6);
  EXPECT_GT(c.up().y(), 0) << "y is up on the picture";
  EXPECT_GT(c.right().x(), 0.99f) << "yaw 0: x to the right";
}

TEST(OrbitCamera, RayThroughAPixelProjectsBackOntoIt) {
  OrbitCamera c;
  c.yawDegrees = -35, c.pitchDegrees = 25, c.distance = 1.7f, c.fovDegrees = 50;
  const int w = 64, h = 48;
  // The picture's centre looks at the target.
  EXPECT_NEAR((c.rayThrough(w / 2.0f, h / 2.0f, w, h).direction - c.forward()).norm(), 0, 1e-6);
  for (const Eigen::Vector2f& px : {Eigen::Vector2f(0.5f, 0.5f), Eigen::Vector2f(63.5f, 10.5f), Eigen::Vector2f(20.5f, 47.5f)}) {
    const Ray ray = c.rayThrough(px.x(), px.y(), w, h);
    EXPECT_NEAR(ray.direction.norm(), 1, 1e-6);
    for (float t : {0.5f, 1.0f, 3.0f}) {
      const Eigen::Vector2f back = pixelOf(c, ray.at(t), w, h);
      EXPECT_NEAR(back.x(), px.x(), 1e-3) << "t = " << t;
      EXPECT_NEAR(back.y(), px.y(), 1e-3) << "t = " << t;
    }
  }
  // The vertical field of view: the top edge's ray is fov / 2 above forward.
  const Ray top = c.rayThrough(w / 2.0f, float(h), w, h);
  EXPECT_NEAR(std::acos(top.direction.dot(c.forward())) * 180 / 3.14159265, 25, 1e-3);
}

TEST(OrbitCamera, ParametersAndTheMouse) {
  sf::app::Registry p;
  declareCameraParameters(p);
  const OrbitCamera defaults;
  EXPECT_FLOAT_EQ(cameraFrom(p).yawDegrees, defaults.yawDegrees);
  EXPECT_FLOAT_EQ(cameraFrom(p).distance, defaults.distance);
  EXPECT_LT(p.param("camera_pitch").max, 90) << "the pitch stays off the vertical, where right() is undefined";
  EXPECT_GT(p.param("camera_distance").min, std::sqrt(3.0) / 2) << "the eye stays outside the cube";

  sf::app::Brush drag;
  drag.dx = 0.1f, drag.dy = 0.05f;
  orbitByBrush(p, drag);
  EXPECT_NEAR(p.number("camera_yaw"), 30 - kYawPerWidth * 0.1, 1e-4);
  EXPECT_NEAR(p.number("camera_pitch"), 20 - kPitchPerWidth * 0.05, 1e-4);
  drag.dy = -5;  // far beyond the range
  orbitByBrush(p, drag);
  EXPECT_DOUBLE_EQ(p.number("camera_pitch"), p.param("camera_pitch").max);
  drag.dx = 1.5f, drag.dy = 0;  // 270 degrees: wraps around
  const double yaw = p.number("camera_yaw");
  orbitByBrush(p, drag);
  EXPECT_NEAR(p.number("camera_yaw"), std::remainder(yaw - 270, 360.0), 1e-4);

  sf::app::Brush zoom;
  zoom.erase = true, zoom.dy = 0.1f;
  orbitByBrush(p, zoom);
  EXPECT_NEAR(p.number("camera_distance"), 2.2 * std::exp(-kZoomPerWidth * 0.1), 1e-5);
  zoom.dy = 10;
  orbitByBrush(p, zoom);
  EXPECT_DOUBLE_EQ(p.number("camera_distance"), p.param("camera_distance").min);
}
