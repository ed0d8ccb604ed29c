// Chapter 05's checks, each running the learner's function in a small pass of its own (check/,
// a fragment per particle) on inputs that expose the usual mistakes, against the CPU twins of
// chapters/05_pic_flip_liquid/pic_flip_cpu.h:
//   05.1  picFlipBlend() (pic_flip_blend.glsl) on a table of particle and grid velocities and
//         PIC shares r, pure FLIP and pure PIC among them
//   05.2  moveParticle() and clampToDomain() (move_particle.glsl) through a swirling, spreading
//         grid velocity, particles everywhere and crowded against the four walls, both
//         integrators
//   05.3  picShareForHalfLife() (pic_share.glsl) through check/pic_share_check.frag, for half-lives
//         of 1 to 200 steps against 1 - 2^(-1/steps), and what the learner's r does to a particle
//         off the grid's velocity through pic_flip::picFlipBlend, step by step
// When a result is wrong, the report also says which common mistake it matches, if any.
#include <algorithm>
#include <cmath>
#include <random>

#include "check.h"
#include "pic_flip_cpu.h"

namespace sf::exercises {
namespace {

using advection::Vec2;
using cpu::Grid;
using pic_flip::Integrator;

// The velocity check/move_check.frag answers a read beyond the walls with.
constexpr float kOutsideU = 23.0f, kOutsideV = -17.0f;  // domain/s: far from any cell's velocity

// The same function on every texel of the inputs, as one grid per component.
using PerParticle = std::function<Vec2(int i, int j)>;
std::pair<Grid, Grid> tabulate(int nx, int ny, const PerParticle& f) {
  Grid x(ny, nx), y(ny, nx);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 v = f(i, j);
      x(j, i) = v.x;
      y(j, i) = v.y;
    }
  return {x, y};
}

// One case per component: the learner's grid against the twin's, and for a failure the first of
// the mistakes (each a function of the particle) that gives the learner's answer.
CheckResult compareParticles(const std::string& what, const Components& got, const std::pair<Grid, Grid>& expected,
                             const std::vector<std::pair<std::string, PerParticle>>& mistakes, float tolerance) {
  CheckResult all{true, ""};
  const char* component[] = {"x", "y"};
  for (int c = 0; c < 2; ++c) {
    const Grid& want = c == 0 ? expected.first : expected.second;
    std::vector<Mistake> named;
    for (const auto& [words, f] : mistakes)
      named.push_back({words, [&, f = f](const Grid&) {
                         const auto t = tabulate(int(want.cols()), int(want.rows()), f);
                         return c == 0 ? t.first : t.second;
                       }});
    append(all, judge(what + ", " + component[c] + " component", got[size_t(c)], want, tolerance, named));
  }
  return all;
}

// ---- 05.1 the blend -------------------------------------------------------------------------

constexpr int kBlendW = 32, kBlendH = 12;

struct BlendInputs {
  Grid up[2], oldGrid[2], newGrid[2], r;
};

// Velocities in [-3, 3] domain/s, the particle's own unlike the grid's (a particle that agreed
// with the grid would hide FLIP and PIC from each other), and a PIC share per row: pure FLIP, pure
// PIC, the paper's 0.05, a half, two others, and random shares in the rest.
BlendInputs blendInputs() {
  std::mt19937 rng(505);
  std::uniform_real_distribution<float> speed(-3.0f, 3.0f), unit(0.0f, 1.0f);
  BlendInputs in;
  for (auto* g : {&in.up[0], &in.up[1], &in.oldGrid[0], &in.oldGrid[1], &in.newGrid[0], &in.newGrid[1]})
    *g = Grid(kBlendH, kBlendW);
  in.r = Grid(kBlendH, kBlendW);
  const float rows[] = {0.0f, 1.0f, 0.05f, 0.5f, 0.25f, 0.9f};
  for (int j = 0; j < kBlendH; ++j)
    for (int i = 0; i < kBlendW; ++i) {
      for (int c = 0; c < 2; ++c) {
        in.up[c](j, i) = speed(rng);
        in.oldGrid[c](j, i) = speed(rng);
        in.newGrid[c](j, i) = speed(rng);
      }
      in.r(j, i) = j < 6 ? rows[j] : unit(rng);
    }
  return in;
}

// [listing check-blend]
CheckResult checkBlend(const gl::ShaderLibrary& shaders) {
  const gl::Program pass = gl::Program::fullscreen(withCheckPasses(shaders, "05_pic_flip_liquid"), "blend_check.frag");
  const BlendInputs in = blendInputs();
  const Components out = Draw(pass)
                             .input("u_particle", {&in.up[0], &in.up[1], &in.oldGrid[0], &in.oldGrid[1]})
                             .input("u_grid", {&in.newGrid[0], &in.newGrid[1], &in.r})
                             .read(kBlendW, kBlendH, 2);

  // The particle (i, j)'s inputs, and the blend of them that each mistake makes.
  auto at = [&in](int i, int j, Vec2& up, Vec2& o, Vec2& n, float& r) {
    up = {in.up[0](j, i), in.up[1](j, i)};
    o = {in.oldGrid[0](j, i), in.oldGrid[1](j, i)};
    n = {in.newGrid[0](j, i), in.newGrid[1](j, i)};
    r = in.r(j, i);
  };
  auto made = [&at](std::function<Vec2(Vec2, Vec2, Vec2, float)> f) -> PerParticle {
    return [&at, f](int i, int j) {
      Vec2 up, o, n;
      float r;
      at(i, j, up, o, n, r);
      return f(up, o, n, r);
    };
  };
  auto mixOf = [](Vec2 pic, Vec2 flip, float r) { return Vec2{r * pic.x + (1.0f - r) * flip.x, r * pic.y + (1.0f - r) * flip.y}; };
  const auto expected = tabulate(kBlendW, kBlendH, made(pic_flip::picFlipBlend));
  const std::vector<std::pair<std::string, PerParticle>> mistakes = {
      {"every particle keeps its own velocity: the grid's forces (gravity, pressure) never reach it.\n"
       "      Blend the grid's new velocity (PIC) with the particle's own changed by the grid's change (FLIP).",
       made([](Vec2 up, Vec2, Vec2, float) { return up; })},
      {"every particle takes the grid's new velocity whatever r is: that is pure PIC (r = 1), which\n"
       "      smooths the motion away. The PIC share r must weigh it against FLIP.",
       made([](Vec2, Vec2, Vec2 n, float) { return n; })},
      {"r is ignored and the answer is pure FLIP, u_p + (u^{n+1} - u^n): weigh it by (1 - r) and add\n"
       "      r times the grid's new velocity.",
       made([](Vec2 up, Vec2 o, Vec2 n, float) { return Vec2{up.x + (n.x - o.x), up.y + (n.y - o.y)}; })},
      {"the shares are exchanged: r weighs FLIP and (1 - r) PIC. r is the PIC share (r = 1: pure PIC).",
       made([&mixOf](Vec2 up, Vec2 o, Vec2 n, float r) { return mixOf({up.x + (n.x - o.x), up.y + (n.y - o.y)}, n, r); })},
      {"FLIP subtracts the grid's change instead of adding it: u_p - du with du = u^n - u^{n+1} is\n"
       "      u_p + (newGrid - oldGrid), the particle gains what the grid gained.",
       made([&mixOf](Vec2 up, Vec2 o, Vec2 n, float r) { return mixOf(n, {up.x - (n.x - o.x), up.y - (n.y - o.y)}, r); })},
      {"FLIP adds the grid's new velocity, not its change: the particle gains u^{n+1}, where it must gain\n"
       "      only u^{n+1} - u^n, what the forces did this step.",
       made([&mixOf](Vec2 up, Vec2, Vec2 n, float r) { return mixOf(n, {up.x + n.x, up.y + n.y}, r); })},
      {"PIC takes the grid's old velocity (the splat's, before the forces): PIC is the grid's new one.",
       made([&mixOf](Vec2 up, Vec2 o, Vec2 n, float r) { return mixOf(o, {up.x + (n.x - o.x), up.y + (n.y - o.y)}, r); })},
  };
  // Three float operations a component on either side (the GPU may fuse a multiply and an add):
  // within a few ulps of values below 10, ~1e-6. The mistakes differ by 0.05 or more almost
  // everywhere (the smallest share but pure PIC and FLIP is 0.05, the velocities ~1).
  return compareParticles("the blend of 384 particles, r from 0 to 1", out, expected, mistakes, 1e-5f);
}
// [/listing]

// ---- 05.2 the move --------------------------------------------------------------------------

constexpr int kCells = 32, kMoveW = 24, kMoveH = 16;
constexpr float kMoveDt = 0.02f;  // s: up to ~3 cells a step near the walls, 0.8 of it outward

// A velocity on 32^2 cell centres that turns (w = 6 /s), spreads outward from the centre (s = 5
// /s, so that particles near every wall are pushed through it) and shears (a ripple in u along y):
// RK2's midpoint sees a velocity other than the start's everywhere.
advection::Velocity moveVelocity() {
  advection::Velocity u{Grid(kCells, kCells), Grid(kCells, kCells)};
  const double pi = 3.14159265358979323846;
  for (int j = 0; j < kCells; ++j)
    for (int i = 0; i < kCells; ++i) {
      const double x = (i + 0.5) / kCells - 0.5, y = (j + 0.5) / kCells - 0.5;
      u.u(j, i) = float(-6.0 * y + 5.0 * x + 0.8 * std::sin(6.0 * pi * y));
      u.v(j, i) = float(6.0 * x + 5.0 * y);
    }
  return u;
}

// 384 starting positions: half anywhere in the box, half within two cells of a wall (a quarter of
// those on the wall's gap itself, as clamped particles sit), and the four corners.
std::pair<Grid, Grid> movePositions() {
  std::mt19937 rng(52);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const float gap = pic_flip::kWallGap / float(kCells);
  Grid x(kMoveH, kMoveW), y(kMoveH, kMoveW);
  for (int j = 0; j < kMoveH; ++j)
    for (int i = 0; i < kMoveW; ++i) {
      float a = gap + (1.0f - 2.0f * gap) * unit(rng), b = gap + (1.0f - 2.0f * gap) * unit(rng);
      if (j >= kMoveH / 2) {
        const float depth = (i % 4 == 0) ? gap : gap + 2.0f / kCells * unit(rng);
        switch (i % 4 + (j % 2) * 4) {
          case 0: case 4: a = depth; break;
          case 1: case 5: a = 1.0f - depth; break;
          case 2: case 6: b = depth; break;
          default: b = 1.0f - depth; break;
        }
      }
      x(j, i) = a;
      y(j, i) = b;
    }
  const float corner[2] = {gap, 1.0f - gap};
  for (int k = 0; k < 4; ++k) x(0, k) = corner[k % 2], y(0, k) = corner[k / 2];
  return {x, y};
}

// The learner's sampler as the check's pass sees it (check/move_check.frag): the twin's
// bilinear read in the box, the marker velocity outside it.
Vec2 probedVelocity(const advection::Velocity& u, Vec2 x) {
  const Vec2 p = {x.x * float(kCells), x.y * float(kCells)};
  if (p.x < 0 || p.y < 0 || p.x > float(kCells) || p.y > float(kCells)) return {kOutsideU, kOutsideV};
  return {advection::sampleBilinear(u.u, p), advection::sampleBilinear(u.v, p)};
}
Vec2 clampWith(Vec2 x, float gap) { return {std::clamp(x.x, gap, 1.0f - gap), std::clamp(x.y, gap, 1.0f - gap)}; }
Vec2 step(Vec2 x, Vec2 v, float h) { return {x.x + h * v.x, x.y + h * v.y}; }

// How a wrong move goes, as the parts it gets wrong.
struct MoveVariant {
  bool rk2 = true, clampMid = true, clampEnd = true;
  float gap = pic_flip::kWallGap / float(kCells);
  bool endFromMid = false;  // the whole step taken from the midpoint
};
Vec2 moveAs(const MoveVariant& m, const advection::Velocity& u, Vec2 x) {
  auto keep = [&m](Vec2 p, bool on) { return on ? clampWith(p, m.gap) : p; };
  if (!m.rk2) return keep(step(x, probedVelocity(u, x), kMoveDt), m.clampEnd);
  const Vec2 mid = keep(step(x, probedVelocity(u, x), 0.5f * kMoveDt), m.clampMid);
  return keep(step(m.endFromMid ? mid : x, probedVelocity(u, mid), kMoveDt), m.clampEnd);
}

CheckResult checkMoveWith(const gl::Program& pass, Integrator integrator) {
  const advection::Velocity u = moveVelocity();
  const auto [px, py] = movePositions();
  const Components out = Draw(pass)
                             .input("u_velocity", {&u.u, &u.v})
                             .input("u_positions", {&px, &py})
                             .set("u_dt", kMoveDt)
                             .set("u_cells", float(kCells))
                             .set("u_integrator", integrator == Integrator::RK2 ? 0 : 1)
                             .read(kMoveW, kMoveH, 2);

  auto from = [&, px = px, py = py](std::function<Vec2(Vec2)> f) -> PerParticle {
    return [f, px, py](int i, int j) { return f({px(j, i), py(j, i)}); };
  };
  auto as = [&](MoveVariant m) { return from([m, &u](Vec2 x) { return moveAs(m, u, x); }); };
  const auto expected = tabulate(kMoveW, kMoveH, from([&u, integrator](Vec2 x) { return pic_flip::moveParticle(x, u, kMoveDt, kCells, integrator); }));
  const bool rk2 = integrator == Integrator::RK2;
  MoveVariant euler, noClamp, noMidClamp, noEndClamp, noGap, domainGap, fromMid;
  euler.rk2 = false;
  noClamp.rk2 = rk2, noClamp.clampMid = noClamp.clampEnd = false;
  noMidClamp.clampMid = false;
  noEndClamp.rk2 = rk2, noEndClamp.clampEnd = false;
  noGap.rk2 = rk2, noGap.gap = 0.0f;
  domainGap.rk2 = rk2, domainGap.gap = pic_flip::kWallGap;
  fromMid.endFromMid = true;
  std::vector<std::pair<std::string, PerParticle>> mistakes = {
      {"the particles do not move: x + dt u, at least, and kept in the box.", from([](Vec2 x) { return x; })}};
  if (rk2) {
    mistakes.push_back({"one Euler step, x + dt u(x), for integrator 0: the midpoint rule takes half a step, reads the\n"
                        "      velocity there, and takes the whole step from x with that velocity.", as(euler)});
    mistakes.push_back({"the midpoint is not clamped into the box: the second stage read the velocity at a point beyond a\n"
                        "      wall, where the grid has none (this check's grid answers there with a velocity no cell\n"
                        "      holds). Clamp the midpoint as well as the end.", as(noMidClamp)});
    mistakes.push_back({"the whole step is taken from the midpoint: x_mid + dt u(x_mid) goes a step and a half. Step from\n"
                        "      x with the midpoint's velocity.", as(fromMid)});
  } else {
    MoveVariant midpointRule;
    mistakes.push_back({"integrator 1 runs the midpoint rule: it is one Euler step, x + dt u(x), clamped.", as(midpointRule)});
  }
  mistakes.push_back({"nothing is clamped: particles near a wall end beyond it. Clamp every position the step computes\n"
                      "      into the box, WALL_GAP cells from the walls.", as(noClamp)});
  mistakes.push_back({"the end of the step is not clamped: particles pushed through a wall end beyond it.", as(noEndClamp)});
  mistakes.push_back({"the clamp keeps positions in [0, 1], on the walls: keep them WALL_GAP cells inside, WALL_GAP / cells\n"
                      "      in domain units.", as(noGap)});
  mistakes.push_back({"the gap is WALL_GAP in domain units: WALL_GAP is in cells, WALL_GAP / cells in domain units.", as(domainGap)});
  // Positions below 1, a few float operations and four bilinear reads: within a few ulps,
  // ~1e-6 (the GPU may fuse a multiply and an add). Euler and RK2 differ by ~0.005 here, the
  // clamps by the particle's whole overshoot, the gap by 0.0003 (a hundredth of a cell).
  const float tolerance = 2e-6f;
  return compareParticles(std::string("384 particles moved by ") + (rk2 ? "rk2 (integrator 0)" : "euler (integrator 1)") +
                              " for 0.02 s on 32x32",
                          out, expected, mistakes, tolerance);
}

// [listing check-move]
CheckResult checkMove(const gl::ShaderLibrary& shaders) {
  // The move #includes chapter 01's advect.glsl for its sampler: 05.2 must not fail because 01.1
  // is not solved yet, so that one is the course's.
  const WithReferenceFiles isolated(shaders, {"01_advection/advect.glsl"});
  const gl::Program pass = gl::Program::fullscreen(withCheckPasses(isolated.library(), "05_pic_flip_liquid"), "move_check.frag",
                                                   {{"WALL_GAP", std::to_string(pic_flip::kWallGap)},
                                                    {"OUTSIDE_U", std::to_string(kOutsideU)},
                                                    {"OUTSIDE_V", std::to_string(kOutsideV)}});
  CheckResult all = checkMoveWith(pass, Integrator::RK2);
  append(all, checkMoveWith(pass, Integrator::Euler));
  return all;
}
// [/listing]

// ---- 05.3 the PIC share for a half-life ----------------------------------------------------

// A particle 1 m/s off the grid's velocity (both falling: the grid gains g dt every step) through
// `steps` blends of the chapter's CPU twin with share r: how far off it is at the end.
float differenceAfter(float r, int steps) {
  const float gain = -9.81f * 0.01f;  // g dt, the same for the grid and, through FLIP, the particle
  Vec2 grid{0.3f, -0.2f}, particle{grid.x + 0.6f, grid.y + 0.8f};
  for (int n = 0; n < steps; ++n) {
    const Vec2 before = grid;
    grid.y += gain;
    particle = pic_flip::picFlipBlend(particle, before, grid, r);
  }
  return std::hypot(particle.x - grid.x, particle.y - grid.y);
}

// [listing check-pic-share]
CheckResult checkPicShare(const gl::ShaderLibrary& shaders) {
  const gl::Program pass = gl::Program::fullscreen(withCheckPasses(shaders, "05_pic_flip_liquid"), "pic_share_check.frag");
  const std::vector<float> halfLives{1, 2, 5, 14, 40, 200};
  const std::vector<float> got = evaluateAt(pass, halfLives);
  const double ln2 = std::log(2.0);
  const std::vector<FormulaMistake> mistakes = {
      {"the paper's r = 0.05 whatever the half-life: that share halves the noise in about 13.5 steps only.",
       [](double) { return 0.05; }},
      {"ln 2 / steps: the small-r approximation. Each step keeps the share 1 - r of the difference, so\n"
       "      after n steps (1 - r)^n of it is left: solve (1 - r)^n = 1/2 exactly.",
       [=](double n) { return ln2 / n; }},
      {"half the difference shared out evenly over the steps: each step removes a share of what is left,\n"
       "      not a fixed amount, so the difference falls geometrically: (1 - r)^n = 1/2.",
       [](double n) { return 0.5 / n; }},
      {"1 / steps: the whole difference shared out over the steps. Each step keeps 1 - r of what is left.",
       [](double n) { return 1.0 / n; }},
      {"that is 1 - r, the FLIP share: the share of the difference each step keeps. r is the rest.",
       [](double n) { return std::pow(0.5, 1.0 / n); }},
      {"the exponent upside down: 1 - (1/2)^steps. (1 - r)^steps = 1/2 gives 1 - r = (1/2)^(1/steps).",
       [](double n) { return 1.0 - std::pow(0.5, n); }},
      {"the difference falls to 1/e in that many steps, not to 1/2.", [](double n) { return 1.0 - std::exp(-1.0 / n); }},
  };
  // pow or exp2 and a subtraction in fp32: for 200 steps r ~ 3e-3 is 1 - 0.9965, which loses
  // about 5 bits, ~2e-5 relative. 1e-4; the nearest mistake (ln 2 / steps) is 1.7e-3 off at 200.
  CheckResult r = judgeFormula("picShareForHalfLife", halfLives, got,
                               [](double n) { return 1.0 - std::pow(0.5, 1.0 / n); }, 1e-4, mistakes);
  // What the learner's shares do, through the chapter's own blend: 0.5 left each time, if right.
  r.report += measuredItems(
      "measured through pic_flip::picFlipBlend, a particle 1 m/s off a falling grid's velocity, what is\n"
      "      left of that 1 m/s after the steps with your r (0.5 asked each time):",
      halfLives, got, [](float share) { return share >= 0.0f && share <= 1.0f; },
      [](float steps, float share) { return format("%g steps %.3f", steps, differenceAfter(share, int(steps))); });
  return r;
}
// [/listing]

const bool registered = registerCheck("pic-flip-blend", checkBlend) && registerCheck("rk2-move-clamp", checkMove) &&
                        registerCheck("pic-share", checkPicShare);

}  // namespace
}  // namespace sf::exercises
