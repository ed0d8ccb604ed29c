// Chapter 06's checks, each running the learner's function at every cell of a surface the check
// uploads (the passes in check/, a fragment a cell), against the CPU twins of
// chapters/06_shallow_water/shallow_water_cpu.h:
//   06.1  heightForce() (height_force.glsl): -g grad(s) on a rough surface and on a smooth,
//         tilted one, against shallow_water::heightForces
//   06.2  meshNormal() (mesh_normal.glsl): the unit normal of z = heightScale s on a rough
//         surface and on steep waves, against shallow_water::meshNormal
//   06.3  sloshingPeriod() (sloshing_period.glsl) for four depths against 2 L / sqrt(g h), and
//         the period measured on a linearised basin between two walls
// Every surface slopes up to the walls, so a stencil that does not mirror there shows, and no
// grid is square where the axes could hide each other. When a result is wrong, the report also
// says which common mistake it matches, if any.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "check.h"
#include "shallow_water_cpu.h"

namespace sf::exercises {
namespace {

using shallow_water::Grid;

// ---- the slopes, right and wrong ------------------------------------------------------------

// What a stencil reads beyond a wall, and how it makes a slope of its neighbours.
enum class Beyond { Mirror, Zero, Wrap };
enum class Difference {
  Central,        // (s[i+1] - s[i-1]) / (2 dx): the chapter's
  CentralOverDx,  // (s[i+1] - s[i-1]) / dx: the neighbours are 2 dx apart
  Forward,        // (s[i+1] - s[i]) / dx
  InCells,        // (s[i+1] - s[i-1]) / 2: per cell, not per domain unit
};

float read(const Grid& s, int i, int j, Beyond beyond) {
  const int nx = int(s.cols()), ny = int(s.rows());
  if (beyond == Beyond::Mirror) return density_pressure::scalarAt(s, i, j);
  if (beyond == Beyond::Wrap) return s((j + ny) % ny, (i + nx) % nx);
  return i < 0 || j < 0 || i >= nx || j >= ny ? 0.0f : s(j, i);
}

// ds/dx and ds/dy at every cell, as `difference` and `beyond` make them; `swapped`: the x slope
// taken along y and the y slope along x.
struct Slopes {
  Grid x, y;
};
Slopes slopes(const Grid& s, float dx, Difference difference, Beyond beyond = Beyond::Mirror, bool swapped = false) {
  Slopes d{Grid(s.rows(), s.cols()), Grid(s.rows(), s.cols())};
  auto slope = [&](int i, int j, int di, int dj) {
    const float next = read(s, i + di, j + dj, beyond), here = read(s, i, j, beyond), last = read(s, i - di, j - dj, beyond);
    switch (difference) {
      case Difference::Central: return (next - last) / (2.0f * dx);
      case Difference::CentralOverDx: return (next - last) / dx;
      case Difference::Forward: return (next - here) / dx;
      case Difference::InCells: return (next - last) / 2.0f;
    }
    return 0.0f;
  };
  for (int j = 0; j < int(s.rows()); ++j)
    for (int i = 0; i < int(s.cols()); ++i) {
      d.x(j, i) = swapped ? slope(i, j, 0, 1) : slope(i, j, 1, 0);
      d.y(j, i) = swapped ? slope(i, j, 1, 0) : slope(i, j, 0, 1);
    }
  return d;
}

// The components of a result (the force's x, y; the normal's x, y, z), as its report names them.
// A mistake is recognised in all of them at once (the y component alone of one mistake may look
// like another's).
const std::vector<std::string> kComponents = {"x component", "y component", "z component"};

// Surfaces (s = h + ground, domain units) that slope up to every wall, in nx x ny cells.
// Rough: noise on a tilt, every cell unlike its neighbours, so that every wrong weight shows.
Grid roughSurface(int nx, int ny, unsigned seed, float amplitude) {
  Grid s = amplitude * noiseGrid(nx, ny, seed);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) s(j, i) += 0.3f + 0.15f * (i + 0.5f) / nx - 0.1f * (j + 0.5f) / ny;
  return s;
}
// Smooth: waves on a tilt and a bump, slopes of order one and more once the mesh exaggerates them.
Grid smoothSurface(int nx, int ny) {
  const float pi = 3.14159265358979f;
  Grid s(ny, nx);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const float x = (i + 0.5f) / nx, y = (j + 0.5f) / ny;
      const float r2 = (x - 0.6f) * (x - 0.6f) + (y - 0.35f) * (y - 0.35f);
      s(j, i) = 0.2f + 0.25f * x + 0.1f * y + 0.04f * std::sin(2 * pi * 3 * x) * std::cos(2 * pi * 2 * y) + 0.1f * std::exp(-r2 / 0.02f);
    }
  return s;
}

// ---- 06.1 the height force ------------------------------------------------------------------

CheckResult checkForceOn(const gl::Program& pass, const std::string& name, const Grid& s, float gravity, float dx) {
  const Components got =
      Draw(pass).input("u_surface", {&s}).set("u_gravity", gravity).set("u_dx", dx).read(int(s.cols()), int(s.rows()), 2);

  // The twin's new velocity from rest over one second with no ground and no user's force: the
  // force itself.
  const Grid zero = Grid::Zero(s.rows(), s.cols());
  const advection::Velocity pushed = shallow_water::heightForces({zero, zero}, s, zero, gravity, {0, 0}, 1.0f, dx);
  auto force = [&](float factor, Difference d, Beyond b = Beyond::Mirror, bool swapped = false) {
    return [=, &s]() {
      const Slopes g = slopes(s, dx, d, b, swapped);
      return Components{factor * g.x, factor * g.y};
    };
  };
  const std::vector<ComponentMistake> mistakes = {
      {"no force at all: the water never feels gravity. The force is -g times the slope of the surface.",
       [&]() { return Components{zero, zero}; }},
      {"the wrong sign: the water is pushed up its own slope. Gravity pulls it down: -g grad(s).",
       force(gravity, Difference::Central)},
      {"g is missing: that is -grad(s), the slope alone. Multiply by the gravity g.", force(-1.0f, Difference::Central)},
      {"a one-sided difference (s[i+1] - s[i]) / dx: the chapter's differences are central, over the two\n"
       "      neighbours, which are 2 dx apart.",
       force(-gravity, Difference::Forward)},
      {"(s[i+1] - s[i-1]) / dx: the two neighbours are 2 dx apart, so the force is twice too strong.",
       force(-gravity, Difference::CentralOverDx)},
      {"the slope is per cell, not per domain unit: divide the difference by 2 dx (dx is the cell's size).",
       force(-gravity, Difference::InCells)},
      {"the axes are swapped: the x force comes from the cells north and south, the y force from east and west.",
       force(-gravity, Difference::Central, Beyond::Mirror, true)},
      {"the surface beyond the walls read as 0 (texelFetch outside the texture): read the neighbours with\n"
       "      scalarAt, which mirrors the surface there, so that nothing pushes through a wall.",
       force(-gravity, Difference::Central, Beyond::Zero)},
      {"the grid wraps around at the walls (the far side's surface read beyond a wall): read the neighbours\n"
       "      with scalarAt, which mirrors the surface there.",
       force(-gravity, Difference::Central, Beyond::Wrap)},
  };
  // Both sides do a subtraction, a division and a multiplication in fp32 (the GPU may fuse or
  // divide through a reciprocal): a few ulps of the force's scale. 1e-5 of it; every mistake is
  // off by a tenth of the scale or more in most cells (the wall mistakes in every edge cell).
  const float tolerance = scaledTolerance(pushed.u.abs().max(pushed.v.abs()), 1e-5f);
  return judgeComponents("the force on " + name, kComponents, got, {pushed.u, pushed.v}, tolerance, mistakes);
}

// [listing check-height-force]
CheckResult checkHeightForce(const gl::ShaderLibrary& shaders) {
  const gl::Program pass = gl::Program::fullscreen(withCheckPasses(shaders, "06_shallow_water"), "height_force_check.frag");
  // g and dx other than 1 and than each other's, so that one missing or misplaced shows.
  return combine({checkForceOn(pass, "a rough surface, 48x40, g 9.81", roughSurface(48, 40, 61, 0.05f), 9.81f, 1.0f / 48),
                  checkForceOn(pass, "waves on a tilt, 40x32, g 3.7", smoothSurface(40, 32), 3.7f, 1.0f / 40)});
}
// [/listing]

// ---- 06.2 the mesh normal -------------------------------------------------------------------

// The normal (nx, ny, nz) = (a sx + b, ..., z) made of slopes: each mistake's recipe.
struct NormalRecipe {
  Difference difference = Difference::Central;
  Beyond beyond = Beyond::Mirror;
  bool swapped = false;
  float slopeSign = -1.0f;   // the x and y components' sign: -dz/dx, -dz/dy
  float ySign = 1.0f;        // an extra sign on the y component only
  float z = 1.0f;            // the z component before normalising
  bool scaled = true;        // the slopes times heightScale
  bool normalised = true;
};
Components normalsAs(const NormalRecipe& m, const Grid& s, float dx, float heightScale) {
  const Slopes g = slopes(s, dx, m.difference, m.beyond, m.swapped);
  const float k = m.scaled ? heightScale : 1.0f;
  Components n{Grid(s.rows(), s.cols()), Grid(s.rows(), s.cols()), Grid(s.rows(), s.cols())};
  for (Eigen::Index c = 0; c < s.size(); ++c) {
    Eigen::Vector3f v(m.slopeSign * k * g.x.data()[c], m.ySign * m.slopeSign * k * g.y.data()[c], m.z);
    if (m.normalised) v.normalize();
    for (int a = 0; a < 3; ++a) n[a].data()[c] = v[a];
  }
  return n;
}

CheckResult checkNormalOn(const gl::Program& pass, const std::string& name, const Grid& s, float dx, float heightScale) {
  Components got = Draw(pass)
                       .input("u_surface", {&s})
                       .set("u_dx", dx)
                       .set("u_height_scale", heightScale)
                       .read(int(s.cols()), int(s.rows()), 4);
  got.pop_back();  // (x, y, z, 0)

  Components expected{Grid(s.rows(), s.cols()), Grid(s.rows(), s.cols()), Grid(s.rows(), s.cols())};
  for (int j = 0; j < int(s.rows()); ++j)
    for (int i = 0; i < int(s.cols()); ++i) {
      const Eigen::Vector3f n = shallow_water::meshNormal(s, i, j, dx, heightScale);
      for (int a = 0; a < 3; ++a) expected[a](j, i) = n[a];
    }
  auto as = [&](NormalRecipe m) { return [m, &s, dx, heightScale]() { return normalsAs(m, s, dx, heightScale); }; };
  NormalRecipe notNormalised, uphill, downward, unscaled, scaleOnZ, overDx, inCells, forward, swapped, zeroBeyond, ySign;
  notNormalised.normalised = false;
  uphill.slopeSign = 1.0f;
  downward.slopeSign = 1.0f, downward.z = -1.0f;
  unscaled.scaled = false;
  scaleOnZ.scaled = false, scaleOnZ.z = heightScale;
  overDx.difference = Difference::CentralOverDx;
  inCells.difference = Difference::InCells;
  forward.difference = Difference::Forward;
  swapped.swapped = true;
  zeroBeyond.beyond = Beyond::Zero;
  ySign.ySign = -1.0f;
  const Grid zero = Grid::Zero(s.rows(), s.cols()), one = Grid::Ones(s.rows(), s.cols());
  const std::vector<ComponentMistake> mistakes = {
      {"every normal is (0, 0, 1): the mesh is lit as if it were flat. Tilt the normal by the surface's slopes.",
       [=]() { return Components{zero, zero, one}; }},
      {"the normal is not normalised: (-dz/dx, -dz/dy, 1) is perpendicular to the surface but longer than 1\n"
       "      where it slopes, and the lighting's dot product needs a unit vector.",
       as(notNormalised)},
      {"the normal leans uphill: (dz/dx, dz/dy, 1) is the mirror image of the normal. A surface that rises\n"
       "      to the east faces west: the x component is -dz/dx.",
       as(uphill)},
      {"the normal points down, into the ground (z < 0): the cross product is taken in the wrong order.\n"
       "      The x tangent crossed with the y tangent points up.",
       as(downward)},
      {"heightScale is ignored: the mesh is drawn at z = heightScale s, and its slopes are heightScale times s's.",
       as(unscaled)},
      {"heightScale is the z component: the slopes must be multiplied by it instead (z = heightScale s).",
       as(scaleOnZ)},
      {"(s[i+1] - s[i-1]) / dx: the two neighbours are 2 dx apart, so the slopes are twice too steep.", as(overDx)},
      {"the slopes are per cell, not per domain unit: divide the differences by 2 dx (dx is the cell's size).",
       as(inCells)},
      {"a one-sided difference (s[i+1] - s[i]) / dx: the chapter's differences are central, over the two\n"
       "      neighbours, which are 2 dx apart.",
       as(forward)},
      {"the axes are swapped: the x component comes from the cells north and south.", as(swapped)},
      {"the surface beyond the walls read as 0 (texelFetch outside the texture): read the neighbours with\n"
       "      scalarAt, which mirrors the surface there.",
       as(zeroBeyond)},
      {"the y component has the wrong sign: both slopes enter the same way, (-dz/dx, -dz/dy, 1).", as(ySign)},
  };
  // Components of a unit vector, a handful of fp32 operations and a square root: the GPU's
  // normalize() may go through an approximate inverse square root, a few 1e-6 on real hardware.
  // 2e-5; every mistake but the walls' is off by 1e-2 or more in most cells.
  return judgeComponents("the normals of " + name, kComponents, got, expected, 2e-5f, mistakes);
}

// [listing check-mesh-normal]
CheckResult checkMeshNormal(const gl::ShaderLibrary& shaders) {
  const gl::Program pass = gl::Program::fullscreen(withCheckPasses(shaders, "06_shallow_water"), "mesh_normal_check.frag");
  // heightScale other than 1, slopes from gentle to steep (the normal far from vertical).
  return combine({checkNormalOn(pass, "a rough surface, 48x40, heightScale 0.6", roughSurface(48, 40, 62, 0.03f), 1.0f / 48, 0.6f),
                  checkNormalOn(pass, "steep waves on a tilt, 40x32, heightScale 2.5", smoothSurface(40, 32), 1.0f / 40, 2.5f)});
}
// [/listing]

// ---- 06.3 the sloshing period ----------------------------------------------------------------

// Still water `depth` deep between two walls a box apart, its surface tilted along its slowest
// mode, stepped by the linearised shallow-water equations (h_t = -depth u_x, u_t = -g h_x) on a
// staggered row of cells, the velocity first: the time between the first and the third time the
// water at the west wall passes its rest height, the period of the sloshing.
double measuredPeriod(double depth, double gravity, double box) {
  const int n = 128;
  const double dx = box / n, dt = 0.1 * dx / std::sqrt(gravity * depth);
  std::vector<double> h(n), u(n + 1, 0.0);  // u on the faces, 0 at the two walls
  for (int i = 0; i < n; ++i) h[size_t(i)] = 0.01 * depth * std::cos(3.14159265358979 * (i + 0.5) / n);
  std::vector<double> crossings;
  double last = h[0];
  for (long step = 1; crossings.size() < 3 && step < 200000; ++step) {
    for (int f = 1; f < n; ++f) u[size_t(f)] -= dt * gravity * (h[size_t(f)] - h[size_t(f - 1)]) / dx;
    for (int i = 0; i < n; ++i) h[size_t(i)] -= dt * depth * (u[size_t(i + 1)] - u[size_t(i)]) / dx;
    if ((last > 0) != (h[0] > 0)) crossings.push_back((double(step) - h[0] / (h[0] - last)) * dt);  // between the steps
    last = h[0];
  }
  return crossings.size() == 3 ? crossings[2] - crossings[0] : 0.0;
}

// [listing check-sloshing-period]
CheckResult checkSloshingPeriod(const gl::ShaderLibrary& shaders) {
  const gl::Program pass = gl::Program::fullscreen(withCheckPasses(shaders, "06_shallow_water"), "sloshing_period_check.frag");
  const double g = 9.81, box = 1.0;  // the stub's GRAVITY and BOX
  const std::vector<float> depths{0.01f, 0.05f, 0.1f, 0.4f};
  const std::vector<float> got = evaluateAt(pass, depths);
  auto wave = [=](double h) { return std::sqrt(g * h); };
  const std::vector<FormulaMistake> mistakes = {
      {"the time a wave takes to cross the box once: the sloshing goes to the far wall and back.",
       [=](double h) { return box / wave(h); }},
      {"a quarter wavelength across the box: with a wall at each end the slowest wave has a crest at one\n"
       "      and a trough at the other, half a wavelength across.",
       [=](double h) { return 4 * box / wave(h); }},
      {"2 pi L / c: the period is the wavelength over the speed, and the wavelength is twice the box.",
       [=](double h) { return 2 * 3.14159265358979 * box / wave(h); }},
      {"the square root is missing: a long wave runs at c = sqrt(g h).", [=](double h) { return 2 * box / (g * h); }},
      {"gravity is missing: a long wave runs at c = sqrt(g h), not sqrt(h).", [=](double h) { return 2 * box / std::sqrt(h); }},
      {"the speed over the length, upside down: the period is the wavelength over the speed.",
       [=](double h) { return wave(h) / (2 * box); }},
  };
  // A division and a square root in fp32: ~1e-7 relative. 1e-5; the mistakes are off by factors.
  CheckResult r = judgeFormula("sloshingPeriod", depths, got, [=](double h) { return 2 * box / wave(h); }, 1e-5, mistakes);
  std::string measured;
  for (float h : depths) measured += format("%s depth %g: %.4g s", measured.empty() ? "" : ",", h, measuredPeriod(h, g, box));
  r.report += "\n      measured on a basin of 128 cells between two walls, the linearised equations from the slowest\n"
              "      mode, its period:" + measured;
  return r;
}
// [/listing]

const bool registered = registerCheck("height-force", checkHeightForce) && registerCheck("mesh-normal", checkMeshNormal) &&
                        registerCheck("sloshing-period", checkSloshingPeriod);

}  // namespace
}  // namespace sf::exercises
