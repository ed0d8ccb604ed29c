#include "splatting.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "advection.h"  // chapter 01's velocity pass
#include "app/errors.h"
#include "shapes.h"     // chapter 01's scene shapes

namespace splatting {

using sf::app::UsageError;
using sf::gl::Field;
using sf::gl::Program;

void declareParameters(sf::app::Registry& p) {
  p.addChoice("method", "rasterizer", {"rasterizer", "atomics", "gather"},
              "rasterizer: quads and additive blending (GL 4.1, the paper's); atomics: compute with atomicAdd (GL 4.3); "
              "gather: bin by cell, each cell sums its neighbours (GL 4.3, deterministic)");
  p.addChoice("atomics", "auto", {"auto", "float", "fixed"},
              "the atomics method's adds: float (GL_NV_shader_atomic_float), fixed (int32, 1/65536 steps), auto: float where there");
  p.addFloat("radius", 3, 1, 6, "cells", "l: the splat radius; each particle reaches the cells whose centres are nearer than l");
  p.addChoice("kernel", "exponential", {"exponential", "cubic"},
              "W(r, l): the paper's (e^(1 - r/l) - 1)/(e - 1), or the cubic B-spline; both 1 at r = 0 and 0 from r = l");
  p.addInt("particles_per_cell", 1, 1, 16, "", "particles seeded in each cell of the scene's shapes, jittered within the cell").rebuilds();
  p.addFloat("mass", 1, 1e-3, 1e3, "", "m: every particle's mass; the density is m sum W");
  p.addInt("resolution", 128, 16, 1024, "cells", "grid cells across the unit square").rebuilds();
  p.addChoice("precision", "fp32", {"fp32", "fp16"}, "the splat's and the grid's storage: fp16 halves the memory traffic, keeps ~3 digits").rebuilds();
  p.addChoice("motion", "flow", {"flow", "still"}, "flow: chapter 01's flow carries the particles; still: only the mouse moves them");
  advection::declareFlowParameters(p);
  p.addFloat("brush_radius", 0.05, 0.005, 0.5, "domain", "radius of the mouse brush that pushes the particles");
  p.addChoice("display", "density", {"density", "particles", "velocity"},
              "what is drawn: the splatted density, the particles (coloured by speed), or the grid's speed |u|");
  p.addChoice("colormap", "viridis", {"viridis", "gray", "diverging"}, "how values become colours");
  p.addFloat("display_max", 1.5, 1e-3, 100, "",
             "the top of the colormap: density in units of a uniform region's (m ppc l^2 times the kernel's integral); speed in domain/s");
}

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

// The four channels of a 2D RGBA field, in the order the header gives them.
std::vector<Grid> channelsOf(const Field& f) { return sf::cpu::splitChannels(f.download(), f.width(), f.height(), 4); }

}  // namespace

Splatting::Splatting(const sf::app::Setup& s)
    : params_(s.params),
      shaders_(s.shaders),
      n_(s.params.i("resolution")),
      atomics_(atomicsSupport(s.gl)),
      method_(Method(s.params.i("method"))),
      moving_(s.params.choice("motion") == "flow") {
  if (method_ != Method::Rasterizer && !atomics_.compute)
    throw UsageError(std::string("method=") + name(method_) + ": " + atomics_.why + "; use method=rasterizer");
  if (method_ == Method::Atomics && params_.choice("atomics") == "float" && !atomics_.floatAdd)
    throw UsageError("atomics=float: this context lacks GL_NV_shader_atomic_float; use atomics=fixed or auto");

  const std::vector<advection::Shape> shapes = advection::readShapes(s.scene);
  checkShapesInDomain(s.scene, shapes);
  const int perCell = params_.i("particles_per_cell");
  const Points x = seedParticles([&](double px, double py) { return advection::dyeAt(shapes, px, py) > 0; }, n_, perCell, s.seed,
                                 kMaxParticles);
  if (size_t(x.rows()) > kMaxParticles)
    throw UsageError("the scene's shapes hold more than " + std::to_string(kMaxParticles) + " particles (the buffer limit) at " +
                     std::to_string(perCell) + " per cell on " + std::to_string(n_) + "^2: lower particles_per_cell or resolution");
  particles_ = sf::gl::ParticleSet({std::max<size_t>(1, size_t(x.rows())), 2, {}, "particles"});
  particles_.upload(x, Points::Zero(x.rows(), 2));

  const auto precision = sf::gl::parsePrecision(params_.choice("precision"));
  splat_ = Field({n_, n_, 1, 4, precision, sf::gl::Filter::Nearest, "splat"});
  grid_ = Field({n_, n_, 1, 4, precision, sf::gl::Filter::Nearest, "grid"});
  velocity_ = Field({n_, n_, 1, 2, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "velocity"});

  auto keep = [this](Program& p) { programs_.push_back(&p); };
  normalise_ = Program::fullscreen(shaders_, "04_splatting/normalise.frag", {{"WEIGHT_GUARD", std::to_string(kWeightGuard)}});
  keep(normalise_);
  display_ = Program::fullscreen(shaders_, "lib/display.frag");
  keep(display_);
  stepDt_ = dt();
  buildPasses();
  splat(method_);  // step 0 shows the splat of the particles as seeded
}

Splatting::~Splatting() {
  if (accumulator_) glDeleteBuffers(1, &accumulator_);
  if (gatherBuffers_[0]) glDeleteBuffers(4, gatherBuffers_);
}

Kernel Splatting::kernel() const { return Kernel(params_.i("kernel")); }
float Splatting::radius() const { return params_.f("radius"); }
advection::FlowSpec Splatting::flow() const { return advection::flowFromParameters(params_); }

bool Splatting::fixedPoint() const {
  const std::string& a = params_.choice("atomics");
  return a == "fixed" || (a == "auto" && !atomics_.floatAdd);
}

double Splatting::dt() const {
  const advection::FlowSpec f = flow();
  return f.period / advection::stepsPerPeriod(f, n_, params_.number("cfl"));
}

void Splatting::buildPasses() {
  passes_.clear();
  // [listing pass-list]
  if (moving_) {
    // Chapter 01's velocity pass, then every particle one RK2 step through that velocity.
    passes_.add("velocity", [this] { fillVelocity(time_ + 0.5 * stepDt_); });
    passes_.add("move", [this] {
      if (!move_.id()) {
        sf::gl::ProgramSources src;
        src.vertex = "04_splatting/move.vert";
        src.feedback = {"newPosition", "newVelocity"};
        move_ = Program(shaders_, src);
        programs_.push_back(&move_);
      }
      move_.use();
      move_.texture("u_velocity", 0, velocity_.texture());
      move_.set("u_h", float(stepDt_ / dx()));
      move_.set("u_cells", float(n_));
      particles_.update(move_);
    });
  }
  passes_.add(std::string("splat ") + name(method_), [this] {
    if (method_ == Method::Rasterizer) accumulateRasterizer();
    if (method_ == Method::Atomics) accumulateAtomics();
    if (method_ == Method::Gather) accumulateGather();
  });
  passes_.add("normalise", [this] { normalisePass(); });
  // [/listing]
}

void Splatting::fillVelocity(double t) {
  if (!velocityPass_.id()) {
    velocityPass_ = Program::fullscreen(shaders_, "01_advection/velocity.frag");
    programs_.push_back(&velocityPass_);
  }
  const advection::FlowSpec f = flow();
  if (f == filledFlow_ && (f.kind != advection::Flow::Deformation || t == filledTime_) && filledTime_ >= 0) return;
  advection::fillFlowVelocity(velocityPass_, velocity_, f, t);
  filledFlow_ = f;
  filledTime_ = t;
}

void Splatting::accumulateRasterizer() {
  if (!rasterize_.id()) {
    rasterize_ = Program(shaders_, {"04_splatting/splat.vert", "04_splatting/splat.frag", "04_splatting/splat.geom", "", {}, {}});
    programs_.push_back(&rasterize_);
  }
  splat_.bindAsTarget();
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);  // every fragment adds: the sum over particles
  rasterize_.use();
  rasterize_.set("u_cells", float(n_));
  rasterize_.set("u_radius", radius());
  rasterize_.set("u_mass", params_.f("mass"));
  rasterize_.set("u_kernel", int(kernel()));
  particles_.drawPoints();
  glDisable(GL_BLEND);
}

void Splatting::accumulateAtomics() {
  const bool fixed = fixedPoint();
  Program& add = fixed ? atomicFixed_ : atomicFloat_;
  Program& resolve = fixed ? resolveFixed_ : resolveFloat_;
  if (!add.id()) {
    std::map<std::string, std::string> defines = {{"FIXED_POINT", fixed ? "1" : "0"}, {"FIXED_SCALE", "65536.0"}};
    add = Program::compute(shaders_, "04_splatting/splat_atomics.comp", defines);
    defines["IMAGE_FORMAT"] = splat_.spec().precision == sf::gl::Precision::F16 ? "rgba16f" : "rgba32f";
    resolve = Program::compute(shaders_, "04_splatting/resolve.comp", defines);
    programs_.push_back(&add);
    programs_.push_back(&resolve);
  }
  if (!accumulator_) {
    glGenBuffers(1, &accumulator_);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, accumulator_);
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(size_t(4) * n_ * n_ * 4), nullptr, GL_DYNAMIC_COPY);
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, accumulator_);
  const GLuint zero = 0;  // 0.0f and int 0 have the same bits
  glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  particles_.bindStorage(0);  // position 0, velocity 1 (the write side, 2 and 3, unused)
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, accumulator_);
  add.use();
  add.set("u_count", int(particles_.size()));
  add.set("u_cells", n_);
  add.set("u_radius", radius());
  add.set("u_mass", params_.f("mass"));
  add.set("u_kernel", int(kernel()));
  sf::gl::dispatchCompute(int(particles_.size()), 1, 1, 64);
  resolve.use();
  resolve.set("u_cells", n_);
  splat_.bindImage(0, GL_WRITE_ONLY);
  sf::gl::dispatchCompute(n_, n_, 1, 8, 8);
}

void Splatting::accumulateGather() {
  if (!gatherSum_.id()) {
    const std::map<std::string, std::string> defines = {
        {"IMAGE_FORMAT", splat_.spec().precision == sf::gl::Precision::F16 ? "rgba16f" : "rgba32f"}};
    Program* built[] = {&gatherCount_, &gatherScan_, &gatherScatter_, &gatherOrder_, &gatherSum_};
    const char* files[] = {"count", "scan", "scatter", "order", "sum"};
    for (int k = 0; k < 5; ++k) {
      *built[k] = Program::compute(shaders_, std::string("04_splatting/gather_") + files[k] + ".comp", defines);
      programs_.push_back(built[k]);
    }
  }
  const size_t cells = size_t(n_) * n_;
  if (!gatherBuffers_[0]) {
    glGenBuffers(4, gatherBuffers_);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, gatherBuffers_[0]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(cells * 4), nullptr, GL_DYNAMIC_COPY);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, gatherBuffers_[1]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr((cells + 1) * 4), nullptr, GL_DYNAMIC_COPY);
  }
  if (gatherCapacity_ < particles_.capacity()) {
    gatherCapacity_ = particles_.capacity();
    for (int k : {2, 3}) {
      glBindBuffer(GL_SHADER_STORAGE_BUFFER, gatherBuffers_[k]);
      glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(gatherCapacity_ * 4), nullptr, GL_DYNAMIC_COPY);
    }
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, gatherBuffers_[0]);
  const GLuint zero = 0;
  glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  particles_.bindStorage(0);
  for (int k = 0; k < 4; ++k) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, GLuint(4 + k), gatherBuffers_[k]);
  const int count = int(particles_.size());
  auto run = [&](Program& p, int width, int height, int local) {
    p.use();
    p.set("u_count", count);
    p.set("u_cells", n_);
    sf::gl::dispatchCompute(width, height, 1, local, local == 8 ? 8 : 1);
  };
  run(gatherCount_, count, 1, 64);
  run(gatherScan_, 256, 1, 256);  // one work group
  run(gatherScatter_, count, 1, 64);
  run(gatherOrder_, n_, n_, 8);
  gatherSum_.use();
  gatherSum_.set("u_radius", radius());
  gatherSum_.set("u_mass", params_.f("mass"));
  gatherSum_.set("u_kernel", int(kernel()));
  splat_.bindImage(0, GL_WRITE_ONLY);
  run(gatherSum_, n_, n_, 8);
}

void Splatting::normalisePass() {
  normalise_.use();
  normalise_.texture("u_splat", 0, splat_.texture());
  sf::gl::drawFullscreen(grid_);
}

void Splatting::splat(Method m) {
  if (m != Method::Rasterizer && !atomics_.compute) throw UsageError(std::string("method=") + name(m) + ": " + atomics_.why);
  if (m == Method::Rasterizer) accumulateRasterizer();
  if (m == Method::Atomics) accumulateAtomics();
  if (m == Method::Gather) accumulateGather();
  normalisePass();
}

void Splatting::step() {
  // method and motion switch live: the pass list changes, the particles stay.
  const Method wanted = Method(params_.i("method"));
  const bool moving = params_.choice("motion") == "flow";
  if (wanted != Method::Rasterizer && !atomics_.compute) {
    notice_ = std::string("method=") + name(wanted) + " is off: " + atomics_.why;
  } else if (wanted != method_ || moving != moving_) {
    method_ = wanted;
    moving_ = moving;
    notice_.clear();
    buildPasses();
  }
  stepDt_ = dt();
  passes_.run();
  time_ += stepDt_;
}

void Splatting::setParticles(const Points& x, const Points& u) {
  if (size_t(x.rows()) > kMaxParticles)
    throw std::invalid_argument(std::to_string(x.rows()) + " particles: more than the limit " + std::to_string(kMaxParticles));
  if (size_t(x.rows()) > particles_.capacity()) particles_ = sf::gl::ParticleSet({size_t(x.rows()), 2, {}, "particles"});
  particles_.upload(x, u);
}

Splat Splatting::readSplat() const {
  const auto c = channelsOf(splat_);
  return {c[0], c[1], c[2], c[3]};
}

GridState Splatting::readGrid() const {
  const auto c = channelsOf(grid_);
  return {c[0], c[1], c[2], c[3]};
}

size_t Splatting::textureBytes() const {
  auto bytes = [](const Field& f) {
    return f.texture() ? f.texelCount() * f.channels() * (f.spec().precision == sf::gl::Precision::F16 ? 2 : 4) : 0;
  };
  const size_t cells = size_t(n_) * n_;
  return bytes(splat_) + bytes(grid_) + bytes(velocity_) + bytes(speed_) + (accumulator_ ? 16 * cells : 0) +
         (gatherBuffers_[0] ? 4 * (2 * cells + 1) + 8 * gatherCapacity_ : 0);
}

void Splatting::paint(const sf::app::Brush& b) {
  if (b.dx == 0 && b.dy == 0) return;
  if (!push_.id()) {
    sf::gl::ProgramSources src;
    src.vertex = "04_splatting/push.vert";
    src.feedback = {"newPosition", "newVelocity"};
    push_ = Program(shaders_, src);
    programs_.push_back(&push_);
  }
  push_.use();
  push_.set("u_brush", b.x, b.y);
  push_.set("u_motion", b.dx, b.dy);
  push_.set("u_brushRadius", params_.f("brush_radius"));
  push_.set("u_dt", float(dt()));
  particles_.update(push_);
}

void Splatting::draw() {
  const std::string& what = params_.choice("display");
  const int colormap = int(params_.number("colormap"));
  if (what == "particles") {
    if (!points_.id()) {
      points_ = Program(shaders_, {"04_splatting/points.vert", "04_splatting/points.frag", "", "", {}, {}});
      programs_.push_back(&points_);
    }
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    glClearColor(0.05f, 0.05f, 0.08f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_PROGRAM_POINT_SIZE);
    points_.use();
    points_.set("u_pointSize", std::max(1.0f, 0.6f * float(viewport[2]) / float(n_)));
    points_.set("u_speedMax", params_.f("display_max"));
    points_.set("u_colormap", colormap);
    particles_.drawPoints();
    glDisable(GL_PROGRAM_POINT_SIZE);
    return;
  }
  if (what == "velocity") {
    if (!speedPass_.id()) {
      speedPass_ = Program::fullscreen(shaders_, "04_splatting/speed.frag");
      programs_.push_back(&speedPass_);
      speed_ = Field({n_, n_, 1, 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "speed"});
    }
    GLint framebuffer = 0, viewport[4];
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
    glGetIntegerv(GL_VIEWPORT, viewport);
    speedPass_.use();
    speedPass_.texture("u_grid", 0, grid_.texture());
    sf::gl::drawFullscreen(speed_);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(framebuffer));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    sf::gl::drawColormap(display_, speed_, 0, 0.0f, params_.f("display_max"), colormap);
    return;
  }
  // Density in units of a region filled uniformly: 1 is "as dense as the seeding".
  const double uniform = params_.number("mass") * params_.i("particles_per_cell") * radius() * radius() * kernelIntegral(kernel());
  sf::gl::drawColormap(display_, grid_, 0, 0.0f, float(params_.number("display_max") * uniform), colormap);
}

std::vector<sf::cpu::NamedArray> Splatting::fields() {
  const GridState g = readGrid();
  return {sf::cpu::NamedArray::fromGrid("density", g.density), sf::cpu::NamedArray::fromGrid("u", g.u),
          sf::cpu::NamedArray::fromGrid("v", g.v), sf::cpu::NamedArray::fromGrid("weight", g.weight),
          sf::cpu::namedPoints("particles_x", particles_.positions()), sf::cpu::namedPoints("particles_u", particles_.velocities())};
}

sf::cpu::Diagnostics Splatting::diagnose() {
  const GridState g = readGrid();
  sf::cpu::Diagnostics d = sf::cpu::diagnose(g.density, &g.u, &g.v, dx());
  const Points x = particles_.positions();
  d.nan_count += long((!x.isFinite()).count());
  d.extra = {{"particles_in_domain", double(particlesInDomain(x))}, {"particles_per_cell_max", double(particlesPerCellMax(x, n_))}};
  return d;
}

std::string Splatting::reloadShaders() { return sf::gl::reloadChanged(programs_); }

std::string Splatting::status() const {
  std::ostringstream s;
  s << particles_.size() << " particles on " << n_ << "^2, splat " << name(method_);
  if (method_ == Method::Atomics) s << (fixedPoint() ? " (fixed point, 1/65536)" : " (float atomics)");
  s << ", radius " << radius() << " cells";
  if (!notice_.empty()) s << "; " << notice_;
  return s.str();
}

sf::app::Chapter chapter() {
  return {"04_splatting", "splatting: particles to a grid with the paper's kernel, by the rasterizer or by atomics",
          declareParameters,
          [](const sf::app::Setup& s) { return std::make_unique<Splatting>(s); },
          {"shape"}};
}

}  // namespace splatting
