// Chapter 00's solver: a scalar field (heat, dye) diffusing on the GPU, one fragment pass per
// substep, painted with the mouse, shown through a colormap.
#pragma once

#include "app/simulation.h"
#include "diffusion_cpu.h"
#include "gl/field.h"

namespace hello {

// The chapter's parameters, declared once for the panel, --set, scenes and --list-params.
void declareParameters(sf::app::Registry& params);

// The parameters of the brush and the colormap view (brush_radius, brush_amount, colormap,
// display_max), which chapters that paint and show a scalar share; `what` names the scalar.
void declareBrushAndView(sf::app::Registry& params, const std::string& what);

// Chapter 00's brush (paint.frag) applied to `field`, a grid of n cells across, with the
// brush_radius and brush_amount parameters. Chapter 01 paints its dye with it too.
void paintBrush(const sf::gl::Program& paint, sf::gl::PingPong& field, const sf::app::Brush& brush,
                const sf::app::Registry& params, int n);

class HelloGrid final : public sf::app::Simulation {
 public:
  explicit HelloGrid(const sf::app::Setup& setup);

  void step() override;
  double dt() const override { return params_.number("dt"); }
  double dx() const override { return 1.0 / n_; }
  int width() const override { return n_; }
  int height() const override { return n_; }
  void draw() override;
  sf::gl::PassList& passes() override { return passes_; }
  std::vector<sf::cpu::NamedArray> fields() override;
  sf::cpu::Diagnostics diagnose() override;
  void paint(const sf::app::Brush& brush) override;
  std::string reloadShaders() override;

  // For tests and the benchmark: the field being diffused.
  sf::gl::Field& field() { return state_.read(); }

 private:
  // The passes of one step: substeps(), or with substeps=off a single pass of the whole alpha.
  Substeps plannedSubsteps() const;

  const sf::app::Registry& params_;
  int n_;
  sf::gl::PingPong state_;
  sf::gl::Program diffuse_, paint_, display_;
  sf::gl::PassList passes_;
};

// For main.cpp and the tests: the chapter as the framework runs it.
sf::app::Chapter chapter();

}  // namespace hello
