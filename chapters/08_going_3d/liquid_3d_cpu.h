// Chapter 08's 3D liquid on the CPU: the twin of every pass of liquid_3d (liquid_3d.h) that is
// its own, written as plainly as the math in the shaders' float arithmetic and order, plus the
// scene's liquid and jets. The splat's twin is splat_3d_cpu.h, the blend's transfer_3d.h, the
// obstacles' obstacles_3d_cpu.h.
//
// Units and places: splat_3d_cpu.h's (the unit cube, n^3 cells, positions in domain units, y up,
// gravity along -y). Density: every particle has mass m = the cells^3 of liquid it stands for
// (seedLiquid3d), so the splat rho = m sum W3 of the liquid as seeded is 1, and k is a squared
// speed as in chapter 05 (c = sqrt(k gamma / rho0) with eos, sqrt(k rho) with the paper's form).
//
// The step (Liquid3D::buildStep, liquid_3d.cpp), numbered as below: 1. splat and normalise
// (splat_3d_cpu.h), 2. forces with the walls (applyForces3d), 3. obstacle boundary
// (obstacles_3d_cpu.h), 4. blend (transfer_3d.h), 5. move (move3d), 6. push out, 7. emit.
// step3d runs them all, for the GPU-against-CPU test of whole steps.
#pragma once

#include <cstdint>
#include <vector>

#include "app/scene.h"
#include "obstacles_3d_cpu.h"
#include "pic_flip_cpu.h"  // chapter 05: Forces, Pressure, Integrator, kWallGap, soundSpeed
#include "splat_3d_cpu.h"
#include "transfer_3d.h"

namespace going3d {

using pic_flip::Forces;
using pic_flip::Integrator;
using pic_flip::Pressure;

// The share of the kernel W3 around every cell centre that falls outside the unit cube, chapter
// 05's wallFraction in 3D: the midpoint rule on a lattice of kWallLattice3^3 points per cell
// fixed to the grid, so that one table of weights serves every cell and inside + outside = 1
// exactly for the quadrature; the inside sum over the box of cells within the cube is read from
// the table's summed volume. 0 for a cell farther than l from every wall.
constexpr int kWallLattice3 = 4;
Volume wallFraction3d(int n, Kernel kernel, float radius);
// rho_walls = rho0 x wallFraction3d.
Volume wallDensity3d(int n, Kernel kernel, float radius, float rho0);
// rest_density = initial: the mean of rho + rho_walls over the cells at 0.9 of its largest value
// or more (chapter 05's restDensityOf); 1 with nothing splatted.
float restDensity3d(const Volume& density, const Volume& walls);

// 2. u^{n+1} from the splat's grid (the "forces" pass): rho_t = rho + rho_walls + rho_obstacle
// (empty volumes for none), read clamped beyond the walls (chapter 05's mirror, one cell deep),
//   paper  a = -k grad(rho_t)       eos  a = -grad(P(rho_t)) / max(rho_t, rho0)
// by central differences over two cells, u^{n+1} = u^n + dt (a + (0, -gravity, 0)) in every
// cell; then chapter 02's walls in 3D: the normal component zero in the edge cells of each face.
Velocity3d applyForces3d(const Grid3d& grid, const Volume& walls, const Volume& obstacle, const Forces& forces, float dt, float dx);

// 5. One particle through u^{n+1} for dt: the midpoint rule or one Euler step, clamped after each
// stage into the box less chapter 05's kWallGap cells. The velocity is not changed (the blend's).
Vec3 moveParticle3d(Vec3 x, const Velocity3d& u, float dt, int n, Integrator integrator);
void move3d(Points& positions, const Velocity3d& u, float dt, int n, Integrator integrator);

// The mouse's push (chapter 05's in 3D, seen along z as the picture is): the particles within
// `radius` of the brush (bx, by) in x and y, at any depth, move by share (dx, dy, 0) and take
// share of the brush's velocity (dx, dy, 0) / dt, share = (1 - q)^2, q = d^2 / radius^2 (at most 1).
void brushPush3d(Points& positions, Points& velocities, float bx, float by, float dx, float dy, float radius, float dt, int n);

// The liquid a scene seeds ([[liquid]]): a box (x0, y0, z0, x1, y1, z1) or a ball (x, y, z,
// radius), with a velocity (u, v, w).
struct LiquidRegion3 {
  bool ball = false;
  float x0 = 0, y0 = 0, z0 = 0, x1 = 1, y1 = 0.3f, z1 = 1;  // box
  float x = 0.5f, y = 0.5f, z = 0.5f, radius = 0.2f;         // ball
  float u = 0, v = 0, w = 0;
  double volume() const;
  bool contains(float px, float py, float pz) const;
};
// About `count` particles on a cubic lattice of spacing s = (V / count)^(1/3) (V the regions'
// volume), each box's lattice fitted to its sides (a whole number of spacings an axis), jittered
// by +-kSeedJitter3 s from `seed`; mass the cells^3 each stands for, V n^3 / (particles seeded).
constexpr float kSeedJitter3 = 0.1f;
struct Seeding3 {
  Points positions, velocities;
  float mass = 1;
};
Seeding3 seedLiquid3d(const std::vector<LiquidRegion3>& regions, int n, int count, std::uint64_t seed);

// A jet's inflow ([[emitter]]): a disc of `radius` at (x, y, z) facing its velocity (u, v, w)
// (not zero), pouring `rate` particles a second. Each step an emitter owes rate dt; the whole
// ones are placed uniformly on the disc, spread along the velocity over the distance a step
// carries them, with its velocity; the fraction carries over. splitmix64 on `rng` (a seed
// reproduces a pour, as chapter 05's emit).
struct JetEmitter3 {
  float x = 0.1f, y = 0.6f, z = 0.5f, radius = 0.06f;
  float u = 1.5f, v = 0, w = 0;
  float rate = 20000;
};
struct Emission3 {
  Points positions, velocities;
  bool full = false;
};
Emission3 emit3d(const std::vector<JetEmitter3>& emitters, std::vector<double>& owed, double dt, size_t room, std::uint64_t& rng);
// The mass a jet's particles stand for when no liquid is seeded: the cells^3 the first emitter's
// flux pours a second over its rate, pi r^2 |u| n^3 / rate.
float jetMass(const JetEmitter3& e, int n);

// The density the acoustic limit takes c at: the largest rho + rho_walls over the cells the
// splat reaches (rho > 0), plus rho0 where obstacles run (rho_obstacle is at most rho0 within a
// splat radius of their surface, where the liquid can be; chapter 05's acousticDensity).
double acousticDensity3d(const Volume& density, const Volume& walls, double obstacleShare);

// One whole step as the GPU runs it (the splat's direct sum for either method), for the tests.
struct StepOptions3 {
  Kernel kernel = Kernel::Exponential;
  float radius = 3, mass = 1;
  Forces forces;
  float r = 0.5f;
  Integrator integrator = Integrator::RK2;
  float dt = 1e-3f;
  const Obstacles3* obstacles = nullptr;  // with the obstacles effect: its shapes at time `time` + dt
  double time = 0;
  float rho0 = 1;
};
struct StepResult3 {
  Grid3d before;     // the splat's grid (u^n)
  Velocity3d after;  // u^{n+1}, walls and obstacle boundary applied
};
StepResult3 step3d(Points& positions, Points& velocities, const Volume& walls, const StepOptions3& options, int n);

}  // namespace going3d
