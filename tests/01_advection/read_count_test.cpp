// The read budget of chapter 01's passes (gl::Reads, printed by --describe) against an
// independent count from the shaders the solver runs (tests/support/read_count.h), for each
// scheme. The semi-Lagrangian step starts its backtrace at the cell centre with the cell's own
// velocity texel: 1 + 4 + 4 reads, where sampling that centre bilinearly made it 4 + 4 + 4.
#include <gtest/gtest.h>

#include "advection.h"
#include "support/read_count.h"

using namespace advection;

TEST(ReadBudget, TheSemiLagrangianStepReadsNineTexelsACell) {
  const auto reads = sf::test::countSolverReads<Advection>(declareParameters, {});
  bool found = false;
  for (const auto& p : reads)
    if (p.name == "advect") {
      found = true;
      EXPECT_EQ(p.counted, 9u) << "the cell's velocity, then two bilinear samples";
    }
  EXPECT_TRUE(found) << "no pass 'advect'";
}

TEST(ReadBudget, EveryPassDeclaresWhatItReads) {
  for (const std::string scheme : {"semi-lagrangian", "maccormack", "bfecc"})
    for (const std::string limiter : {"true", "false"})
      for (const std::string sampling : {"bilinear", "hardware"}) {
        const std::vector<std::string> sets = {"scheme=" + scheme, "limiter=" + limiter, "sampling=" + sampling};
        sf::test::expectDeclaredAsCounted(sf::test::countSolverReads<Advection>(declareParameters, sets),
                                          scheme + ", limiter " + limiter + ", " + sampling);
      }
}
