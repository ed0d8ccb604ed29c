#include "gl/pass.h"

#include <algorithm>
#include <stdexcept>

#include "gl/context.h"

namespace sf::gl {

namespace {
long g_drawCount = 0;  // one per glDrawArrays / glDispatchCompute issued below

void bindEmptyVertexArray() {
  Context* c = Context::current();
  if (!c) throw std::logic_error("drawFullscreen without a current context");
  glBindVertexArray(c->emptyVertexArray());
}
}  // namespace

long drawCount() { return g_drawCount; }

void drawFullscreen(Field& target) {
  target.bindAsTarget();
  drawFullscreenBound();
}

void drawFullscreenBound() {
  bindEmptyVertexArray();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ++g_drawCount;
}

ColormapUse drawColormap(const Program& display, const Field& field, int channel, float min, float max, int colormap) {
  display.use();
  display.texture("u_field", 0, field.texture());
  display.set("u_channel", channel);
  display.set("u_min", min);
  display.set("u_max", max);
  display.set("u_colormap", colormap);
  drawFullscreenBound();
  return {true, min, max, colormap};
}

void dispatchCompute(int width, int height, int depth, int lx, int ly, int lz) {
  glDispatchCompute(GLuint((width + lx - 1) / lx), GLuint((height + ly - 1) / ly), GLuint((depth + lz - 1) / lz));
  ++g_drawCount;
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                  GL_SHADER_STORAGE_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT);
}

void clearStorage(GLuint buffer) {
  const GLuint zero = 0;
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffer);
  glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

GpuTimer::GpuTimer() {
  for (Query& q : queries_) q = Query::make();
  // Mesa's llvmpipe (22.3) writes the start of a time query into every tile of the batch of
  // commands it was issued in, and each render thread overwrites it as it reaches a tile: work
  // drawn in that same batch is timed by its last tiles only. A flush right after the start puts
  // the query in a batch of its own. Real GPUs need none, and there a flush would add CPU
  // submission time.
  const Context* c = Context::current();
  flushAfterBegin_ = c && c->info().renderer.find("llvmpipe") != std::string::npos;
}

void GpuTimer::begin() {
  // A query still in flight in this slot is dropped: its frame is too old to matter.
  if (pending_[next_]) {
    GLuint64 ns = 0;
    glGetQueryObjectui64v(queries_[next_].id(), GL_QUERY_RESULT, &ns);
    pending_[next_] = false;
  }
  glBeginQuery(GL_TIME_ELAPSED, queries_[next_].id());
  if (flushAfterBegin_) glFlush();
}

void GpuTimer::end() {
  glEndQuery(GL_TIME_ELAPSED);
  pending_[next_] = true;
  latest_ = next_;
  next_ = (next_ + 1) % kRing;
}

double GpuTimer::ms() {
  // Walk from the oldest to the newest slot, keeping the newest available result.
  for (int k = 0; k < kRing; ++k) {
    int slot = (next_ + k) % kRing;
    if (!pending_[slot]) continue;
    GLint available = 0;
    glGetQueryObjectiv(queries_[slot].id(), GL_QUERY_RESULT_AVAILABLE, &available);
    if (!available) continue;
    GLuint64 ns = 0;
    glGetQueryObjectui64v(queries_[slot].id(), GL_QUERY_RESULT, &ns);
    pending_[slot] = false;
    ms_ = double(ns) * 1e-6;
  }
  return ms_;
}

double GpuTimer::waitMs() {
  if (latest_ >= 0 && pending_[latest_]) {
    GLuint64 ns = 0;
    glGetQueryObjectui64v(queries_[latest_].id(), GL_QUERY_RESULT, &ns);
    pending_[latest_] = false;
    ms_ = double(ns) * 1e-6;
  }
  return ms();
}

void PassList::add(std::string name, std::function<void()> run, Reads reads) {
  passes_.push_back(Pass{std::move(name), std::move(run), GpuTimer{}, 0, by_, std::move(reads)});
}

int Reads::of(Unit per, Kind kind) const {
  if (parts.empty()) return -1;
  int sum = 0;
  for (const Part& p : parts)
    if (p.per == per && p.of == kind) sum += p.count();
  return sum;
}

std::string readsNote(const Pass& pass) {
  if (!pass.reads.declared()) return "";
  // Each unit and kind the budget has a part of, with what it reads now; those at zero are left
  // out unless every one is.
  std::vector<std::string> all, nonZero;
  for (const Reads::Unit per : {Reads::Cell, Reads::Particle})
    for (const Reads::Kind kind : {Reads::Texels, Reads::BufferValues}) {
      const auto& parts = pass.reads.parts;
      if (std::none_of(parts.begin(), parts.end(), [&](const Reads::Part& p) { return p.per == per && p.of == kind; })) continue;
      const int n = pass.reads.of(per, kind);
      const char* what = kind == Reads::Texels ? (n == 1 ? " texel" : " texels") : (n == 1 ? " buffer value" : " buffer values");
      all.push_back(std::to_string(n) + what + (per == Reads::Cell ? " a cell" : " a particle"));
      if (n != 0) nonZero.push_back(all.back());
    }
  const std::vector<std::string>& said = nonZero.empty() ? all : nonZero;
  std::string note = "reads ";
  for (size_t k = 0; k < said.size(); ++k) note += (k ? ", " : "") + said[k];
  return note;
}

void PassList::run() {
  for (auto& p : passes_) {
    p.timer.begin();
    p.run();
    p.timer.end();
  }
}

void PassList::collect(bool wait) {
  for (auto& p : passes_) p.ms = wait ? p.timer.waitMs() : p.timer.ms();
}

double PassList::totalMs() const {
  double t = 0;
  for (const auto& p : passes_) t += p.ms;
  return t;
}

std::vector<std::string> PassList::names() const {
  std::vector<std::string> n;
  for (const auto& p : passes_) n.push_back(p.name);
  return n;
}

}  // namespace sf::gl
