#include "splatter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <stdexcept>

#include "app/errors.h"
#include "gl/pass.h"  // drawFullscreen, dispatchCompute
#include "shapes.h"  // chapter 01's scene shapes

namespace splatting {

using sf::app::UsageError;
using sf::gl::Field;
using sf::gl::Program;

const char* name(Method m) {
  switch (m) {
    case Method::Rasterizer: return "rasterizer";
    case Method::Atomics: return "atomics";
    case Method::Gather: return "gather";
  }
  return "?";
}

AtomicsSupport atomicsSupport(const sf::gl::ContextInfo& info) {
  AtomicsSupport a;
  a.compute = info.hasCompute();
  a.floatAdd = a.compute && epoxy_has_gl_extension("GL_NV_shader_atomic_float");
  if (!a.compute) a.why = "the atomics and gather methods need OpenGL 4.3 compute shaders; this context has " + info.version;
  return a;
}

Method chosenMethod(const sf::app::Registry& params, const AtomicsSupport& atomics) {
  if (params.choice("method") == "auto") return atomics.compute ? Method::Gather : Method::Rasterizer;
  return Method(params.i("method"));  // the first three choices, in the enum's order
}

std::string methodLabel(const sf::app::Registry& params, Method running) {
  return std::string(name(running)) + (params.choice("method") == "auto" ? " (auto)" : "");
}

std::vector<MethodSettings> benchmarkMethods(const AtomicsSupport& atomics, bool quick) {
  std::vector<MethodSettings> methods = {{"rasterizer-instanced", {"method=rasterizer", "quads=instanced"}},
                                         {"rasterizer-geometry", {"method=rasterizer", "quads=geometry"}}};
  if (atomics.floatAdd) methods.push_back({"atomics-float", {"method=atomics", "atomics=float"}});
  if (atomics.compute && (!atomics.floatAdd || !quick)) methods.push_back({"atomics-fixed", {"method=atomics", "atomics=fixed"}});
  if (atomics.compute) methods.push_back({"gather", {"method=gather"}});
  return methods;
}

void declareSplatParameters(sf::app::Registry& p, const std::string& defaultMethod) {
  p.addChoice("method", defaultMethod, {"rasterizer", "atomics", "gather", "auto"},
              "rasterizer: quads and additive blending (GL 4.1, the paper's); atomics: compute with atomicAdd (GL 4.3); "
              "gather: bin by cell, each cell sums its neighbours (GL 4.3, deterministic); auto: the gather where the "
              "context has compute shaders, else the rasterizer");
  p.addChoice("quads", "instanced", {"instanced", "geometry"},
              "how the rasterizer makes each particle's quad: instanced 4-vertex strips, or a geometry shader (the paper's)");
  p.addChoice("atomics", "auto", {"auto", "float", "fixed"},
              "the atomics method's adds: float (GL_NV_shader_atomic_float), fixed (int32, 1/65536 steps), auto: float where there");
  p.addFloat("radius", 3, 1, 6, "cells", "l: the splat radius; each particle reaches the cells whose centres are nearer than l");
  p.addChoice("kernel", "exponential", {"exponential", "cubic"},
              "W(r, l): the paper's (e^(1 - r/l) - 1)/(e - 1), or the cubic B-spline; both 1 at r = 0 and 0 from r = l");
  p.addInt("particles_per_cell", 1, 1, 16, "", "particles seeded in each cell of the scene's shapes, jittered within the cell").rebuilds();
}

SplatOptions splatOptions(const sf::app::Registry& params, const AtomicsSupport& atomics, float mass) {
  SplatOptions o;
  o.method = chosenMethod(params, atomics);
  o.kernel = Kernel(params.i("kernel"));
  o.radius = params.f("radius");
  o.mass = mass;
  // atomics=float where float atomics are missing adds in fixed point (the caller says so).
  o.fixedPoint = params.choice("atomics") == "fixed" || !atomics.floatAdd;
  o.geometryQuads = params.choice("quads") == "geometry";
  return o;
}

Splatter::Splatter(const sf::gl::ShaderLibrary& shaders, int n, sf::gl::Precision precision, const AtomicsSupport& atomics)
    : shaders_(&shaders), n_(n), compute_(atomics.compute), floatAdd_(atomics.floatAdd), noCompute_(atomics.why) {
  splat_ = Field({n_, n_, 1, 4, precision, sf::gl::Filter::Nearest, "splat"});
  grid_ = Field({n_, n_, 1, 4, precision, sf::gl::Filter::Nearest, "grid"});
  normalise_ = Program::fullscreen(shaders, "04_splatting/normalise.frag", {{"WEIGHT_GUARD", std::to_string(kWeightGuard)}});
}

namespace {

// The per-particle masses must be one float a particle (ParticleSet's quantities 0 and 1, the
// position and velocity, have two or three).
void checkMassQuantity(const sf::gl::ParticleSet& particles, int q) {
  if (q < 0) return;
  if (q >= particles.quantityCount() || particles.components(q) != 1)
    throw std::invalid_argument("SplatOptions::massQuantity = " + std::to_string(q) + ": not a 1-component quantity of " +
                                particles.spec().name);
}

// The compute methods read the masses as `masses[]` at storage binding 2 (splat_atomics.comp,
// gather_sum.comp), whatever the quantity's own binding: bound after bindStorage, this one wins.
void bindMasses(const sf::gl::ParticleSet& particles, int q) {
  if (q >= 0) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, particles.buffer(q));
}

}  // namespace

void Splatter::accumulate(const sf::gl::ParticleSet& particles, const SplatOptions& o) {
  checkMassQuantity(particles, o.massQuantity);
  if (o.method != Method::Rasterizer && !compute_) throw UsageError(std::string("method=") + name(o.method) + ": " + noCompute_);
  if (o.method == Method::Atomics && !o.fixedPoint && !floatAdd_)
    throw UsageError("atomics=float: this context lacks GL_NV_shader_atomic_float; use atomics=fixed or auto");
  if (o.method == Method::Rasterizer) accumulateRasterizer(particles, o);
  if (o.method == Method::Atomics) accumulateAtomics(particles, o);
  if (o.method == Method::Gather) accumulateGather(particles, o);
}

void Splatter::accumulateRasterizer(const sf::gl::ParticleSet& particles, const SplatOptions& o) {
  Program& rasterize = o.geometryQuads ? rasterizeGeometry_ : rasterize_;
  int& builtFor = builtFor_[o.geometryQuads ? 1 : 0];
  if (!rasterize.id() || builtFor != o.massQuantity) {
    // The vertex shader reads each particle's mass as vertex attribute MASS_QUANTITY: attribute
    // location q is quantity q (ParticleSet's layout); -1 gives every particle 1.
    const std::map<std::string, std::string> defines = {{"MASS_QUANTITY", std::to_string(o.massQuantity)}};
    rasterize =
        o.geometryQuads
            ? Program(*shaders_, {"04_splatting/splat.vert", "04_splatting/splat.frag", "04_splatting/splat.geom", "", defines, {}})
            : Program(*shaders_, {"04_splatting/splat_quad.vert", "04_splatting/splat.frag", "", "", defines, {}});
    builtFor = o.massQuantity;
  }
  splat_.bindAsTarget();
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);  // every fragment adds: the sum over particles
  rasterize.use();
  rasterize.set("u_cells", float(n_));
  rasterize.set("u_radius", o.radius);
  rasterize.set("u_mass", o.mass);
  rasterize.set("u_kernel", int(o.kernel));
  if (o.geometryQuads) particles.drawPoints();  // splat.geom makes each point a quad
  else particles.drawQuads();
  glDisable(GL_BLEND);
}

void Splatter::accumulateAtomics(const sf::gl::ParticleSet& particles, const SplatOptions& o) {
  const bool fixed = o.fixedPoint;
  Program& add = fixed ? atomicFixed_ : atomicFloat_;
  Program& resolve = fixed ? resolveFixed_ : resolveFloat_;
  int& builtFor = builtFor_[fixed ? 3 : 2];
  if (!add.id() || builtFor != o.massQuantity) {
    // PARTICLE_MASS 1: the density has a channel of its own, sum m_p W (m_p the quantity's value), in
    // the same units of 1 / FIXED_SCALE as the rest; resolve.comp multiplies it by m afterwards.
    std::map<std::string, std::string> defines = {{"FIXED_POINT", fixed ? "1" : "0"}, {"FIXED_SCALE", "65536.0"},
                                                  {"PARTICLE_MASS", o.massQuantity >= 0 ? "1" : "0"}};
    add = Program::compute(*shaders_, "04_splatting/splat_atomics.comp", defines);
    defines["IMAGE_FORMAT"] = splat_.spec().precision == sf::gl::Precision::F16 ? "rgba16f" : "rgba32f";
    resolve = Program::compute(*shaders_, "04_splatting/resolve.comp", defines);
    builtFor = o.massQuantity;
  }
  if (!accumulator_) {  // 4 x n x n floats or int32s
    accumulator_ = sf::gl::Buffer::make();
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, accumulator_.id());
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(size_t(4) * n_ * n_ * 4), nullptr, GL_DYNAMIC_COPY);
  }
  sf::gl::clearStorage(accumulator_.id());
  particles.bindStorage(0);  // position 0, velocity 1 (the write side unused)
  bindMasses(particles, o.massQuantity);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, accumulator_.id());
  add.use();
  add.set("u_count", int(particles.size()));
  add.set("u_cells", n_);
  add.set("u_radius", o.radius);
  add.set("u_kernel", int(o.kernel));
  sf::gl::dispatchCompute(int(particles.size()), 1, 1, 64);
  resolve.use();
  resolve.set("u_cells", n_);
  resolve.set("u_mass", o.mass);
  splat_.bindImage(0, GL_WRITE_ONLY);
  sf::gl::dispatchCompute(n_, n_, 1, 8, 8);
}

void Splatter::accumulateGather(const sf::gl::ParticleSet& particles, const SplatOptions& o) {
  for (const GatherStage& stage : gatherStages(particles, o)) stage.run();
}

std::vector<GatherStage> Splatter::gatherStages(const sf::gl::ParticleSet& particles, const SplatOptions& o) {
  checkMassQuantity(particles, o.massQuantity);
  if (!compute_) throw UsageError(std::string("method=gather: ") + noCompute_);
  const bool masses = o.massQuantity >= 0;
  if (!gatherSum_.id() || builtFor_[4] != o.massQuantity || gatherKernel_ != o.kernel) {
    // The sort carries the mass factors along where there are any (PARTICLE_MASS); the sum adds
    // one kernel, named at build time, so that it evaluates that one alone.
    const std::map<std::string, std::string> defines = {
        {"IMAGE_FORMAT", splat_.spec().precision == sf::gl::Precision::F16 ? "rgba16f" : "rgba32f"},
        {"PARTICLE_MASS", masses ? "1" : "0"},
        {"KERNEL_W", o.kernel == Kernel::Exponential ? "exponentialW" : "cubicSplineW"}};
    Program* built[] = {&gatherCount_, &gatherScan_, &gatherScatter_, &gatherOrder_, &gatherSum_};
    const char* files[] = {"count", "scan", "scatter", "order", "sum"};
    for (int k = 0; k < 5; ++k) *built[k] = Program::compute(*shaders_, std::string("04_splatting/gather_") + files[k] + ".comp", defines);
    builtFor_[4] = o.massQuantity, gatherKernel_ = o.kernel;
  }
  // gather.glsl's SSBOs: counts, offsets (a bin's each), and a particle's each: its bin, the
  // sorted indices, the records and, where the particles have masses, the mass factors. Each
  // grows when it must. The sum reads three of them as buffer textures, attached to their
  // buffers when those are made or grow.
  const size_t cells = size_t(n_) * n_, capacity = particles.capacity();
  GLint texels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &texels);
  if (std::max(capacity, cells + 1) > size_t(texels))
    throw sf::gl::LimitError("the gather reads its records as a buffer texture of one texel a particle and its offsets as one of a "
                             "texel a cell; this context's buffer textures hold at most " + std::to_string(texels) +
                             " texels: use method=atomics or fewer particles");
  const size_t bytes[6] = {4 * cells, 4 * (cells + 1), 4 * capacity, 4 * capacity, 16 * capacity, masses ? 4 * capacity : 0};
  const std::pair<GLenum, int> views[3] = {{GL_R32I, 1}, {GL_RGBA32F, 4}, {GL_R32F, 5}};  // format, buffer
  for (size_t k = 0; k < 6; ++k) {
    if (bytes[k] <= gatherBytes_[k]) continue;
    if (!gatherBuffers_[k]) gatherBuffers_[k] = sf::gl::Buffer::make();
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, gatherBuffers_[k].id());
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(bytes[k]), nullptr, GL_DYNAMIC_COPY);
    gatherBytes_[k] = bytes[k];
    for (size_t t = 0; t < 3; ++t) {
      if (size_t(views[t].second) != k) continue;
      if (!gatherTextures_[t]) gatherTextures_[t] = sf::gl::Texture::make();
      glBindTexture(GL_TEXTURE_BUFFER, gatherTextures_[t].id());
      glTexBuffer(GL_TEXTURE_BUFFER, views[t].first, gatherBuffers_[k].id());
      glBindTexture(GL_TEXTURE_BUFFER, 0);
    }
  }
  // The sort: the counts cleared, then the four binning passes (each stage binds what it reads,
  // so that either may run again alone).
  const int count = int(particles.size());
  auto sort = [this, &particles, o, masses, count] {
    sf::gl::clearStorage(gatherBuffers_[0].id());
    particles.bindStorage(0);
    bindMasses(particles, o.massQuantity);
    for (int k = 0; k < (masses ? 6 : 5); ++k) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, GLuint(4 + k), gatherBuffers_[size_t(k)].id());
    auto run = [&](Program& p, int width, int height, int local) {
      p.use();
      p.set("u_count", count);
      p.set("u_cells", n_);
      sf::gl::dispatchCompute(width, height, 1, local, local == 8 ? 8 : 1);
    };
    run(gatherCount_, count, 1, 64);
    run(gatherScan_, 256, 1, 256);  // one work group
    run(gatherScatter_, count, 1, 64);
    run(gatherOrder_, count, 1, 64);
  };
  auto sum = [this, o, masses] {
    gatherSum_.use();
    gatherSum_.set("u_cells", n_);
    gatherSum_.set("u_radius", o.radius);
    gatherSum_.set("u_mass", o.mass);
    const char* samplers[] = {"u_offsets", "u_records", "u_masses"};
    for (int t = 0; t < (masses ? 3 : 2); ++t) gatherSum_.texture(samplers[t], 1 + t, gatherTextures_[size_t(t)].id(), GL_TEXTURE_BUFFER);
    splat_.bindImage(0, GL_WRITE_ONLY);
    sf::gl::dispatchCompute(n_, (n_ + 1) / 2, 1, 8, 8);  // two cells an invocation
  };
  return {{"sort", sort}, {"sum", sum}};
}

void Splatter::normalise() {
  normalise_.use();
  normalise_.texture("u_splat", 0, splat_.texture());
  sf::gl::drawFullscreen(grid_);
}

namespace {
// The four channels of a 2D RGBA field, in the order the header gives them.
std::vector<Grid> channelsOf(const Field& f) { return sf::cpu::splitChannels(f.download(), f.width(), f.height(), 4); }
}  // namespace

Splat Splatter::readSplat() const {
  const auto c = channelsOf(splat_);
  return {c[0], c[1], c[2], c[3]};
}

GridState Splatter::readGrid() const {
  const auto c = channelsOf(grid_);
  return {c[0], c[1], c[2], c[3]};
}

size_t Splatter::bytes() const {
  const size_t cells = size_t(n_) * n_;
  return splat_.bytes() + grid_.bytes() + (accumulator_ ? 16 * cells : 0) +
         std::accumulate(gatherBytes_.begin(), gatherBytes_.end(), size_t(0));
}

sf::gl::Reads Splatter::reads(std::function<SplatOptions()> options) const {
  using sf::gl::Reads;
  const auto masses = [options] { return options().massQuantity >= 0 ? 1 : 0; };
  // The bins of the gather's sum within reach of a cell, each way: its radius + 1/2 (gather_sum.comp).
  const auto reach = [options] { return int(std::ceil(options().radius + 0.5f)) - 1; };
  const auto method = [options] { return options().method; };
  const Reads particleValues([=] {
    const SplatOptions o = options();
    if (o.method == Method::Rasterizer) return (4 + masses()) * (o.geometryQuads ? 1 : 4);
    if (o.method == Method::Atomics) return 4 + masses();
    // count: its position; scatter: its bin, the run's start; order: its bin, the run's start and
    // end, position, velocity (and mass factor), and the index of every particle of its bin.
    return 2 + 2 + 7 + masses() + crowdedBin();
  }, Reads::Particle, Reads::BufferValues);
  const Reads cellValues([=] {
    if (method() == Method::Atomics) return 3 + masses();  // resolve: the sums
    return method() == Method::Gather ? 2 : 0;              // scan: the bin's count, twice
  }, Reads::Cell, Reads::BufferValues);
  // The sum: a record (and mass factor) from each of the 2 reach + 1 columns and reach + 1 rows of
  // invocations (two cells each) whose search holds its bin; the offset that ends a row of bins
  // and starts the next, from the reach + 1 columns clamped at either edge, reach + 1 rows each.
  const Reads particleTexels([=] { return method() == Method::Gather ? (2 * reach() + 1) * (reach() + 1) * (1 + masses()) : 0; },
                             Reads::Particle);
  const Reads cellTexels([=] { return method() == Method::Gather ? 2 * (reach() + 1) * (reach() + 1) : 0; });
  return cellTexels.plus(cellValues).plus(particleTexels).plus(particleValues);
}

int Splatter::crowdedBin() const {
  if (!gatherBuffers_[0]) return 0;
  // After the sort the counts are the scatter's cursors again: each bin's particles.
  std::vector<GLint> counts(size_t(n_) * size_t(n_));
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, gatherBuffers_[0].id());
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(counts.size() * sizeof(GLint)), counts.data());
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  return counts.empty() ? 0 : *std::max_element(counts.begin(), counts.end());
}

std::vector<Program*> Splatter::programs() {
  std::vector<Program*> built;
  for (Program* p : {&rasterize_, &rasterizeGeometry_, &atomicFloat_, &atomicFixed_, &resolveFloat_, &resolveFixed_, &normalise_,
                     &gatherCount_, &gatherScan_, &gatherScatter_, &gatherOrder_, &gatherSum_})
    if (p->id()) built.push_back(p);
  return built;
}

namespace {

// A scene shape must lie in the unit square: the particles seeded in it start on the grid.
void checkShapesInDomain(const sf::app::Scene& scene, const std::vector<advection::Shape>& shapes) {
  const toml::array* list = scene.table().get("shape") ? scene.table().get("shape")->as_array() : nullptr;
  for (size_t k = 0; k < shapes.size(); ++k) {
    const advection::Shape& s = shapes[k];
    const bool box = s.kind == advection::Shape::Box;
    const double hx = box ? s.width / 2 : s.radius, hy = box ? s.height / 2 : s.radius;
    const double eps = 1e-9;
    if (s.x - hx >= -eps && s.x + hx <= 1 + eps && s.y - hy >= -eps && s.y + hy <= 1 + eps) continue;
    char what[240];
    std::snprintf(what, sizeof what, "shape %zu reaches outside the domain [0, 1] x [0, 1] (x from %g to %g, y from %g to %g): "
                  "its particles would start off the grid", k + 1, s.x - hx, s.x + hx, s.y - hy, s.y + hy);
    if (list && k < list->size()) scene.fail(*list->get(k), what);
    throw UsageError(what);
  }
}

}  // namespace

Points seedSceneParticles(const sf::app::Scene& scene, int n, int perCell, std::uint64_t seed, size_t limit,
                          const std::vector<std::string>& alsoAllowed) {
  const std::vector<advection::Shape> shapes = advection::readShapes(scene, alsoAllowed);
  checkShapesInDomain(scene, shapes);
  const Points x = seedParticles([&](double px, double py) { return advection::dyeAt(shapes, px, py) > 0; }, n, perCell, seed, limit);
  if (size_t(x.rows()) > limit)
    throw UsageError("the scene's shapes hold more than " + std::to_string(limit) + " particles (the buffer limit) at " +
                     std::to_string(perCell) + " per cell on " + std::to_string(n) + "^2: lower particles_per_cell or resolution");
  return x;
}

}  // namespace splatting
