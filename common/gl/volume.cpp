#include "gl/volume.h"

#include <stdexcept>

#include "gl/context.h"

namespace sf::gl {

namespace {
long g_volumeDraws = 0;
}

Program volumeProgram(const ShaderLibrary& lib, const std::string& fragment, std::map<std::string, std::string> defines) {
  ProgramSources s;
  s.vertex = "lib/volume.vert";
  s.geometry = "lib/volume.geom";
  s.fragment = fragment;
  s.defines = std::move(defines);
  return Program(lib, std::move(s));
}

void drawVolume(Field& target) {
  Context* c = Context::current();
  if (!c) throw std::logic_error("drawVolume without a current context");
  target.bindAsTarget();  // every layer of a 3D field (layered framebuffer), the viewport one layer
  glBindVertexArray(c->emptyVertexArray());
  glDrawArraysInstanced(GL_TRIANGLES, 0, 3, target.depth());
  ++g_volumeDraws;
}

long volumeDrawCount() { return g_volumeDraws; }

}  // namespace sf::gl
