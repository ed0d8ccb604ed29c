// Chapter 07's obstacles on the CPU: the shapes a scene places as signed distance functions
// (the paper's §3.6), their algebra, the field the solvers read (phi, its gradient, rho_obstacle),
// and the CPU twins of every obstacle pass on the GPU (obstacle_field.h, obstacles.h), written as
// plainly as the math, in float like the shaders.
//
// Conventions. The domain is the unit square, n x n cells of dx = 1/n, cell (i, j) centred at
// ((i + 0.5) dx, (j + 0.5) dx), grids g(j, i) (chapter 01). phi < 0 inside an obstacle, > 0 in
// the fluid, |grad phi| = 1 where phi is an exact distance; the normal n = grad phi / |grad phi|
// points out of the obstacle, into the fluid. The scene's keys: at Kind below.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "advection_cpu.h"  // chapter 01: Grid, Velocity, Vec2, sampleBilinear
#include "app/scene.h"
#include "cpu/grid.h"
#include "cpu/points.h"

namespace obstacles {

using advection::Vec2;
using advection::Velocity;
using sf::cpu::Grid;
using sf::cpu::Points;

// A scene's [[obstacle]] tables (readObstacles below): kind = ...; position (x, y) and rotation
// `angle` in degrees, counter-clockwise, for all but terrain and mask:
//   circle     radius r                         phi = |p - c| - r
//   box        half_width, half_height          exact box distance (Inigo Quilez's form)
//   capsule    length (of the segment), radius  distance to the segment, less r
//   metaballs  balls = [[dx, dy, r], ...] about (x, y), threshold T (default 1):
//              f(p) = sum r_i^2 / |p - c_i|^2, inside where f >= T; phi = (T - f) / |grad f|,
//              a distance estimate exact to first order at the surface (f = T), not beyond it
//              (guards: each |p - c_i|^2 at least 1e-12, |grad f| at least 1e-6)
//   terrain    heights = [h_0 .. h_{m-1}] at x_k = k / (m - 1): the polyline between them; the
//              solid is below it; phi = +-distance to the polyline (exact)
//   mask       image = "file.png" (relative to the scene file): pixels darker than half are
//              solid; the image is sampled at each cell centre (nearest pixel, the image
//              stretched over the unit square, its top row at y = 1); phi at the cell centres by
//              a distance transform (below), between them bilinear. A mask does not move.
// Where no shape is (an empty list), phi = 1e30. Algebra, in the scene's order: `operation =
// "union"` (the default) phi = min(phi, phi_shape); `"subtract"` phi = max(phi, -phi_shape)
// carves the shape out of the obstacles listed before it.
// Each shape's velocity goes with its distance: where the union takes a shape's phi (or the
// subtraction takes -phi_shape), the obstacle velocity there is that shape's.
//
// Motion. `path = "none"` (default) | "linear" | "circular"; `period` (s):
//   linear     travel = [dx, dy]: back and forth between (x, y) and (x, y) + travel at constant
//              speed, there at t = period / 2 and back at t = period (a triangle wave)
//   circular   path_radius R: the shape's reference point goes round the circle of radius R
//              centred at (x, y), starting at angle 0 (x + R, y), counter-clockwise, one turn a period
// `drag = true`: the mouse may drag it (obstacles.cpp). A moving shape translates; it does not turn.
// Its velocity is the derivative of its path (at t), or the drag's motion over the step.
enum class Kind { Circle, Box, Capsule, Metaballs, Terrain, Mask };
const std::vector<std::string>& kindNames();  // "circle", "box", ... in Kind's order
enum class Operation { Union, Subtract };
enum class Path { None, Linear, Circular };

struct Ball {
  float dx = 0, dy = 0, r = 0.05f;  // about the shape's position
};

struct Shape {
  Kind kind = Kind::Circle;
  Operation operation = Operation::Union;
  float x = 0.5f, y = 0.5f;  // the reference point: centre (circle, box, capsule), metaballs' origin
  float angle = 0;           // degrees, counter-clockwise (box, capsule)
  float radius = 0.05f;      // circle, capsule
  float halfWidth = 0.05f, halfHeight = 0.05f;  // box
  float length = 0.1f;       // capsule: its segment, along its axis (x when angle = 0)
  std::vector<Ball> balls;   // metaballs
  float threshold = 1;       // metaballs
  std::vector<float> heights;  // terrain
  Grid mask;                 // mask: 1 solid, 0 fluid, at the n x n cell centres (made by readObstacles)
  Grid maskDistance;         // mask: phi at the cell centres (exactDistance, or the GPU's jump flood)
  Path path = Path::None;
  float travelX = 0, travelY = 0;  // linear
  float pathRadius = 0;            // circular
  float period = 1;                // linear, circular (s, > 0)
  bool drag = false;
  float dragX = 0, dragY = 0;      // how far the mouse has moved it (obstacle_field.h adds to these)
  float dragU = 0, dragV = 0;      // and its velocity from the drag over the last step
};

// Where a shape's reference point is at time t (its path, plus the drag), and its velocity.
Vec2 positionAt(const Shape& s, double t);
Vec2 velocityAt(const Shape& s, double t);

// [listing box-sdf-cpu]
// The exact signed distance of a box of half sizes (hx, hy) centred at the origin, axes aligned,
// and its gradient (a unit vector; inside, the normal of the nearest face). The CPU twin of
// exercise 07.1 (shaders/07_obstacles/box_sdf.glsl, boxDistance).
struct Distance {
  float phi = 0;
  Vec2 gradient{0, 0};
};
Distance boxDistance(Vec2 p, float hx, float hy);
// [/listing]
Distance circleDistance(Vec2 p, float r);
Distance capsuleDistance(Vec2 p, float length, float r);  // segment from (-length/2, 0) to (length/2, 0)
Distance metaballDistance(Vec2 p, const std::vector<Ball>& balls, float threshold);
Distance terrainDistance(Vec2 p, const std::vector<float>& heights);
// One shape at time t, in domain coordinates: its position and rotation applied (the gradient
// rotated back); a mask samples maskDistance bilinearly and its gradient by centred differences.
Distance shapeDistance(const Shape& s, Vec2 p, double t);

// The obstacles of a scene, in order: phi by the algebra above, its gradient analytic (the chosen
// shape's gradient) and the obstacle velocity at p (the chosen shape's).
struct Sample {
  Distance d;
  Vec2 velocity{0, 0};
};
Sample sampleObstacles(const std::vector<Shape>& shapes, Vec2 p, double t);

// ---- the scene ------------------------------------------------------------------------------

// [[obstacle]] tables (the keys at Kind above; unknown keys fail at their line). Bad input is an
// sf::app::UsageError (exit 2) at the file:line:column of the table or key: an unknown kind
// (listing the known ones), a radius, size, length, period or threshold <= 0, a ball's r <= 0,
// terrain with fewer than 2 heights, a mask whose image is missing or not a PNG (naming the
// path tried), a mask with a path or drag, more than one mask, more shapes, balls or heights than
// the GPU's arrays hold (below). `n`: the grid the masks are sampled on (their maskDistance is
// the exact transform). An empty scene has no obstacles.
// The most shapes a scene may have (the uniform arrays of shaders/07_obstacles/obstacles.glsl),
// and metaballs' balls and terrain's heights in all.
constexpr int kMaxShapes = 8;
constexpr int kMaxBalls = 16;
constexpr int kMaxHeights = 64;
std::vector<Shape> readObstacles(const sf::app::Scene& scene, int n);
// A UsageError when every cell centre of the n x n grid is inside an obstacle at t = 0:
// "the obstacles cover the whole domain: ...".
void checkNotCovering(const std::vector<Shape>& shapes, int n);

// ---- the obstacle field (obstacle_field.h is the GPU's) --------------------------------------

enum class GradientMode { Analytic, FiniteDifference };  // the `obstacle_gradient` parameter
// rho_obstacle from phi, for the liquid: rho0 (l dx - phi) / (2 l dx) where positive: half the
// rest density at the surface, the whole of it a splat radius l (cells) inside, and on growing
// deeper, so its gradient pushes out everywhere inside. A linear stand-in for the share of the
// splat's disk that the obstacle cuts away (chapter 05's rho_walls for a straight wall).
float obstacleDensity(float phi, float rho0, float radiusCells, float dx);

// At every cell centre at time t: phi, grad phi (Analytic: sampleObstacles's; FiniteDifference:
// centred differences of phi over two cells, one-sided at the domain's edge cells), the
// obstacle's velocity, rho_obstacle (obstacleDensity with rho0, radiusCells).
struct Field {
  Grid phi, gradX, gradY, density;
  Velocity velocity;
};
Field obstacleField(const std::vector<Shape>& shapes, int n, double t, GradientMode mode, float rho0, float radiusCells);

// ---- the mask's distance transform ------------------------------------------------------------

// The exact transform: phi at each cell centre, from the distance between cell centres of
// different kinds: for a fluid cell, the distance to the nearest solid cell's centre less half a
// cell; for a solid one, minus (the distance to the nearest fluid cell's centre less half a
// cell). In domain units (dx = 1 / mask.cols()); a mask of one kind only: +-2 everywhere
// (farther than anything in the unit square). Brute force over the boundary cells (an
// independent answer for the jump flood).
Grid exactDistance(const Grid& mask);
// The jump flood (Rong & Tan 2006) exactly as the GPU runs it: each cell keeps the nearest seed
// of either kind it has seen; rounds of the steps jumpFloodSteps(n) look at the 8 cells that far
// away (and the cell itself), keep the nearest seed of each kind (obstacles_cpu.cpp says the
// order and the seeds' encoding); then phi as exactDistance computes it from
// the seeds found. Not always the nearest seed (a few cells may be off by a fraction of a cell).
Grid jumpFloodDistance(const Grid& mask);
// The rounds' steps on an n-cell grid: n/2, then halving rounded up, down to 1 (n = 64: 32, 16,
// 8, 4, 2, 1; n = 48: 24, 12, 6, 3, 2, 1, where halving down would skip 2), then 2 and 1 again
// (Rong & Tan's "JFA+2": two more rounds mend most cells the first missed; twin_test.cpp's
// TwinTransform.JumpFloodHasTheSignEverywhereAndIsNearlyExact holds what is left).
std::vector<int> jumpFloodSteps(int n);

// ---- the boundary passes' twins -----------------------------------------------------------------

// [listing boundary-velocity-cpu]
// The Neumann condition at a moving wall: u with its normal component relative to the obstacle
// removed, (u - u_o) . n = 0, the tangential part kept (free slip). `normal` is a unit vector.
// The CPU twin of exercise 07.2 (shaders/07_obstacles/boundary_velocity.glsl).
Vec2 boundaryVelocity(Vec2 u, Vec2 obstacleVelocity, Vec2 normal);
// [/listing]

// Which cells a boundary pass treats: inside (phi < 0), the band (0 <= phi < dx: the fluid cells
// whose centre is within a cell of the surface), the rest untouched.
// Smoke (chapter 03's state (u, v, rho, 0)): inside, (u_o, rho0); in the band, u by
// boundaryVelocity with n = grad phi / |grad phi| (|grad phi| > 0, else u kept), rho kept.
void smokeBoundary(Velocity& u, Grid& rho, const Field& field, float rho0);
// Liquid (chapter 05's u^{n+1}): inside u_o, in the band boundaryVelocity; as smokeBoundary but
// no density.
void liquidBoundary(Velocity& u, const Field& field);

// The particles' safety net, after their move: a particle with phi(x) < margin (phi from
// sampleObstacles at time t: exact for the analytic shapes) moves along n to phi = margin, up to
// kPushIterations Newton steps x += (margin - phi) n (one is exact for a true distance; near a
// metaball's centre, at d from it, the estimate is about -d/2, so a step takes the particle only
// from d to 1.5 d: one at a hundredth of a radius needs about a dozen), and its velocity's inward part relative to the obstacle is removed
// ((u - u_o) . n < 0 -> u -= ((u - u_o) . n) n). Returns how many particles it moved.
// margin = kPushMargin cells. Positions stay inside the domain (chapter 05's kWallGap).
constexpr float kPushMargin = 0.05f;  // cells
constexpr int kPushIterations = 16;
int pushOut(Points& positions, Points& velocities, const std::vector<Shape>& shapes, double t, int n);

// Particles whose centre is inside an obstacle (phi < 0 by sampleObstacles at t): what the tests
// count (zero after every step).
int particlesInside(const Points& positions, const std::vector<Shape>& shapes, double t);

}  // namespace obstacles
