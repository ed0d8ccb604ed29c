// Chapter 07 — obstacles from signed distance functions.
//
// An obstacle is a signed distance function phi (the paper's §3.6): negative inside, its
// gradient the normal. Circles, boxes and capsules are exact distances, combined by min
// (union) and max(phi, -phi_shape) (subtract); metaballs, a terrain of heights and a PNG mask
// (distance by a jump flood) join them. Nothing is voxelised: each step a pass draws phi, its
// gradient and the obstacle's velocity onto the grid. The scene's `fluid` picks who flows past:
// chapter 03's one-pass smoke, whose obstacle cells are held at (u_o, rho0) and whose band cells
// lose their normal velocity relative to the obstacle; or chapter 05's liquid, pushed off by
// the obstacle's density rho_obstacle in -k grad(rho + rho_obstacle), with a push out that puts
// back, along the normal, any particle the move left inside. A shape may follow a path, or be
// dragged with the mouse (drag = true): its velocity enters the boundary condition.
// obstacles.cpp wires the effect into both solvers, obstacle_field.cpp holds the GPU passes,
// obstacles_cpu.h the shapes and every pass's CPU twin.
//
//   ./course run 07                                  smoke past a cylinder (scenes/smoke_past_cylinder.toml;
//                                                    no GPU: its _small.toml, --full for the big one)
//   ./course run 07 --scene chapters/07_obstacles/scenes/paddle.toml    drag the paddle through the water
//   ./course run 07 --headless --scene chapters/07_obstacles/scenes/liquid_over_terrain_small.toml --steps 200 --dump out/ --stats out/stats.csv
#include "app/session.h"
#include "obstacles.h"

int main(int argc, char** argv) {
  // The scene says which fluid flows past its obstacles (fluid = "smoke" or "liquid"): that
  // fluid's chapter brings its parameters and solver, chapter 07 the obstacles.
  return sf::app::run(argc, argv, obstacles::chapter(obstacles::fluidOf(argc, argv)));
}
