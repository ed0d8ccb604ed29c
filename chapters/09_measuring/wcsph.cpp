#include "wcsph.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "app/effects.h"
#include "app/errors.h"
#include "app/text.h"
#include "gl/pass.h"
#include "measuring.h"
#include "pic_flip_cpu.h"   // chapter 05: surgeFront, kFrontBand's band
#include "pic_flip.h"
#include "splatting.h"      // chapter 04: the particles' display
#include "splatting_cpu.h"  // particlesInDomain, particlesPerCellMax

namespace measuring {

using sf::app::UsageError;
using sf::gl::Program;

namespace {
// The storage buffers, in the order of their bindings 4..10 (sph.glsl): what --describe calls
// each and its length in 4-byte words, for a neighbour grid of `cells` and `capacity` particles.
const char* const kBufferNames[] = {"counts (a cell)",   "start (a cell, + 1)",  "cell of (a particle)",          "rank (a particle)",
                                    "sorted (a particle)", "density (a particle)", "acceleration (a particle, x y)"};
std::array<size_t, 7> bufferWords(size_t cells, size_t capacity) {
  return {cells, cells + 1, capacity, capacity, capacity, capacity, 2 * capacity};
}
}  // namespace

// The step: one line a pass, in the order they run.
void Wcsph::buildStep() {
  // [listing step]
  sf::app::Step step(passes_);
  step.pass("dt limits", [this] { limitDt(); });  // from max|v| and max|a| of the last step (read back)
  step.pass("count", [this] { countCells(); });         // each particle's cell and rank: an atomic add a particle
  step.pass("scan", [this] { scanCounts(); });          // start[c]: the counts' exclusive prefix sum
  step.pass("scatter", [this] { scatterIndices(); });   // sorted[start[cell] + rank] = particle
  step.pass("density", [this] { computeDensity(); });  // rho_i = sum_j m W_ij over the 3 x 3 cells
  step.pass("forces", [this] { computeForces(); });    // pressure, viscosity, gravity, walls
  step.pass("integrate", [this] { integrate(); });     // v += dt a, x += dt v
  // [/listing]
}

Wcsph::Wcsph(const sf::app::Setup& s) : GridSolver(s, s.params.i("resolution")) {
  if (!s.gl.hasCompute())
    throw UsageError(sf::app::format("solver=wcsph needs compute shaders and storage buffers (OpenGL 4.3); this context is OpenGL "
                                     "%d.%d (%s): use solver=flip, chapter 05's liquid, which needs neither",
                                     s.gl.major, s.gl.minor, s.gl.renderer.c_str()));
  Points x, u;
  seedLattice(s.scene, latticeSpacing(params_), &x, &u);
  if (x.rows() == 0) throw UsageError("the scene seeds no particle: give it a [[shape]] of liquid");
  if (params_.choice("timestep") == "manual" && !(params_.number("dt") > 0))
    throw UsageError("timestep = manual needs dt > 0");
  k_ = constantsOf(params_, x, u);
  grid_ = cellGridFor(k_.h);
  allocate(size_t(x.rows()));
  particles_.upload(x, u);
  const Points zero = Points::Zero(x.rows(), 2);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, acceleration_.id());
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(zero.size() * sizeof(float)), zero.data());
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);

  const char* names[] = {"count", "scan", "scatter", "density", "forces", "integrate"};
  Program* programs[] = {&count_, &scan_, &scatter_, &densityPass_, &forces_, &integrate_};
  for (int p = 0; p < 6; ++p) keep(*programs[p] = Program::compute(shaders_, std::string("09_measuring/") + names[p] + ".comp"));
  keep(points_ = Program(shaders_, {"09_measuring/particles.vert", "09_measuring/particles.frag", "", "", {}, {}}));
  stepDt_ = chooseDt(maxNorm(u), 0, k_);
  buildStep();
}

void Wcsph::allocate(size_t capacity) {
  particles_ = sf::gl::ParticleSet({capacity, 2, {}, "particles"});
  const size_t cells = size_t(grid_.cells());
  sf::gl::Buffer* buffers[] = {&counts_, &start_, &cellOf_, &rank_, &sorted_, &density_, &acceleration_};
  const std::array<size_t, 7> words = bufferWords(cells, capacity);
  for (int b = 0; b < 7; ++b) {
    *buffers[b] = sf::gl::Buffer::make();
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[b]->id());
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(4 * words[b]), nullptr, GL_DYNAMIC_COPY);
    sf::gl::clearStorage(buffers[b]->id());
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

void Wcsph::bind() const {
  particles_.bindStorage(0);  // positions 0, velocities 1 (read side; the passes update it in place)
  const sf::gl::Buffer* buffers[] = {&counts_, &start_, &cellOf_, &rank_, &sorted_, &density_, &acceleration_};
  for (int b = 0; b < 7; ++b) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, GLuint(4 + b), buffers[b]->id());
  for (const Program* p : {&count_, &scan_, &scatter_, &densityPass_, &forces_, &integrate_}) {
    p->use();
    p->set("u_count", int(particles_.size()));
    p->set("u_across", grid_.across);
  }
}

namespace {
// Reads `count` floats (or ints) of a storage buffer back.
template <class T>
std::vector<T> readBuffer(const sf::gl::Buffer& b, size_t count) {
  std::vector<T> out(count);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, b.id());
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(count * sizeof(T)), out.data());
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  return out;
}
}  // namespace

void Wcsph::limitDt() {
  const double speed = maxNorm(particles_.velocities()), accel = maxNorm(readAccelerations());
  dtCfl_ = double(k_.cfl) * k_.h / (k_.c0 + speed);
  dtForce_ = accel > 0 ? 0.25 * std::sqrt(double(k_.h) / accel) : INFINITY;
  // timestep = manual keeps the learner's dt whatever the limits say (the stats' dt_cfl and
  // dt_force show how far past them it is): the way to see the SPH blow up.
  stepDt_ = params_.choice("timestep") == "manual" ? params_.number("dt") : chooseDt(speed, accel, k_);
}

void Wcsph::countCells() {
  sf::gl::clearStorage(counts_.id());
  bind();
  count_.use();
  sf::gl::dispatchCompute(int(particles_.size()), 1, 1, 64);
}

void Wcsph::scanCounts() {  // one work group of 256 (scan.comp)
  scan_.use();
  sf::gl::dispatchCompute(256, 1, 1, 256);
}

void Wcsph::scatterIndices() {
  scatter_.use();
  sf::gl::dispatchCompute(int(particles_.size()), 1, 1, 64);
}

void Wcsph::sortOnly() {
  countCells();
  scanCounts();
  scatterIndices();
}

void Wcsph::computeDensity() {
  densityPass_.use();
  densityPass_.set("u_mass", k_.mass);
  densityPass_.set("u_h", k_.h);
  sf::gl::dispatchCompute(int(particles_.size()), 1, 1, 64);
}

void Wcsph::computeForces() {
  Program& p = forces_;
  p.use();
  p.set("u_mass", k_.mass);
  p.set("u_h", k_.h);
  p.set("u_rho0", k_.rho0);
  p.set("u_B", k_.B());
  p.set("u_gamma", k_.gamma);
  p.set("u_c0", k_.c0);
  p.set("u_alpha", k_.alpha);
  p.set("u_gravity", k_.gravity);
  p.set("u_walls", int(k_.walls));
  p.set("u_wallPush", k_.wallPush);
  p.set("u_wallRange", 0.5f * k_.spacing);
  sf::gl::dispatchCompute(int(particles_.size()), 1, 1, 64);
}

void Wcsph::integrate() {
  integrate_.use();
  integrate_.set("u_dt", float(stepDt_));
  integrate_.set("u_walls", int(k_.walls));
  sf::gl::dispatchCompute(int(particles_.size()), 1, 1, 64);
}

void Wcsph::setParticles(const Points& positions, const Points& velocities) {
  if (size_t(positions.rows()) > particles_.capacity()) allocate(size_t(positions.rows()));
  particles_.upload(positions, velocities);
  const Points zero = Points::Zero(positions.rows(), 2);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, acceleration_.id());
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(zero.size() * sizeof(float)), zero.data());
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

CellLists Wcsph::readCellLists() const {
  const size_t n = particles_.size(), cells = size_t(grid_.cells());
  return {readBuffer<int>(cellOf_, n), readBuffer<int>(rank_, n), readBuffer<int>(counts_, cells), readBuffer<int>(start_, cells + 1),
          readBuffer<int>(sorted_, n)};
}

Eigen::VectorXf Wcsph::readDensity() const {
  const std::vector<float> rho = readBuffer<float>(density_, particles_.size());
  return Eigen::Map<const Eigen::VectorXf>(rho.data(), Eigen::Index(rho.size()));
}

Points Wcsph::readAccelerations() const {
  const std::vector<float> a = readBuffer<float>(acceleration_, 2 * particles_.size());
  Points out(Eigen::Index(particles_.size()), 2);
  std::copy(a.begin(), a.end(), out.data());
  return out;
}

sf::gl::ColormapUse Wcsph::draw() {
  const std::string& what = params_.choice("display");
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  const bool surface = what == "surface", discs = surface || what == "speed";
  // The dark ground of chapter 04's particles, or the surface look's air.
  if (surface) glClearColor(0.93f, 0.95f, 0.97f, 1);
  else glClearColor(0.05f, 0.05f, 0.08f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const float pixelsPerMetre = float(viewport[2]);  // the domain is 1 m across the viewport
  const float cell = pixelsPerMetre / float(n_);
  const float size = discs ? 2 * k_.h * pixelsPerMetre : 0.6f * cell;
  const bool density = what == "density";
  const float top = density || surface ? params_.f("error_max") : params_.f("display_max");
  const float mapFrom = what == "speed" ? 0.0f : splatting::kParticleMapFrom;
  glEnable(GL_PROGRAM_POINT_SIZE);
  points_.use();
  points_.set("u_mode", surface ? 2 : density ? 1 : 0);
  points_.set("u_pointSize", std::max(1.0f, size));
  points_.set("u_valueMax", top);
  points_.set("u_rho0", k_.rho0);
  points_.set("u_colormap", int(params_.number("colormap")));
  points_.set("u_mapFrom", mapFrom);
  points_.set("u_round", int(discs));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 9, density_.id());  // sph.glsl's Density binding
  particles_.drawPoints();
  glDisable(GL_PROGRAM_POINT_SIZE);
  if (surface) return sf::gl::noColormap(
        "display = surface (SPH: each particle a disc of radius h in the liquid's colours, deeper where compressed, on air)");
  sf::gl::ColormapUse used{true, 0.0f, top, int(params_.number("colormap"))};
  used.mapFrom = mapFrom;
  if (density)
    return used.labelled("SPH density error |rho - rho0| / rho0 (each particle's summation density; 1 = 100 %)");
  return used.labelled(what == "speed" ? "particle speed |v| (m/s), on discs of the kernel's reach 2h" : "particle speed |v| (m/s)");
}

std::vector<sf::app::Simulation::BufferUse> Wcsph::buffers() const {
  std::vector<BufferUse> out = {{"particles (x, v; both sides)", particles_.bytes() / 4, particles_.bytes()}};
  const std::array<size_t, 7> words = bufferWords(size_t(grid_.cells()), particles_.capacity());
  for (int b = 0; b < 7; ++b) out.push_back({kBufferNames[b], words[b], 4 * words[b]});
  return out;
}

std::vector<sf::cpu::NamedArray> Wcsph::fields() {
  const Eigen::VectorXf rho = readDensity();
  Points density(rho.size(), 1);
  for (Eigen::Index i = 0; i < rho.size(); ++i) density(i, 0) = rho(i);
  return {sf::cpu::namedPoints("particles_x", particles_.positions()), sf::cpu::namedPoints("particles_u", particles_.velocities()),
          sf::cpu::namedPoints("particles_density", density)};
}

sf::cpu::Diagnostics Wcsph::diagnose() {
  const Points x = particles_.positions(), v = particles_.velocities();
  const Eigen::VectorXf rho = readDensity();
  sf::cpu::Diagnostics d;
  d.mass = double(k_.mass) * double(x.rows());
  d.max_speed = maxNorm(v);
  d.kinetic_energy = 0.5 * double(k_.mass) * double(v.square().sum());
  d.nan_count = long((!x.isFinite()).count() + (!v.isFinite()).count() + (!rho.array().isFinite()).count());
  // Compression only: the thin particles at the free surface, whose kernel reaches into air, do not count.
  const Eigen::ArrayXf over = (rho.array() / k_.rho0 - 1.0f).max(0.0f);
  const bool steps = steps_ > 0;  // before the first step the density buffer holds nothing yet
  d.extra = {{"particles", double(x.rows())},
             {"particles_in_domain", double(splatting::particlesInDomain(x))},
             {"particles_per_cell_max", double(splatting::particlesPerCellMax(x, n_))},
             {"rho0", k_.rho0},
             {"sound_speed", k_.c0},
             {"dt_cfl", dtCfl_},
             {"dt_force", dtForce_},
             {"front_x", pic_flip::surgeFront(x, pic_flip::kFrontBand)},
             {"density_error", steps && over.size() ? double(over.maxCoeff()) : 0.0},
             {"density_error_mean", steps && over.size() ? double(over.mean()) : 0.0},
             {"mach", d.max_speed / k_.c0}};
  return d;
}

std::string Wcsph::status() const {
  return sf::app::format("%zu particles, dp = %.3g m, h = %.3g m, c0 = %.3g m/s (B = %.3g Pa, gamma %d), config %s, a %d^2 neighbour grid",
                         particles_.size(), k_.spacing, k_.h, k_.c0, k_.B(), k_.gamma, params_.choice("config").c_str(), grid_.across);
}

}  // namespace measuring
