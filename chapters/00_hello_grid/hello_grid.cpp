#include "hello_grid.h"

#include "diffusion_cpu.h"

namespace hello {

using sf::gl::Program;

void declareParameters(sf::app::Registry& p) {
  p.addInt("resolution", 128, 16, 1024, "cells", "grid cells across the square domain").rebuilds();
  p.addChoice("precision", "fp32", {"fp32", "fp16"}, "texture storage: fp16 halves the memory traffic, keeps ~3 digits").rebuilds();
  p.addFloat("diffusivity", 1e-3, 0, 1e-2, "domain^2/s", "D in du/dt = D laplacian(u)");
  p.addFloat("dt", 0.01, 1e-4, 0.1, "s", "time step; substeps keep alpha = D dt/dx^2 <= 1/4");
  p.addFloat("brush_radius", 0.05, 0.005, 0.5, "domain", "radius of the mouse brush");
  p.addFloat("brush_amount", 0.2, 0, 5, "per frame", "value the brush adds at its centre each frame");
  p.addChoice("colormap", "viridis", {"viridis", "gray", "diverging"}, "how values become colours");
  p.addFloat("display_max", 1, 1e-3, 100, "", "value shown at the top of the colormap (0 at the bottom)");
}

HelloGrid::HelloGrid(const sf::app::Setup& s)
    : params_(s.params),
      n_(s.params.i("resolution")),
      state_({n_, n_, 1, 1, sf::gl::parsePrecision(s.params.choice("precision"))}),
      diffuse_(Program::fullscreen(s.shaders, "00_hello_grid/diffuse.frag")),
      paint_(Program::fullscreen(s.shaders, "00_hello_grid/paint.frag")),
      display_(Program::fullscreen(s.shaders, "lib/display.frag")) {
  state_.read().upload(initialField(s.scene, n_, s.seed));
  // [listing pass-list]
  // The solver is its pass list: here one pass, run as many times as the stability limit asks.
  passes_.add("diffuse", [this] {
    const Substeps sub = substeps(params_.number("diffusivity"), dt(), dx());
    diffuse_.use();
    diffuse_.set("u_alpha", sub.alpha);
    for (int k = 0; k < sub.count; ++k) {
      diffuse_.texture("u_field", 0, state_.read().texture());
      sf::gl::drawFullscreen(state_.write());
      state_.swap();
    }
  });
  // [/listing]
}

void HelloGrid::step() { passes_.run(); }

void HelloGrid::paint(const sf::app::Brush& b) {
  paint_.use();
  paint_.texture("u_field", 0, state_.read().texture());
  paint_.set("u_center", b.x * n_, b.y * n_);
  paint_.set("u_radius", params_.f("brush_radius") * n_);
  paint_.set("u_amount", params_.f("brush_amount"));
  paint_.set("u_sign", b.erase ? -1.0f : 1.0f);
  sf::gl::drawFullscreen(state_.write());
  state_.swap();
}

void HelloGrid::draw() {
  display_.use();
  display_.texture("u_field", 0, state_.read().texture());
  display_.set("u_channel", 0);
  display_.set("u_min", 0.0f);
  display_.set("u_max", params_.f("display_max"));
  display_.set("u_colormap", int(params_.number("colormap")));
  sf::gl::drawFullscreenBound();
}

std::vector<sf::cpu::NamedArray> HelloGrid::fields() {
  return {sf::cpu::NamedArray::fromGrid("value", state_.read().downloadChannel(0))};
}

sf::cpu::Diagnostics HelloGrid::diagnose() {
  const Grid u = state_.read().downloadChannel(0);
  sf::cpu::Diagnostics d = sf::cpu::diagnose(u, nullptr, nullptr, dx());
  d.extra = {{"min", u.minCoeff()},
             {"max", u.maxCoeff()},
             {"substeps", substeps(params_.number("diffusivity"), dt(), dx()).count}};
  return d;
}

std::string HelloGrid::reloadShaders() { return sf::gl::reloadChanged({&diffuse_, &paint_, &display_}); }

sf::app::Chapter chapter() {
  return {"00_hello_grid", "hello grid: a field, a pass, a colormap",
          declareParameters,
          [](const sf::app::Setup& s) { return std::make_unique<HelloGrid>(s); },
          {"shape"}};
}

}  // namespace hello
