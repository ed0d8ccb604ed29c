// Chapter 01's checks, each run through the chapter's own passes a few steps on a swirl (every
// step from the GPU's last result), against the CPU twins of chapters/01_advection/advection_cpu.h:
//   01.1  backtrace() and sampleField() (advect.glsl) through semi_lagrangian.frag, sharp shapes
//         and noise, a step forward and one backward
//   01.2  maccormack() (maccormack.glsl) through the forward, backward and correct passes, with
//         the limiter on and off
// When a result is wrong, the report also says which common mistake it matches, if any.
// Heun's rule in place of the midpoint rule is rejected on purpose, and the report says why: the
// check compares cell by cell with the chapter's twin, which uses the midpoint rule (an exact
// comparison names every mistake; a convergence-order check that accepted any RK2 would be
// slower and looser). exercises/01_advection/README.md explains the choice to the learner.
#include <cmath>
#include <functional>

#include "advection_cpu.h"
#include "check.h"

namespace sf::exercises {
namespace {

using advection::Grid;
using advection::Vec2;
using advection::Velocity;

// Both sides do the same fp32 arithmetic in the same order; the GPU may fuse multiply-adds, which
// moves a departure point (up to ~60 cells from the origin here) by an ulp or so, ~4e-6 cells.
// Bilinear sampling is continuous, so that changes a value by at most that times the steepest
// step between cells (1 at the sharp edges): a few 1e-6 per step, and each step is compared
// from the same input. The mistakes these fields catch are off by 1e-2 or more in many cells (an
// Euler step moves the departure point by ~0.1 cell near the corners).
constexpr float kTolerance = 1e-4f;
constexpr int kSteps = 3;

Vec2 centre(Eigen::Index i, Eigen::Index j) { return {float(i) + 0.5f, float(j) + 0.5f}; }

// ---- the fields ---------------------------------------------------------------------------

// A turn about a point off the centre plus a shift, in cells per second (dx = 1, so h = dt):
// both velocity components vary, and in both directions, so swapped or mirrored components
// show. With the h of the cases the turn is 0.07-0.11 radian a step, far enough from a translation that a single
// Euler step misses the midpoint rule's departure point by ~0.1 cell near the corners.
Velocity swirl(int nx, int ny) {
  const float omega = 0.043f, shiftU = 0.31f, shiftV = -0.23f;  // no round numbers: see ambiguousCells()
  const float cx = 0.45f * nx, cy = 0.55f * ny;
  Velocity vel{Grid(ny, nx), Grid(ny, nx)};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 p = centre(i, j);
      vel.u(j, i) = omega * (cy - p.y) + shiftU;
      vel.v(j, i) = omega * (p.x - cx) + shiftV;
    }
  return vel;
}

// Sharp edges (a box and a disk of 1 on 0, where the limiter has work to do), a smooth bump,
// and structure along three walls, where the departure points leave the grid: reading zero
// outside, or wrapping around, gets those cells wrong.
Grid shapes(int nx, int ny) {
  Grid g = Grid::Zero(ny, nx);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const float x = (i + 0.5f) / nx, y = (j + 0.5f) / ny;  // in [0, 1] along each side
      const float bump = 1.0f - ((x - 0.3f) * (x - 0.3f) + (y - 0.35f) * (y - 0.35f)) / 0.04f;
      if (bump > 0) g(j, i) = 0.8f * bump * bump;
      if (x > 0.6f && x < 0.85f && y > 0.3f && y < 0.6f) g(j, i) = 1.0f;                         // box
      if ((x - 0.35f) * (x - 0.35f) * nx * nx + (y - 0.78f) * (y - 0.78f) * ny * ny < 36.0f) g(j, i) = 1.0f;  // disk, r 6 cells
    }
  for (int i = 0; i < nx; ++i) g(0, i) = 0.2f + 0.6f * float(i) / float(nx - 1);  // a ramp along the south wall
  g.col(0) = 0.7f;                                                                 // the west wall
  for (int j = 0; j < ny; ++j) g(j, nx - 1) = j % 3 == 0 ? 0.9f : 0.1f;           // stripes on the east wall
  return g;
}

// Noise (noiseGrid): every wrong weight shows, and the limiter clamps in many cells.
Grid noise(int nx, int ny) { return noiseGrid(nx, ny, 11); }

struct Case {
  std::string name;
  Grid dye;
  float h;  // dt / dx; negative: the backward step of MacCormack
  bool limiter = true;
};

// "shapes 56x40, h 2.50, up to 4.3 cells a step"
std::string describe(const Case& c, const Velocity& vel) {
  const float cells = std::sqrt((vel.u.square() + vel.v.square()).maxCoeff()) * std::abs(c.h);
  return format("%s %dx%d, h %.2f, up to %.1f cells a step", c.name.c_str(), int(c.dye.cols()), int(c.dye.rows()), c.h, cells);
}

// ---- the GPU side -------------------------------------------------------------------------

// One semi-Lagrangian step from `in` into `out`, as the chapter's solver runs it.
void semiLagrangian(const gl::Program& pass, const gl::Field& in, const gl::Field& velocity, float h, gl::Field& out) {
  Draw(pass).input("u_field", in).input("u_velocity", velocity).set("u_h", h).into(out);
}

// ---- what wrong answers give, to name the mistake -----------------------------------------

// Cells left out of a comparison (true = not compared).
using Mask = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Runs `gpuStep` kSteps times from the case's dye; each step's result is compared with the CPU
// step `cpuStep` from the same input (what the GPU gave the step before), so that a mistake
// shows at the step it happens and a cell that differs does not spread to its neighbours. On
// the first wrong step, names the mistake that step matches. Cells in `leaveOut` count as equal.
CheckResult compareSteps(const Case& c, const Velocity& vel, const std::function<void(gl::PingPong&)>& gpuStep,
                         const std::function<Grid(const Grid&)>& cpuStep, const std::vector<Mistake>& mistakes,
                         const Mask* leaveOut = nullptr) {
  gl::PingPong dye({int(c.dye.cols()), int(c.dye.rows()), 1, 1, gl::Precision::F32});
  dye.read().upload(c.dye);
  std::string what = describe(c, vel);
  if (leaveOut && leaveOut->count() > 0)
    what += " (" + std::to_string(leaveOut->count()) + " cells with a departure point on a cell boundary left out)";
  Grid worstGot, worstExpected;
  float worst = -1;
  for (int step = 1; step <= kSteps; ++step) {
    const Grid before = dye.read().downloadChannel(0);
    gpuStep(dye);
    const Grid expected = cpuStep(before);
    Grid got = dye.read().downloadChannel(0);
    if (leaveOut) got = leaveOut->select(expected, got);
    const CheckResult r = judge(what + ", step " + std::to_string(step) + " of " + std::to_string(kSteps), got, expected,
                                kTolerance, mistakes, &before);
    if (!r.passed) return r;
    const float diff = (got - expected).abs().maxCoeff();
    if (diff > worst) worst = diff, worstGot = got, worstExpected = expected;
  }
  return compareGrids(what + ", " + std::to_string(kSteps) + " steps", worstGot, worstExpected, kTolerance);
}

// ---- 01.1: backtrace() and sampleField() --------------------------------------------------

// How some wrong answers read a field between cell centres; the defaults are sampleBilinear.
struct Sampling {
  bool nearest = false;       // every read takes the cell p lies in
  float centre = 0.5f;        // cell centres sit at integer p - centre; 0: off by half a cell
  bool weightsSwapped = false;  // 1 - f in place of f
  enum { Floor, TruncateMinus, TruncateFract } cell = Floor;  // int() in place of floor(), f = q - c or fract(q)
  bool zeroOutside = false;   // texelFetch beyond the walls (0 there) in place of fetchClamped
};

float sampleWith(const Grid& g, Vec2 p, const Sampling& s) {
  auto get = [&](int i, int j) {
    const bool inside = i >= 0 && j >= 0 && i < g.cols() && j < g.rows();
    return s.zeroOutside && !inside ? 0.0f : advection::fetchClamped(g, i, j);
  };
  if (s.nearest) return get(int(std::floor(p.x)), int(std::floor(p.y)));
  const float qx = p.x - s.centre, qy = p.y - s.centre;
  float cx = std::floor(qx), cy = std::floor(qy), fx = qx - cx, fy = qy - cy;
  if (s.cell != Sampling::Floor) {
    cx = std::trunc(qx), cy = std::trunc(qy);
    if (s.cell == Sampling::TruncateMinus) fx = qx - cx, fy = qy - cy;  // negative below zero: extrapolates
  }
  if (s.weightsSwapped) fx = 1.0f - fx, fy = 1.0f - fy;
  const int i = int(cx), j = int(cy);
  auto mix = [](float a, float b, float t) { return a * (1.0f - t) + b * t; };  // GLSL's mix
  return mix(mix(get(i, j), get(i + 1, j), fx), mix(get(i, j + 1), get(i + 1, j + 1), fx), fy);
}

// One semi-Lagrangian step, traced and sampled the way some wrong answers do.
struct Tracing {
  enum { Midpoint, Euler, Heun } rule = Midpoint;
  float midpointStep = 0.5f;  // how far the midpoint rule goes for its velocity: 1 = the whole step
  bool swapped = false;       // u and v exchanged
  float hSign = 1;            // -1: traced the wrong way
  Sampling sampling;          // how the field and the velocity are read
};

Grid traceWith(const Grid& phi, const Velocity& vel, float h, const Tracing& t) {
  auto velocityAt = [&](Vec2 p) {
    const float u = sampleWith(vel.u, p, t.sampling), v = sampleWith(vel.v, p, t.sampling);
    return t.swapped ? Vec2{v, u} : Vec2{u, v};
  };
  auto back = [](Vec2 p, float k, Vec2 u) { return Vec2{p.x - k * u.x, p.y - k * u.y}; };
  h *= t.hSign;
  Grid out(phi.rows(), phi.cols());
  for (Eigen::Index j = 0; j < phi.rows(); ++j)
    for (Eigen::Index i = 0; i < phi.cols(); ++i) {
      const Vec2 p = centre(i, j);
      const Vec2 u = velocityAt(p);
      Vec2 from;
      if (t.rule == Tracing::Euler) {
        from = back(p, h, u);
      } else if (t.rule == Tracing::Heun) {  // the average of the velocities at p and at Euler's point
        const Vec2 w = velocityAt(back(p, h, u));
        from = back(p, h, {0.5f * (u.x + w.x), 0.5f * (u.y + w.y)});
      } else {
        from = back(p, h, velocityAt(back(p, t.midpointStep * h, u)));
      }
      out(j, i) = sampleWith(phi, from, t.sampling);
    }
  return out;
}

std::vector<Mistake> tracingMistakes(const Velocity& vel, float h) {
  auto with = [&](Tracing t) { return [&vel, h, t](const Grid& phi) { return traceWith(phi, vel, h, t); }; };
  auto sampled = [](Sampling s) {
    Tracing t;
    t.sampling = s;
    return t;
  };
  Tracing euler, heun, fullStep, swapped, backwards;
  euler.rule = Tracing::Euler;
  heun.rule = Tracing::Heun;
  fullStep.midpointStep = 1;
  swapped.swapped = true;
  backwards.hSign = -1;
  Sampling nearest, offByHalf, weightsSwapped, truncated, truncatedFract, zeroOutside;
  nearest.nearest = true;
  offByHalf.centre = 0;
  weightsSwapped.weightsSwapped = true;
  truncated.cell = Sampling::TruncateMinus;
  truncatedFract.cell = Sampling::TruncateFract;
  zeroOutside.zeroOutside = true;
  const std::string truncation =
      "int() in place of floor() for the cell below and to the west of p: the two differ below zero,\n"
      "      where the departure points beyond the west and the south wall land (int() goes up to\n"
      "      the next whole number there, floor() down), so the cells and weights there are wrong.";
  return {
      {"the dye did not move: backtrace() must return where the fluid came from, not p itself.",
       [](const Grid& phi) { return phi; }},
      {"a single Euler step, one step back with the velocity at p. The chapter traces back by the\n"
       "      midpoint rule (RK2), and so must you: half a step back for the velocity, then the whole step\n"
       "      from p with it. Euler's error grows with the turn of the flow.",
       with(euler)},
      {"the whole step taken to find the midpoint's velocity: the midpoint rule goes only HALF a step\n"
       "      back from p for it, then takes the whole step from p with the velocity found there.",
       with(fullStep)},
      {"Heun's rule (the average of the velocities at p and at the Euler departure point). It is a\n"
       "      sound second-order method, but this exercise asks for the midpoint rule: the check compares\n"
       "      your pass cell by cell with the chapter's CPU twin, which uses it, and the two rules part\n"
       "      where the path leaves the grid (exercises/01_advection/README.md says more).",
       with(heun)},
      {"the step went the wrong way, p + h u: the fluid now at p came from upstream, p - h u.", with(backwards)},
      {"u and v swapped: .x of the velocity is the speed along x (to the east), .y along y.", with(swapped)},
      {"nearest-cell reads: between cell centres sampleField() must blend the four cells around p\n"
       "      (bilinear). Or did it use the texture unit (sampleHardware) although SF_HARDWARE_FILTER\n"
       "      is not defined? This check's textures do not filter.",
       with(sampled(nearest))},
      {"every read is off by half a cell: cell (i, j) has its centre at (i + 0.5, j + 0.5), so the\n"
       "      four centres around p and the weights must be found from p - 0.5, not from p.",
       with(sampled(offByHalf))},
      {"the bilinear weights swapped: the cell to the east (north) weighs f, how far p lies past the\n"
       "      centre of cell c towards it, and the cell c itself 1 - f, not the other way round.",
       with(sampled(weightsSwapped))},
      {truncation, with(sampled(truncated))},
      {truncation, with(sampled(truncatedFract))},
      {"the cells beyond the walls read as 0, as texelFetch outside the texture often does (its result\n"
       "      there is undefined): departure points near a wall leave the grid. Read every cell with\n"
       "      fetchClamped, which gives the edge cell beyond a wall.",
       with(sampled(zeroOutside))},
  };
}

// [listing check-backtrace]
CheckResult checkBacktrace(const gl::ShaderLibrary& shaders) {
  // The chapter's semi-Lagrangian pass, which #includes 01_advection/advect.glsl from `shaders`.
  const gl::Program pass = gl::Program::fullscreen(shaders, "01_advection/semi_lagrangian.frag");
  // Non-square grids; a forward step and a backward one (h < 0), both more than a cell long.
  const Case cases[] = {{"shapes", shapes(56, 40), 2.5f}, {"noise", noise(40, 56), -1.6f}};
  std::vector<CheckResult> results;
  for (const Case& c : cases) {
    const Velocity vel = swirl(int(c.dye.cols()), int(c.dye.rows()));
    const gl::Field velocity = upload({&vel.u, &vel.v});
    auto gpu = [&](gl::PingPong& dye) {
      semiLagrangian(pass, dye.read(), velocity, c.h, dye.write());
      dye.swap();
    };
    auto cpu = [&](const Grid& phi) { return advection::semiLagrangian(phi, vel, c.h); };
    results.push_back(compareSteps(c, vel, gpu, cpu, tracingMistakes(vel, c.h)));
  }
  return combine(results);
}
// [/listing]

// ---- 01.2: maccormack() -------------------------------------------------------------------

// The limiter's range is not continuous: it comes from the four cells around floor(departure
// point - 0.5), and where that lands within a rounding error of a whole number, a GPU that
// rounds the backtrace a little differently takes the next four cells, a correct answer that
// differs by up to the jump between cells. 01.2 leaves out the cells whose departure point
// lies within kBoundary cells of such a boundary: about 0.4 % of them, so every mistake still
// shows in hundreds of cells. 1e-3 is a hundred times the rounding of a departure point.
constexpr float kBoundary = 1e-3f;

Mask ambiguousCells(const Velocity& vel, float h) {
  auto nearWhole = [](float x) { return std::abs(x - std::round(x)) < kBoundary; };
  Mask out(vel.u.rows(), vel.u.cols());
  for (Eigen::Index j = 0; j < out.rows(); ++j)
    for (Eigen::Index i = 0; i < out.cols(); ++i) {
      const Vec2 d = advection::backtrace(vel, centre(i, j), h);
      out(j, i) = nearWhole(d.x - 0.5f) || nearWhole(d.y - 0.5f);
    }
  return out;
}

// MacCormack's last step with `weight` times (phi_n - phi_back) added to phi_hat, clamped to the
// departure cells' range when `clampToRange` (weight 0.5 and the limiter's flag: the chapter's),
// or to [0, 1] when `clampToUnit`.
Grid correctWith(const Grid& phi, const Velocity& vel, float h, float weight, bool clampToRange, bool clampToUnit = false) {
  const Grid forward = advection::semiLagrangian(phi, vel, h);
  const Grid backward = advection::semiLagrangian(forward, vel, -h);
  Grid out(phi.rows(), phi.cols());
  for (Eigen::Index j = 0; j < phi.rows(); ++j)
    for (Eigen::Index i = 0; i < phi.cols(); ++i) {
      float value = forward(j, i) + weight * (phi(j, i) - backward(j, i));
      if (clampToRange) {
        float lo, hi;
        advection::cellRange(phi, advection::backtrace(vel, centre(i, j), h), lo, hi);
        value = std::clamp(value, lo, hi);
      }
      if (clampToUnit) value = std::clamp(value, 0.0f, 1.0f);
      out(j, i) = value;
    }
  return out;
}

std::vector<Mistake> correctionMistakes(const Velocity& vel, float h, bool limiter) {
  auto with = [&vel, h](float weight, bool clampToRange) {
    return [&vel, h, weight, clampToRange](const Grid& phi) { return correctWith(phi, vel, h, weight, clampToRange); };
  };
  std::vector<Mistake> out = {
      {"no correction: that is phi_hat, the plain semi-Lagrangian step. Add (phi_n - phi_back) / 2.", with(0, limiter)},
      {"the correction with the wrong sign: phi_back is phi_n plus twice the error, so add\n"
       "      (phi_n - phi_back) / 2, not its opposite.", with(-0.5f, limiter)},
      {"the whole of (phi_n - phi_back) added: it is twice one step's error, so add half of it.", with(1, limiter)},
  };
  if (limiter) {
    out.push_back({"the limiter is missing: with limit true, clamp the corrected value to [lo, hi].", with(0.5f, false)});
    out.push_back({"clamped to a fixed range [0, 1]: the limiter clamps to [lo, hi], the range of the four cells\n"
                   "      around the departure point, which is narrower wherever the field is not flat.",
                   [&vel, h](const Grid& phi) { return correctWith(phi, vel, h, 0.5f, false, true); }});
  }
  else
    out.push_back({"clamped although limit is false (then the pass leaves lo = hi = 0): clamp only when limit is true.",
                   [](const Grid& phi) { return Grid(Grid::Zero(phi.rows(), phi.cols())); }});
  return out;
}

// [listing check-maccormack]
CheckResult checkMacCormack(const gl::ShaderLibrary& shaders) {
  // maccormack.frag calls backtrace() too (for the limiter's range): 01.2 must not fail because
  // 01.1 is not solved yet, so its advect.glsl is the course's.
  const WithReferenceFiles isolated(shaders, {"01_advection/advect.glsl"});
  const gl::Program semi = gl::Program::fullscreen(isolated.library(), "01_advection/semi_lagrangian.frag");
  const gl::Program correct = gl::Program::fullscreen(isolated.library(), "01_advection/maccormack.frag");
  // Sharp edges with the limiter on (without it the correction overshoots) and off (clamping
  // anyway cuts the overshoot), and noise, whose many extremes keep the limiter busy.
  const Case cases[] = {{"shapes, limiter on,", shapes(56, 40), 2.5f, true},
                        {"shapes, limiter off,", shapes(56, 40), 2.5f, false},
                        {"noise, limiter on,", noise(40, 56), -1.6f, true}};
  std::vector<CheckResult> results;
  for (const Case& c : cases) {
    const Velocity vel = swirl(int(c.dye.cols()), int(c.dye.rows()));
    const gl::Field velocity = upload({&vel.u, &vel.v});
    gl::Field forward = upload({&c.dye}), backward = upload({&c.dye});  // scratch fields of the dye's size
    auto gpu = [&](gl::PingPong& dye) {
      semiLagrangian(semi, dye.read(), velocity, c.h, forward);  // phi_hat
      semiLagrangian(semi, forward, velocity, -c.h, backward);   // phi_back
      Draw(correct)
          .input("u_field", dye.read())
          .input("u_forward", forward)
          .input("u_backward", backward)
          .input("u_velocity", velocity)
          .set("u_h", c.h)
          .set("u_limiter", int(c.limiter))
          .into(dye.write());
      dye.swap();
    };
    auto cpu = [&](const Grid& phi) { return advection::macCormack(phi, vel, c.h, c.limiter); };
    const Mask leaveOut = ambiguousCells(vel, c.h);
    results.push_back(compareSteps(c, vel, gpu, cpu, correctionMistakes(vel, c.h, c.limiter), c.limiter ? &leaveOut : nullptr));
  }
  return combine(results, "(the forward and backward steps use the course's backtrace, so only your maccormack() counts)");
}
// [/listing]

const bool registered =
    registerCheck("backtrace-bilinear", checkBacktrace) && registerCheck("maccormack-correction", checkMacCormack);

}  // namespace
}  // namespace sf::exercises
