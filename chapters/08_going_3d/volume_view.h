// How a chapter 08 solver shows its volume: the picture passes (the ray cast of one channel of a
// 3D field from the orbit camera, then FXAA into the framebuffer), the particles drawn as points
// through the same camera, and the mouse turning the camera. Smoke3D and the liquid each hold one;
// its pass list is what the panel shows under "Picture" (Simulation::picturePasses), beside the
// step's passes, so that a learner sees what a picture costs beside what a step costs.
//
// The liquid's picture draws its obstacles too (the terrain and the stone of obstacles_3d.h), from
// their signed distances at the obstacle field's time: bindSolids sets obstacle3d.glsl's uniforms
// for the ray caster's shader, solidsOf gives castLiquid (the twin) the same shapes.
//
// The picture is ray cast at the size of the viewport it is drawn into (the window's, or
// --png's: picture_width x picture_height, times --scale), into an RGBA fp16 field of that size
// made when the size first appears, then smoothed into the bound framebuffer by FXAA (fxaa =
// false copies it through unsmoothed).
#pragma once

#include <optional>

#include "app/params.h"
#include "app/simulation.h"
#include "fxaa.h"
#include "gl/particles.h"
#include "obstacles_3d.h"
#include "ray_caster.h"

namespace going3d {

// The camera's, the ray caster's and the picture's parameters (picture_width, picture_height:
// the headless picture's size in pixels, the paper's 1024 x 768 by default).
void declareViewParameters(sf::app::Registry& params);

// The shapes of `obstacles` at time t as the ray caster draws them: obstacle3d.glsl's uniforms
// on `program` (as ObstacleField3d sets them for its passes), and their CPU distances.
void bindSolids(const sf::gl::Program& program, const Obstacles3& obstacles, double t);
Solids solidsOf(const Obstacles3& obstacles, double t);

// The mouse on the stone in the 3D view. brushRay is the orbit camera's ray through the brush's
// point of a width x height picture (the brush's x is [0, 1] across the picture, its y up from
// the bottom in the same unit: the window's Brush). hitSphere is where a ray first meets a sphere
// (the smaller root t > 0 of |o + t d - c| = r). dragStoneInView picks the stone when the ray
// through the stroke's previous point meets it, and moves it by the motion, between that ray and
// the present one, of their points on the horizontal plane through its centre: the stone follows
// the point under the mouse. The plane is horizontal because the stone's drag holds x and z alone
// (obstacles_3d.h's Stone3). False (nothing moved) when the ray misses the stone.
// stoneUnderBrush: whether the ray through the brush's point meets the (draggable) stone, the
// press's test of a stroke. dragStoneInView with `picked` (the stroke's press was on the stone)
// moves it whether or not the ray through the previous point still meets it.
Ray brushRay(const OrbitCamera& camera, const sf::app::Brush& brush, int width, int height);
bool hitSphere(const Ray& ray, const Eigen::Vector3f& centre, float radius, float* t);
bool stoneUnderBrush(const ObstacleField3d& obstacles, const OrbitCamera& camera, int width, int height, const sf::app::Brush& brush);
bool dragStoneInView(ObstacleField3d& obstacles, const OrbitCamera& camera, int width, int height, const sf::app::Brush& brush,
                     double dt, float maxSpeed, bool picked = false);

class VolumeView {
 public:
  VolumeView(const sf::gl::ShaderLibrary& shaders, Look look);

  // Ray casts channel `channel` of `volume` into the bound framebuffer's viewport, through the
  // picture passes, with the obstacles' shapes where given (the liquid's look); returns what the
  // picture is coloured by (no colormap: light and shade).
  sf::gl::ColormapUse draw(const sf::gl::Field& volume, int channel, const sf::app::Registry& params,
                           const ObstacleField3d* obstacles = nullptr);
  // The particles as points of `brightness` each (additive), seen through the camera, or for a z
  // slice along z (the unit square filling the viewport).
  void drawParticles(const sf::gl::ParticleSet& particles, const sf::app::Registry& params, float brightness);
  void drawParticlesAlongZ(const sf::gl::ParticleSet& particles, float brightness);
  // Left-drag turns the camera, right-drag zooms (orbitByBrush).
  static void turnCamera(sf::app::Registry& params, const sf::app::Brush& brush) { orbitByBrush(params, brush); }

  sf::gl::PassList& passes() { return passes_; }
  std::vector<sf::gl::Program*> programs();

 private:
  // The picture passes: the smoke's light volume (with shadows), the ray cast, then "fxaa" or,
  // with fxaa off, "copy" back to the caller. Rebuilt when fxaa or shadows (light_steps > 0) flip.
  struct Built {
    bool fxaa, shadows;
    bool operator!=(const Built& o) const { return fxaa != o.fxaa || shadows != o.shadows; }
  };
  void buildPasses(Built how);
  void bindCallersTarget() const;
  void drawPoints(const sf::gl::ParticleSet& particles, const Eigen::Matrix4f& clip, float brightness);

  RayCaster rayCaster_;
  Fxaa fxaa_;
  sf::gl::Program copy_, points_;
  sf::gl::Field picture_;
  sf::gl::PassList passes_;
  Frame frame_;  // what the ray cast pass draws, set by draw() before the passes run
  GLint viewport_[4] = {0, 0, 0, 0};
  GLint framebuffer_ = 0;
  std::optional<Built> built_;
};

}  // namespace going3d
