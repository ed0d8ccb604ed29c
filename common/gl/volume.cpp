#include "gl/volume.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "gl/context.h"

namespace sf::gl {

namespace {
long g_volumeDraws = 0;

Context& currentContext(const char* caller) {
  Context* c = Context::current();
  if (!c) throw std::logic_error(std::string(caller) + " without a current context");
  return *c;
}

// Binds the target's layered framebuffer (the viewport one layer) and draws `layers` instances of
// the layer triangle: lib/volume.vert numbers them from its u_firstLayer.
void drawLayers(Context& c, Field& target, int layers) {
  target.bindAsTarget();
  glBindVertexArray(c.emptyVertexArray());
  glDrawArraysInstanced(GL_TRIANGLES, 0, 3, layers);
  ++g_volumeDraws;
}
}  // namespace

Program volumeProgram(const ShaderLibrary& lib, const std::string& fragment, std::map<std::string, std::string> defines) {
  ProgramSources s;
  s.vertex = "lib/volume.vert";
  s.geometry = "lib/volume.geom";
  s.fragment = fragment;
  s.defines = std::move(defines);
  return Program(lib, std::move(s));
}

void drawVolume(Field& target) { drawLayers(currentContext("drawVolume"), target, target.depth()); }

void drawVolumeBox(const Program& program, Field& target, const CellBox& box) {
  Context& c = currentContext("drawVolumeBox");
  const int x0 = std::max(box.x0, 0), y0 = std::max(box.y0, 0), z0 = std::max(box.z0, 0);
  const int x1 = std::min(box.x1, target.width()), y1 = std::min(box.y1, target.height()), z1 = std::min(box.z1, target.depth());
  if (x1 <= x0 || y1 <= y0 || z1 <= z0) return;
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, y0, x1 - x0, y1 - y0);
  program.set("u_firstLayer", z0);
  drawLayers(c, target, z1 - z0);
  program.set("u_firstLayer", 0);  // the program's next drawVolume starts at layer 0 again
  glDisable(GL_SCISSOR_TEST);
}

long volumeDrawCount() { return g_volumeDraws; }

}  // namespace sf::gl
