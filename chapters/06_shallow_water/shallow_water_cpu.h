// Chapter 06's CPU twins: one step of the shallow-water solver (the paper's §3.5, eq. 5 and 6) as
// plain loops on Eigen arrays, in the same float arithmetic and order as the GPU passes
// (shaders/06_shallow_water/), for both of its variants (particles and eulerian), plus the
// mesh's normals and a 1D reference solver with the exact dam breaks the tests and the book
// measure against.
//
// Units and places: chapter 04's (splatting_cpu.h) and chapter 05's (pic_flip_cpu.h). The domain
// is the unit square seen from above (the book: 1 m across), n x n cells of dx = 1/n, grids
// indexed g(j, i); heights h (water depth) and the ground b = h_ground in domain units; g in
// domain/s^2, acting along the vertical, which is not one of the grid's axes: in the plane it
// appears only through the surface s = h + b. Velocities in domain/s, depth-averaged.
//
// The particles (variant `particles`, the paper's): each particle carries the height of the water
// column it was seeded in, h_p, which never changes: a particle is a fixed volume of water,
// V_p = h_p A (A = the seeding lattice's cell, 1 / particles_across^2). The grid's height is the
// splat of those volumes, chapter 04's density with a mass per particle,
//   h_i = sum_p m h_p W(r_ip, l),   m = pic_flip::liquidMass(kernel, l, ppc),
// ppc = dx^2 / A = (particles_across / n)^2 the particles a cell (0.63 for 203 on 256^2),
// so a uniform fill of height H splats H: eq. (5) with nothing integrated, and why the height
// never diffuses (the paper: the divergence term is not applied to the particles).
//
// One step runs the passes in the order of ShallowWater::buildStep (shallow_water.cpp), for
// either variant; the functions below are its passes' twins. The eulerian variant reads the
// height as chapter 02's gas reads its density (its advection and continuity, no density clamp,
// then h = max(h, 0) where a cell dries).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "pic_flip_cpu.h"  // chapter 05: picFlipBlend, moveParticle, wallFraction, liquidMass (and 01, 02, 04)
#include "ground.h"
#include "shapes.h"        // chapter 01: the scene's [[shape]]s

namespace shallow_water {

using advection::Vec2;
using advection::Velocity;
using sf::cpu::Grid;
using sf::cpu::Points;
using splatting::GridState;
using splatting::Kernel;

// In the order of the `solver` parameter's choices.
enum class Variant { Particles, Eulerian };

// 1 / (1 - wallFraction) in every cell (chapter 05's wallFraction): a liquid of uniform height
// that fills a wall's neighbourhood splats h_raw = h (1 - wallFraction) there, so h_raw times this
// gives h back. (Chapter 05 adds rho0 wallFraction instead: its liquid has one rest density; here
// the height varies, and the walls must mirror what is there.)
Grid wallCorrection(int n, Kernel kernel, float radius);

// [listing height-force-cpu]
// The grid's new velocity from the height: u^{n+1} = u^n + dt (-g grad(h + b) + f) in every cell,
// central differences over two cells, h + b mirrored beyond the walls (chapter 02's mirror).
// Walls not applied (the walls pass does that).
Velocity heightForces(const Velocity& u, const Grid& h, const Grid& ground, float g, Vec2 force, float dt, float dx);
// [/listing]

// The force effect's pass (force.frag): u + dt f in every cell, f the user's force (the step's
// forces pass gives heightForces f = 0, and this adds it after, as the GPU's two passes do).
Velocity userForce(const Velocity& u, Vec2 force, float dt);

struct StepOptions {
  Variant variant = Variant::Particles;
  Kernel kernel = Kernel::Exponential;
  float radius = 3;           // l, cells
  float mass = 1;             // pic_flip::liquidMass(kernel, radius, ppc): the splat's m (particles only)
  float gravity = 9.81f;      // g, domain/s^2
  Vec2 force = {0, 0};        // f, domain/s^2
  float r = 0.05f;            // the PIC share (particles only)
  pic_flip::Integrator integrator = pic_flip::Integrator::RK2;
  bool wallCorrection = true; // particles only
  // eulerian only: chapter 02's choices
  density_pressure::VelocityScheme velocityScheme = density_pressure::VelocityScheme::SemiLagrangian;
  bool limiter = true;
  density_pressure::Continuity continuity = density_pressure::Continuity::Conservative;
  float dt = 1e-3f;
};

// The particles: positions, velocities (N x 2) and their heights h_p (N x 1).
struct ParticleState {
  Points positions, velocities, heights;
};
struct StepResult {
  GridState before;  // the splat's grid (u^n; density = h_raw)
  Grid height;       // h as the forces saw it (h_raw x the wall correction)
  Velocity after;    // u^{n+1}, walls applied
};
// One step of the particles variant, as the GPU runs it (rasterizer-equivalent splat).
StepResult stepParticles(ParticleState& particles, const Grid& ground, const Grid& correction, const StepOptions& o, int n);

// The eulerian variant's state and step (h, u on the grid; ground b).
struct GridWater {
  Grid h;
  Velocity u;
};
void stepEulerian(GridWater& water, const Grid& ground, const StepOptions& o);

// The gravity wave's CFL limit dx / (max|u| + sqrt(g max h)) (c = sqrt(g h) is the speed of a
// small wave on water of depth h), with the flow's own speed added, as a wave rides it; the step
// is safety times this. +infinity when nothing can move (no water, no speed).
double timeStepLimit(double dx, double gravity, double maxHeight, double maxSpeed);

// ---- the initial water -----------------------------------------------------------------------

// The scene's water: the still-water level ([water] level: the surface h + b of a lake, 0 = none)
// and chapter 01's [[shape]]s, each adding its `value` of height where it is (so a box with
// value 0.2 is a dam's column of 0.2). h0(x) = max(level - b(x), 0) + sum of the shapes at x.
struct Water {
  double level = 0;
  std::vector<advection::Shape> shapes;
};
// Throws sf::app::UsageError at the line: level < 0, a shape's value < 0 ("a negative initial
// height"), a shape reaching outside the box.
Water readWater(const sf::app::Scene& scene);
double initialHeight(const Water& water, const Ground& ground, double x, double y);
Grid initialHeightGrid(const Water& water, const Ground& ground, int n);

// The particles for that water: one jittered particle in every cell of an m x m lattice
// (m = particles_across; chapter 04's seedParticles on that lattice) whose initial height is above
// zero, carrying h_p = the initial height at its position, velocity zero. More than `limit`
// particles is a UsageError naming the count.
ParticleState seedWater(const Water& water, const Ground& ground, int particlesAcross, std::uint64_t seed, size_t limit);

// ---- the mesh ----------------------------------------------------------------------------------

// [listing mesh-normal-cpu]
// The unit normal of the surface z = heightScale s(x, y) at cell (i, j): (-dz/dx, -dz/dy, 1)
// normalised, central differences over two cells, s mirrored beyond the walls.
Eigen::Vector3f meshNormal(const Grid& surface, int i, int j, float dx, float heightScale);
// [/listing]

// The look's display-only smoothing of the depth h (look_smooth.frag): a separable Gaussian,
// sigma = radius / 2 cells, cut at `radius` cells, normalised over what it keeps, along x then
// along y, the edge cell repeated beyond the walls. radius 0: h as it is. The solver never reads it.
Grid displaySmoothing(const Grid& h, int radius);

// ---- what the tests and the book measure ---------------------------------------------------

double volume(const Grid& h, float dx);                      // sum h dx^2
double particleVolume(const Points& heights, int particlesAcross);  // sum h_p / m^2
// 1/2 sum h |u|^2 dx^2 and 1/2 g sum (h + b)^2 - b^2 dx^2 over the grid (energy per density).
double kineticEnergy(const Grid& h, const Velocity& u, float dx);
double potentialEnergy(const Grid& h, const Grid& ground, float gravity, float dx);
// The largest |(h + b) - level| over the cells wetter than `wet`: how far a lake is from flat.
double surfaceDeviation(const Grid& h, const Grid& ground, double level, double wet);
// The dry-bed front along x: the largest cell centre x whose row-averaged height exceeds `wet`.
double frontX(const Grid& h, double wet);

// ---- the 1D reference: exact dam breaks and a finite-volume solver -----------------------------

struct State1D {
  double h = 0, u = 0;
};
// Ritter (1892): still water h0 for x < x0, dry beyond, released at t = 0 (validation.md).
State1D ritter(double x, double t, double h0, double x0, double g);
// Stoker (1957): the wet bed, h_left for x < x0, h_right > 0 beyond: a rarefaction upstream, a
// bore downstream; the middle state from the shock conditions, solved by Newton's method.
State1D stoker(double x, double t, double hLeft, double hRight, double x0, double g);

// A 1D finite-volume solver of the shallow-water equations on [0, 1] with closed walls: HLL fluxes,
// the hydrostatic reconstruction over the ground (Audusse et al. 2004, well balanced, dry cells
// allowed), forward Euler at cfl x dx / max(|u| + sqrt(g h)). An answer that does not share the
// 2D solver's method, to compare it with where no closed form exists.
struct Profile1D {
  std::vector<double> h, u;  // cell-centred, cells of 1 / h.size()
};
Profile1D solve1D(Profile1D initial, const std::vector<double>& ground, double g, double tEnd, double cfl = 0.4);

}  // namespace shallow_water
