// Chapter 08's obstacles for the 3D liquid on the GPU: the terrain and the stone of
// obstacles_3d_cpu.h (its conventions, shapes and the CPU twin of each pass) evaluated by the
// shaders from uniforms (shaders/08_going_3d/obstacle3d.glsl), in three passes the liquid's
// obstacles effect adds (liquid_3d.cpp):
//   "obstacle density"   rho_obstacle at the cell centres (R32F "obstacle density", n^3), drawn
//                        when the shapes are first placed and again only when the stone moved
//   "obstacle boundary"  u^{n+1} inside and along the obstacles (a volume pass on a ping-pong)
//   "push out"           the particles put back outside, after their move (transform feedback)
// The distances are the shapes' own, not sampled from a grid, so a particle is pushed out of the
// stone exactly, wherever it went between cells.
#pragma once

#include <vector>

#include "gl/field.h"
#include "gl/particles.h"
#include "gl/shader.h"
#include "obstacles_3d_cpu.h"

namespace going3d {

// obstacle3d.glsl's uniforms for the terrain and the stone at time t (the stone's velocity aside,
// which only the solver's passes read): for the solver's passes and the ray caster's picture alike.
void bindObstacleShapes(const sf::gl::Program& p, const Obstacles3& o, double t);

class ObstacleField3d {
 public:
  ObstacleField3d(const sf::gl::ShaderLibrary& shaders, const Obstacles3& obstacles, int n, float rho0, float radiusCells);

  // The shapes at time t: redraws "obstacle density" when they moved since it was drawn (or it
  // never was). True when it drew.
  bool update(double t);
  void boundary(sf::gl::PingPong& velocity);  // at the time of the last update
  void pushOut(sf::gl::ParticleSet& particles);

  // The mouse: when (x, y) (seen along z) lies within the stone's disc and it may be dragged, it
  // moves by (dx, dy) in the horizontal plane (x, z), its velocity (dx, dy) / dt clamped to
  // maxSpeed. False when the brush missed it.
  bool drag(float x, float y, float dx, float dy, double dt, float maxSpeed);
  void endStep();  // a drag's velocity lasts one step

  const sf::gl::Field& density() const { return density_; }
  const Obstacles3& obstacles() const { return obstacles_; }
  double time() const { return time_; }
  float stoneSpeed() const;  // for the advective limit, domain/s
  std::vector<sf::gl::Program*> programs() { return {&densityPass_, &boundaryPass_, &push_}; }

 private:
  void bind(const sf::gl::Program& p) const;  // the shapes' uniforms at time_
  Obstacles3 obstacles_;
  int n_;
  float rho0_, radius_;
  double time_ = 0;
  bool drawn_ = false, dirty_ = false;
  sf::gl::Field density_;
  sf::gl::Program densityPass_, boundaryPass_, push_;
};

}  // namespace going3d
