#include "hello_grid.h"

#include "app/text.h"
#include "diffusion_cpu.h"

namespace hello {

using sf::gl::Program;

namespace {
constexpr float kStableAlpha = 0.25f;  // the explicit diffusion's limit on alpha = D dt / dx^2
}  // namespace

void declareParameters(sf::app::Registry& p) {
  p.addInt("resolution", 128, 16, 1024, "cells", "grid cells across the square domain").rebuilds();
  p.addChoice("precision", "fp32", {"fp32", "fp16"}, "texture storage: fp16 halves the memory traffic, keeps ~3 digits").rebuilds();
  p.addFloat("diffusivity", 1e-3, 0, 1e-2, "domain^2/s", "D in du/dt = D laplacian(u)");
  p.addFloat("dt", 0.01, 1e-4, 0.1, "s", "time step; substeps keep alpha = D dt/dx^2 <= 1/4");
  p.addChoice("substeps", "auto", {"auto", "off"},
              "auto: split a step into passes of alpha <= 1/4 (stable); off: one pass of the whole alpha, to see alpha > 1/4 blow up");
  declareBrushAndView(p, "value");
}

void declareBrushAndView(sf::app::Registry& p, const std::string& what) {
  p.addFloat("brush_radius", 0.05, 0.005, 0.5, "domain", "radius of the mouse brush");
  p.addFloat("brush_amount", 0.2, 0, 5, "per frame", what + " the brush adds at its centre each frame");
  p.addChoice("colormap", "viridis", {"viridis", "gray", "diverging"}, "how values become colours");
  p.addFloat("display_max", 1, 1e-3, 100, "", what + " shown at the top of the colormap (0 at the bottom; -display_max on the diverging map, 0 its middle)");
  declareDisplayFilter(p);
}

void declareDisplayFilter(sf::app::Registry& p) {
  p.addChoice("display_filter", "cells", {"cells", "smooth"},
              "how the picture reads the field between cells: cells, one flat colour each; smooth, bilinear between their centres");
}

void setDisplayFilter(const Program& display, const sf::app::Registry& params) {
  display.use();
  display.set("u_smooth", params.choice("display_filter") == "smooth" ? 1 : 0);
}

HelloGrid::HelloGrid(const sf::app::Setup& s)
    : GridSolver(s, s.params.i("resolution")),
      state_({n_, n_, 1, 1, sf::gl::parsePrecision(s.params.choice("precision")), sf::gl::Filter::Nearest, "value"}) {
  fullscreen(diffuse_, "00_hello_grid/diffuse.frag");
  fullscreen(paint_, "00_hello_grid/paint.frag");
  fullscreen(display_, "00_hello_grid/display.frag");
  state_.read().upload(initialField(s.scene, n_, s.seed));
  beforeStep();
  buildStep();
}

// [listing step]
// The solver is its pass list: here one pass, run as many times as the stability limit asks.
void HelloGrid::buildStep() {
  sf::app::Step step(passes_);
  step.pass("diffuse", [this] { diffuse(); });
}
// [/listing]

// [listing diffuse]
void HelloGrid::diffuse() {
  const Substeps sub = plannedSubsteps();
  diffuse_.use();
  diffuse_.set("u_alpha", sub.alpha);
  for (int k = 0; k < sub.count; ++k) {
    diffuse_.texture("u_field", 0, state_.read().texture());
    sf::gl::drawFullscreen(state_.write());
    state_.swap();
  }
}
// [/listing]

Substeps HelloGrid::plannedSubsteps(const sf::app::Registry& params) const {
  const double diffusivity = params.number("diffusivity"), dt = params.number("dt");
  if (params.choice("substeps") == "off") return {1, float(diffusivity * dt / (dx() * dx()))};  // unprotected
  return substeps(diffusivity, dt, dx());
}

void HelloGrid::beforeStep() { withinLimits_ = plannedSubsteps().alpha <= kStableAlpha; }

// Live, a change that takes a run whose passes kept alpha <= 1/4 beyond it (substeps = off with
// dt or D raised, or substeps switched off at such a dt): the field's checkerboard mode would grow
// from then on. A run started beyond it (substeps = off on purpose) is not refused.
std::string HelloGrid::refuseLive(const sf::app::Registry& params) const {
  if (!withinLimits_) return "";
  const Substeps planned = plannedSubsteps(params);
  if (planned.alpha <= kStableAlpha) return "";
  const double limit = kStableAlpha * dx() * dx() / params.number("diffusivity");
  return sf::app::format("substeps = off, dt = %.3g s: alpha = D dt/dx^2 = %.3g, above the diffusion limit 1/4 (dt <= dx^2/(4D) = "
                         "%.3g s), beyond which the field blows up; lower dt or diffusivity first, or substeps = auto",
                         params.number("dt"), double(planned.alpha), limit);
}

void paintBrush(const Program& paint, sf::gl::PingPong& field, const sf::app::Brush& b, const sf::app::Registry& params,
                int n) {
  paint.use();
  paint.texture("u_field", 0, field.read().texture());
  paint.set("u_center", b.x * n, b.y * n);
  paint.set("u_radius", params.f("brush_radius") * n);
  paint.set("u_amount", params.f("brush_amount"));
  paint.set("u_sign", b.erase ? -1.0f : 1.0f);
  sf::gl::drawFullscreen(field.write());
  field.swap();
}

void HelloGrid::paint(const sf::app::Brush& b) { paintBrush(paint_, state_, b, params_, n_); }

sf::gl::ColormapUse drawScalar(const Program& display, const sf::gl::Field& field, float top, int colormap) {
  const float bottom = colormap == kDivergingColormap ? -top : 0.0f;
  return sf::gl::drawColormap(display, field, 0, bottom, top, colormap);
}

sf::gl::ColormapUse HelloGrid::draw() {
  setDisplayFilter(display_, params_);
  return drawScalar(display_, state_.read(), params_.f("display_max"), int(params_.number("colormap")))
      .labelled("value u (what diffuses; no unit)");
}

std::vector<sf::cpu::NamedArray> HelloGrid::fields() {
  return {sf::cpu::NamedArray::fromGrid("value", state_.read().downloadChannel(0))};
}

sf::cpu::Diagnostics HelloGrid::diagnose() {
  const Grid u = state_.read().downloadChannel(0);
  sf::cpu::Diagnostics d = sf::cpu::diagnose(u, nullptr, nullptr, dx());
  d.extra = {{"min", u.minCoeff()},
             {"max", u.maxCoeff()},
             {"substeps", plannedSubsteps().count}};
  return d;
}

sf::app::Chapter chapter() {
  return {"00_hello_grid", "hello grid: a field, a pass, a colormap",
          declareParameters,
          [](const sf::app::Setup& s) { return std::make_unique<HelloGrid>(s); },
          {"shape"}};
}

}  // namespace hello
