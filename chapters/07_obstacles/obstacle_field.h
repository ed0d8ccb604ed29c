// Chapter 07's obstacles on the GPU: the scene's shapes as signed distance functions evaluated by
// the shaders (shaders/07_obstacles/obstacles.glsl reads the shapes from uniforms), the obstacle
// field on the grid, and the boundary passes the solvers call, under the pass names "mask
// distance", "obstacle field", "obstacle gradient", "obstacle boundary" and "push out"
// (obstacles.cpp adds them at each fluid's stages). obstacles_cpu.h holds the conventions, the
// shapes and every pass's CPU twin.
#pragma once

#include <string>
#include <vector>

#include "app/params.h"
#include "gl/field.h"
#include "gl/handle.h"
#include "gl/particles.h"
#include "gl/pass.h"
#include "gl/shader.h"
#include "obstacles_cpu.h"

namespace obstacles {

// The obstacle effect's parameters (Param::group "obstacles"), for both fluids:
//   obstacle_gradient (analytic|fd), drag_speed_max (domain/s: the drag's velocity is clamped to
//   it), show_obstacle (bool: the obstacles drawn, shaded and outlined, over the picture).
void declareObstacleParameters(sf::app::Registry& params);

class ObstacleField {
 public:
  // Builds the field's textures and programs for `shapes` (readObstacles) on n x n cells; draws
  // nothing. rho0 and radiusCells feed rho_obstacle (the liquid's; the smoke passes 1 and its
  // own values, and ignores it).
  ObstacleField(const sf::gl::ShaderLibrary& shaders, std::vector<Shape> shapes, int n, GradientMode mode, float rho0,
                float radiusCells);

  // Moves the shapes to time t (their paths and drags) and makes the field there: the
  // "mask distance" when still owed, the "obstacle field" (and "obstacle gradient") when
  // anything moved since the last call, nothing otherwise. True when the field was drawn.
  bool update(double t) {
    updateMaskDistance();
    const bool drawn = updateField(t);
    updateGradient();
    return drawn;
  }
  // The same in steps, so that a solver's pass list times each as its own pass:
  // updateMaskDistance is "mask distance" (the jump flood, log2 n draws into the R texture "mask
  // distance", when the mask's distance is owed: the first time only; true when it ran),
  // updateField "obstacle field" (it says whether it drew; std::logic_error while the mask's
  // distance is owed), updateGradient "obstacle gradient" (fd only; it draws when the last
  // updateField did).
  bool updateMaskDistance();
  bool updateField(double t);
  void updateGradient();
  // The mouse (obstacles.cpp routes the window's brush here): the draggable shape nearest to (x, y)
  // within `reach` moves by (dx, dy); its velocity is (dx, dy) / dt, clamped to maxSpeed. False
  // when no draggable shape is within reach.
  bool drag(float x, float y, float dx, float dy, double dt, float maxSpeed, float reach);
  // After a step: the drags' velocities decay to zero (a shape the mouse let go stops).
  void endStep();

  // The boundary passes (obstacles_cpu.h's twins: smokeBoundary, liquidBoundary, pushOut).
  void smokeBoundary(sf::gl::PingPong& state, float rho0);
  void liquidBoundary(sf::gl::PingPong& velocity);
  // Evaluated from the shapes themselves (exact for the analytic ones), not from the field.
  // Writes back position, velocity and, when the set has it, the attribute "pushed" (1 for a
  // particle moved this step, else 0).
  void pushOut(sf::gl::ParticleSet& particles);

  // Draws the obstacles over the bound framebuffer, blended (nothing before the field is first
  // made): each shaded by its normal (grad phi) and outlined on phi = 0 (outline.frag). Over a
  // liquid (`liquid`: its density in channel 0, n x n), the contact line: the outline light and
  // wider where the liquid beside it is at or above `threshold`.
  void drawOutline(const sf::gl::Field* liquid = nullptr, float threshold = 0);

  // "obstacle" as last made (RGBA, F32, n x n): (phi, d phi/dx, d phi/dy, rho_obstacle) at the
  // cell centres, obstacles_cpu.h's obstacleField.
  const sf::gl::Field& field() const;
  // "obstacle velocity" (RG): each cell's obstacle velocity, allocated only when a shape moves
  // (a path or drag); nullptr otherwise, and the passes read zero.
  const sf::gl::Field* velocity() const;
  const std::vector<Shape>& shapes() const { return shapes_; }
  double time() const { return time_; }
  bool moves() const;                       // a shape has a path or drag
  bool hasMask() const;                     // a shape is a mask: the pass "mask distance" is needed
  float fastestSpeed() const;               // the largest obstacle speed now (for dt), domain/s
  Field download() const;                   // the field as the CPU twin's struct (tests, --dump)
  const Grid& maskDistance() const;         // the jump flood's phi of the masks (empty without one, or before it ran)
  std::vector<sf::gl::Program*> programs(); // for hot reload
  size_t textureBytes() const;

 private:
  void bindShapes(const sf::gl::Program& p) const;  // the shapes' uniforms at time_
  void makeField();                                 // "obstacle field"
  const sf::gl::Program& pushProgram(bool withPushed);
  std::vector<Shape> shapes_;
  int n_;
  GradientMode mode_;
  float rho0_, radiusCells_;
  double time_ = -1;
  bool made_ = false;
  bool maskOwed_ = false;      // a mask whose jump flood has not run yet
  bool gradientOwed_ = false;  // fd: updateField drew phi, updateGradient has not yet differenced it
  bool dirty_ = false;  // a drag or its end changed a shape since the field was made
  // The field always ends in field_ (a solver may keep a pointer to it); with fd the field pass
  // writes phi into phi_ and the gradient pass reads it.
  sf::gl::Field field_, phi_;
  sf::gl::Field velocity_, maskDistance_;
  sf::gl::Framebuffer targets_;  // the field pass's framebuffer: the field and, when a shape moves, the velocity
  Grid maskGrid_;
  sf::gl::ShaderLibrary shaders_;
  sf::gl::Program fieldPass_, gradientPass_, smokePass_, liquidPass_, outline_;
  sf::gl::Program push_, pushFlagged_;  // without and with the attribute "pushed" (built when first used)
};

}  // namespace obstacles
