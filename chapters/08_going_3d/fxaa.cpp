#include "fxaa.h"

#include <stdexcept>

#include "ray_caster_cpu.h"  // kFxaaSearch

namespace going3d {

Fxaa::Fxaa(const sf::gl::ShaderLibrary& shaders) : program_(sf::gl::Program::fullscreen(shaders, "08_going_3d/fxaa.frag")) {}

void Fxaa::draw(const sf::gl::Field& colour) {
  if (colour.is3D()) throw std::logic_error("Fxaa::draw: the picture is a 3D field");
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  program_.use();
  program_.texture("u_colour", 0, colour.texture());
  program_.set("u_viewport", float(viewport[0]), float(viewport[1]), float(viewport[2]), float(viewport[3]));
  sf::gl::drawFullscreenBound();
}

void Fxaa::addPass(sf::gl::PassList& passes, std::function<const sf::gl::Field*()> colour) {
  // Reads: its 3 x 3 lumas, then two bilinear samples (4 texels each) a search step each way,
  // and the final bilinear sample.
  constexpr int kReads = 9 + 2 * kFxaaSearch * 4 + 4;
  passes.add("fxaa", [this, colour] { draw(*colour()); }, kReads);
}

}  // namespace going3d
