// The numbers of the stats CSV, computed on the CPU from grids (a CPU twin's state, or a GPU
// field read back): the same code measures both, so they can be compared.
//
// All grids are cell-centred on a square grid of spacing dx; sums are integrals over the domain.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cpu/grid.h"

namespace sf::cpu {

struct Diagnostics {
  double mass = 0;            // ∫ ρ dA
  double max_speed = 0;       // max |u|
  double kinetic_energy = 0;  // ∫ ½ ρ |u|² dA  (ρ = 1 where the chapter has no density)
  double divergence_l2 = 0;   // (∫ (∇·u)² dA)^½, central differences, edge cells clamped
  long nan_count = 0;         // non-finite values in every field looked at
  std::vector<std::pair<std::string, double>> extra;  // chapter-specific columns
};

double mass(const Grid& density, double dx);
double maxSpeed(const Grid& u, const Grid& v);
double kineticEnergy(const Grid& u, const Grid& v, const Grid* density, double dx);
double divergenceL2(const Grid& u, const Grid& v, double dx);
long nanCount(const Grid& g);

// Everything at once: `density` is the conserved quantity; u and v may be null (no flow).
Diagnostics diagnose(const Grid& density, const Grid* u, const Grid* v, double dx);

}  // namespace sf::cpu
