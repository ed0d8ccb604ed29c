// Chapter 00's solver: a scalar field (heat, dye) diffusing on the GPU, one fragment pass per
// substep, painted with the mouse, shown through a colormap. Its step is buildStep() at the top
// of hello_grid.cpp; the CPU twin of the pass and the substep rule are in diffusion_cpu.h.
// Its one limit is the diffusion's, alpha = D dt/dx^2 <= 1/4: with substeps = auto the passes
// keep it whatever dt is; with substeps = off, a live change that takes a run kept within it
// beyond it is refused (refuseLive), and a run started beyond it is the learner's to watch.
// It has no effects: the solver is one pass, with nothing a scene may add or leave out.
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

// The `colormap` parameter's choices in lib/colormap.glsl's order: viridis, gray, diverging.
constexpr int kDivergingColormap = 2;
// A scalar of `field` (its channel 0) shown through colormap `colormap` from 0 at the bottom to
// `top`; on the diverging map, whose middle means zero, from -top to top instead, so that zero is
// its white middle and the range is symmetric: a sign reads as blue or red (the checkerboard of an
// unstable step swings both ways). The answer is unlabelled, as drawColormap's.
sf::gl::ColormapUse drawScalar(const sf::gl::Program& display, const sf::gl::Field& field, float top, int colormap);

// How a field's display reads it between cells (00_hello_grid/display.frag, which chapters 00,
// 01, 02 and 04 draw with): the parameter display_filter, cells (each cell one flat colour: the
// default, the texels as they are) or smooth (bilinear between cell centres, for pictures many
// pixels a cell: the book's figures). setDisplayFilter sets it on the display program before a draw.
void declareDisplayFilter(sf::app::Registry& params);
void setDisplayFilter(const sf::gl::Program& display, const sf::app::Registry& params);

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
  // Live: substeps = off and a change (dt, diffusivity, substeps itself) that takes alpha, which
  // the run kept within 1/4, beyond it.
  std::string refuseLive(const sf::app::Registry& params) const override;

  // For tests and the benchmark: the field being diffused.
  sf::gl::Field& field() { return state_.read(); }

 private:
  void buildStep();
  void beforeStep() override;  // withinLimits_ for the step about to run
  void diffuse();
  // The passes of one step: substeps(), or with substeps=off a single pass of the whole alpha.
  Substeps plannedSubsteps() const { return plannedSubsteps(params_); }
  Substeps plannedSubsteps(const sf::app::Registry& params) const;

  sf::gl::PingPong state_;
  sf::gl::Program diffuse_, paint_, display_;
  bool withinLimits_ = true;  // the last step's passes each had alpha <= 1/4 (refuseLive)
};

// For main.cpp and the tests: the chapter as the framework runs it.
sf::app::Chapter chapter();

}  // namespace hello
