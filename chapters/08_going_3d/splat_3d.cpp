#include "splat_3d.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "app/errors.h"
#include "app/text.h"
#include "gl/context.h"
#include "gl/pass.h"  // dispatchCompute
#include "gl/volume.h"

namespace going3d {

using sf::app::UsageError;
using sf::gl::Field;
using sf::gl::Program;

Method chosenMethod3d(const sf::app::Registry& params, const AtomicsSupport& atomics) {
  const std::string method = params.choice("method");
  if (method == "gather")
    throw UsageError("method=gather: chapter 08's 3D splat has no gather; use rasterizer, atomics or auto");
  if (method == "auto") return atomics.compute ? Method::Atomics : Method::Rasterizer;
  return method == "atomics" ? Method::Atomics : Method::Rasterizer;
}

Splat3dOptions splat3dOptions(const sf::app::Registry& params, const AtomicsSupport& atomics, float mass) {
  Splat3dOptions o;
  o.method = chosenMethod3d(params, atomics);
  o.kernel = Kernel(params.i("kernel"));
  o.radius = params.f("radius");
  o.mass = mass;
  o.fixedPoint = params.choice("atomics") == "fixed" || !atomics.floatAdd;
  return o;
}

int splatLayers(float radius) { return 2 * int(std::ceil(radius)) + 1; }

sf::gl::Reads splatReads3d(Method method) {
  using sf::gl::Reads;
  const Reads particles{6, Reads::Particle, Reads::BufferValues};
  return method == Method::Atomics ? particles.plus(Reads{4, Reads::Cell, Reads::BufferValues}) : particles;
}

Splatter3d::Splatter3d(const sf::gl::ShaderLibrary& shaders, int n, sf::gl::Precision gridPrecision, const AtomicsSupport& atomics)
    : shaders_(&shaders), n_(n), atomics_(atomics) {
  splat_ = Field({n_, n_, n_, 4, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "splat"});
  grid_ = Field({n_, n_, n_, 4, gridPrecision, sf::gl::Filter::Nearest, "grid"});
  normalise_ = sf::gl::volumeProgram(shaders, "08_going_3d/splat3d_normalise.frag");
}

void Splatter3d::accumulate(const sf::gl::ParticleSet& particles, const Splat3dOptions& o) {
  if (particles.dimensions() != 3)
    throw std::invalid_argument("the 3D splat needs 3D particles; " + particles.spec().name + " has " +
                                std::to_string(particles.dimensions()) + " dimensions");
  if (o.method == Method::Gather) throw UsageError("method=gather: chapter 08's 3D splat has no gather; use rasterizer, atomics or auto");
  if (o.method == Method::Atomics && !atomics_.compute) throw UsageError("method=atomics: " + atomics_.why);
  if (o.method == Method::Atomics && !o.fixedPoint && !atomics_.floatAdd)
    throw UsageError("atomics=float: this context lacks GL_NV_shader_atomic_float; use atomics=fixed or auto");
  last_ = o;
  if (o.method == Method::Rasterizer) accumulateRasterizer(particles, o);
  else accumulateAtomics(particles, o);
}

void Splatter3d::accumulateRasterizer(const sf::gl::ParticleSet& particles, const Splat3dOptions& o) {
  const int layers = splatLayers(o.radius);
  GLint most = 0;  // 32 at least (OpenGL 4.0): chapter 04's radius parameter stays far below
  glGetIntegerv(GL_MAX_GEOMETRY_SHADER_INVOCATIONS, &most);
  if (layers > most)
    throw sf::gl::LimitError(sf::app::format("radius %g: the rasterizer splat runs its geometry shader once per layer, %d of them, and "
                                             "this context runs it at most %d times a point: use a smaller radius or method=atomics",
                                             double(o.radius), layers, int(most)));
  if (!rasterize_.id() || rasterizeLayers_ != layers) {
    // The geometry shader's invocation count is a constant of its source: one program a reach.
    rasterize_ = Program(*shaders_, {"08_going_3d/splat3d.vert", "08_going_3d/splat3d.frag", "08_going_3d/splat3d.geom", "",
                                     {{"LAYERS", std::to_string(layers)}, {"REACH", std::to_string(int(std::ceil(o.radius)))}}, {}});
    rasterizeLayers_ = layers;
  }
  splat_.bindAsTarget();  // every layer: the geometry shader picks one per square
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);  // every fragment adds: the sum over particles
  rasterize_.use();
  rasterize_.set("u_cells", float(n_));
  rasterize_.set("u_radius", o.radius);
  rasterize_.set("u_kernel", int(o.kernel));
  particles.drawPoints();
  glDisable(GL_BLEND);
}

void Splatter3d::accumulateAtomics(const sf::gl::ParticleSet& particles, const Splat3dOptions& o) {
  const bool fixed = o.fixedPoint;
  Program& add = fixed ? atomicFixed_ : atomicFloat_;
  Program& resolve = fixed ? resolveFixed_ : resolveFloat_;
  if (!add.id()) {
    char scale[32];
    std::snprintf(scale, sizeof scale, "%.1f", kFixedScale3d);
    const std::map<std::string, std::string> defines = {{"FIXED_POINT", fixed ? "1" : "0"}, {"FIXED_SCALE", scale}};
    add = Program::compute(*shaders_, "08_going_3d/splat3d_atomics.comp", defines);
    resolve = Program::compute(*shaders_, "08_going_3d/splat3d_resolve.comp", defines);
  }
  const size_t cells = size_t(n_) * n_ * n_;
  if (!accumulator_) {  // 4 x n^3 floats or int32s
    sf::gl::checkMemory(16 * cells, "the 3D atomics splat's sums");
    accumulator_ = sf::gl::Buffer::make();
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, accumulator_.id());
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(16 * cells), nullptr, GL_DYNAMIC_COPY);
  }
  sf::gl::clearStorage(accumulator_.id());
  particles.bindStorage(0);  // position 0, velocity 1 (the write side unused)
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, accumulator_.id());
  add.use();
  add.set("u_count", int(particles.size()));
  add.set("u_cells", n_);
  add.set("u_radius", o.radius);
  add.set("u_kernel", int(o.kernel));
  sf::gl::dispatchCompute(int(particles.size()), 1, 1, 64);
  resolve.use();
  resolve.set("u_cells", n_);
  splat_.bindImage(0, GL_WRITE_ONLY);
  sf::gl::dispatchCompute(n_, n_, n_, 4, 4, 4);
}

void Splatter3d::normalise() {
  normalise_.use();
  normalise_.texture("u_splat", 0, splat_.texture(), GL_TEXTURE_3D);
  normalise_.set("u_mass", last_.mass);
  normalise_.set("u_guard", weightGuard3d(last_.kernel, last_.radius));
  sf::gl::drawVolume(grid_);
}

namespace {
std::vector<sf::cpu::Volume> channelsOf(const Field& f) {
  return sf::cpu::splitVolumeChannels(f.download(), f.width(), f.height(), f.depth(), 4);
}
}  // namespace

Splat3d Splatter3d::readSplat() const {
  auto c = channelsOf(splat_);
  return {std::move(c[0]), std::move(c[1]), std::move(c[2]), std::move(c[3])};
}

Grid3d Splatter3d::readGrid() const {
  auto c = channelsOf(grid_);
  return {std::move(c[0]), std::move(c[1]), std::move(c[2]), std::move(c[3])};
}

size_t Splatter3d::bytes() const { return splat_.bytes() + grid_.bytes() + (accumulator_ ? size_t(16) * n_ * n_ * n_ : 0); }

std::vector<Program*> Splatter3d::programs() {
  std::vector<Program*> built;
  for (Program* p : {&rasterize_, &atomicFloat_, &atomicFixed_, &resolveFloat_, &resolveFixed_, &normalise_})
    if (p->id()) built.push_back(p);
  return built;
}

}  // namespace going3d
