// The read budget of chapter 03's passes (gl::Reads, printed by --describe): each pass's
// declared texels a cell against an independent count, from the shaders the solver runs
// rebuilt with counting texelFetch and texture (tests/support/read_count.h). The one pass reads
// each texel it needs once: its own, the four neighbours (velocity and density from one texel),
// and two bilinear samples of four for the backtrace's midpoint and departure point, 13 where
// reading the neighbours twice and sampling the cell's own centre bilinearly took 21.
#include <gtest/gtest.h>

#include "one_pass_ablations.h"
#include "bare_gas.h"
#include "one_pass_smoke.h"
#include "support/run_command.h"
#include "support/read_count.h"

using namespace one_pass_smoke;

namespace {

using sf::test::ch03::bare;
using sf::test::ch03::declareAll;


std::vector<sf::test::PassReads> countedReads(const std::vector<std::string>& sets) {
  return sf::test::countSolverReads<OnePassSmoke>(declareAll, sets);
}

void expectDeclaredAsCounted(const std::vector<std::string>& sets, const std::string& label) {
  sf::test::expectDeclaredAsCounted(countedReads(sets), label);
}

}  // namespace

TEST(ReadBudget, TheOnePassReadsThirteenTexelsACell) {
  const auto reads = countedReads(bare());
  ASSERT_EQ(reads.size(), 1u);
  EXPECT_EQ(reads[0].name, "one pass");
  EXPECT_LE(reads[0].counted, 13u) << "the one pass reads each texel it needs once: 1 + 4 + 4 + 4";
  EXPECT_EQ(reads[0].declared, int(reads[0].counted));
}

TEST(ReadBudget, EveryPassDeclaresWhatItReads) {
  expectDeclaredAsCounted(bare(), "bare");
  expectDeclaredAsCounted(bare({"state_fetch=cubic"}), "cubic");
  expectDeclaredAsCounted(bare({"density_transport=centred"}), "centred");
  expectDeclaredAsCounted({}, "default effects");
  expectDeclaredAsCounted({"fire=true", "vorticity=true"}, "fire, vorticity");
  expectDeclaredAsCounted(bare({"solver=split"}), "split");
  expectDeclaredAsCounted(bare({"solver=split-jacobi", "jacobi=2"}), "split, jacobi 2");
  for (const std::string scheme : {"maccormack", "bfecc"})
    for (const std::string limiter : {"true", "false"})
      expectDeclaredAsCounted({"scalar_scheme=" + scheme, "scalar_limiter=" + limiter}, scheme + ", limiter " + limiter);
}

// The benchmark's ablations (one_pass_ablations.h) read what they declare: the one pass with one
// piece removed, counted the same way from its edited shader.
TEST(ReadBudget, EachAblationOfTheOnePassReadsWhatItDeclares) {
  for (const auto& a : onePassAblations()) {
    sf::test::SolverFixture<OnePassSmoke> f(declareAll, bare());
    f.shaders = ablated(sf::test::countingLibrary(), a, sf::test::scratchDir());
    auto sim = f.make();
    sf::test::ReadCounter counter(sim->width(), sim->height());
    const auto reads = sf::test::countReads(sim->passes(), counter);
    ASSERT_EQ(reads.size(), 1u);
    EXPECT_EQ(int(reads[0].counted), a.reads) << "one-pass-" << a.name;
  }
}
