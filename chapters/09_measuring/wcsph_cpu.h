// Chapter 09's CPU twin: the WCSPH step written out plainly in Eigen, with its own cell list
// (a counting sort, as the GPU's passes do it), for the tests and the book. Every function here
// is what one pass of wcsph.cpp does on the GPU (shaders/09_measuring/), in the same order and
// the same float arithmetic where it matters (the cell a particle falls in).
//
// Units: the domain is the unit square, 1 m across; positions in m, velocities in m/s, density
// in kg/m^3 (a 2D density: mass per area times a unit depth), pressure in Pa (per unit depth).
//
// The kernel is Wendland's C2 with its 2D normalisation, W(r, h) = 7 / (4 pi h^2) (1 - q/2)^4
// (2q + 1), q = r / h, support 2h. The neighbour grid's cells are at least 2h wide, so a
// particle's neighbours all lie in the 3 x 3 cells around its own.
//
//   a_i = - sum_j m (P_i / rho_i^2 + P_j / rho_j^2 + Pi_ij) grad W_ij + g + (walls)
//
// with Monaghan's artificial viscosity Pi_ij, Tait's P = B ((rho / rho0)^gamma - 1) clamped at 0,
// and the symplectic Euler step v += dt a, x += dt v.
#pragma once

#include <vector>

#include "cpu/points.h"

namespace measuring {

using Points = sf::cpu::Points;

// Water's rest density (and the DirectX sample's), kg/m^3.
constexpr float kRho0 = 1000.0f;

// The kernel and dW/dr (2D Wendland C2, support 2h); both 0 from r = 2h on.
float kernelW(float r, float h);
float kernelDW(float r, float h);

// The neighbour grid: `across` cells of 1 / across each way over the unit box; a particle outside
// the box is binned into the nearest edge cell (clamped), which keeps every pair closer than a
// cell in neighbouring cells.
struct CellGrid {
  int across = 1;
  int cells() const { return across * across; }
};
// The grid for support 2h: as many cells as fit, each at least 2h wide.
CellGrid cellGridFor(float h);
// The cell index (y * across + x) of a position, in float arithmetic as the count pass has it.
int cellOf(const CellGrid& grid, float x, float y);

// The counting sort, pass by pass: count (each particle's cell, and its rank among the particles
// counted into that cell before it), the exclusive prefix sum of the counts (start, cells + 1
// entries, start[cells] = N), and the scatter (sorted[start[cell] + rank] = particle).
struct CellLists {
  std::vector<int> cellOfParticle, rank, counts, start, sorted;
  // The particles of `cell`: sorted[start[cell]] .. sorted[start[cell + 1] - 1].
};
CellLists countingSort(const Points& positions, const CellGrid& grid);

// What a step needs to know, from the parameters and the scene (wcsph.cpp's constants()).
struct Constants {
  float spacing = 0.01f;  // the particles' lattice spacing dp, m
  float h = 0.013f;       // smoothing length, m (support 2h)
  float mass = 0.1f;      // rho0 dp^2, kg per unit depth
  float rho0 = kRho0;
  float c0 = 10;          // sound speed at rest density, m/s
  int gamma = 7;          // Tait's exponent
  float alpha = 0.1f;     // Monaghan's artificial viscosity
  float gravity = 9.81f;  // downward, m/s^2
  bool walls = true;      // the box's four walls push (wallAcceleration)
  float wallPush = 0;     // the walls' largest push, m/s^2, at a particle on the wall
  float cfl = 0.4f;       // dt <= cfl h / (c0 + max|v|)
  float dtMax = 1;        // and at most this, s
  float B() const { return rho0 * c0 * c0 / float(gamma); }  // B = rho0 c0^2 / gamma
};

// Tait's P = B ((rho / rho0)^gamma - 1), at least 0 (the surface's thin liquid does not pull).
float pressure(float rho, const Constants& k);
// The walls' push on a particle at (x, y): within dp / 2 of a wall, wallPush (1 - d / (dp / 2))
// away from it, for each wall (none when walls is off).
void wallAcceleration(float x, float y, const Constants& k, float* ax, float* ay);

// The pressure part of a pair's force, P_i / rho_i^2 + P_j / rho_j^2 (pressure_term.glsl's twin),
// and the type of a function in its place (exercise 09.2's check passes the mistakes it names).
float pressureTerm(float pressureI, float rhoI, float pressureJ, float rhoJ);
using PressureTerm = float (*)(float pressureI, float rhoI, float pressureJ, float rhoJ);

// Summation density rho_i = sum_j m W(|x_i - x_j|, h), j over the 3 x 3 cells (i included).
Eigen::VectorXf density(const Points& x, const CellLists& lists, const CellGrid& grid, const Constants& k);
// The accelerations (N x 2): pressure, artificial viscosity, gravity, walls.
Points accelerations(const Points& x, const Points& v, const Eigen::VectorXf& rho, const CellLists& lists, const CellGrid& grid,
                     const Constants& k, PressureTerm term = pressureTerm);

// dt = min(cfl h / (c0 + max|v|), 0.25 sqrt(h / max|a|), dtMax): the CFL and force limits.
double chooseDt(double maxSpeed, double maxAcceleration, const Constants& k);
double maxNorm(const Points& p);

// The state a step carries, and one step in the GPU's order: dt from v and a of the last step,
// the sort, density, forces, and v += dt a, x += dt v (a position past a wall is put on it and
// its velocity into the wall dropped). Returns the dt taken.
struct State {
  Points x, v, a;  // N x 2 each; a: the last step's accelerations (zero at first)
  Eigen::VectorXf rho;
};
double step(State& s, const Constants& k);

// The mass that gives an infinite square lattice of spacing dp a summation density of exactly
// rho0: rho0 / sum_ij W(dp |(i, j)|, h), near rho0 dp^2 (the sum is the kernel's integral by the
// midpoint rule), so that the liquid as seeded is at rest and feels no pressure.
float latticeMass(float rho0, float spacing, float h);

// The lattice a scene's box is seeded with: points (i + 1/2) dp, (j + 1/2) dp of the unit box
// that lie in [x0, x1] x [y0, y1].
Points latticeIn(float x0, float y0, float x1, float y1, float spacing);

}  // namespace measuring
