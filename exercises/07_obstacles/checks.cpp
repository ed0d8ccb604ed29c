// Chapter 07's checks, each running the learner's function at every texel of inputs the check
// uploads (the passes in check/, a fragment a case), against the CPU twins of
// chapters/07_obstacles/obstacles_cpu.h:
//   07.1  boxDistance() (box_sdf.glsl): phi and its gradient at points inside, beside the faces,
//         beyond the corners and far out of a wide box and a tall one, against obstacles::boxDistance
//   07.2  boundaryVelocity() (boundary_velocity.glsl): the fluid's velocity at a wall for random
//         velocities and normals, beside a moving obstacle and a still one, against
//         obstacles::boundaryVelocity
//   07.3  stiffnessToStop() (stopping_stiffness.glsl) for five speeds against (v^2 + 2 g l dx) / rho0,
//         and how deep a drop goes with the learner's k, measured through obstacles::obstacleDensity
// No box is square and no point sits on an axis or where two faces are equally near, so that
// neither the axes nor a tie can hide a mistake. When a result is wrong, the report also says
// which common mistake it matches, if any.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "check.h"
#include "obstacles_cpu.h"

namespace sf::exercises {
namespace {

using cpu::Grid;
using obstacles::Vec2;

// The learner's result, every component made finite (NaN and infinities as 1e30), compared so.
Components finiteEach(Components got) {
  for (Grid& c : got) c = finite(c);
  return got;
}

// ---- 07.1 the box's distance ----------------------------------------------------------------

// Points around a box of half sizes (hx, hy): a jittered grid reaching well beyond the box on
// every side, so that it holds points inside, beside each face, beyond each corner. A point too
// near an axis (whose quadrant a rounding could flip) or where two faces are nearly equally near
// (the inside gradient jumps there from one face's normal to the other's) is moved off it.
struct Points {
  Grid x, y;
};
Points pointsAround(float hx, float hy, int nx, int ny, unsigned seed) {
  const Grid jitterX = noiseGrid(nx, ny, seed), jitterY = noiseGrid(nx, ny, seed + 1);
  const float reachX = hx + 0.15f, reachY = hy + 0.12f;
  Points p{Grid(ny, nx), Grid(ny, nx)};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      float x = -reachX + 2 * reachX * (i + jitterX(j, i)) / nx, y = -reachY + 2 * reachY * (j + jitterY(j, i)) / ny;
      if (std::abs(x) < 2e-3f) x += 5e-3f;
      if (std::abs(y) < 2e-3f) y += 5e-3f;
      const float qx = std::abs(x) - hx, qy = std::abs(y) - hy;
      if (qx < 0 && qy < 0 && std::abs(qx - qy) < 2e-3f) x *= (std::abs(x) + 5e-3f) / std::abs(x);
      p.x(j, i) = x, p.y(j, i) = y;
    }
  return p;
}

// What a box distance gives at every point, made by `at` (phi and gradient at one point).
Components eachPoint(const Points& p, const std::function<obstacles::Distance(Vec2)>& at) {
  Components c{Grid(p.x.rows(), p.x.cols()), Grid(p.x.rows(), p.x.cols()), Grid(p.x.rows(), p.x.cols())};
  for (Eigen::Index k = 0; k < p.x.size(); ++k) {
    const obstacles::Distance d = at({p.x.data()[k], p.y.data()[k]});
    c[0].data()[k] = d.phi, c[1].data()[k] = d.gradient.x, c[2].data()[k] = d.gradient.y;
  }
  return c;
}

// The pieces a box distance is made of, at p: q per axis (how far beyond each face), the
// quadrant's signs, and the nearest face inside.
struct BoxParts {
  float qx, qy, sx, sy;
  bool outside() const { return qx > 0 || qy > 0; }
  bool xFaceNearer() const { return qx > qy; }
};
BoxParts partsAt(Vec2 p, float hx, float hy) {
  return {std::abs(p.x) - hx, std::abs(p.y) - hy, p.x < 0 ? -1.0f : 1.0f, p.y < 0 ? -1.0f : 1.0f};
}

CheckResult checkBoxOn(const gl::Program& pass, const std::string& name, float hx, float hy, unsigned seed) {
  const Points p = pointsAround(hx, hy, 48, 40, seed);
  Components got = Draw(pass).input("u_points", {&p.x, &p.y}).set("u_half_size", hx, hy).read(48, 40, 4);
  got.pop_back();  // (phi, gradient, 0)

  const Components expected = eachPoint(p, [=](Vec2 q) { return obstacles::boxDistance(q, hx, hy); });
  // Each mistake as the learner would make it, from the same pieces.
  auto as = [&](std::function<obstacles::Distance(const BoxParts&, Vec2)> wrong) {
    return [=, &p]() { return eachPoint(p, [=](Vec2 q) { return wrong(partsAt(q, hx, hy), q); }); };
  };
  const auto right = [=](Vec2 q) { return obstacles::boxDistance(q, hx, hy); };
  const std::vector<int> phiOnly{0}, gradientOnly{1, 2};
  const std::vector<ComponentMistake> mistakes = {
      {"every point is 1 away with no gradient: the box is nowhere. Measure how far p is beyond each face first.",
       as([](const BoxParts&, Vec2) { return obstacles::Distance{1, {0, 0}}; }), {}},
      {"phi is 0 inside: that is the distance from p to the box's nearest point, which inside is p itself.\n"
       "      Inside, phi is minus the distance to the nearest face, and the solvers need it to tell how deep a cell is.",
       as([](const BoxParts& b, Vec2) { return obstacles::Distance{std::hypot(std::max(b.qx, 0.0f), std::max(b.qy, 0.0f)), {0, 0}}; }),
       phiOnly},
      {"phi is positive inside: inside is where phi < 0. The nearest face is -max(q.x, q.y) away, and phi is\n"
       "      minus that distance.",
       as([=](const BoxParts&, Vec2 q) { return obstacles::Distance{std::abs(right(q).phi), {0, 0}}; }), phiOnly},
      {"inside, phi measures to the farther face (min(q.x, q.y)): the nearest face is the one q is largest for.",
       as([=](const BoxParts& b, Vec2 q) { return obstacles::Distance{b.outside() ? right(q).phi : std::min(b.qx, b.qy), {0, 0}}; }),
       phiOnly},
      {"beyond a corner phi is max(q.x, q.y), the distance along one axis only (the Chebyshev distance): there\n"
       "      the nearest point of the box is the corner, |max(q, 0)| away, farther than either axis says.",
       as([=](const BoxParts& b, Vec2 q) {
         return obstacles::Distance{b.outside() ? std::max(b.qx, b.qy) : right(q).phi, {0, 0}};
       }),
       phiOnly},
      {"the half sizes are swapped: halfSize.x is the box's half width, along x.",
       as([=](const BoxParts&, Vec2 q) { return obstacles::boxDistance(q, hy, hx); }), {}},
      {"the gradient outside is not normalised: max(q, 0) (with p's signs) points the right way, but it is\n"
       "      phi long, not 1. Divide it by phi.",
       as([=](const BoxParts& b, Vec2 q) {
         return b.outside() ? obstacles::Distance{0, {b.sx * std::max(b.qx, 0.0f), b.sy * std::max(b.qy, 0.0f)}} : right(q);
       }),
       gradientOnly},
      {"beyond a corner the gradient is (+-1, +-1): not a unit vector, and not the direction from the corner to p.\n"
       "      There the nearest point of the box is the corner itself.",
       as([=](const BoxParts& b, Vec2 q) {
         return b.outside() ? obstacles::Distance{0, {b.qx > 0 ? b.sx : 0.0f, b.qy > 0 ? b.sy : 0.0f}} : right(q);
       }),
       gradientOnly},
      {"beyond a corner the gradient is a face's normal: there the nearest point of the box is the corner, and\n"
       "      the gradient points from the corner to p (normalised).",
       as([=](const BoxParts& b, Vec2 q) {
         return b.qx > 0 && b.qy > 0 ? obstacles::Distance{0, b.qx > b.qy ? Vec2{b.sx, 0} : Vec2{0, b.sy}} : right(q);
       }),
       gradientOnly},
      {"the gradient inside points into the box: it is the nearest face's outward normal, as phi grows towards the face.",
       as([=](const BoxParts& b, Vec2 q) {
         const obstacles::Distance d = right(q);
         return b.outside() ? d : obstacles::Distance{0, {-d.gradient.x, -d.gradient.y}};
       }),
       gradientOnly},
      {"the gradient forgets p's quadrant: it always points to +x and +y. Give each axis the sign of p's coordinate.",
       as([=](const BoxParts&, Vec2 q) {
         const obstacles::Distance d = right(q);
         return obstacles::Distance{0, {std::abs(d.gradient.x), std::abs(d.gradient.y)}};
       }),
       gradientOnly},
  };
  // Both sides compute abs, a subtraction, a max and a length in fp32 (the GPU may fuse or take
  // an approximate square root): a few ulps of values up to about 0.5. 1e-5; every mistake is
  // off by 1e-2 or more (phi) or by a unit vector's worth (the gradient) in its region.
  return judgeComponents("the box distance " + name, {"phi", "gradient x", "gradient y"}, finiteEach(got), expected, 1e-5f,
                         mistakes);
}

// [listing check-box-sdf]
CheckResult checkBoxDistance(const gl::ShaderLibrary& shaders) {
  const gl::Program pass = gl::Program::fullscreen(withCheckPasses(shaders, "07_obstacles"), "box_sdf_check.frag");
  // A wide box and a tall one, so that neither half size can stand in for the other.
  return combine({checkBoxOn(pass, "of a wide box, half sizes 0.23 x 0.11", 0.23f, 0.11f, 71),
                  checkBoxOn(pass, "of a tall box, half sizes 0.07 x 0.19", 0.07f, 0.19f, 72)});
}
// [/listing]

// ---- 07.2 the boundary velocity -------------------------------------------------------------

// Random cases: the fluid's velocity u and the obstacle's (domain/s, both up to 1 in each
// component, every case unlike its neighbours), and unit normals in every direction.
struct Cases {
  Grid u, v, obstacleU, obstacleV, normalX, normalY;
};
Cases randomCases(int nx, int ny, unsigned seed, bool obstacleMoves) {
  auto uniform = [&](unsigned s) { return (2.0f * noiseGrid(nx, ny, s) - 1.0f).eval(); };
  const Grid angle = 6.2831853f * noiseGrid(nx, ny, seed + 4);
  const Grid still = Grid::Zero(ny, nx);
  return {uniform(seed), uniform(seed + 1), obstacleMoves ? Grid(0.8f * uniform(seed + 2)) : still,
          obstacleMoves ? Grid(0.8f * uniform(seed + 3)) : still, angle.cos(), angle.sin()};
}

CheckResult checkWallOn(const gl::Program& pass, const std::string& name, const Cases& c) {
  const Components got = Draw(pass)
                             .input("u_velocities", {&c.u, &c.v, &c.obstacleU, &c.obstacleV})
                             .input("u_normals", {&c.normalX, &c.normalY})
                             .read(int(c.u.cols()), int(c.u.rows()), 2);

  // What a boundary condition gives for every case, made by `at` (u, u_o, n -> the new u).
  auto each = [&c](std::function<Vec2(Vec2, Vec2, Vec2)> at) {
    return [at, &c]() {
      Components r{Grid(c.u.rows(), c.u.cols()), Grid(c.u.rows(), c.u.cols())};
      for (Eigen::Index k = 0; k < c.u.size(); ++k) {
        const Vec2 w = at({c.u.data()[k], c.v.data()[k]}, {c.obstacleU.data()[k], c.obstacleV.data()[k]},
                          {c.normalX.data()[k], c.normalY.data()[k]});
        r[0].data()[k] = w.x, r[1].data()[k] = w.y;
      }
      return r;
    };
  };
  auto dot = [](Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; };
  // u less k times the normal part of (u - base) along `along`.
  auto minus = [dot](Vec2 u, Vec2 base, Vec2 along, float k) {
    const float part = dot({u.x - base.x, u.y - base.y}, along);
    return Vec2{u.x - k * part * along.x, u.y - k * part * along.y};
  };
  const Components expected = each(obstacles::boundaryVelocity)();
  const std::vector<ComponentMistake> mistakes = {
      {"the fluid keeps its velocity: it flows into the obstacle as if it were not there. Remove the part of\n"
       "      its velocity, relative to the obstacle, that crosses the wall.",
       each([](Vec2 u, Vec2, Vec2) { return u; }), {}},
      {"the fluid takes the obstacle's velocity: that is a wall the fluid sticks to (no slip). The condition only\n"
       "      forbids crossing the wall: the fluid keeps sliding along it.",
       each([](Vec2, Vec2 uo, Vec2) { return uo; }), {}},
      {"the normal velocity is zeroed, not the normal velocity relative to the obstacle: a moving wall must push\n"
       "      the fluid ahead of it and draw it behind. Zero (u - obstacleVelocity) . normal.",
       each([minus](Vec2 u, Vec2, Vec2 n) { return minus(u, {0, 0}, n, 1); }), {}},
      {"the tangential part is gone: what is left is the obstacle's normal velocity alone. The wall does not\n"
       "      hold the fluid back along it: keep u's part along the surface.",
       each([dot](Vec2, Vec2 uo, Vec2 n) { return Vec2{dot(uo, n) * n.x, dot(uo, n) * n.y}; }), {}},
      {"the normal part has the wrong sign: it is doubled instead of removed. Subtract it.",
       each([minus](Vec2 u, Vec2 uo, Vec2 n) { return minus(u, uo, n, -1); }), {}},
      {"the answer is the velocity relative to the obstacle: add the obstacle's velocity back, the fluid's\n"
       "      velocity is asked for in the domain's frame.",
       each([minus](Vec2 u, Vec2 uo, Vec2 n) {
         const Vec2 w = minus(u, uo, n, 1);
         return Vec2{w.x - uo.x, w.y - uo.y};
       }), {}},
      {"only fluid approaching the wall is corrected: fluid leaving it keeps its velocity. The condition is an\n"
       "      equality, (u - obstacleVelocity) . normal = 0: the fluid beside a wall neither enters nor leaves it.",
       each([minus, dot](Vec2 u, Vec2 uo, Vec2 n) { return dot({u.x - uo.x, u.y - uo.y}, n) < 0 ? minus(u, uo, n, 1) : u; }), {}},
      {"the part along the surface is removed instead of the part across it: normal is perpendicular to the\n"
       "      surface, so the part to remove is the one along normal.",
       each([minus](Vec2 u, Vec2 uo, Vec2 n) { return minus(u, uo, {-n.y, n.x}, 1); }), {}},
  };
  // A dot product, a multiplication and a subtraction in fp32 on values up to about 2: a few
  // ulps. 1e-5; every mistake is off by 0.1 or more in most cases.
  return judgeComponents("the velocity " + name, {"x component", "y component"}, finiteEach(got), expected, 1e-5f, mistakes);
}

// [listing check-boundary-velocity]
CheckResult checkBoundaryVelocity(const gl::ShaderLibrary& shaders) {
  const gl::Program pass = gl::Program::fullscreen(withCheckPasses(shaders, "07_obstacles"), "boundary_velocity_check.frag");
  // A moving obstacle, where the normal velocity relative to it is not the normal velocity, and a
  // still one, where it is.
  return combine({checkWallOn(pass, "beside a moving obstacle, 40x32 cases", randomCases(40, 32, 81, true)),
                  checkWallOn(pass, "beside a still obstacle, 40x32 cases", randomCases(40, 32, 91, false))});
}
// [/listing]

// ---- 07.3 the stiffness that stops a drop -----------------------------------------------------

// The stub's constants.
constexpr double kRadiusCells = 3.0, kCell = 1.0 / 128.0, kRestDensity = 1.0, kGravity = 9.81;

// A lone drop falling at `speed` onto a flat obstacle, from the top of its density ramp: only
// gravity and -k d(rho_Obstacle)/d(phi) along the normal act, rho_Obstacle the chapter's own
// (obstacles::obstacleDensity), its slope read on the side the drop falls into (the ramp is
// linear, and its kink at the top must not halve the first push). The lowest phi it reaches, in
// cells (0: the surface, < 0: inside), or kThrough when it is still falling kThrough cells deep.
constexpr double kThrough = -50.0;
double deepestPhi(double k, double speed) {
  auto density = [](double phi) { return double(obstacles::obstacleDensity(float(phi), kRestDensity, kRadiusCells, kCell)); };
  const double step = 0.1 * kCell, dt = 1e-6;
  double phi = kRadiusCells * kCell, v = -speed, lowest = phi;
  for (int n = 0; n < 2000000 && v <= 0.0 && lowest > kThrough * kCell; ++n) {
    const double slope = (density(phi) - density(phi - step)) / step;
    v += dt * (-k * slope - kGravity);
    phi += dt * v;
    lowest = std::min(lowest, phi);
  }
  return std::max(lowest / kCell, kThrough);
}

// [listing check-stopping-stiffness]
CheckResult checkStoppingStiffness(const gl::ShaderLibrary& shaders) {
  const gl::Program pass = gl::Program::fullscreen(withCheckPasses(shaders, "07_obstacles"), "stopping_stiffness_check.frag");
  const std::vector<float> speeds{0.25f, 0.5f, 1.0f, 2.0f, 4.0f};
  const std::vector<float> got = evaluateAt(pass, speeds);
  const double ramp = kRadiusCells * kCell;  // l dx: where the ramp begins, outside the surface
  const std::vector<FormulaMistake> mistakes = {
      {"the chapter's default k whatever the speed: a fast drop needs a stiffer push than a slow one.",
       [](double) { return 0.1; }},
      {"gravity left out: it pulls the drop on while the push brakes it, all the way down the ramp.",
       [](double v) { return v * v / kRestDensity; }},
      {"gravity on the wrong side: it pulls the drop into the obstacle, against the push, not with it.",
       [=](double v) { return (v * v - 2 * kGravity * ramp) / kRestDensity; }},
      {"the ramp twice as steep as it is: rho_Obstacle rises by rho0 / 2 from a splat radius outside to the\n"
       "      surface, a slope of rho0 / (2 l dx).",
       [=](double v) { return (v * v + 2 * kGravity * ramp) / (2 * kRestDensity); }},
      {"the drop stopped a splat radius inside, where rho_Obstacle is rho0: the question is the surface.",
       [=](double v) { return (v * v + 4 * kGravity * ramp) / (2 * kRestDensity); }},
      {"the kinetic energy without its 1/2: (k rho0 / (2 l dx) - g) l dx = v^2 / 2.",
       [=](double v) { return (2 * v * v + 2 * kGravity * ramp) / kRestDensity; }},
  };
  // A few multiplications in fp32: ~1e-7 relative. 1e-5; the mistakes are off by 5 % or more.
  CheckResult r = judgeFormula("stiffnessToStop", speeds, got,
                               [=](double v) { return (v * v + 2 * kGravity * ramp) / kRestDensity; }, 1e-5, mistakes);
  r.report += measuredItems(
      "measured, a drop falling through the chapter's rho_Obstacle with your k, the lowest phi it reached\n"
      "      in cells (0 is the surface, below 0 inside the obstacle):",
      speeds, got, [](float k) { return k > 0.0f && k < 1e4f; },
      [](float speed, float k) {
        const double lowest = deepestPhi(k, speed);
        return format("%g domain/s: ", speed) + (lowest <= kThrough ? std::string("never stops") : format("%.2f", lowest));
      });
  return r;
}
// [/listing]

const bool registered = registerCheck("box-distance", checkBoxDistance) &&
                        registerCheck("boundary-velocity", checkBoundaryVelocity) &&
                        registerCheck("stopping-stiffness", checkStoppingStiffness);

}  // namespace
}  // namespace sf::exercises
