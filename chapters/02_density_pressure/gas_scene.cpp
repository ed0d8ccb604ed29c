#include "gas_scene.h"

#include <algorithm>
#include <cmath>

namespace density_pressure {

GasScene readGasScene(const sf::app::Scene& scene) {
  GasScene g;
  if (scene.empty()) {  // the program run without --scene: the pulse (scenes/pulse.toml)
    g.bumps.push_back(Bump{0.5, 0.5, 0.08, 0.1});
    return g;
  }
  g.bumps = readList<Bump>(scene, "bump", [&](const toml::table& t) {
    scene.checkKeys(t, {"x", "y", "radius", "amplitude"});
    Bump b;
    b.x = scene.number(t, "x", b.x), b.y = scene.number(t, "y", b.y);
    b.radius = scene.positive(t, "radius", b.radius);
    b.amplitude = scene.number(t, "amplitude", b.amplitude);
    checkInside(scene, t, "bump", b.x, b.y);
    return b;
  });
  g.boxes = readList<DensityBox>(scene, "box", [&](const toml::table& t) {
    scene.checkKeys(t, {"x", "y", "width", "height", "amplitude"});
    DensityBox b;
    b.x = scene.number(t, "x", b.x), b.y = scene.number(t, "y", b.y);
    b.width = scene.positive(t, "width", b.width), b.height = scene.positive(t, "height", b.height);
    b.amplitude = scene.number(t, "amplitude", b.amplitude);
    checkInside(scene, t, "box", b.x, b.y);
    return b;
  });
  g.jets = readList<Jet>(scene, "jet", [&](const toml::table& t) {
    scene.checkKeys(t, {"x", "y", "radius", "u", "v"});
    Jet j;
    j.x = scene.number(t, "x", j.x), j.y = scene.number(t, "y", j.y);
    j.radius = scene.positive(t, "radius", j.radius);
    j.u = scene.number(t, "u", j.u), j.v = scene.number(t, "v", j.v);
    checkInside(scene, t, "jet", j.x, j.y);
    return j;
  });
  if (g.jets.size() > 8) scene.fail(*scene.table().get("jet"), "at most 8 [[jet]]s (jet.frag's MAX_JETS)");
  if (const toml::node* node = scene.table().get("taylor_green")) {
    const toml::table* t = node->as_table();
    if (!t) scene.fail(*node, "'taylor_green' must be a table: [taylor_green]");
    scene.checkKeys(*t, {"amplitude", "modes", "balanced"});
    g.taylorGreen.present = true;
    g.taylorGreen.amplitude = scene.number(*t, "amplitude", g.taylorGreen.amplitude);
    const double modes = scene.positive(*t, "modes", g.taylorGreen.modes);
    if (modes != std::floor(modes)) scene.fail(*t->get("modes"), "taylor_green modes must be a whole number");
    g.taylorGreen.modes = int(modes);
    if (const toml::node* b = t->get("balanced")) {
      if (!b->is_boolean()) scene.fail(*b, "taylor_green balanced must be true or false");
      g.taylorGreen.balanced = b->as_boolean()->get();
    }
  }
  return g;
}

GasState initialState(const GasScene& scene, int n, const EquationOfState& eos) {
  GasState s{Grid::Constant(n, n, eos.rho0), {Grid::Zero(n, n), Grid::Zero(n, n)}};
  const double pi = 3.14159265358979323846;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n, y = (j + 0.5) / n;
      double rho = eos.rho0;
      for (const Bump& b : scene.bumps) {
        const double w = std::max(0.0, 1.0 - (std::pow(x - b.x, 2) + std::pow(y - b.y, 2)) / (b.radius * b.radius));
        rho += eos.rho0 * b.amplitude * w * w;
      }
      for (const DensityBox& b : scene.boxes)
        if (std::abs(x - b.x) <= b.width / 2 && std::abs(y - b.y) <= b.height / 2) rho += eos.rho0 * b.amplitude;
      const TaylorGreen& tg = scene.taylorGreen;
      if (tg.present) {
        const double a = tg.modes * pi, U = tg.amplitude;
        s.velocity.u(j, i) = float(U * std::sin(a * x) * std::cos(a * y));
        s.velocity.v(j, i) = float(-U * std::cos(a * x) * std::sin(a * y));
        if (tg.balanced) {
          // The pressure of the steady inviscid vortex, P = rho0 U^2/4 (cos 2ax + cos 2ay), and
          // the density the equation of state gives it: (rho/rho0)^gamma = 1 + P/k.
          const double p = eos.rho0 * U * U / 4 * (std::cos(2 * a * x) + std::cos(2 * a * y));
          rho *= std::pow(std::max(1e-6, 1 + p / eos.k), 1.0 / eos.gamma);
        }
      }
      s.density(j, i) = float(rho);
    }
  return s;
}

}  // namespace density_pressure
