#include "gl/volume.h"

#include <algorithm>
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

void drawVolumeBox(const Program& program, Field& target, const CellBox& box) {
  Context* c = Context::current();
  if (!c) throw std::logic_error("drawVolumeBox without a current context");
  const int x0 = std::max(box.x0, 0), y0 = std::max(box.y0, 0), z0 = std::max(box.z0, 0);
  const int x1 = std::min(box.x1, target.width()), y1 = std::min(box.y1, target.height()), z1 = std::min(box.z1, target.depth());
  if (x1 <= x0 || y1 <= y0 || z1 <= z0) return;
  target.bindAsTarget();
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, y0, x1 - x0, y1 - y0);
  program.set("u_firstLayer", z0);
  glBindVertexArray(c->emptyVertexArray());
  glDrawArraysInstanced(GL_TRIANGLES, 0, 3, z1 - z0);
  program.set("u_firstLayer", 0);  // the program's next drawVolume starts at layer 0 again
  glDisable(GL_SCISSOR_TEST);
  ++g_volumeDraws;
}

long volumeDrawCount() { return g_volumeDraws; }

}  // namespace sf::gl
