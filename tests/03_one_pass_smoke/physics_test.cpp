// Chapter 03 against answers that do not come from its code: the one pass and chapter 02's split
// passes agree on a smooth flow (the splitting error is O(dt): halving dt halves it); each
// effect builds its documented passes and fields and nothing else (the fields' bytes worked out
// from their documented sizes); with no effects a step is exactly one draw; passive smoke keeps
// its mass without sources; vorticity confinement puts swirl back; the hard cases stay finite and
// inside bounds that follow from the maximum principle of the transport and the density clamp.
// The CPU twins (one_pass_test.cpp, effects_test.cpp) check that the GPU does what the CPU does;
// these check the physics and the bookkeeping.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "app/session.h"
#include "one_pass_smoke.h"
#include "support/gl_environment.h"
#include "support/moments.h"
#include "support/run_command.h"

using namespace one_pass_smoke;
using sf::cpu::Grid;

namespace {

// Chapter 03 as its program runs it: the chapter's parameters and effects declared, then the
// scene's `effects` list and [params], then `sets` (as --set), then the solver (a Session).
// `effects` is written into the scene as its top-level list, so only those (and their needs) run.
struct Smoke {
  sf::app::Chapter chapter = one_pass_smoke::chapter();
  sf::app::Registry params;
  sf::app::Scene scene;
  std::unique_ptr<sf::app::Session> session;

  Smoke(const std::vector<std::string>& effects, const std::string& sceneTables, const std::vector<std::string>& sets) {
    chapter.declareAll(params);
    params.assign("resolution=64");
    params.assign("smoke_resolution=64");
    std::string list = "effects = [";
    for (size_t k = 0; k < effects.size(); ++k) list += (k ? ", \"" : "\"") + effects[k] + "\"";
    scene = sf::app::Scene::load(sf::test::scratchFile("scene.toml", list + "]\n" + sceneTables));
    sf::app::applySceneEffects(scene, chapter.effects, params);
    scene.applyParams(params);
    for (const auto& s : sets) params.assign(s);
    session = std::make_unique<sf::app::Session>(chapter, params, scene, sf::gl::ShaderLibrary::reference(), 1,
                                                 sf::test::context());
  }
  OnePassSmoke& sim() { return static_cast<OnePassSmoke&>(session->sim()); }
  void run(int steps) {
    for (int k = 0; k < steps; ++k) session->step();
  }
  // A dumped field by name ([y, x]); fails the test when the solver has none of that name.
  Grid field(const std::string& name) {
    for (const auto& f : sim().fields())
      if (f.name == name) return Eigen::Map<const Grid>(f.data.data(), Eigen::Index(f.shape[0]), Eigen::Index(f.shape[1]));
    ADD_FAILURE() << "no field " << name;
    return Grid();
  }
  double stat(const std::string& name) {
    for (const auto& [key, value] : sim().diagnose().extra)
      if (key == name) return value;
    ADD_FAILURE() << "no stats column " << name;
    return std::nan("");
  }
};

// One emitter of everything near the bottom (scenes/plume.toml's place), at rest.
const char* kPlume = "[[emitter]]\nx = 0.5\ny = 0.1\nradius = 0.06\nsmoke = 1\ntemperature = 1\nfuel = 1\n";

long nonFinite(const std::vector<sf::cpu::NamedArray>& fields) {
  long bad = 0;
  for (const auto& f : fields)
    for (float v : f.data) bad += !std::isfinite(v);
  return bad;
}

// The mean of a field over the domain: its total times dx^2, in double.
double meanOf(const Grid& g) { return g.cast<double>().sum() / double(g.size()); }

}  // namespace

// ---- only the effects a scene calls for ---------------------------------------------------

namespace {

// What each effect documents (smoke_effects.cpp's table) that it makes, with the default
// semi-Lagrangian transport: its fields (a ping-pong is two) and the prefixes of its passes.
// A field's bytes are its cells x channels x 4 (fp32): one channel each.
struct Owned {
  std::vector<std::string> fields;
  bool onSmokeGrid;
  std::vector<std::string> passPrefixes;
};
const std::map<std::string, Owned> kOwned = {
    {"smoke", {{"smoke", "smoke"}, true, {"smoke:"}}},
    {"temperature", {{"temperature", "temperature"}, true, {"temperature:"}}},
    {"buoyancy", {{}, false, {"buoyancy"}}},
    {"vorticity", {{"curl"}, false, {"vorticity:"}}},
    {"fire", {{"fuel", "fuel"}, true, {"fire:", "fuel:"}}},
    {"emitters", {{}, false, {"emitters:"}}},
};

bool ownedPass(const std::string& pass, const Owned& o) {
  for (const auto& p : o.passPrefixes)
    if (pass.rfind(p, 0) == 0) return true;
  return false;
}

struct Built {
  std::vector<std::string> passes, effects;
  std::multiset<std::string> fields;
  size_t bytes = 0;
};

Built build(const std::vector<std::string>& effects, int n, int m, const std::string& scene = kPlume) {
  Smoke s(effects, scene, {"resolution=" + std::to_string(n), "smoke_resolution=" + std::to_string(m)});
  Built b;
  b.passes = s.sim().passes().names();
  b.effects = s.sim().effectNames();
  for (const auto& f : s.session->solverFields()) b.fields.insert(f.name), b.bytes += f.bytes;
  return b;
}

// The effects that need `name`, directly or through another (they would pull it in).
bool needs(const std::vector<sf::app::EffectSpec>& specs, const std::string& effect, const std::string& name) {
  for (const auto& s : specs)
    if (s.name == effect)
      for (const auto& n : s.needs)
        if (n == name || needs(specs, n, name)) return true;
  return false;
}

}  // namespace

// With no effects the solver holds the one pass's state and nothing else: a ping-pong of RGBA
// fp32 texels, 2 x n^2 x 16 bytes, and its pass list is the one pass alone (the plume's
// emitter has no velocity, so the core adds no emitter pass).
TEST(EffectsPhysics, NoEffectsIsTheStateTextureAndOnePass) {
  const int n = 32;
  const Built b = build({}, n, 64);
  EXPECT_TRUE(b.effects.empty());
  EXPECT_EQ(b.passes, std::vector<std::string>{"one pass"});
  EXPECT_EQ(b.fields, (std::multiset<std::string>{"state", "state"}));
  EXPECT_EQ(b.bytes, size_t(2 * n * n * 16));
}

// The plume and a second emitter that blows upwards, so that every effect has its passes to build.
const std::string kBlowingPlume = std::string(kPlume) + "[[emitter]]\nx = 0.5\ny = 0.5\nradius = 0.05\nv = 0.1\n";

// For every effect: the scene with every other effect that does not need it, against the same
// scene with it. The difference is exactly its documented passes and fields, their bytes are
// what the documented sizes give (smoke grid m^2, velocity grid n^2, 4 bytes a texel), and the
// scene without it holds none of them. n != m, so a field on the wrong grid shows in the bytes.
TEST(EffectsPhysics, EachEffectBuildsItsPassesAndFieldsAndNoSceneWithoutItDoes) {
  const int n = 32, m = 48;
  const auto specs = effectSpecs();
  ASSERT_EQ(specs.size(), kOwned.size()) << "an effect without its row in kOwned";
  for (const auto& spec : specs) {
    SCOPED_TRACE("effect " + spec.name);
    const Owned& own = kOwned.at(spec.name);
    std::vector<std::string> others;
    for (const auto& s : specs)
      if (s.name != spec.name && !needs(specs, s.name, spec.name)) others.push_back(s.name);
    std::vector<std::string> with = others;
    with.push_back(spec.name);
    const Built without = build(others, n, m, kBlowingPlume), withIt = build(with, n, m, kBlowingPlume);

    EXPECT_EQ(std::count(without.effects.begin(), without.effects.end(), spec.name), 0);
    EXPECT_EQ(std::count(withIt.effects.begin(), withIt.effects.end(), spec.name), 1);
    for (const auto& p : without.passes) EXPECT_FALSE(ownedPass(p, own)) << "pass '" << p << "' without the effect";
    for (const auto& f : own.fields) EXPECT_EQ(without.fields.count(f), 0u) << "field '" << f << "' without the effect";

    // The passes it adds: all its own, at least one, and the others' passes unchanged in order.
    std::vector<std::string> added, kept;
    for (const auto& p : withIt.passes) (ownedPass(p, own) ? added : kept).push_back(p);
    EXPECT_FALSE(added.empty());
    EXPECT_EQ(kept, without.passes) << "the effect changed the other passes";
    // The fields it adds, by name, and their bytes from the documented sizes.
    std::multiset<std::string> addedFields = withIt.fields;
    for (const auto& f : without.fields) addedFields.erase(addedFields.find(f));
    EXPECT_EQ(addedFields, std::multiset<std::string>(own.fields.begin(), own.fields.end()));
    const size_t cells = own.onSmokeGrid ? size_t(m) * m : size_t(n) * n;
    EXPECT_EQ(withIt.bytes - without.bytes, own.fields.size() * cells * 4);
  }
}

// A need runs with what needs it, in the chapter's order, switched on or not; and the fields it
// brings are the need's own: buoyancy alone is smoke + temperature + one force pass, no field.
TEST(EffectsPhysics, AnEffectPullsInWhatItNeeds) {
  const int n = 32, m = 48;
  const Built buoyancy = build({"buoyancy"}, n, m), fire = build({"fire"}, n, m), vorticity = build({"vorticity"}, n, m);
  EXPECT_EQ(buoyancy.effects, (std::vector<std::string>{"smoke", "temperature", "buoyancy"}));
  EXPECT_EQ(fire.effects, (std::vector<std::string>{"smoke", "temperature", "fire"}));
  EXPECT_EQ(vorticity.effects, std::vector<std::string>{"vorticity"});
  const size_t state = 2 * size_t(n) * n * 16, scalar = 2 * size_t(m) * m * 4;
  EXPECT_EQ(buoyancy.bytes, state + 2 * scalar) << "smoke and temperature, and buoyancy holds nothing";
  EXPECT_EQ(fire.bytes, state + 3 * scalar) << "smoke, temperature and fuel";
  EXPECT_EQ(vorticity.bytes, state + size_t(n) * n * 4) << "the curl on the velocity grid";
}

// gl::drawCount() across steps: the one pass with no effects draws once a step, whatever the
// step (10 steps, 10 draws); an emitter that pushes adds its pass (2 a step); chapter 02's split
// passes take 7 (its dt pass reads back and draws nothing).
TEST(EffectsPhysics, WithNoEffectsTheOnePassIsOneDrawAStep) {
  auto drawsIn = [](Smoke& s, int steps) {
    s.run(1);  // first use of each program out of the way
    const long before = sf::gl::drawCount();
    s.run(steps);
    return sf::gl::drawCount() - before;
  };
  Smoke bare({}, kPlume, {});
  EXPECT_EQ(drawsIn(bare, 10), 10);
  Smoke pushing({"emitters"}, "[[emitter]]\nx = 0.5\ny = 0.1\nradius = 0.05\nv = 0.2\n", {});
  EXPECT_EQ(drawsIn(pushing, 10), 20);
  Smoke split({}, kPlume, {"solver=split"});
  EXPECT_EQ(drawsIn(split, 10), 70);
}

// ---- one pass against the split passes -------------------------------------------------------

namespace {

const char* kVortex = "[taylor_green]\namplitude = 0.05\nmodes = 1\nbalanced = true\n";

struct GasFlow {
  Grid u, v, rho;
};
GasFlow flowAfter(const std::string& solver, double dt, double duration) {
  char step[64];
  std::snprintf(step, sizeof step, "dt=%.17g", dt);
  Smoke s({}, kVortex, {"solver=" + solver, "timestep=manual", step});
  const int steps = int(std::lround(duration / dt));
  s.run(steps);
  const Velocity u = s.sim().flow();
  return {u.u, u.v, s.sim().density()};
}
double relativeDifference(const GasFlow& a, const GasFlow& b) {
  const double diff = (a.u - b.u).cast<double>().square().sum() + (a.v - b.v).cast<double>().square().sum();
  const double norm = a.u.cast<double>().square().sum() + a.v.cast<double>().square().sum();
  return std::sqrt(diff / norm);
}

}  // namespace

// The one pass is the split step's operators applied at once, every right-hand side reading the
// step's input: the difference from chapter 02's passes (which apply them in sequence) is a
// splitting error of O(dt) per unit time (both carry rho and u semi-Lagrangian with the same
// fetch, so little else differs). On the balanced Taylor-Green vortex at Mach 0.16, 64^2, 0.2 s,
// the same manual dt:
//   - the velocities agree within 5e-4 (relative L2; measured 1.8e-4 at dt 0.004), far less than
//     the flow itself changed over the run (9.4e-3: the agreement is not two solvers that did
//     nothing);
//   - the densities within 5e-4 rho0 (measured 1.4e-4, of a balanced deviation of 6e-3);
//   - halving dt halves the difference, as a first-order error does: each ratio between 1.6
//     and 2.5 (measured 2.03 and 2.00). A discretisation that differed between the two (a
//     centred density transport in one of them, say) leaves a part that stays at any dt.
TEST(SplitPhysics, OnePassAndSplitAgreeOnASmoothFlowToTheSplittingError) {
  std::vector<double> difference;
  for (double dt : {0.004, 0.002, 0.001}) {
    const GasFlow one = flowAfter("one-pass", dt, 0.2), split = flowAfter("split", dt, 0.2);
    difference.push_back(relativeDifference(one, split));
    const double rho = double((one.rho - split.rho).abs().maxCoeff());
    std::printf("one pass against split, dt %g: velocity %.4g (relative L2), density %.4g rho0 (max)\n", dt,
                difference.back(), rho);
    EXPECT_LT(difference.back(), 5e-4) << "dt " << dt;
    EXPECT_LT(rho, 5e-4) << "dt " << dt;
    if (dt == 0.004) {
      const GasFlow start = flowAfter("one-pass", dt, 0);
      const double changed = relativeDifference(start, one);
      std::printf("  the flow itself changed by %.4g over the run\n", changed);
      EXPECT_GT(changed, 10 * difference.back()) << "the run must move the flow more than the solvers differ";
    }
  }
  for (size_t k = 0; k + 1 < difference.size(); ++k) {
    const double ratio = difference[k] / difference[k + 1];
    EXPECT_GT(ratio, 1.6) << "the difference does not shrink like dt (halving " << k + 1 << ")";
    EXPECT_LT(ratio, 2.5) << "halving " << k + 1;
  }
}

// ---- the fetch's own viscosity ------------------------------------------------------------------

namespace {

const double kPi = 3.14159265358979323846;

// The viscosity a run's energy decay implies: the Taylor-Green vortex of one mode has |k|^2 = 2
// pi^2, so its velocity decays as exp(-2 pi^2 nu t) and sum |u|^2 as exp(-4 pi^2 nu t).
double impliedViscosity(const std::string& fetch, double amplitude, double nu, double duration) {
  char vortex[160], viscosity[64];
  std::snprintf(vortex, sizeof vortex, "[taylor_green]\namplitude = %.17g\nmodes = 1\nbalanced = true\n", amplitude);
  std::snprintf(viscosity, sizeof viscosity, "nu=%.17g", nu);
  Smoke s({}, vortex, {"state_fetch=" + fetch, viscosity});
  auto energy = [&] {
    const Velocity u = s.sim().flow();
    return u.u.cast<double>().square().sum() + u.v.cast<double>().square().sum();
  };
  const double e0 = energy(), t0 = s.sim().time();
  while (s.sim().time() - t0 < duration) s.run(1);
  return -std::log(energy() / e0) / (4 * kPi * kPi * (s.sim().time() - t0));
}

// What bilinear's smearing adds, by its modified equation: interpolating at a fraction C of a cell
// along an axis diffuses along that axis by D = (1 - C) |u_axis| dx / 2 (C ~ 0.003 here: D =
// |u_axis| dx / 2), so the energy decays at 2 sum D |d_axis u|^2 for 2 nu |grad u|^2: the
// viscosity that would do the same is the ratio of their integrals over the vortex, sampled here.
double bilinearViscosity(double amplitude, double dx) {
  const int n = 200;
  double smear = 0, gradient = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = kPi * (i + 0.5) / n, y = kPi * (j + 0.5) / n, a = amplitude;
      const double u = a * std::sin(x) * std::cos(y), v = -a * std::cos(x) * std::sin(y);
      const double ux = kPi * a * std::cos(x) * std::cos(y), uy = -kPi * a * std::sin(x) * std::sin(y);
      const double vx = -uy, vy = -ux;
      smear += std::abs(u) * dx / 2 * (ux * ux + vx * vx) + std::abs(v) * dx / 2 * (uy * uy + vy * vy);
      gradient += ux * ux + uy * uy + vx * vx + vy * vy;
    }
  return smear / gradient;
}

}  // namespace

// The fetch's viscosity grows with the speed; the rest of the scheme's extra decay (its walls,
// which zero the normal velocity of the edge cells, and its sound) does not. So halving the
// vortex's amplitude and taking the difference of the implied viscosities isolates the fetch's
// share. On the vortex at 64^2 (U = 0.05 and 0.025, Mach 0.16 and 0.08), nu = 3e-4, 1 s:
//   bilinear  5.44e-4 and 4.56e-4 (measured): a share of 8.8e-5, the modified equation's
//             7.0e-5 x 1.25 (bounds 0.8-1.6 x: the equation leaves out the RK2 backtrace's
//             curved path and the (1 - C));
//   cubic     3.64e-4 and 3.65e-4 (measured): a share of -1.7e-6, 2 % of bilinear's (bound 10 %).
// Both keep some 6.5e-5 that is not the fetch's: it does not change with the amplitude (the
// cubic's 6.4e-5 and 6.5e-5) and halves with dx (3.1e-5 at 128^2). A cubic not wired to the shader, a limiter
// that clipped everywhere or a fetch that smeared as bilinear does fail the second; a bilinear
// with wrong weights fails the first.
TEST(FetchPhysics, TheCubicFetchAddsAlmostNoneOfBilinearsViscosity) {
  const double nu = 3e-4, dx = 1.0 / 64, speed = 0.05;
  auto share = [&](const std::string& fetch) {
    const double fast = impliedViscosity(fetch, speed, nu, 1.0), slow = impliedViscosity(fetch, speed / 2, nu, 1.0);
    std::printf("%-8s implied viscosity at U %g: %.4g, at U/2: %.4g; the fetch's share %.3g\n", fetch.c_str(), speed, fast, slow,
                fast - slow);
    return fast - slow;
  };
  const double predicted = bilinearViscosity(speed, dx) - bilinearViscosity(speed / 2, dx);
  const double bilinear = share("bilinear"), cubic = share("cubic");
  std::printf("bilinear's share by its modified equation: %.3g\n", predicted);
  EXPECT_GT(bilinear, 0.8 * predicted) << "bilinear should smear as its modified equation says";
  EXPECT_LT(bilinear, 1.6 * predicted);
  EXPECT_LT(std::abs(cubic), 0.1 * bilinear) << "the cubic fetch should add almost none of bilinear's viscosity";
}

// ---- passive smoke keeps its mass --------------------------------------------------------------

// A disk of smoke (radius 0.15, density 1, a sharp edge) in the Taylor-Green vortex at 0.1
// domain/s for 0.6 s (the disk turned about a third of the way round and sheared),
// no emitter: the total may change only by what each transport scheme's interpolation does
// not keep. Bilinear semi-Lagrangian is not conservative and loses most at the sharp edge
// (measured -3.6e-3 at 32^2 velocity, 64^2 smoke, 201 steps; bound 1e-2). MacCormack and BFECC cancel that
// first-order error, and their limiter, which clips the corrected value back into the range of
// the cells it came from, is what moves their total (measured +8.0e-4 and +8.3e-4; bound 3e-3);
// MacCormack without the limiter keeps the total better (measured -3.0e-4; bound 3e-3) but not
// the range: it overshoots at the edge (measured -0.49 .. 1.5), which the book shows. The
// limited schemes and semi-Lagrangian keep the maximum principle exactly (every value a convex
// combination of the previous ones, or clipped to one): 0 <= s <= 1. A transport that drops a
// weight, a backtrace to the wrong grid or a wall that leaks changes the total at first order.
TEST(MassPhysics, PassiveSmokeKeepsItsMassWithoutSources) {
  struct Scheme {
    std::vector<std::string> sets;
    double bound;
    bool bounded;  // keeps 0 <= s <= 1
  };
  const std::vector<Scheme> schemes = {{{"scalar_scheme=semi-lagrangian"}, 1e-2, true},
                                       {{"scalar_scheme=maccormack", "scalar_limiter=true"}, 3e-3, true},
                                       {{"scalar_scheme=maccormack", "scalar_limiter=false"}, 3e-3, false},
                                       {{"scalar_scheme=bfecc", "scalar_limiter=true"}, 3e-3, true}};
  const int m = 64;
  Grid disk(m, m);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) disk(j, i) = std::hypot((i + 0.5) / m - 0.5, (j + 0.5) / m - 0.3) < 0.15 ? 1.0f : 0.0f;
  for (const Scheme& scheme : schemes) {
    std::string what;
    for (const auto& s : scheme.sets) what += s + " ";
    std::vector<std::string> sets = scheme.sets;
    sets.push_back("resolution=32");
    sets.push_back("smoke_resolution=" + std::to_string(m));
    Smoke s({"smoke"}, "[taylor_green]\namplitude = 0.1\nmodes = 1\nbalanced = true\n", sets);
    ASSERT_TRUE(s.sim().emitters().empty()) << "a scene without [[emitter]] has no sources";
    s.sim().scalar("smoke")->read().upload(std::vector<const Grid*>{&disk});
    const double m0 = meanOf(s.field("smoke"));
    ASSERT_GT(m0, 0.05);
    while (s.session->time() < 0.6) s.session->step();
    const Grid after = s.field("smoke");
    const double drift = meanOf(after) / m0 - 1;
    std::printf("smoke mass drift after 0.6 s (%ld steps), %s: %.3g (range %.3g .. %.3g)\n", s.session->steps(), what.c_str(), drift,
                double(after.minCoeff()), double(after.maxCoeff()));
    EXPECT_LT(std::abs(drift), scheme.bound) << what;
    EXPECT_GT(std::abs(drift), 0.0) << what << ": no drift at all is suspect for an interpolating transport";
    if (scheme.bounded) {
      EXPECT_GE(after.minCoeff(), 0.0f) << what;
      EXPECT_LE(after.maxCoeff(), 1.0f + 1e-6f) << what;
    }
  }
}

// ---- vorticity confinement ---------------------------------------------------------------------

// The plume (smoke, temperature, buoyancy) for 250 steps at 64^2, with and without vorticity
// confinement: the enstrophy (sum 1/2 w^2 dx^2, the solver's stats, measured on the velocity
// read back) must be higher with it; confinement = 0 must change nothing at all (the curl pass
// runs, the force it adds is an exact 0), so the rise is the force's. Measured +7.5 % after 250
// steps (+8.8 % at safety 0.8); 3 % asks for under half of it. A force along N instead of N x w, or with its sign
// flipped, damps the swirl instead.
TEST(VorticityPhysics, ConfinementRaisesTheEnstrophy) {
  auto enstrophyAfter = [](bool vorticity, const std::string& confinement) {
    std::vector<std::string> effects = {"smoke", "temperature", "buoyancy"};
    if (vorticity) effects.push_back("vorticity");
    Smoke s(effects, kPlume, {"confinement=" + confinement});
    s.run(250);
    return s.stat("enstrophy");
  };
  const double without = enstrophyAfter(false, "0.5"), with = enstrophyAfter(true, "0.5"), zero = enstrophyAfter(true, "0");
  std::printf("enstrophy after 250 steps: without confinement %.5g, with %.5g (x%.4g), with epsilon 0 %.5g\n", without, with,
              with / without, zero);
  EXPECT_GT(with, 1.03 * without);
  EXPECT_NEAR(zero, without, 1e-6 * without) << "confinement = 0 must be no force";
}

// ---- hard cases: finite and bounded ------------------------------------------------------------

namespace {

struct HardCase {
  std::string name;
  std::vector<std::string> effects;
  std::string scene;
  std::vector<std::string> sets;
  int steps;
  double smokeRate, heatRate;  // per second, the emitters' (with fire, plus what their fuel burns into)
  bool withinLimits;           // dt within the one pass's limits: the gas moves under a cell a step
};

// Runs a hard case and checks what every case must keep, whatever it does:
//   - every value of every field finite (the fields read back, and the stats' nan_count);
//   - the density within GCE11's clamp, [0.5, 3] rho0 (density_clamp is on by default);
//   - the smoke and the temperature within [0, rate t]: the emitters add at most rate dt to a
//     cell a step (coverage <= 1), burning fuel adds at most its heat and soot per fuel of what
//     was emitted, cooling only lowers, and the semi-Lagrangian transport takes convex
//     combinations (no new maximum): so no cell can hold more than rate x the time run;
//   - within the time-step limits, max|u| dt/dx <= 1: the gas moves less than a cell a step,
//     the range the semi-Lagrangian fetch and the centred differences are written for.
// Returns the largest speed seen (checked every 25 steps).
double checkHardCase(const HardCase& c) {
  SCOPED_TRACE(c.name);
  Smoke s(c.effects, c.scene, c.sets);
  double smokeRate = c.smokeRate, heatRate = c.heatRate;
  if (s.sim().effect("fire")) {  // burning a unit of fuel adds soot_per_fuel of smoke and heat_per_fuel of heat
    double fuel = 0;
    for (const Emitter& e : s.sim().emitters()) fuel = std::max(fuel, e.fuel);
    smokeRate += s.params.number("soot_per_fuel") * fuel, heatRate += s.params.number("heat_per_fuel") * fuel;
  }
  double fastest = 0;
  for (int k = 0; k < c.steps; ++k) {
    s.session->step();
    if (k % 25 == 24) fastest = std::max(fastest, s.sim().diagnose().max_speed);
  }
  const sf::cpu::Diagnostics d = s.sim().diagnose();
  const double t = s.session->time(), slack = 1 + 1e-3;  // fp16 rounds to 1 part in 2048
  const Grid smoke = s.field("smoke"), heat = s.field("temperature");
  std::printf("%-22s t %.3g s, dt %.3g s: max|u| %.4g domain/s (%.3g cells a step; most seen %.4g), rho [%.4g, %.4g] rho0, "
              "smoke max %.4g (bound %.4g), temperature max %.4g (bound %.4g)\n",
              c.name.c_str(), t, s.sim().dt(), d.max_speed, d.max_speed * s.sim().dt() / s.sim().dx(), fastest,
              s.stat("density_min"), s.stat("density_max"), double(smoke.maxCoeff()), smokeRate * t,
              double(heat.maxCoeff()), heatRate * t);
  EXPECT_EQ(nonFinite(s.sim().fields()), 0);
  EXPECT_EQ(d.nan_count, 0);
  EXPECT_GE(s.stat("density_min"), 0.5 / slack);
  EXPECT_LE(s.stat("density_max"), 3 * slack);
  EXPECT_GE(smoke.minCoeff(), 0.0f);
  EXPECT_GE(heat.minCoeff(), 0.0f);
  EXPECT_LE(smoke.maxCoeff(), smokeRate * t * slack);
  EXPECT_LE(heat.maxCoeff(), heatRate * t * slack);
  EXPECT_GT(smoke.maxCoeff(), 0.0f) << "the emitter emitted nothing";
  if (c.withinLimits) {
    EXPECT_LE(fastest * s.sim().dt() / s.sim().dx(), 1.0);
  }
  return fastest;
}

const std::vector<std::string> kGas = {"smoke", "temperature", "buoyancy", "vorticity"};
const char* kSmallPlume = "[[emitter]]\nx = 0.5\ny = 0.1\nradius = 0.08\nsmoke = 1\ntemperature = 1\n";

}  // namespace

// Ten times the default lift (buoyancy_beta 10): the plume shoots up at Mach 3.5 (measured 1.13
// domain/s, 0.17 cells a step at 32^2) and hits the top wall, where the density reaches the clamp.
TEST(HardPhysics, BuoyancyTenTimesTheDefault) {
  checkHardCase({"buoyancy x10", kGas, kSmallPlume, {"resolution=32", "smoke_resolution=64", "buoyancy_beta=10"}, 300, 1, 1, true});
}

// A stiff gas: k = 10, a hundred times the chapter's (c = 3.2 domain/s). dt = auto follows the
// sound (dt <= nu/c^2), so nu is raised to 0.05 to keep the step near the default's.
TEST(HardPhysics, LargeStiffness) {
  checkHardCase({"k x100", kGas, kSmallPlume, {"resolution=32", "smoke_resolution=64", "k=10", "nu=0.05"}, 300, 1, 1, true});
}

// A manual dt of 1.5 x the acoustic limit dx/c. No viscosity can make the one pass stable there:
// damping needs nu dt/dx^2 >= (c dt/dx)^2 = 2.25 and the viscosity's own limit is 1/4
// (one_pass_cpu.h), so sound grows. FINDING (reported to the lead): the velocity grows far past
// the sound speed and stays there (measured 6.5 domain/s = 20 c, 19 cells a step, at 32^2; 5000
// domain/s at 64^2 with the plume and dt 0.074); only the density clamp bounds the gas. What is checked is what "bounded" can mean here: every value
// finite, the density inside the clamp, the scalars inside their maximum-principle bounds.
TEST(HardPhysics, TimeStepAboveTheAcousticLimit) {
  const double dx = 1.0 / 32, c = std::sqrt(0.1);  // the chapter's k = 0.1, rho0 = 1
  char dt[64];
  std::snprintf(dt, sizeof dt, "dt=%.9g", 1.5 * dx / c);
  const double fastest = checkHardCase(
      {"dt 1.5 x acoustic", kGas, kSmallPlume, {"resolution=32", "smoke_resolution=64", "timestep=manual", dt}, 300, 1, 1, false});
  std::printf("  past the acoustic limit the speed reached %.3g c\n", fastest / c);
}

// fp16 textures with temperatures of hundreds (an emitter of 1000 a second; the lift per unit
// temperature cut to 0.001, so the force is the default plume's): nothing may overflow (65504)
// and the bounds above hold. And the heat must still be mostly there against the fp32 run:
// FINDING (reported to the lead): on llvmpipe the fp16 run ends with 12 % less heat (measured
// 18.71 against 21.24), and as much less smoke at a rate of 1 (-10.8 %, -8 % with MacCormack):
// it is not the size of the values (floating point is scale-free) but a store that rounds
// towards zero. Such a store loses on average half an ulp, 2^-12 .. 2^-11 of the value, at each
// of the two stores a step (emit, advect): after 300 steps 1 - (1 - 2^-11)^600 = 25 % at most,
// the bound checked; a store that rounds to nearest loses nothing on average.
TEST(HardPhysics, HalfPrecisionWithLargeTemperatures) {
  const char* hot = "[[emitter]]\nx = 0.5\ny = 0.1\nradius = 0.08\nsmoke = 1\ntemperature = 1000\n";
  const std::vector<std::string> sets = {"resolution=32", "smoke_resolution=64", "buoyancy_beta=0.001"};
  std::vector<std::string> half = sets;
  half.push_back("precision=fp16");
  checkHardCase({"fp16, 1000/s of heat", kGas, hot, half, 300, 1, 1000, true});
  auto heatTotal = [&](const std::vector<std::string>& s) {
    Smoke run(kGas, hot, s);
    run.run(300);
    return meanOf(run.field("temperature"));
  };
  const double h16 = heatTotal(half), h32 = heatTotal(sets);
  std::printf("  mean temperature after 300 steps: fp16 %.5g, fp32 %.5g\n", h16, h32);
  EXPECT_LT(h16, h32) << "the loss is a bias: a store that rounds to nearest would not lose heat";
  EXPECT_NEAR(h16, h32, 0.25 * h32);
}

// An emitter centred on the bottom-left corner, blowing into it (u = v = -0.2 domain/s): the
// walls must hold the push and the smoke piled against them. And, in a gas at rest (smoke
// alone, no push), the quarter of its disk inside the box is all it emits: rate pi R^2 / 4 a
// second, so after t the smoke's mean over the domain is pi R^2 t / 4 (within 2 % for the rim on
// 64 cells); an emitter that counted its whole disk, or wrapped it round, would give 4 times that.
TEST(HardPhysics, EmitterInACornerAgainstTwoWalls) {
  checkHardCase({"corner emitter", {"smoke", "temperature", "buoyancy", "vorticity", "emitters"},
                 "[[emitter]]\nx = 0.0\ny = 0.0\nradius = 0.1\nsmoke = 1\ntemperature = 1\nu = -0.2\nv = -0.2\n",
                 {"resolution=32", "smoke_resolution=64"}, 300, 1, 1, true});
  Smoke still({"smoke"}, "[[emitter]]\nx = 0.0\ny = 0.0\nradius = 0.1\nsmoke = 1\n", {"resolution=32", "smoke_resolution=64"});
  still.run(100);
  const double expected = 3.141592653589793 * 0.01 * still.session->time() / 4, mean = meanOf(still.field("smoke"));
  std::printf("  corner emitter at rest: smoke %.5g against pi R^2 t / 4 = %.5g\n", mean, expected);
  EXPECT_NEAR(mean, expected, 0.02 * expected);
}

// 1000 steps of fire at 32^2: fuel burning into heat and soot, lifted by buoyancy and swirled by
// confinement. What a cell can gain a second: the emitter's smoke (1) and heat (1) and, from
// burning its fuel (1 a second), soot_per_fuel and heat_per_fuel of it (checkHardCase reads them).
TEST(HardPhysics, ThousandStepsOfFire) {
  checkHardCase({"fire, 1000 steps", {"fire", "buoyancy", "vorticity"}, kPlume, {"resolution=32", "smoke_resolution=32"}, 1000,
                 1, 1, true});
}
