// Chapter 03's effects (smoke_effects.h): their parameters now; their passes follow.
#include "smoke_effects.h"

#include <stdexcept>

#include "app/errors.h"

namespace one_pass_smoke {

using sf::app::Registry;

namespace {

// ---- the effects' parameters ---------------------------------------------------------------
// Read live every step unless marked .rebuilds(). The solver declares the ones every effect
// shares: scalar_scheme (semi-lagrangian|maccormack|bfecc, rebuilds), scalar_limiter,
// brush_radius, brush_amount and show.

void declareSmoke(Registry& p) {
  p.addFloat("smoke_display", 1, 1e-3, 1e3, "1", "smoke shown white at this density (show = smoke)");
}

void declareTemperature(Registry& p) {
  p.addFloat("cooling", 0.5, 0, 100, "1/s", "heat decays as T <- T exp(-cooling dt) (Newton's law against the ambient)");
  p.addFloat("temperature_display", 1, 1e-3, 1e3, "1", "temperature at the top of the heat map (show = temperature, fire)");
}

void declareBuoyancy(Registry& p) {
  p.addFloat("buoyancy_beta", 1, 0, 1000, "domain/s^2", "lift per unit temperature: v += dt (beta T - alpha s)");
  p.addFloat("buoyancy_alpha", 0.1, 0, 1000, "domain/s^2", "weight per unit smoke density: v += dt (beta T - alpha s)");
}

void declareVorticity(Registry& p) {
  p.addFloat("confinement", 0.5, 0, 100, "1", "epsilon of f = epsilon dx (N x w): how hard the swirls are pushed back");
  p.addFloat("curl_display", 50, 1e-3, 1e5, "1/s", "|curl| at the ends of the diverging map (show = curl)");
}

void declareFire(Registry& p) {
  p.addFloat("burn_rate", 4, 0, 1000, "1/s", "fuel above the ignition temperature burns as fuel exp(-burn_rate t)");
  p.addFloat("ignition", 0.2, 0, 1000, "1", "temperature (above ambient) below which fuel does not burn");
  p.addFloat("heat_per_fuel", 2, 0, 1000, "1", "temperature a unit of burned fuel adds");
  p.addFloat("soot_per_fuel", 0.5, 0, 1000, "1", "smoke density a unit of burned fuel adds");
  p.addFloat("fuel_display", 1, 1e-3, 1e3, "1", "fuel shown at the top of the map (show = fuel)");
  p.addFloat("soot_darkening", 2, 0, 100, "1", "fire picture: the flame's light is dimmed by exp(-soot_darkening s)");
}

}  // namespace

std::vector<sf::app::EffectSpec> effectSpecs() {
  return {
      {"smoke", "soot density on the smoke grid: emitted, advected (1 pass a step, 3-4 with maccormack/bfecc)", {}, true,
       declareSmoke},
      {"temperature", "heat above ambient on the smoke grid: emitted and cooled (1 pass), advected (1, or 3-4)", {}, true,
       declareTemperature},
      {"buoyancy", "hot gas rises, soot weighs it down (1 force pass on the velocity grid)", {"smoke", "temperature"}, true,
       declareBuoyancy},
      {"vorticity", "vorticity confinement puts back the swirls the grid smears (a curl pass and a force pass)", {}, true,
       declareVorticity},
      {"fire", "fuel burning into heat and soot (a fuel field, its emission and transport, a combustion pass)",
       {"smoke", "temperature"}, false, declareFire},
  };
}

std::unique_ptr<GasEffect> makeEffect(const std::string& name, Host&) {
  throw std::logic_error("effect '" + name + "' is not built yet");
}

}  // namespace one_pass_smoke
