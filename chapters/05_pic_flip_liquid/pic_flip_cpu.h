// Chapter 05's CPU twins: one whole step of the PIC/FLIP liquid (the paper's §3.4) as plain
// loops on Eigen arrays, in the same float arithmetic and order as the GPU passes
// (shaders/05_pic_flip_liquid/), plus what the tests and the book measure (energies, the
// dam-break front).
//
// Units and places: chapter 04's (splatting_cpu.h). The domain is the unit square (the book:
// 1 m across), n x n cells of dx = 1/n, cell (i, j) centred at ((i + 0.5) dx, (j + 0.5) dx), grids
// indexed g(j, i); positions in domain units, velocities in domain/s, gravity in domain/s^2
// pointing down (-y). Chapter 02's walls: the four sides of the box, closed, free slip, read by
// the mirror rule (density_pressure_cpu.h).
//
// Density units. The splat's mass is chosen so that a region filled uniformly with the seeding's
// particles_per_cell has density 1: m = 1 / (ppc l^2 kernelIntegral(kernel)) (liquidMass). The
// stiffness k is then a squared speed: the paper's pressure has the sound speed c = sqrt(k rho).
//
// One step runs the passes in the order of PicFlip::buildStep (pic_flip.cpp); the functions
// below are numbered in it: 1. splat (chapter 04's, with its normalise), 2. forces, 3. walls,
// 4. jacobi (the projection effect), 5. blend, 6. move, then the emitters' new particles.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "advection_cpu.h"         // chapter 01: Grid, Velocity, Vec2, sampleBilinear
#include "density_pressure_cpu.h"  // chapter 02: EquationOfState, pressureOf, walls, projectJacobi, timeStepLimits
#include "splatting_cpu.h"         // chapter 04: Kernel, splatDirect, normalise, seedParticles, Points

namespace pic_flip {

using advection::Velocity;
using sf::cpu::Grid;
using sf::cpu::Points;
using splatting::GridState;
using splatting::Kernel;

// In the order of the parameters' choices.
enum class Pressure { Paper, EquationOfState };  // `pressure`: paper | eos
enum class Integrator { RK2, Euler };            // `integrator`: rk2 | euler

// How close to a wall a particle may come, in cells: every stage of the move clamps its position
// into [kWallGap dx, 1 - kWallGap dx] on both axes, so a particle never sits on or beyond a wall
// (where its splat would lose half its disk and a bilinear sample would read past the grid).
constexpr float kWallGap = 0.01f;

// m for a uniform fill of `perCell` particles a cell to splat density 1 (the units above).
// perCell need not be whole: chapter 06 seeds (particles_across / n)^2 a cell.
float liquidMass(Kernel kernel, float radius, double perCell);

// The fraction of the kernel's weight around cell (i, j)'s centre that falls outside the unit
// square, for every cell: the share of a uniformly filled neighbourhood the walls cut away.
// Midpoint quadrature on an 8 x 8 lattice per cell, over the cells within `radius` of a wall;
// 0 for a cell farther than radius cells from every wall.
Grid wallFraction(int n, Kernel kernel, float radius);
// rho_walls = rho0 x wallFraction: a liquid at rest density that fills a wall's neighbourhood
// splats rho + rho_walls = rho0 there, as it does far from the walls.
Grid wallDensity(int n, Kernel kernel, float radius, float rho0);

// The rest density measured from a splat (rest_density = initial): the mean of rho + rho_walls
// over the cells where it is at least 0.9 of its largest value: the liquid's interior. (Half the
// largest would count the cells under the surface, which the kernel reaches only in part: rho0
// would come out low, and the liquid would start squeezed above its rest density.)
// 1 (a uniform fill's density in these units) when nothing is splatted yet (a scene that pours).
float restDensityOf(const Grid& density, const Grid& wallDensity);

struct Forces {
  Pressure pressure = Pressure::Paper;  // (the chapter's parameter defaults to eos: pic_flip.cpp says why)
  float k = 200;         // paper: (domain/s)^2 per unit density; eos: the EOS's k
  float gravity = 9.81f; // domain/s^2, downward
  density_pressure::EquationOfState eos;  // eos only: k (= k above), rho0, gamma, clamp
};

// 2. and 3.: u^{n+1} from the splat's grid, walls applied (the "forces" and "walls" passes).
// rho_t = rho + rho_walls (the density the walls stand in for), then in every cell
//   pressure = paper:  a = -k grad(rho_t)                       (the paper's form)
//   pressure = eos:    a = -grad(P(rho_t)) / max(rho_t, rho0), P chapter 02's pressureOf
// (a cell thinner than rho0 is pushed as one at rest density: forces.frag says why)
// with central differences over two cells, rho_t mirrored beyond the walls, and
// u^{n+1} = u^n + dt (a + (0, -gravity)): empty cells too, where u^n = 0 and u^{n+1} is the fall
// the particles at the surface sample. Then chapter 02's walls: the normal component zero in the
// edge cells.
Velocity applyForces(const GridState& grid, const Grid& wallDensity, const Forces& forces, float dt, float dx);

// [listing blend-cpu]
// 5. The paper's blend of PIC and FLIP for one particle: `up` its velocity, `oldGrid` and
// `newGrid` u^n(x_p) and u^{n+1}(x_p). r = 1 is PIC (the grid's velocity), r = 0 FLIP (the
// particle's own, changed by what the grid's changed).
advection::Vec2 picFlipBlend(advection::Vec2 up, advection::Vec2 oldGrid, advection::Vec2 newGrid, float r);
// [/listing]
// Every particle: velocities updated in place, the grids sampled at the positions.
void blend(const Points& positions, Points& velocities, const Velocity& before, const Velocity& after, float r, int n);

// [listing move-cpu]
// 6. One particle through `u` for dt: the midpoint rule (rk2) or one Euler step, clamped into
// the domain (kWallGap) after each stage. Positions in domain units.
advection::Vec2 moveParticle(advection::Vec2 x, const Velocity& u, float dt, int n, Integrator integrator);
// [/listing]
void move(Points& positions, const Velocity& u, float dt, int n, Integrator integrator);

// A disk the scene pours particles from ([[emitter]]: x, y, radius, u, v, rate in particles per
// second). Each step an emitter owes rate dt particles; the whole ones are placed uniformly in
// its disk (the run's generator) with velocity (u, v), the fraction is carried to the next step.
struct Emitter {
  double x = 0.5, y = 0.9, radius = 0.03, u = 0, v = 0, rate = 2000;
};
// The particles emitters add in one step, at most `room` in all (what the buffer has left):
// `owed` carries each emitter's fraction between steps (resized to one entry per emitter, new
// ones 0). `full` is set when some were due and there was no room for them (those are dropped;
// the program then says when, and stops emitting). `rng` is a splitmix64 state: a seed reproduces.
struct Emission {
  Points positions, velocities;
  bool full = false;
};
Emission emit(const std::vector<Emitter>& emitters, std::vector<double>& owed, double dt, size_t room, std::uint64_t& rng);

// The whole step as the GPU runs it (rasterizer-equivalent splat: splatDirect + normalise), for
// the GPU-against-CPU tests. Emitters are not part of it.
struct StepOptions {
  Kernel kernel = Kernel::Exponential;
  float radius = 3;
  float mass = 1;     // liquidMass(...)
  Forces forces;
  float r = 0.05f;
  Integrator integrator = Integrator::RK2;
  int jacobi = 0;
  float dt = 1e-3f;
};
struct StepResult {
  GridState before;  // the splat's grid (u^n)
  Velocity after;    // u^{n+1}, walls and projection applied
};
StepResult step(Points& positions, Points& velocities, const Grid& wallDensity, const StepOptions& options, int n);

// The step the parameters ask for when timestep = auto: safety x the smallest of chapter 02's
// acoustic limit dx/c (c = soundSpeed below at the densest cell) and advective limit dx/max|u|.
// paper: c = sqrt(k rho); eos: chapter 02's soundSpeedAt.
double soundSpeed(const Forces& forces, double rho);
// The density that c is taken at: the largest rho + rho_walls + rho_extra (chapter 07's
// rho_obstacle) over the cells the liquid's splat reaches (rho > 0), the only cells whose
// pressure moves liquid. Over the whole grid it would see rho_obstacle deep inside an obstacle,
// where it grows without bound and no liquid goes, and dt would shrink with the obstacle's
// depth; where the liquid reaches (a splat radius into it) rho_obstacle is at most rho0.
// walls, extra: empty grids for none. 0 with no liquid.
double acousticDensity(const Grid& density, const Grid& walls, const Grid& extra);

// ---- what the tests and the book measure ----------------------------------------------------

// 1/2 m sum |u_p|^2 and m gravity sum y_p (potential energy above the floor y = 0).
double particleKineticEnergy(const Points& velocities, float mass);
double potentialEnergy(const Points& positions, float mass, float gravity);

// The dam break's surge front, in domain units: the 99th percentile of x over the particles
// lower than `band` (the book uses a / 4: the tongue along the floor, not the spray above it).
// 0 when no particle is that low.
double surgeFront(const Points& positions, double band);

}  // namespace pic_flip
