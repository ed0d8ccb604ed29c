// Chapter 01's solver: dye carried by a prescribed flow (flows.h), on the GPU. The velocity
// lives in a texture filled by a pass; the dye is advected by the scheme the `scheme` parameter
// picks (semi-Lagrangian, MacCormack or BFECC), and only that scheme's passes and fields are
// built. Its step is buildStep() at the top of advection.cpp; the CPU twins are advection_cpu.h.
#pragma once

#include "app/grid_solver.h"
#include "flows.h"
#include "gl/field.h"
#include "shapes.h"

namespace advection {

// The chapter's parameters, declared once for the panel, --set, scenes and --list-params.
void declareParameters(sf::app::Registry& params);

// In the order of the `scheme` parameter's choices.
enum class Scheme { SemiLagrangian, MacCormack, Bfecc };

class Advection final : public sf::app::GridSolver {
 public:
  explicit Advection(const sf::app::Setup& setup);

  double dt() const override;  // one period of the flow in a whole number of steps, at the cfl asked
  sf::gl::ColormapUse draw() override;
  // "dye", "u", "v" ([y, x]; u and v are the velocity the last step used, at its middle time)
  // and, where the flow has a closed form at this time and nobody painted, "exact".
  std::vector<sf::cpu::NamedArray> fields() override;
  sf::cpu::Diagnostics diagnose() override;
  void paint(const sf::app::Brush& brush) override;
  // "rotation flow, one period (T = ...) = N steps of dt = ...": what --steps one period takes.
  std::string status() const override;

  // For tests and the benchmark.
  sf::gl::Field& dye() { return dye_.read(); }
  sf::gl::Field& velocity() { return velocity_; }
  FlowSpec flow() const;          // as the parameters say now
  int stepsPerPeriod() const;     // one period of the flow, at the current cfl
  bool exact(Grid* out) const;    // the exact dye now, when known
  size_t textureBytes() const;    // GPU memory of the fields this scheme allocated

 private:
  void buildStep();
  void beforeStep() override;     // fixes the step's dt; a changed flow ends the exact answer
  // The passes (semiLagrangian: one step from `in` into `out`; h < 0 steps forward in time).
  void fillVelocity(double t);
  void semiLagrangian(const sf::gl::Field& in, sf::gl::Field& out, float h);
  float cellsPerStep() const { return float(stepDt_ / dx()); }
  void advect();
  void forward();
  void backward();
  void correct();
  void compensate();
  void advectCompensated();

  Scheme scheme_;
  std::vector<Shape> shapes_;
  FlowSpec startFlow_;            // the flow the run began with
  bool exactPossible_ = true;     // false once the dye was painted or the flow changed
  FlowSpec filledFlow_;           // what the velocity texture holds, and for what time
  double filledTime_ = -1;
  mutable FlowSpec peakFlow_;     // peakSpeed() costs a pass over the grid: remember it
  mutable double peak_ = -1;

  sf::gl::PingPong dye_;
  sf::gl::Field velocity_;
  sf::gl::Field forward_, backward_, compensated_;  // only for the schemes that use them
  sf::gl::Program velocityPass_, semiLagrangian_, macCormack_, compensate_, bfeccAdvect_, paint_, display_;
};

// The velocity pass: `velocityPass` (01_advection/velocity.frag) fills `velocity`, a 2-channel
// square field, with `flow` at time t on its cell centres. Chapter 04 moves its particles by it.
void fillFlowVelocity(const sf::gl::Program& velocityPass, sf::gl::Field& velocity, const FlowSpec& flow, double t);

// For main.cpp and the tests: the chapter as the framework runs it.
sf::app::Chapter chapter();

}  // namespace advection
