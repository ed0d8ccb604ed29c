// Chapter 02's solver: a weakly compressible gas in a closed box, on the GPU. The pressure is not
// solved for: it is computed from the density by an equation of state (the paper's §3.1-3.2),
// and a few Jacobi iterations of a Poisson projection can be added after it (§3.3's remedy).
//
// The pass list, in order (each its own entry, so the panel shows its cost; the discretisation
// of each is written out in density_pressure_cpu.h, whose functions are its CPU twins):
//   dt limits             reads the velocity and density back for max|u| and max rho (the
//                         advective and acoustic limits) and sets the step's dt from them
//   advect velocity       chapter 01's semi-Lagrangian pass on u            velocity_scheme = semi-lagrangian
//   advect velocity: forward, backward, correct  chapter 01's MacCormack    velocity_scheme = maccormack
//   continuity: transport chapter 01's semi-Lagrangian step of rho           continuity = advective
//   continuity            advective: rho -= dt rho div(u); conservative: the donor-cell flux step
//   equation of state     P = k ((rho/rho0)^gamma - 1) [max(P, 0)]           k, rho0, gamma, pressure_clamp
//   pressure gradient     u -= dt grad(P) / rho
//   viscosity             u += dt nu lap(u)                                   nu
//   jet                   only when the scene has [[jet]]s: u and rho held in the jets' disks
//   walls                 normal velocity 0 in the edge cells
//   divergence, jacobi, project   only when jacobi > 0: the Poisson projection, `jacobi`
//                         iterations timed together in the one "jacobi" entry
//
// Fields (FieldSpec::name): "velocity" (2 channels, ping-pong), "density" (ping-pong),
// "pressure"; with continuity = advective "density transported"; with MacCormack
// "velocity forward", "velocity backward"; with jacobi > 0
// "divergence" and "phi" (ping-pong). Nothing else is allocated.
//
// Dumps (--dump, [y, x], float32): "density", "pressure", "u", "v" (domain/s), "divergence"
// (D u, the projection's divergence). Stats columns (Diagnostics::extra) after the common ones:
//   sound_speed       c = sqrt(k gamma / rho0), domain/s: at rest density
//   sound_speed_max   the fastest sound speed in the grid, c (rho_max/rho0)^((gamma-1)/2) (= c for gamma = 1)
//   dt_acoustic       dx / sound_speed_max, s
//   dt_advective      dx / max|u| (inf when the gas is at rest), s
//   dt_viscous        dx^2 / (4 nu) (inf when nu = 0), s
//   dt_binding        which is smallest: 0 acoustic, 1 advective, 2 viscous
//   dt_over_limit     dt / the smallest limit: > 1 means a manual dt exceeds it
//   density_min, density_max   in units of rho0
//   checkerboard_density, checkerboard_pressure   density_pressure::checkerboard() of rho, P
// The common columns: mass = sum rho dx^2 (mass_drift its relative change), kinetic_energy =
// sum 1/2 rho |u|^2 dx^2, divergence_l2 = the L2 of D u (the divergence the projection removes,
// with the walls' mirror rule; not common/'s clamped one).
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "app/simulation.h"
#include "density_pressure_cpu.h"
#include "gl/field.h"

namespace density_pressure {

// The chapter's parameters, declared once for the panel, --set, scenes and --list-params:
//   resolution (cells, rebuilds), precision (fp32|fp16, rebuilds),
//   velocity_scheme (semi-lagrangian|maccormack, rebuilds), limiter (MacCormack's clamp),
//   continuity (advective|conservative, rebuilds), rho0, k, gamma (1|3|5|7), pressure_clamp (max(P, 0)),
//   density_clamp (GCE11's [0.5, 3] rho0), nu (domain^2/s, >= 0),
//   timestep (auto|manual), dt (s, the manual step; must be > 0 when manual),
//   safety (dt = safety x the smallest limit when auto), jacobi (0..200, rebuilds),
//   show (density|pressure|u|v), display_range, brush_radius, stir_gain.
void declareParameters(sf::app::Registry& params);

// The initial state and forcing a scene gives (scenes/*.toml; read by readGasScene):
//   [[bump]]  x, y, radius, amplitude      rho += rho0 amplitude (1 - (r/R)^2)^2 for r < R
//   [[box]]   x, y, width, height, amplitude   rho += rho0 amplitude inside the box (a sharp step:
//                                          amplitude 9 is a 10x density step); (x, y) its centre
//   [[jet]]   x, y, radius, u, v           the velocity is held at (u, v) and the density at rho0
//                                          inside the disk (a nozzle fed at rest density)
//   [taylor_green]  amplitude, modes       u = U sin(m pi x) cos(m pi y), v = -U cos(m pi x) sin(m pi y)
//                                          (free slip at all four walls), with, if `balanced`
//                                          (default true), the density whose pressure balances it:
//                                          P = rho0 U^2 / 4 (cos 2 m pi x + cos 2 m pi y)
// A bump, box or jet centre outside the unit box, or a size <= 0, is an error at its line (exit 2).
// Without a scene file (Scene::empty()) the scene is scenes/pulse.toml's bump; a scene file
// with none of these tables is the gas at rest.
struct Bump {
  double x = 0.5, y = 0.5, radius = 0.1, amplitude = 0.1;
};
struct DensityBox {
  double x = 0.5, y = 0.5, width = 0.2, height = 0.2, amplitude = 1;
};
struct Jet {
  double x = 0.05, y = 0.5, radius = 0.05, u = 0.5, v = 0;
};
struct TaylorGreen {
  bool present = false;
  double amplitude = 0.1;
  int modes = 1;
  bool balanced = true;
};
struct GasScene {
  std::vector<Bump> bumps;
  std::vector<DensityBox> boxes;
  std::vector<Jet> jets;
  TaylorGreen taylorGreen;
};
GasScene readGasScene(const sf::app::Scene& scene);

// The uniforms of a pass that holds the velocity in disks (jet.frag; chapter 03's
// emit_velocity.frag), for the program in use: u_count, u_cells, and u_disk[k] = (x, y, radius),
// u_speed[k] = (u, v) of each of `disks` (Jets, or anything with those members).
template <class Disk>
void setDisks(const sf::gl::Program& pass, const std::vector<Disk>& disks, int cells) {
  pass.set("u_count", int(disks.size()));
  pass.set("u_cells", float(cells));
  for (size_t k = 0; k < disks.size(); ++k) {
    const std::string disk = "u_disk[" + std::to_string(k) + "]", speed = "u_speed[" + std::to_string(k) + "]";
    pass.set(disk.c_str(), float(disks[k].x), float(disks[k].y), float(disks[k].radius));
    pass.set(speed.c_str(), float(disks[k].u), float(disks[k].v));
  }
}

// Reading a scene's tables (chapter 03 reads its [[emitter]]s with them too): a centre outside the
// unit box fails at its x or y; readList reads every [[key]] table with `read`, failing at a
// `key` that is not an array of tables.
inline void checkInside(const sf::app::Scene& scene, const toml::table& t, const char* what, double x, double y) {
  if (x < 0 || x > 1 || y < 0 || y > 1) {
    std::ostringstream s;
    s << what << " centre (" << x << ", " << y << ") lies outside the box [0, 1] x [0, 1]";
    const toml::node* at = (x < 0 || x > 1) ? t.get("x") : t.get("y");
    scene.fail(at ? *at : static_cast<const toml::node&>(t), s.str());
  }
}

template <class Item, class Read>
std::vector<Item> readList(const sf::app::Scene& scene, const char* key, Read read) {
  std::vector<Item> out;
  const toml::node* node = scene.table().get(key);
  if (!node) return out;
  const toml::array* list = node->as_array();
  if (!list) scene.fail(*node, std::string("'") + key + "' must be an array of tables: [[" + key + "]]");
  for (const auto& item : *list) {
    const toml::table* t = item.as_table();
    if (!t) scene.fail(item, std::string("each [[") + key + "]] must be a table");
    out.push_back(read(*t));
  }
  return out;
}

// The state at t = 0 on an n x n grid: rho0 plus the bumps and boxes, and the Taylor-Green velocity.
struct GasState {
  Grid density;
  Velocity velocity;
};
GasState initialState(const GasScene& scene, int n, const EquationOfState& eos);

// The Jacobi projection on the GPU as a part other solvers hold too (chapter 05 projects its
// liquid's u^{n+1} with it): the fields "divergence" and "phi" (ping-pong), n x n at `precision`,
// the divergence, jacobi and project programs, and their three passes (the CPU twins: divergence,
// jacobiStep, subtractGradient of density_pressure_cpu.h).
class JacobiProjection {
 public:
  JacobiProjection() = default;
  JacobiProjection(const sf::gl::ShaderLibrary& shaders, int n, sf::gl::Precision precision, int iterations);
  // Adds "divergence" (D u of `velocity`), "jacobi" (phi from 0, all the iterations timed as one
  // pass) and "project" (u - G phi, written back into `velocity`).
  void addPasses(sf::gl::PassList& passes, sf::gl::PingPong& velocity, float dx);
  sf::gl::Field& divergence() { return divergence_; }
  sf::gl::Field& phi() { return phi_.read(); }
  size_t bytes() const { return divergence_.bytes() + 2 * phi_.read().bytes(); }
  std::vector<sf::gl::Program*> programs() { return {&divergencePass_, &jacobiPass_, &project_}; }

 private:
  int iterations_ = 0;
  sf::gl::Field divergence_;
  sf::gl::PingPong phi_;
  sf::gl::Program divergencePass_, jacobiPass_, project_;
};

class DensityPressure final : public sf::app::Simulation {
 public:
  explicit DensityPressure(const sf::app::Setup& setup);

  void step() override;
  double dt() const override { return stepDt_; }
  double dx() const override { return 1.0 / n_; }
  int width() const override { return n_; }
  int height() const override { return n_; }
  void draw() override;
  sf::gl::PassList& passes() override { return passes_; }
  std::vector<sf::cpu::NamedArray> fields() override;
  sf::cpu::Diagnostics diagnose() override;
  void paint(const sf::app::Brush& brush) override;  // drag pushes the gas (stir)
  std::string mouseHelp() const override { return "left-drag pushes the gas, right-drag stills it"; }
  std::string reloadShaders() override;
  // "c = 1 domain/s; dt limits: acoustic 0.0078 s, advective inf, viscous 7.8 s; dt = auto =
  // 0.5 x acoustic = 0.0039 s", or with a manual dt beyond a limit "... exceeds the acoustic
  // limit 2.6x".
  std::string status() const override;

  // For tests and the benchmark.
  sf::gl::Field& velocity() { return velocity_.read(); }
  sf::gl::PingPong& velocityPair() { return velocity_; }  // chapter 03 lends it to its effects
  sf::gl::Field& density() { return density_.read(); }
  sf::gl::Field& pressureField() { return pressure_; }
  sf::gl::Field& divergenceField() { return projection_.divergence(); }  // jacobi > 0 only
  sf::gl::Field& phi() { return projection_.phi(); }                     // jacobi > 0 only
  EquationOfState equationOfState() const;  // as the parameters say now
  double soundSpeed() const { return density_pressure::soundSpeed(equationOfState()); }
  // The limits for the state now (max|u| and max rho as measured at the start of the last step,
  // or now before the first step).
  TimeStepLimits limits() const;
  double fastestSoundSpeed() const { return soundSpeedAt(equationOfState(), maxDensity_); }
  double time() const { return time_; }
  const GasScene& scene() const { return scene_; }
  size_t textureBytes() const;  // GPU memory of the fields allocated
  // Replace the state (tests: a CPU-made state to compare a pass with its twin).
  void setState(const Grid& density, const Velocity& velocity);

 private:
  double chooseDt() const;   // auto: safety x the smallest limit; manual: the dt parameter
  void measureLimits();  // maxSpeed_, maxDensity_ from the fields

  const sf::app::Registry& params_;
  int n_;
  VelocityScheme scheme_;
  Continuity continuityForm_;
  int jacobi_;
  GasScene scene_;
  double time_ = 0;
  double stepDt_ = 0;
  double maxSpeed_ = 0;    // max|u| at the start of the step
  double maxDensity_ = 0;  // max rho at the start of the step

  sf::gl::PingPong velocity_, density_;
  sf::gl::Field pressure_;
  sf::gl::Field forward_, backward_;  // MacCormack only
  JacobiProjection projection_;       // jacobi > 0 only
  sf::gl::Field transported_;         // continuity = advective only: rho*
  sf::gl::Program advect_, transport_, correct_, continuity_, stateEquation_, gradient_, viscosity_, jet_, walls_,
      stir_, display_;
  std::vector<sf::gl::Program*> programs_;  // the ones built
  sf::gl::PassList passes_;
};

// The mouse's stir (stir.frag, built into `stir`) on a velocity pair, brush_radius and stir_gain
// from `params`; the pass keeps .zw, so chapter 03 stirs its (u, v, rho, 0) state with it too.
void stirVelocity(const sf::gl::Program& stir, sf::gl::PingPong& velocity, const sf::app::Brush& brush,
                  const sf::app::Registry& params);

// For main.cpp and the tests: the chapter as the framework runs it.
sf::app::Chapter chapter();

}  // namespace density_pressure
