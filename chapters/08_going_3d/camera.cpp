#include "camera.h"

#include <algorithm>
#include <cmath>

namespace going3d {

namespace {
constexpr float kPi = 3.14159265358979f;
float radians(float degrees) { return degrees * kPi / 180.0f; }
}  // namespace

Eigen::Vector3f OrbitCamera::eye() const {
  const float yaw = radians(yawDegrees), pitch = radians(pitchDegrees);
  const Eigen::Vector3f away(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  return target + distance * away;
}

Eigen::Vector3f OrbitCamera::forward() const { return (target - eye()).normalized(); }

// The pitch stays within (-90, 90) degrees (its parameter's range), so forward is never along y.
Eigen::Vector3f OrbitCamera::right() const { return forward().cross(Eigen::Vector3f::UnitY()).normalized(); }

Eigen::Vector3f OrbitCamera::up() const { return right().cross(forward()); }

Eigen::Matrix4f OrbitCamera::view() const {
  const Eigen::Vector3f f = forward(), r = right(), u = up(), e = eye();
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(e), m(1, 3) = -u.dot(e), m(2, 3) = f.dot(e);
  return m;
}

Eigen::Matrix4f OrbitCamera::projection(float aspect, float n, float f) const {
  const float cot = 1.0f / std::tan(0.5f * radians(fovDegrees));
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = cot / aspect;
  m(1, 1) = cot;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2 * f * n / (n - f);
  m(3, 2) = -1;
  return m;
}

// [listing camera-ray]
Ray OrbitCamera::rayThrough(float px, float py, int width, int height) const {
  const float tanHalf = std::tan(0.5f * radians(fovDegrees)), aspect = float(width) / float(height);
  const float sx = 2 * px / float(width) - 1, sy = 2 * py / float(height) - 1;  // [-1, 1] across the picture
  Ray ray;
  ray.origin = eye();
  ray.direction = (forward() + sx * tanHalf * aspect * right() + sy * tanHalf * up()).normalized();
  return ray;
}
// [/listing]

void declareCameraParameters(sf::app::Registry& p) {
  p.addFloat("camera_yaw", 30, -180, 180, "degrees", "the orbit camera's turn about the vertical through the cube's centre (left-drag)");
  p.addFloat("camera_pitch", 20, -89, 89, "degrees", "the orbit camera's height above the horizon (left-drag up and down)");
  p.addFloat("camera_distance", 2.2, 0.9, 10, "domain", "the eye's distance from the cube's centre (right-drag zooms)");
  p.addFloat("camera_fov", 45, 10, 120, "degrees", "the camera's vertical field of view");
}

OrbitCamera cameraFrom(const sf::app::Registry& p) {
  OrbitCamera c;
  c.yawDegrees = p.f("camera_yaw");
  c.pitchDegrees = p.f("camera_pitch");
  c.distance = p.f("camera_distance");
  c.fovDegrees = p.f("camera_fov");
  return c;
}

namespace {
// Sets `name` to `value` clamped to its range (the yaw wraps around instead).
void setClamped(sf::app::Registry& p, const std::string& name, double value) {
  const sf::app::Param& param = p.param(name);
  p.setNumber(name, std::clamp(value, param.min, param.max));
}
}  // namespace

void orbitByBrush(sf::app::Registry& p, const sf::app::Brush& brush) {
  if (brush.erase) {
    setClamped(p, "camera_distance", p.number("camera_distance") * std::exp(-double(kZoomPerWidth) * brush.dy));
    return;
  }
  double yaw = p.number("camera_yaw") - double(kYawPerWidth) * brush.dx;
  yaw = std::remainder(yaw, 360.0);  // into [-180, 180]
  setClamped(p, "camera_yaw", yaw);
  setClamped(p, "camera_pitch", p.number("camera_pitch") - double(kPitchPerWidth) * brush.dy);
}

}  // namespace going3d
