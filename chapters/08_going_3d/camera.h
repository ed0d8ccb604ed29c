// Chapter 08's orbit camera: an eye that circles the unit cube's centre (0.5, 0.5, 0.5), y up, at
// a yaw about y, a pitch above the horizon and a distance, with a vertical field of view. It gives
// the view and projection matrices (to draw the particles as points over the ray-cast picture)
// and the ray through a pixel, the same ray the ray caster's shaders make (raycast.glsl's
// cameraRay), so that the CPU twin (ray_caster_cpu.h) casts exactly the GPU's rays.
//
// How a program holds it: the parameter registry is the camera's only state. declareCameraParameters
// adds camera_yaw, camera_pitch, camera_distance and camera_fov (the panel's sliders, --set and
// scenes); cameraFrom(params) builds the camera for each picture; the solver's paint(Brush) calls
// orbitByBrush(params, brush), which writes the dragged yaw, pitch or distance back into the
// registry, clamped to their ranges, so the panel shows what the mouse did.
//
// Conventions: yaw 0, pitch 0 puts the eye on the +z side looking along -z, x to the right; yaw
// turns the eye towards +x, pitch raises it towards +y. Pixels are counted from the picture's
// bottom-left corner (OpenGL's gl_FragCoord), pixel (i, j)'s centre at (i + 0.5, j + 0.5).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross

#include "app/params.h"
#include "app/simulation.h"

namespace going3d {

struct Ray {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();     // domain units
  Eigen::Vector3f direction = Eigen::Vector3f::UnitZ();  // unit length
  Eigen::Vector3f at(float t) const { return origin + t * direction; }
};

struct OrbitCamera {
  float yawDegrees = 30, pitchDegrees = 20;
  float distance = 2.2f;          // from the cube's centre, domain units
  float fovDegrees = 45;          // vertical field of view
  Eigen::Vector3f target{0.5f, 0.5f, 0.5f};

  Eigen::Vector3f eye() const;
  // The unit vectors of the eye's frame: forward (towards the target), right and up.
  Eigen::Vector3f forward() const;
  Eigen::Vector3f right() const;
  Eigen::Vector3f up() const;
  // World to eye (OpenGL's: the eye looks along its -z) and eye to clip (perspective, near and far
  // planes in domain units).
  Eigen::Matrix4f view() const;
  Eigen::Matrix4f projection(float aspect, float nearPlane = 0.05f, float farPlane = 20.0f) const;
  // The ray from the eye through the point (px, py) of a width x height picture, in pixels from
  // its bottom-left corner: a pixel's centre is (i + 0.5, j + 0.5).
  Ray rayThrough(float px, float py, int width, int height) const;
};

// camera_yaw and camera_pitch (degrees), camera_distance (domain units), camera_fov (degrees).
void declareCameraParameters(sf::app::Registry& params);
OrbitCamera cameraFrom(const sf::app::Registry& params);
// The mouse, as if it held the cube: a left drag to the right by the picture's whole width turns
// the cube kYawPerWidth degrees to the right (the yaw falls by as much), a drag upwards tips its
// front up (the pitch falls by kPitchPerWidth a width); a right drag (brush.erase) zooms, a drag
// up by dy widths bringing the eye closer by the factor exp(-kZoomPerWidth dy). The new values
// are written into `params`, clamped to their ranges (the yaw wraps around).
constexpr float kYawPerWidth = 180, kPitchPerWidth = 180, kZoomPerWidth = 2;
void orbitByBrush(sf::app::Registry& params, const sf::app::Brush& brush);

}  // namespace going3d
