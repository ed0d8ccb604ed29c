// The read budget of chapter 02's passes (gl::Reads, printed by --describe) against an
// independent count from the shaders the solver runs (tests/support/read_count.h), for each
// velocity scheme, continuity form and projection: a pass declares what it reads.
#include <gtest/gtest.h>

#include "density_pressure.h"
#include "support/read_count.h"

using namespace density_pressure;

namespace {
void declareChapter(sf::app::Registry& p) { chapter().declareAll(p); }
}  // namespace

TEST(ReadBudget, EveryPassDeclaresWhatItReads) {
  for (const std::string scheme : {"semi-lagrangian", "maccormack"})
    for (const std::string continuity : {"advective", "conservative"})
      for (const std::string projection : {"false", "true"}) {
        const std::vector<std::string> sets = {"velocity_scheme=" + scheme, "continuity=" + continuity, "projection=" + projection,
                                               "jacobi=3"};
        sf::test::expectDeclaredAsCounted(sf::test::countSolverReads<DensityPressure>(declareChapter, sets),
                                          scheme + ", " + continuity + ", projection " + projection + " (jacobi 3)");
      }
  sf::test::expectDeclaredAsCounted(
      sf::test::countSolverReads<DensityPressure>(declareParameters, {"velocity_scheme=maccormack", "limiter=false"}),
      "maccormack without its limiter");
}
