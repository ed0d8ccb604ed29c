// Chapter 08's obstacles for the 3D liquid, on the CPU: chapter 07's signed distances
// (obstacles_cpu.h) carried to 3D for the two shapes the paper's liquid has, a terrain height map
// and a spherical stone, with the CPU twin of every obstacle pass on the GPU (obstacles_3d.h,
// shaders/08_going_3d/obstacle3d*.glsl/.frag/.vert), in float like the shaders.
//
// Conventions: positions in domain units (the unit cube, y up), phi < 0 inside, > 0 in the liquid,
// the normal n = grad phi / |grad phi| out of the obstacle. Shapes (a scene's [terrain], [stone]):
//   terrain  y = h(x, z) = base + sum_b height_b exp(-((x - x_b)^2 + (z - z_b)^2) / width_b^2)
//            (a few Gaussian bumps; the solid is below). phi = (y - h) / sqrt(1 + |grad h|^2): the
//            distance to the surface's tangent plane, exact where the terrain is flat and to first
//            order near the surface; gradient (-h_x, 1, -h_z) / sqrt(1 + |grad h|^2).
//   stone    a ball: phi = |p - c(t)| - r, gradient (p - c) / |p - c| ((0, 1, 0) at the centre).
//            c(t): `path = "none"` the centre; `"circular"` round the horizontal circle of radius
//            path_radius about it (x + R cos 2 pi t / T, y, z + R sin 2 pi t / T), one turn a
//            `period`; plus how far the mouse dragged it (dragX, dragZ). Its velocity is c'(t) plus
//            the drag's.
// Union: phi = min(terrain, stone), the velocity the nearer shape's (the terrain is at rest).
// rho_obstacle is chapter 07's obstacleDensity of phi (its units: the splat's radius in cells).
#pragma once

#include <vector>

#include "app/scene.h"
#include "cpu/points.h"
#include "cpu/volume.h"
#include "transfer_3d.h"  // Velocity3d

namespace going3d {

struct Vec3 {
  float x = 0, y = 0, z = 0;
};

constexpr int kMaxBumps3 = 8;  // the uniform array of obstacle3d.glsl

struct Bump3 {
  float x = 0.5f, z = 0.5f, height = 0.1f, width = 0.15f;  // domain units
};
struct Terrain3 {
  float base = 0.05f;
  std::vector<Bump3> bumps;
};
enum class StonePath { None, Circular };
struct Stone3 {
  float x = 0.5f, y = 0.5f, z = 0.5f, radius = 0.1f;
  StonePath path = StonePath::None;
  float pathRadius = 0.2f, period = 4;
  bool drag = true;
  float dragX = 0, dragZ = 0;  // how far the mouse has moved it
  float dragU = 0, dragW = 0;  // and its velocity from the drag over the last step
};
struct Obstacles3 {
  bool terrain = false, stone = false;  // which of the two the scene has
  Terrain3 ground;
  Stone3 ball;
  bool any() const { return terrain || stone; }
};

float terrainHeight(const Terrain3& t, float x, float z);
Vec3 stoneCentre(const Stone3& s, double t);
Vec3 stoneVelocity(const Stone3& s, double t);

struct Sample3 {
  float phi = 1e30f;
  Vec3 gradient{0, 1, 0};
  Vec3 velocity{0, 0, 0};
};
Sample3 terrainDistance(const Terrain3& t, Vec3 p);
Sample3 stoneDistance(const Stone3& s, Vec3 p, double t);
// The union at time t; phi = 1e30 where there is no shape.
Sample3 sampleObstacles3(const Obstacles3& o, Vec3 p, double t);

// The scene's [terrain] (base, bumps = [[x, z, height, width], ...]) and [stone] (x, y, z, radius,
// path = "none" | "circular", path_radius, period, drag); unknown keys, a radius, width or period
// <= 0, more than kMaxBumps3 bumps or a stone centre outside the cube fail at their line (exit 2).
Obstacles3 readObstacles3(const sf::app::Scene& scene);

// ---- the passes' twins ----

// "obstacle density": rho_obstacle at every cell centre at time t (chapter 07's obstacleDensity).
sf::cpu::Volume obstacleDensity3d(const Obstacles3& o, int n, double t, float rho0, float radiusCells);
// "obstacle boundary" on u^{n+1}: inside (phi < 0) the obstacle's velocity; in the band
// 0 <= phi < dx the normal part relative to the obstacle removed, (u - u_o) . n = 0 (chapter 07's
// liquidBoundary in 3D); the rest untouched.
void liquidBoundary3d(Velocity3d& u, const Obstacles3& o, double t);
// "push out" after the move: a particle with phi < kPushMargin3 cells goes along n to phi =
// margin in up to kPushIterations3 Newton steps (clamped to the box less chapter 05's kWallGap),
// and loses its velocity into the obstacle relative to it. Returns how many it moved.
constexpr float kPushMargin3 = 0.05f;  // cells
constexpr int kPushIterations3 = 8;
int pushOut3d(sf::cpu::Points& positions, sf::cpu::Points& velocities, const Obstacles3& o, double t, int n);
// Particles whose centre is inside (phi < 0 at t): what the stats count.
int particlesInside3d(const sf::cpu::Points& positions, const Obstacles3& o, double t);

}  // namespace going3d
