#include "splatting.h"

#include <cmath>

#include "advection.h"  // chapter 01's velocity pass
#include "hello_grid.h"  // chapter 00's drawScalar
#include "app/effects.h"
#include "app/errors.h"
#include "app/text.h"

namespace splatting {

using sf::app::UsageError;
using sf::gl::Field;
using sf::gl::Program;

void declareParameters(sf::app::Registry& p) {
  declareSplatParameters(p);  // method, quads, atomics, radius, kernel, particles_per_cell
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
  hello::declareDisplayFilter(p);
}

// The step, in order: one line a pass (only those the parameters need are built).
void Splatting::buildStep() {
  using sf::gl::Reads;  // each pass's read budget (gl/pass.h), counted in tests/04_splatting/read_count_test.cpp
  // [listing step]
  sf::app::Step step(passes_);
  if (moving_) {
    step.pass("velocity", [this] { fillVelocity(time_ + 0.5 * stepDt_); }, Reads{0});  // chapter 01's flow at the step's middle time
    step.pass("move", [this] { moveParticles(); },  // every particle one RK2 step through it
              Reads{8, Reads::Particle}.plus(Reads{2, Reads::Particle, Reads::BufferValues}));  // two bilinear samples; its position
  }
  step.pass(std::string("splat ") + name(method_), [this] { splatter_.accumulate(particles_, options(method_)); },
            splatter_.reads([this] { return options(method_); }));
  step.pass("normalise", [this] { splatter_.normalise(); }, Reads{1});
  // [/listing]
}

void Splatting::beforeStep() {
  // method and motion switch live: the pass list changes, the particles stay. A method the
  // context cannot run is refused with a notice (status()), and the one running goes on.
  Method wanted = chosenMethod(params_, atomics_);
  const bool moving = params_.choice("motion") == "flow";
  notice_.clear();
  if (wanted != Method::Rasterizer && !atomics_.compute) {
    notice_ = std::string("method=") + name(wanted) + " is off: " + atomics_.why;
    wanted = method_;
  } else if (wanted == Method::Atomics && params_.choice("atomics") == "float" && !atomics_.floatAdd) {
    notice_ = "atomics=float is off: this context lacks GL_NV_shader_atomic_float; adding in fixed point";
  }
  if (wanted != method_ || moving != moving_) {
    method_ = wanted;
    moving_ = moving;
    buildStep();
  }
  stepDt_ = flowDt();
}

Splatting::Splatting(const sf::app::Setup& s)
    : GridSolver(s, s.params.i("resolution")),
      atomics_(atomicsSupport(s.gl)),
      method_(chosenMethod(s.params, atomics_)),
      moving_(s.params.choice("motion") == "flow") {
  if (method_ != Method::Rasterizer && !atomics_.compute)
    throw UsageError(std::string("method=") + name(method_) + ": " + atomics_.why + "; use method=rasterizer");
  if (method_ == Method::Atomics && params_.choice("atomics") == "float" && !atomics_.floatAdd)
    throw UsageError("atomics=float: this context lacks GL_NV_shader_atomic_float; use atomics=fixed or auto");

  const Points x = seedSceneParticles(s.scene, n_, params_.i("particles_per_cell"), s.seed, kMaxParticles);
  particles_ = sf::gl::ParticleSet({std::max<size_t>(1, size_t(x.rows())), 2, {}, "particles"});
  particles_.upload(x, Points::Zero(x.rows(), 2));

  splatter_ = Splatter(shaders_, n_, sf::gl::parsePrecision(params_.choice("precision")), atomics_);
  velocity_ = Field({n_, n_, 1, 2, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "velocity"});

  fullscreen(display_, "00_hello_grid/display.frag");
  stepDt_ = flowDt();
  buildStep();
  splat(method_);  // step 0 shows the splat of the particles as seeded
}

Splatting::~Splatting() = default;

Kernel Splatting::kernel() const { return Kernel(params_.i("kernel")); }
float Splatting::radius() const { return params_.f("radius"); }
advection::FlowSpec Splatting::flow() const { return advection::flowFromParameters(params_); }

bool Splatting::fixedPoint() const { return options(method_).fixedPoint; }

SplatOptions Splatting::options(Method m) const {
  // atomics=float chosen live where float atomics are missing gets fixed point, with a notice.
  SplatOptions o = splatOptions(params_, atomics_, params_.f("mass"));
  o.method = m;
  return o;
}

double Splatting::flowDt() const {
  // The peak speed costs a pass over the grid's cell centres, so it is remembered for the flow
  // it was found for.
  const advection::FlowSpec f = flow();
  if (peak_ < 0 || f != peakFlow_) peak_ = advection::peakSpeed(f, n_), peakFlow_ = f;
  return f.period / advection::stepsFor(f.period, peak_, n_, params_.number("cfl"));
}

void Splatting::fillVelocity(double t) {
  if (!velocityPass_.id()) fullscreen(velocityPass_, "01_advection/velocity.frag");
  const advection::FlowSpec f = flow();
  if (f == filledFlow_ && (f.kind != advection::Flow::Deformation || t == filledTime_) && filledTime_ >= 0) return;
  advection::fillFlowVelocity(velocityPass_, velocity_, f, t);
  filledFlow_ = f;
  filledTime_ = t;
}

void Splatting::moveParticles() {
  if (!move_.id()) {
    sf::gl::ProgramSources src;
    src.vertex = "04_splatting/move.vert";
    src.feedback = {"newPosition", "newVelocity"};
    keep(move_ = Program(shaders_, src));
  }
  move_.use();
  move_.texture("u_velocity", 0, velocity_.texture());
  move_.set("u_h", float(stepDt_ / dx()));
  move_.set("u_cells", float(n_));
  particles_.update(move_);
}

void Splatting::splat(Method m) { splatter_.splat(particles_, options(m)); }

void Splatting::setParticles(const Points& x, const Points& u) {
  if (size_t(x.rows()) > kMaxParticles)
    throw std::invalid_argument(std::to_string(x.rows()) + " particles: more than the limit " + std::to_string(kMaxParticles));
  if (size_t(x.rows()) > particles_.capacity()) particles_ = sf::gl::ParticleSet({size_t(x.rows()), 2, {}, "particles"});
  particles_.upload(x, u);
}

Splat Splatting::readSplat() const { return splatter_.readSplat(); }
GridState Splatting::readGrid() const { return splatter_.readGrid(); }

size_t Splatting::textureBytes() const { return splatter_.bytes() + velocity_.bytes() + speed_.bytes(); }

void Splatting::paint(const sf::app::Brush& b) {
  if (b.dx == 0 && b.dy == 0) return;
  if (!push_.id()) {
    sf::gl::ProgramSources src;
    src.vertex = "04_splatting/push.vert";
    src.feedback = {"newPosition", "newVelocity"};
    keep(push_ = Program(shaders_, src));
  }
  push_.use();
  push_.set("u_brush", b.x, b.y);
  push_.set("u_motion", b.dx, b.dy);
  push_.set("u_brushRadius", params_.f("brush_radius"));
  push_.set("u_dt", float(flowDt()));
  particles_.update(push_);
}

sf::gl::ColormapUse drawParticles(const Program& points, const sf::gl::ParticleSet& particles, int cells, float speedMax, int colormap) {
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  glClearColor(0.05f, 0.05f, 0.08f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_PROGRAM_POINT_SIZE);
  points.use();
  points.set("u_pointSize", std::max(1.0f, 0.6f * float(viewport[2]) / float(cells)));  // about a cell across
  points.set("u_speedMax", speedMax);
  points.set("u_colormap", colormap);
  points.set("u_mapFrom", kParticleMapFrom);
  particles.drawPoints();
  glDisable(GL_PROGRAM_POINT_SIZE);
  sf::gl::ColormapUse used{true, 0.0f, speedMax, colormap};
  used.mapFrom = kParticleMapFrom;
  return used.labelled("particle speed |u| (domain/s)");
}

sf::gl::ColormapUse drawGridSpeed(const Program& speedPass, Field& speed, const Field& grid, const Program& display, float speedMax, int colormap) {
  // The speed pass draws into its own field, so the window's framebuffer and viewport are put back after.
  GLint framebuffer = 0, viewport[4];
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
  glGetIntegerv(GL_VIEWPORT, viewport);
  speedPass.use();
  speedPass.texture("u_grid", 0, grid.texture());
  sf::gl::drawFullscreen(speed);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(framebuffer));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  return hello::drawScalar(display, speed, speedMax, colormap).labelled("speed |u| (domain/s)");
}

sf::gl::ColormapUse Splatting::draw() {
  const std::string& what = params_.choice("display");
  const int colormap = int(params_.number("colormap"));
  hello::setDisplayFilter(display_, params_);
  if (what == "particles") {
    if (!points_.id()) {
      keep(points_ = Program(shaders_, {"04_splatting/points.vert", "04_splatting/points.frag", "", "", {}, {}}));
    }
    return drawParticles(points_, particles_, n_, params_.f("display_max"), colormap);
  }
  if (what == "velocity") {
    if (!speedPass_.id()) {
      fullscreen(speedPass_, "04_splatting/speed.frag");
      speed_ = Field({n_, n_, 1, 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "speed"});
    }
    return drawGridSpeed(speedPass_, speed_, splatter_.gridField(), display_, params_.f("display_max"), colormap);
  }
  // Density in units of a region filled uniformly: 1 is "as dense as the seeding".
  const double uniform = params_.number("mass") * params_.i("particles_per_cell") * radius() * radius() * kernelIntegral(kernel());
  return hello::drawScalar(display_, splatter_.gridField(), float(params_.number("display_max") * uniform), colormap)
      .labelled("density (1: a uniform region's)", uniform);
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

std::string Splatting::status() const {
  std::string s = sf::app::format("%zu particles on %d^2, splat %s", particles_.size(), n_, methodLabel(params_, method_).c_str());
  if (method_ == Method::Atomics) s += fixedPoint() ? " (fixed point, 1/65536)" : " (float atomics)";
  s += sf::app::format(", radius %g cells", double(radius()));
  if (!notice_.empty()) s += "; " + notice_;
  return s;
}

sf::app::Chapter chapter() {
  return {"04_splatting", "splatting: particles to a grid with the paper's kernel, by the rasterizer or by atomics",
          declareParameters,
          [](const sf::app::Setup& s) { return std::make_unique<Splatting>(s); },
          {"shape"}};
}

}  // namespace splatting
