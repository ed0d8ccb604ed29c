// The read budget of chapter 04's passes (gl::Reads, printed by --describe) against an
// independent count from the shaders the solver runs (tests/support/read_count.h), for each
// splat method: the rasterizer with instanced strips (each of a strip's four vertices fetches
// the particle's attributes) and with geometry-shader quads (fetched once), the atomics with
// float and fixed-point adds, and the gather's sort and sum, at two radii (the gather's search
// reaches further with l); the flow moving the particles (velocity and move) and at rest. The
// gather's sort reads as much as its most crowded bin holds: the budget takes the crowd from the
// sort's own counts, and a test crowds a bin and counts it on the CPU.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "splatting.h"
#include "support/read_count.h"

using namespace splatting;

namespace {

std::string labelOf(const std::vector<std::string>& sets) {
  std::string label;
  for (const auto& s : sets) label += (label.empty() ? "" : ", ") + s;
  return label;
}

}  // namespace

TEST(ReadBudget, EveryPassDeclaresWhatItReads) {
  const std::vector<std::vector<std::string>> methods = {{"method=rasterizer", "quads=instanced"},
                                                         {"method=rasterizer", "quads=geometry"},
                                                         {"method=atomics", "atomics=float"},
                                                         {"method=atomics", "atomics=fixed"},
                                                         {"method=gather"}};
  for (const auto& method : methods)
    for (const std::string radius : {"3", "1.5"}) {
      std::vector<std::string> sets = method;
      sets.push_back("radius=" + radius);
      sf::test::expectDeclaredAsCounted(sf::test::countSolverReads<Splatting>(declareParameters, sets), labelOf(sets));
    }
  const std::vector<std::string> still = {"motion=still", "method=gather"};
  sf::test::expectDeclaredAsCounted(sf::test::countSolverReads<Splatting>(declareParameters, still), labelOf(still));
}

// 40 particles in one cell among a few hundred scattered: the gather's order pass reads the
// index of every particle of a particle's bin, so its most crowded bin's particles read 40 of
// them beside their own 11 buffer values, the crowd counted here from the positions.
TEST(ReadBudget, TheGathersSortReadsAsMuchAsItsMostCrowdedBin) {
  sf::test::SolverFixture<Splatting> f(declareParameters, {"method=gather", "motion=still"});
  f.shaders = sf::test::countingLibrary();
  auto sim = f.make();
  const int n = sim->width(), scattered = 300, crowd = 40;
  Points x(scattered + crowd, 2);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> anywhere(0.0f, 1.0f), inCell(0.0f, 1.0f);
  for (int p = 0; p < scattered; ++p) x.row(p) << anywhere(rng), anywhere(rng);
  for (int p = scattered; p < scattered + crowd; ++p) x.row(p) << (20 + inCell(rng)) / float(n), (30 + inCell(rng)) / float(n);
  sim->setParticles(x, Points::Zero(x.rows(), 2));
  std::map<int, int> bins;
  for (int p = 0; p < x.rows(); ++p)
    ++bins[std::clamp(int(std::floor(x(p, 1) * n)), 0, n - 1) * n + std::clamp(int(std::floor(x(p, 0) * n)), 0, n - 1)];
  int crowded = 0;
  for (const auto& [bin, count] : bins) crowded = std::max(crowded, count);
  ASSERT_GE(crowded, crowd);

  const auto reads = sf::test::countStepReads(*sim);
  const auto splat = std::find_if(reads.begin(), reads.end(), [](const auto& r) { return r.name == "splat gather"; });
  ASSERT_NE(splat, reads.end());
  const int values = sf::test::readKind(sf::gl::Reads::Particle, sf::gl::Reads::BufferValues);
  EXPECT_EQ(int(splat->countedOf[size_t(values)]), 11 + crowded) << "its own values and its bin's " << crowded << " indices";
  sf::test::expectDeclaredAsCounted(reads, "a crowded bin");
}
