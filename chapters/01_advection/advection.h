// Chapter 01's solver: dye carried by a prescribed flow, on the GPU. The velocity lives in a
// texture filled by a pass (the later chapters' solvers fill it by simulating instead), and the
// dye is advected by one of three schemes, each a short list of fragment passes:
//   semi-Lagrangian  velocity, advect
//   MacCormack       velocity, forward, backward, correct
//   BFECC            velocity, forward, backward, compensate, advect compensated
// Only the passes and fields of the chosen scheme are built.
#pragma once

#include "app/simulation.h"
#include "flows.h"
#include "gl/field.h"
#include "shapes.h"

namespace advection {

// The chapter's parameters, declared once for the panel, --set, scenes and --list-params.
void declareParameters(sf::app::Registry& params);

// In the order of the `scheme` parameter's choices.
enum class Scheme { SemiLagrangian, MacCormack, Bfecc };

class Advection final : public sf::app::Simulation {
 public:
  explicit Advection(const sf::app::Setup& setup);

  void step() override;
  double dt() const override;
  double dx() const override { return 1.0 / n_; }
  int width() const override { return n_; }
  int height() const override { return n_; }
  void draw() override;
  sf::gl::PassList& passes() override { return passes_; }
  // "dye", "u", "v" ([y, x]; u and v are the velocity the last step used, at its middle time)
  // and, where the flow has a closed form at this time and nobody painted, "exact".
  std::vector<sf::cpu::NamedArray> fields() override;
  sf::cpu::Diagnostics diagnose() override;
  void paint(const sf::app::Brush& brush) override;
  std::string reloadShaders() override;
  // "rotation flow, one period (T = ...) = N steps of dt = ...": what --steps one period takes.
  std::string status() const override;

  // For tests and the benchmark.
  sf::gl::Field& dye() { return dye_.read(); }
  sf::gl::Field& velocity() { return velocity_; }
  double time() const { return time_; }
  FlowSpec flow() const;          // as the parameters say now
  int stepsPerPeriod() const;     // one period of the flow, at the current cfl
  bool exact(Grid* out) const;    // the exact dye now, when known
  size_t textureBytes() const;    // GPU memory of the fields this scheme allocated

 private:
  void fillVelocity(double t);

  const sf::app::Registry& params_;
  int n_;
  Scheme scheme_;
  std::vector<Shape> shapes_;
  FlowSpec startFlow_;            // the flow the run began with
  bool exactPossible_ = true;     // false once the dye was painted or the flow changed
  double time_ = 0;
  double stepDt_ = 0;             // dt of the step being taken, fixed by step()
  FlowSpec filledFlow_;           // what the velocity texture holds, and for what time
  double filledTime_ = -1;
  mutable FlowSpec peakFlow_;     // peakSpeed() costs a pass over the grid: remember it
  mutable double peak_ = -1;

  sf::gl::PingPong dye_;
  sf::gl::Field velocity_;
  sf::gl::Field forward_, backward_, compensated_;  // only for the schemes that use them
  sf::gl::Program velocityPass_, semiLagrangian_, macCormack_, compensate_, bfeccAdvect_, paint_, display_;
  std::vector<sf::gl::Program*> programs_;          // the ones built
  sf::gl::PassList passes_;
};

// The velocity pass: `velocityPass` (01_advection/velocity.frag) fills `velocity`, a 2-channel
// square field, with `flow` at time t on its cell centres. Chapter 04 moves its particles by it.
void fillFlowVelocity(const sf::gl::Program& velocityPass, sf::gl::Field& velocity, const FlowSpec& flow, double t);

// For main.cpp and the tests: the chapter as the framework runs it.
sf::app::Chapter chapter();

}  // namespace advection
