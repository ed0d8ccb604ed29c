#include "measuring.h"

#include <algorithm>
#include <cmath>

#include "app/errors.h"
#include "pic_flip.h"  // chapter 05: its parameters, effects and solver
#include "shapes.h"    // chapter 01: the scene's shapes
#include "wcsph.h"

namespace measuring {

namespace {
const char* const kMainScene = "chapters/09_measuring/scenes/dam_break.toml";
const char* const kSmallScene = "chapters/09_measuring/scenes/dam_break_small.toml";
constexpr float kDamBreakWidth = 0.25f;  // the scenes' column: a = 0.25 wide, 2a high, on the left wall
}  // namespace

void declareParameters(sf::app::Registry& p) {
  pic_flip::declareParameters(p);
  p.addChoice("solver", "wcsph", {"wcsph", "flip"},
              "wcsph: weakly compressible SPH (compute shaders); flip: chapter 05's PIC/FLIP liquid on the same scene")
      .rebuilds();
  p.addChoice("config", "wcsph", {"wcsph", "fluidcs11"},
              "the SPH's constants: wcsph (c0 = c0_factor x the fall speed, Tait gamma 7), fluidcs11 (the DirectX 11 sample's "
              "stiffness and gamma 3, near Mach 1)")
      .rebuilds();
  p.addFloat("c0_factor", 10, 1, 100, "", "config = wcsph: c0 = this x sqrt(2 g H), H the liquid's height (10: density errors near 1 %)")
      .rebuilds();
  p.addFloat("smoothing", 1.3, 1, 2.5, "dp", "config = wcsph: the smoothing length h in lattice spacings (the kernel reaches 2h)").rebuilds();
  p.addFloat("alpha", 0.1, 0, 2, "", "Monaghan's artificial viscosity (both configs)").rebuilds();
  p.addFloat("cfl", 0.4, 0.05, 1, "", "dt <= cfl h / (c0 + max|v|), with the force limit 0.25 sqrt(h / max|a|)").rebuilds();
  p.addFloat("error_max", 0.05, 1e-4, 10, "",
             "solver = wcsph, display = density: the density error |rho - rho0| / rho0 at the colormap's top (0.05: 5 %)");
  p.addBool("walls", true, "the box's walls push the particles back (off: they fly free, binned at the grid's edge)").rebuilds();
}

float latticeSpacing(const sf::app::Registry& p) {
  return float(1.0 / (p.number("resolution") * std::sqrt(p.number("particles_per_cell"))));
}

void seedLattice(const sf::app::Scene& scene, float dp, Points* x, Points* u) {
  *x = Points(0, 2), *u = Points(0, 2);
  if (scene.empty()) {  // a solver made without a scene (the program loads kMainScene itself): its column
    *x = latticeIn(0, 0, kDamBreakWidth, 2 * kDamBreakWidth, dp);
    *u = Points::Zero(x->rows(), 2);
    return;
  }
  const toml::node* list = scene.table().get("shape");
  if (!list) return;
  const std::vector<std::string> velocityKeys = {"u", "v"};
  const std::vector<advection::Shape> shapes = advection::readShapes(scene, velocityKeys);
  std::vector<std::pair<float, float>> speeds;
  for (const auto& item : *list->as_array())
    speeds.emplace_back(float(scene.number(*item.as_table(), "u", 0)), float(scene.number(*item.as_table(), "v", 0)));
  const Points all = latticeIn(0, 0, 1, 1, dp);
  std::vector<Eigen::Index> kept;
  std::vector<size_t> shapeOf;
  for (Eigen::Index p = 0; p < all.rows(); ++p)
    for (size_t k = shapes.size(); k-- > 0;)
      if (advection::dyeAt({shapes[k]}, all(p, 0), all(p, 1)) > 0) {
        kept.push_back(p), shapeOf.push_back(k);
        break;
      }
  *x = Points(Eigen::Index(kept.size()), 2), *u = Points(Eigen::Index(kept.size()), 2);
  for (size_t k = 0; k < kept.size(); ++k) {
    x->row(Eigen::Index(k)) = all.row(kept[k]);
    (*u)(Eigen::Index(k), 0) = speeds[shapeOf[k]].first, (*u)(Eigen::Index(k), 1) = speeds[shapeOf[k]].second;
  }
}

Constants constantsOf(const sf::app::Registry& p, const Points& x, const Points& v) {
  Constants k;
  k.spacing = latticeSpacing(p);
  k.gravity = p.f("gravity");
  k.alpha = p.f("alpha");
  k.cfl = p.f("cfl");
  k.walls = p.b("walls");
  k.rho0 = kRho0;
  const double height = x.rows() ? double(x.col(1).maxCoeff() - x.col(1).minCoeff()) + k.spacing : 0.0;
  const double g = std::abs(double(k.gravity));
  double speed = std::max(std::sqrt(2 * g * height), maxNorm(v));
  if (!(speed > 0)) speed = 1;  // nothing falls and nothing moves: a speed scale of 1 m/s
  if (p.choice("config") == "fluidcs11") {
    namespace s = fluidcs11;
    const double sampleC0 = std::sqrt(s::kGamma * s::kStiffness / s::kRestDensity);
    const double sampleFall = std::sqrt(2 * s::kGravity * s::kBlockHeight);
    k.c0 = float(sampleC0 / sampleFall * speed);
    k.gamma = s::kGamma;
    k.h = float(s::kSmoothlen / s::kSpacing / 2 * k.spacing);  // its support is h; Wendland's is 2h
    const double sampleTime = std::sqrt(s::kBlockHeight / s::kGravity);
    const double time = g > 0 && height > 0 ? std::sqrt(height / g) : sampleTime;
    k.dtMax = float(s::kMaxTimeStep / sampleTime * time);
  } else {
    k.c0 = float(p.number("c0_factor") * speed);
    k.gamma = 7;
    k.h = float(p.number("smoothing") * k.spacing);
    k.dtMax = 1;
  }
  k.mass = latticeMass(k.rho0, k.spacing, k.h);
  k.wallPush = float(10 * speed * speed / k.spacing);
  return k;
}

sf::app::Chapter chapter() {
  return {"09_measuring",
          "measuring: a WCSPH baseline (compute shaders, a counting-sort neighbour grid) beside chapter 05's liquid on one dam break",
          declareParameters,
          [](const sf::app::Setup& s) -> std::unique_ptr<sf::app::Simulation> {
            if (s.params.choice("solver") == "flip") return std::make_unique<pic_flip::PicFlip>(s);
            return std::make_unique<Wcsph>(s);
          },
          {"shape", "emitter"},
          pic_flip::effects(),
          kMainScene,
          kSmallScene};
}

}  // namespace measuring
