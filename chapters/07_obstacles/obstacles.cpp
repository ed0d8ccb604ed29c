// Chapter 07's obstacle effect in both fluids (obstacles.h): the scene's shapes become an
// ObstacleField (obstacle_field.h), whose passes each solver runs at its own stages. The mouse:
// a left-drag on a draggable obstacle (drag = true) moves it, and its velocity enters the
// boundary condition; elsewhere the stroke does what the fluid's chapter does with it.
#include "obstacles.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "app/errors.h"
#include "gl/paths.h"
#include "obstacle_field.h"
#include "one_pass_smoke.h"
#include "pic_flip.h"

namespace obstacles {

namespace {

using sf::app::UsageError;

const char* const kDefaultScene = "chapters/07_obstacles/scenes/smoke_past_cylinder.toml";
const char* const kSmallScene = "chapters/07_obstacles/scenes/smoke_past_cylinder_small.toml";
const char* const kEffect = "obstacles";

GradientMode gradientOf(const sf::app::Registry& params) {
  return params.choice("obstacle_gradient") == "analytic" ? GradientMode::Analytic : GradientMode::FiniteDifference;
}

// The scene's `fluid`: "smoke" (also without the key) or "liquid"; anything else fails at its line.
Fluid readFluid(const sf::app::Scene& scene) {
  if (scene.empty() || !scene.table().get("fluid")) return Fluid::Smoke;
  const std::string fluid = scene.string(scene.table(), "fluid", "smoke");
  if (fluid == "smoke") return Fluid::Smoke;
  if (fluid == "liquid") return Fluid::Liquid;
  scene.fail(*scene.table().get("fluid"), "fluid = \"" + fluid + "\": the fluids are \"smoke\" and \"liquid\"");
  return Fluid::Smoke;
}

// The obstacles a run builds: none when the effect is off (so nothing is read or allocated for
// them); the whole domain covered is refused (exit 2).
std::vector<Shape> shapesOf(const sf::app::Setup& s) {
  if (!s.params.b(kEffect)) return {};
  std::vector<Shape> shapes = readObstacles(s.scene, s.params.i("resolution"));
  if (!shapes.empty()) checkNotCovering(shapes, s.params.i("resolution"));
  return shapes;
}

// The dumps both fluids add: phi and its gradient at the cell centres, [y, x], at time t (the
// solver's now). A dump before the first step makes the field here (its passes have not run);
// true when that drew it.
bool obstacleFields(ObstacleField& field, double t, std::vector<sf::cpu::NamedArray>& out) {
  const bool drawn = field.update(t);
  const Field f = field.download();
  out.push_back(sf::cpu::NamedArray::fromGrid("obstacle_sdf", f.phi));
  out.push_back(sf::cpu::NamedArray::fromGrid("obstacle_grad_x", f.gradX));
  out.push_back(sf::cpu::NamedArray::fromGrid("obstacle_grad_y", f.gradY));
  return drawn;
}

// ---- what the obstacle passes read (gl::Reads; counted in tests/07_obstacles/read_count_test.cpp) ----
// A budget is what a cell (a particle) reads in a step whose pass draws: a field that nothing
// moved is not drawn again, and reads nothing.

// A mask is the only shape read from a texture: its phi by five bilinear samples (its own and
// the four of its centred differences), 20 texels wherever the shapes are evaluated.
int maskTexels(const ObstacleField& field) {
  const auto& s = field.shapes();
  return 20 * int(std::count_if(s.begin(), s.end(), [](const Shape& shape) { return shape.kind == Kind::Mask; }));
}

// The jump flood on n x n cells: the mask's texel, in each round the cells a step away on the
// grid (a cell has both neighbours a step k away along an axis only where 2k < n), then the
// cell's seeds and its mask.
int floodTexels(int n) {
  int texels = 1 + 2;
  for (const int k : jumpFloodSteps(n)) {
    const int along = 2 + (2 * k < n ? 1 : 0);
    texels += along * along;
  }
  return texels;
}

// The boundary passes: the state (smoke) or u (liquid), the obstacle's texel, and where a shape
// moves, the obstacle velocity inside and in the band; the smoke's cell asks once more whether it
// is inside.
sf::gl::Reads boundaryReads(const ObstacleField& field, bool smoke) { return sf::gl::Reads{(smoke ? 3 : 2) + (field.moves() ? 1 : 0)}; }

// With obstacle_gradient = fd, the differences of the phi "obstacle field" drew (when it drew):
// phi at the four neighbours (one-sided at the edges) and the cell's texel.
void addGradientPass(ObstacleField& field, const sf::app::Registry& params, sf::gl::PassList& passes) {
  if (gradientOf(params) == GradientMode::FiniteDifference)
    passes.add("obstacle gradient", [&field] { field.updateGradient(); }, sf::gl::Reads{5});
}

// The mouse, for both fluids: a left-drag near a draggable shape moves it (and takes the stroke).
bool dragObstacle(ObstacleField& field, const sf::app::Brush& b, const sf::app::Registry& params, double dt) {
  if (b.erase) return false;
  return field.drag(b.x, b.y, b.dx, b.dy, dt, params.f("drag_speed_max"), params.f("brush_radius"));
}

// The effect switched on in a scene without [[obstacle]]: it builds nothing and adds no pass.
template <class Base>
class Idle final : public Base {
 public:
  void addPasses(int, sf::gl::PassList&) override {}
};

// ---- smoke ----------------------------------------------------------------------------------

// Chapter 03's gas past the obstacles (solver = one-pass only; the others are refused, exit 2).
// Passes: at Sources, "mask distance" (a mask only: its jump flood, on the first step), "obstacle
// field" (and "obstacle gradient" with obstacle_gradient = fd), the shapes at t + dt, the time
// the flow's new state is at, drawn when something moved; at Boundaries, "obstacle boundary":
// inside (u_o, rho0), the paper's re-injection of the density numerical diffusion loses, and in
// the band (u - u_o) . n = 0. Dumps add obstacle_sdf, obstacle_grad_x, obstacle_grad_y (phi and
// its gradient at the cell centres, [y, x]); stats add obstacle_speed (the fastest obstacle,
// domain/s) and smoke_inside (the largest smoke density more than a cell inside an obstacle).
class SmokeObstacles final : public one_pass_smoke::GasEffect {
 public:
  SmokeObstacles(one_pass_smoke::Host& host, std::vector<Shape> shapes)
      : host_(host),
        rho0_(host.params().f("rho0")),
        field_(host.shaders(), std::move(shapes), host.cells(), gradientOf(host.params()), rho0_, 1.0f) {}
  // Nothing is drawn before the first step: its Sources make the field before the one pass reads it.

  void addPasses(int stage, sf::gl::PassList& passes) override {
    if (stage == one_pass_smoke::Sources) {
      if (field_.hasMask())  // the first step only
        passes.add("mask distance", [this] { field_.updateMaskDistance(); }, sf::gl::Reads{floodTexels(host_.cells())});
      passes.add("obstacle field", [this] { field_.updateField(host_.time() + host_.dt()); }, sf::gl::Reads{maskTexels(field_)});
      addGradientPass(field_, host_.params(), passes);
    }
    if (stage == one_pass_smoke::Boundaries)
      passes.add("obstacle boundary", [this] {
        field_.smokeBoundary(host_.velocity(), rho0_);
        field_.endStep();  // a shape the mouse let go stops
      }, boundaryReads(field_, true));
  }
  bool paint(const sf::app::Brush& b) override { return dragObstacle(field_, b, host_.params(), host_.dt()); }
  std::vector<sf::gl::Program*> programs() override { return field_.programs(); }
  void fields(std::vector<sf::cpu::NamedArray>& out) override { obstacleFields(field_, host_.time(), out); }
  void diagnose(sf::cpu::Diagnostics& d) override {
    d.extra.emplace_back("obstacle_speed", double(field_.fastestSpeed()));
    if (sf::gl::PingPong* smoke = host_.scalar("smoke")) d.extra.emplace_back("smoke_inside", smokeInside(*smoke));
  }
  void drawOver() override {
    if (host_.params().b("show_obstacle")) field_.drawOutline();
  }

 private:
  // The largest smoke density in the smoke cells whose centre is more than one velocity cell
  // inside an obstacle, by the shapes' own distance.
  double smokeInside(sf::gl::PingPong& smoke) const {
    const Grid s = smoke.read().downloadChannel(0);
    const int m = int(s.cols());
    const float deep = -1.0f / float(host_.cells());
    float largest = 0;
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const Vec2 p{(float(i) + 0.5f) / float(m), (float(j) + 0.5f) / float(m)};
        if (sampleObstacles(field_.shapes(), p, field_.time()).d.phi < deep) largest = std::max(largest, s(j, i));
      }
    return largest;
  }

  one_pass_smoke::Host& host_;
  float rho0_;
  ObstacleField field_;
};

// ---- liquid ---------------------------------------------------------------------------------

// Chapter 05's liquid round the obstacles: the seeded particles inside are removed
// (removeSeedsInside); rho_obstacle joins rho + rho_walls in the forces and, where the liquid
// reaches, the acoustic dt limit (read back only when the field was redrawn); the obstacles'
// speed joins the advective one. Passes: at Prepare, "mask distance" (a mask only: its flood and
// the field at t, on the first step, before "dt limits" reads rho_obstacle); at Limits, "obstacle
// field" (and "obstacle gradient"), the shapes at t + dt once dt is known; at Boundaries,
// "obstacle boundary" on u^{n+1} after the walls; at Correction, "push out": the particles the
// move left inside put back on the surface along n. Dumps as the smoke's; stats add
// obstacle_speed, particles_pushed (this step) and particles_inside (after the step, by the
// shapes' own distance: zero).
class LiquidObstacles final : public pic_flip::LiquidEffect {
 public:
  LiquidObstacles(pic_flip::PicFlip& sim, std::vector<Shape> shapes)
      : sim_(sim),
        field_(sim.shaders(), std::move(shapes), sim.width(), gradientOf(sim.params()), sim.restDensity(),
               sim.params().f("radius")) {
    // The first step's dt reads rho_obstacle at t = 0: made now, or with a mask by the pass
    // "mask distance" before the dt limits.
    if (!field_.hasMask()) field_.update(0);
    sim.setExtraDensity(&field_.field(), 3);  // (phi, grad, rho_obstacle): channel 3
    sim.setBoundarySpeed(field_.fastestSpeed());
  }
  ~LiquidObstacles() override {
    sim_.setExtraDensity(nullptr, 0);
    sim_.setBoundarySpeed(0);
  }

  void addPasses(int stage, sf::gl::PassList& passes) override {
    if (stage == pic_flip::Prepare && field_.hasMask())  // the first step only: the flood, and the field at t with it
      passes.add("mask distance", [this] {
        if (field_.updateMaskDistance() && field_.update(sim_.time())) sim_.extraDensityChanged();
      }, sf::gl::Reads{floodTexels(sim_.width()) + maskTexels(field_) +  // the flood, then the field at t (and its gradient)
                       (gradientOf(sim_.params()) == GradientMode::FiniteDifference ? 5 : 0)});
    if (stage == pic_flip::Limits) {  // after "dt limits": the step's dt is known
      passes.add("obstacle field", [this] {
        if (field_.updateField(sim_.time() + sim_.dt())) sim_.extraDensityChanged();  // the next dt reads it back
        sim_.setBoundarySpeed(field_.fastestSpeed());  // for the next step's dt
      }, sf::gl::Reads{maskTexels(field_)});
      addGradientPass(field_, sim_.params(), passes);
    }
    if (stage == pic_flip::Boundaries)
      passes.add("obstacle boundary", [this] { field_.liquidBoundary(sim_.velocityNew()); }, boundaryReads(field_, false));
    // push out: the particle's position and velocity, and the shapes at it, then again after
    // each Newton step it needs (at most kPushIterations: the mask's texels a bound, not a count).
    if (stage == pic_flip::Correction)
      passes.add("push out", [this] {
        field_.pushOut(sim_.particles());
        field_.endStep();
      }, sf::gl::Reads{maskTexels(field_) * (1 + kPushIterations), sf::gl::Reads::Particle}.plus(
             sf::gl::Reads{4, sf::gl::Reads::Particle, sf::gl::Reads::BufferValues}));
  }
  bool paint(const sf::app::Brush& b) override { return dragObstacle(field_, b, sim_.params(), sim_.dt()); }
  std::vector<sf::gl::Program*> programs() override { return field_.programs(); }
  void fields(std::vector<sf::cpu::NamedArray>& out) override {
    if (obstacleFields(field_, sim_.time(), out)) sim_.extraDensityChanged();
  }
  void diagnose(sf::cpu::Diagnostics& d) override {
    sf::gl::ParticleSet& particles = sim_.particles();
    const Points pushed = particles.download(particles.quantity("pushed"));
    d.extra.emplace_back("obstacle_speed", double(field_.fastestSpeed()));
    d.extra.emplace_back("particles_pushed", double(pushed.sum()));
    d.extra.emplace_back("particles_inside", double(particlesInside(particles.positions(), field_.shapes(), field_.time())));
  }
  void drawOver() override {  // with the contact line where the liquid (as the picture shows it) meets an obstacle
    if (sim_.params().b("show_obstacle")) field_.drawOutline(&sim_.pictureDensity(), sim_.params().f("surface_threshold"));
  }

 private:
  pic_flip::PicFlip& sim_;
  ObstacleField field_;
};

// Removes the seeded particles inside an obstacle; refuses a liquid that lies wholly inside.
void removeSeedsInside(const std::vector<Shape>& shapes, Points& x, Points& u) {
  if (x.rows() == 0) return;
  Eigen::Index kept = 0;
  for (Eigen::Index p = 0; p < x.rows(); ++p)
    if (sampleObstacles(shapes, {x(p, 0), x(p, 1)}, 0).d.phi >= 0) {
      x.row(kept) = x.row(p);
      u.row(kept) = u.row(p);
      ++kept;
    }
  if (kept == 0)
    throw UsageError("every particle the scene's [[shape]]s seed is inside an obstacle: there is no liquid to run");
  x.conservativeResize(kept, 2);
  u.conservativeResize(kept, 2);
}

sf::app::EffectSpec obstacleSpec() {
  return {kEffect,
          "the scene's [[obstacle]]s as signed distances: their field (1-2 passes when they move), the boundary pass "
          "(and the liquid's push out); nothing without [[obstacle]]",
          {},
          true,
          declareObstacleParameters};
}

std::unique_ptr<sf::app::Simulation> makeSmoke(const sf::app::Setup& s) {
  readFluid(s.scene);
  std::vector<Shape> shapes = shapesOf(s);
  if (!shapes.empty() && one_pass_smoke::solverOf(s.params) != one_pass_smoke::Solver::OnePass)
    throw UsageError("solver = " + s.params.choice("solver") + ": obstacles run with solver = one-pass");
  one_pass_smoke::EffectCatalogue effects = one_pass_smoke::chapterEffects();
  effects.specs.push_back(obstacleSpec());
  const auto chapter03 = effects.make;
  effects.make = [chapter03, shapes](const std::string& name, one_pass_smoke::Host& host) -> std::unique_ptr<one_pass_smoke::GasEffect> {
    if (name != kEffect) return chapter03(name, host);
    if (shapes.empty()) return std::make_unique<Idle<one_pass_smoke::GasEffect>>();
    return std::make_unique<SmokeObstacles>(host, shapes);
  };
  return std::make_unique<one_pass_smoke::OnePassSmoke>(s, std::move(effects));
}

std::unique_ptr<sf::app::Simulation> makeLiquid(const sf::app::Setup& s) {
  readFluid(s.scene);
  std::vector<Shape> shapes = shapesOf(s);
  pic_flip::LiquidEffects extra;
  extra.specs = {obstacleSpec()};
  extra.make = [shapes](const std::string&, pic_flip::PicFlip& sim) -> std::unique_ptr<pic_flip::LiquidEffect> {
    if (shapes.empty()) return std::make_unique<Idle<pic_flip::LiquidEffect>>();
    return std::make_unique<LiquidObstacles>(sim, shapes);
  };
  if (!shapes.empty()) {
    extra.attributes = {{"pushed", 1}};  // 1 for a particle the push out moved this step
    extra.filterSeeds = [shapes](Points& x, Points& u) { removeSeedsInside(shapes, x, u); };
  }
  return std::make_unique<pic_flip::PicFlip>(s, std::move(extra));
}

}  // namespace

Fluid fluidOf(int argc, char** argv) {
  std::string file = (sf::sourceRoot() / kDefaultScene).string();
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--scene") == 0 && k + 1 < argc) file = argv[k + 1];
    if (std::strncmp(argv[k], "--scene=", 8) == 0) file = argv[k] + 8;
  }
  try {
    return readFluid(sf::app::Scene::load(file));
  } catch (const std::exception&) {
    return Fluid::Smoke;  // run() reads the file again and reports what is wrong with it
  }
}

sf::app::Chapter chapter(Fluid fluid) {
  sf::app::Chapter c;
  c.id = "07_obstacles";
  c.defaultScene = kDefaultScene;
  c.smallScene = kSmallScene;  // on a software renderer (llvmpipe): the 64^2 cylinder, which moves within seconds
  if (fluid == Fluid::Smoke) {
    c.title = "obstacles as signed distances in chapter 03's one-pass smoke: the gas goes round them";
    c.declare = one_pass_smoke::declareParameters;
    c.create = makeSmoke;
    c.sceneSections = {"emitter", "bump", "box", "jet", "taylor_green"};
    c.effects = one_pass_smoke::effectSpecs();
  } else {
    c.title = "obstacles as signed distances in chapter 05's PIC/FLIP liquid: pushed out by their density";
    c.declare = pic_flip::declareParameters;
    c.create = makeLiquid;
    c.sceneSections = {"shape", "emitter"};
    c.effects = pic_flip::effects();
  }
  c.sceneSections.push_back("obstacle");
  c.sceneSections.push_back("fluid");
  c.effects.push_back(obstacleSpec());
  return c;
}

}  // namespace obstacles
