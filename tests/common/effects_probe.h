// A fake chapter with effects (common/app/effects.h), for the framework's tests of them: each
// effect, when built, allocates one field named after it ("gamma_field", 8x8 R32F) and adds one
// pass of its own name (a copy of the probe's state into that field: one draw) at its stage.
// The probe's own pass "flow" runs first; the effects' passes follow, assembled stage by stage.
//
//   alpha  on by default, stage Late,  parameter alpha_gain
//   beta   needs alpha,   stage Late
//   gamma  needs beta,    stage Early  (so it pulls in alpha through beta: a closure of two links)
//   delta  on its own,    stage Early, parameter delta_rate
//
// All on, a step runs: flow, gamma, delta (Early, in list order), alpha, beta (Late).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/effects.h"
#include "app/simulation.h"
#include "gl/field.h"
#include "gl/pass.h"
#include "gl/shader.h"

namespace effects_probe {

enum Stage : int { Early, Late };

constexpr int kEffectCells = 8;  // each effect's field: 8x8, one fp32 channel, 256 bytes
constexpr size_t kEffectFieldBytes = kEffectCells * kEffectCells * 4;

inline std::vector<sf::app::EffectSpec> specs() {
  return {
      {"alpha", "the first effect: one pass, one field", {}, true,
       [](sf::app::Registry& r) { r.addFloat("alpha_gain", 1, 0, 10, "", "alpha's own parameter"); }},
      {"beta", "needs alpha", {"alpha"}, false, nullptr},
      {"gamma", "needs beta, and through it alpha", {"beta"}, false, nullptr},
      {"delta", "needs nothing", {}, false,
       [](sf::app::Registry& r) { r.addInt("delta_rate", 2, 0, 5, "1/s", "delta's own parameter"); }},
  };
}

inline int stageOf(const std::string& effect) { return effect == "gamma" || effect == "delta" ? Early : Late; }

class ProbeEffect final : public sf::app::Effect {
 public:
  ProbeEffect(const std::string& name, const sf::gl::ShaderLibrary& shaders, sf::gl::Field& state)
      : name_(name), stage_(stageOf(name)), state_(state),
        field_({kEffectCells, kEffectCells, 1, 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, name + "_field"}),
        copy_(sf::gl::Program::fullscreen(shaders, "lib/copy.frag")) {}
  void addPasses(int stage, sf::gl::PassList& passes) override {
    if (stage != stage_) return;
    passes.add(name_, [this] {
      copy_.use();
      copy_.texture("u_field", 0, state_.texture());
      sf::gl::drawFullscreen(field_);
    });
  }
  std::vector<sf::gl::Program*> programs() override { return {&copy_}; }

 private:
  std::string name_;
  int stage_;
  sf::gl::Field& state_;
  sf::gl::Field field_;
  sf::gl::Program copy_;
};

class ProbeSim final : public sf::app::Simulation {
 public:
  explicit ProbeSim(const sf::app::Setup& s)
      : n_(s.params.i("resolution")),
        state_({n_, n_, 1, 4, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "state"}),
        scratch_({n_, n_, 1, 4, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "scratch"}),
        copy_(sf::gl::Program::fullscreen(s.shaders, "lib/copy.frag")) {
    const std::vector<std::string> names = sf::app::activeEffects(specs(), s.params);
    for (const std::string& name : names) effects_.push_back(std::make_unique<ProbeEffect>(name, s.shaders, state_));
    // The step: the probe's own pass, then the effects' at each stage.
    sf::app::Step step(passes_, names, effects_);
    step.pass("flow", [this] {
      copy_.use();
      copy_.texture("u_field", 0, state_.texture());
      sf::gl::drawFullscreen(scratch_);
    });
    step.effects(Early);
    step.effects(Late);
  }
  void step() override { passes_.run(); }
  double dt() const override { return 0.1; }
  double dx() const override { return 1.0 / n_; }
  int width() const override { return n_; }
  int height() const override { return n_; }
  sf::gl::ColormapUse draw() override { return {}; }
  sf::gl::PassList& passes() override { return passes_; }
  std::vector<sf::cpu::NamedArray> fields() override { return {}; }
  sf::cpu::Diagnostics diagnose() override { return {}; }

 private:
  int n_;
  sf::gl::Field state_, scratch_;
  sf::gl::Program copy_;
  std::vector<std::unique_ptr<ProbeEffect>> effects_;
  sf::gl::PassList passes_;
};

// The state and scratch fields the probe always makes: n x n RGBA32F each.
inline size_t baseBytes(int n) { return 2 * size_t(n) * size_t(n) * 16; }

inline sf::app::Chapter chapter() {
  sf::app::Chapter c;
  c.id = "effects_probe";
  c.title = "a fake chapter whose effects each add a pass and a field";
  c.declare = [](sf::app::Registry& r) { r.addInt("resolution", 16, 4, 256, "cells", "cells across").rebuilds(); };
  c.create = [](const sf::app::Setup& s) { return std::make_unique<ProbeSim>(s); };
  c.effects = specs();
  return c;
}

}  // namespace effects_probe
