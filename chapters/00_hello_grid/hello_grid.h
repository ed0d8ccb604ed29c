// Chapter 00's solver: a scalar field (heat, dye) diffusing on the GPU, one fragment pass per
// substep, painted with the mouse, shown through a colormap. Its step is buildStep() at the top
// of hello_grid.cpp; the CPU twin of the pass and the substep rule are in diffusion_cpu.h.
#pragma once

#include "app/grid_solver.h"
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

class HelloGrid final : public sf::app::GridSolver {
 public:
  explicit HelloGrid(const sf::app::Setup& setup);

  double dt() const override { return params_.number("dt"); }  // the parameter, live
  sf::gl::ColormapUse draw() override;
  std::vector<sf::cpu::NamedArray> fields() override;  // "value" [y, x]
  sf::cpu::Diagnostics diagnose() override;
  void paint(const sf::app::Brush& brush) override;

  // For tests and the benchmark: the field being diffused.
  sf::gl::Field& field() { return state_.read(); }

 private:
  void buildStep();
  void diffuse();
  // The passes of one step: substeps(), or with substeps=off a single pass of the whole alpha.
  Substeps plannedSubsteps() const;

  sf::gl::PingPong state_;
  sf::gl::Program diffuse_, paint_, display_;
};

// For main.cpp and the tests: the chapter as the framework runs it.
sf::app::Chapter chapter();

}  // namespace hello
