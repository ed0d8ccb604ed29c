// Chapter 02's scenes (scenes/*.toml): the gas's initial state and its jets, read from a scene
// file; chapter 03 reads its emitters with the same helpers.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "app/scene.h"
#include "density_pressure_cpu.h"
#include "gl/shader.h"

namespace density_pressure {

// The initial state and forcing a scene gives (scenes/*.toml; read by readGasScene):
//   [[bump]]  x, y, radius, amplitude      rho += rho0 amplitude (1 - (r/R)^2)^2 for r < R
//   [[box]]   x, y, width, height, amplitude   rho += rho0 amplitude inside the box (a sharp step:
//                                          amplitude 9 is a 10x density step); (x, y) its centre
//   [[jet]]   x, y, radius, u, v           the velocity is held at (u, v) and the density at rho0
//                                          inside the disk (a nozzle fed at rest density)
//   [taylor_green]  amplitude, modes       u = U sin(m pi x) cos(m pi y), v = -U cos(m pi x) sin(m pi y)
//                                          (free slip at all four walls), with, if `balanced`
//                                          (default true), the density whose pressure balances it:
//                                          P = rho0 U^2 / 4 (cos 2 m pi x + cos 2 m pi y)
// A bump, box or jet centre outside the unit box, or a size <= 0, is an error at its line (exit 2).
// Without a scene file (Scene::empty()) the scene is scenes/pulse.toml's bump; a scene file
// with none of these tables is the gas at rest.
struct Bump {
  double x = 0.5, y = 0.5, radius = 0.1, amplitude = 0.1;
};
struct DensityBox {
  double x = 0.5, y = 0.5, width = 0.2, height = 0.2, amplitude = 1;
};
struct Jet {
  double x = 0.05, y = 0.5, radius = 0.05, u = 0.5, v = 0;
};
struct TaylorGreen {
  bool present = false;
  double amplitude = 0.1;
  int modes = 1;
  bool balanced = true;
};
struct GasScene {
  std::vector<Bump> bumps;
  std::vector<DensityBox> boxes;
  std::vector<Jet> jets;
  TaylorGreen taylorGreen;
};
GasScene readGasScene(const sf::app::Scene& scene);

// The uniforms of a pass that holds the velocity in disks (jet.frag; chapter 03's
// emit_velocity.frag), for the program in use: u_count, u_cells, and u_disk[k] = (x, y, radius),
// u_speed[k] = (u, v) of each of `disks` (Jets, or anything with those members).
template <class Disk>
void setDisks(const sf::gl::Program& pass, const std::vector<Disk>& disks, int cells) {
  pass.set("u_count", int(disks.size()));
  pass.set("u_cells", float(cells));
  for (size_t k = 0; k < disks.size(); ++k) {
    const std::string disk = "u_disk[" + std::to_string(k) + "]", speed = "u_speed[" + std::to_string(k) + "]";
    pass.set(disk.c_str(), float(disks[k].x), float(disks[k].y), float(disks[k].radius));
    pass.set(speed.c_str(), float(disks[k].u), float(disks[k].v));
  }
}

// Reading a scene's tables (chapter 03 reads its [[emitter]]s with them too): a centre outside the
// unit box fails at its x or y; readList reads every [[key]] table with `read`, failing at a
// `key` that is not an array of tables.
inline void checkInside(const sf::app::Scene& scene, const toml::table& t, const char* what, double x, double y) {
  if (x < 0 || x > 1 || y < 0 || y > 1) {
    std::ostringstream s;
    s << what << " centre (" << x << ", " << y << ") lies outside the box [0, 1] x [0, 1]";
    const toml::node* at = (x < 0 || x > 1) ? t.get("x") : t.get("y");
    scene.fail(at ? *at : static_cast<const toml::node&>(t), s.str());
  }
}

template <class Item, class Read>
std::vector<Item> readList(const sf::app::Scene& scene, const char* key, Read read) {
  std::vector<Item> out;
  const toml::node* node = scene.table().get(key);
  if (!node) return out;
  const toml::array* list = node->as_array();
  if (!list) scene.fail(*node, std::string("'") + key + "' must be an array of tables: [[" + key + "]]");
  for (const auto& item : *list) {
    const toml::table* t = item.as_table();
    if (!t) scene.fail(item, std::string("each [[") + key + "]] must be a table");
    out.push_back(read(*t));
  }
  return out;
}

// The state at t = 0 on an n x n grid: rho0 plus the bumps and boxes, and the Taylor-Green velocity.
struct GasState {
  Grid density;
  Velocity velocity;
};
GasState initialState(const GasScene& scene, int n, const EquationOfState& eos);

}  // namespace density_pressure
