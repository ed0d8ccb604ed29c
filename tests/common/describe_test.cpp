// --describe and what it stands on: the registry of live fields (gl::liveFields, common/gl/field.h)
// and Session::solverFields / describe (common/app/session.h). A probe solver allocates fields
// of known names, sizes and formats and has two passes, so the list and the bytes can be checked
// against numbers worked out here by hand, not read back from the code under test.
#include <algorithm>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "app/session.h"
#include "gl/field.h"
#include "support/gl_environment.h"

using namespace sf::gl;  // Field, FieldSpec, Filter, LiveField, Precision

namespace {

// The live fields made after serial `after`: the fields of one test, whatever the binary's
// other tests left alive (the shared context makes none, but a test should not rely on that).
std::vector<LiveField> madeSince(std::uint64_t after) {
  std::vector<LiveField> out;
  for (const LiveField& f : sf::gl::liveFields())
    if (f.serial > after) out.push_back(f);
  return out;
}

std::vector<std::string> names(const std::vector<LiveField>& fields) {
  std::vector<std::string> out;
  for (const auto& f : fields) out.push_back(f.name);
  return out;
}

bool holdsSerial(std::uint64_t serial) {
  const auto all = sf::gl::liveFields();
  return std::any_of(all.begin(), all.end(), [&](const LiveField& f) { return f.serial == serial; });
}

// Allocates, as it is built: "value" 5x3 R32F, then a ping-pong "flow" 5x3 RG16F (two fields),
// then "scratch" 4x4x2 RGBA32F (3D). Two passes, "first" then "second", that do nothing.
// A 5 x 3 solver whose step runs its passes and has nothing else: what the probes below share.
class Probe : public sf::app::Simulation {
 public:
  void step() override { passes_.run(); }
  double dt() const override { return 0.1; }
  double dx() const override { return 0.2; }
  int width() const override { return 5; }
  int height() const override { return 3; }
  sf::gl::ColormapUse draw() override { return {}; }
  sf::gl::PassList& passes() override { return passes_; }
  std::vector<sf::cpu::NamedArray> fields() override { return {}; }
  sf::cpu::Diagnostics diagnose() override { return {}; }

 protected:
  sf::gl::PassList passes_;
};

class FieldProbe final : public Probe {
 public:
  explicit FieldProbe(const sf::app::Setup&)
      : value_({5, 3, 1, 1, Precision::F32, Filter::Nearest, "value"}),
        flow_({5, 3, 1, 2, Precision::F16, Filter::Nearest, "flow"}),
        scratch_({4, 4, 2, 4, Precision::F32, Filter::Nearest, "scratch"}) {
    passes_.add("first", [] {});
    passes_.add("second", [] {});
  }

 private:
  Field value_;
  sf::gl::PingPong flow_;
  Field scratch_;
};

sf::app::Chapter probeChapter() {
  return {"field_probe", "fields of known sizes", [](sf::app::Registry&) {},
          [](const sf::app::Setup& s) { return std::make_unique<FieldProbe>(s); }, {}};
}

// The probe's bytes, by hand: texels x channels x bytes per channel (fp16 2, fp32 4).
constexpr size_t kValueBytes = 5 * 3 * 1 * 4;        // 60
constexpr size_t kFlowBytes = 5 * 3 * 2 * 2;         // 60 each, two of them
constexpr size_t kScratchBytes = 4 * 4 * 2 * 4 * 4;  // 512
constexpr size_t kProbeBytes = kValueBytes + 2 * kFlowBytes + kScratchBytes;  // 692

}  // namespace

TEST(FieldRegistry, ListsEachLiveFieldWithItsNameSizeFormatAndBytes) {
  const std::uint64_t before = sf::gl::fieldsMadeSoFar();
  Field a({5, 3, 1, 2, Precision::F32, Filter::Nearest, "rg"});
  Field b({4, 4, 2, 1, Precision::F16, Filter::Linear, "half3d"});
  Field c({7, 1});  // no name given
  const auto made = madeSince(before);
  ASSERT_EQ(made.size(), 3u);
  EXPECT_EQ(names(made), (std::vector<std::string>{"rg", "half3d", ""})) << "in the order they were made";
  EXPECT_EQ(made[0].format, std::string("RG32F"));
  EXPECT_EQ(made[0].bytes, size_t(5 * 3 * 2 * 4));
  EXPECT_EQ(made[1].format, std::string("R16F"));
  EXPECT_EQ(made[1].depth, 2);
  EXPECT_EQ(made[1].bytes, size_t(4 * 4 * 2 * 2));
  EXPECT_EQ(made[2].format, std::string("R32F"));
  EXPECT_EQ(made[2].bytes, size_t(7 * 4));
  EXPECT_EQ(made[0].bytes, a.bytes());
  EXPECT_EQ(sf::gl::fieldsMadeSoFar(), before + 3);
  EXPECT_EQ(made[0].serial, before + 1);
}

TEST(FieldRegistry, AMoveKeepsTheEntryAndDestructionRemovesIt) {
  const std::uint64_t before = sf::gl::fieldsMadeSoFar();
  std::uint64_t serial = 0, overwritten = 0;
  {
    Field a({3, 3, 1, 1, Precision::F32, Filter::Nearest, "moving"});
    serial = a.serial();
    Field b(std::move(a));  // the texture changes hands: one entry, under b
    EXPECT_EQ(a.bytes(), 0u);
    EXPECT_EQ(b.serial(), serial);
    EXPECT_EQ(madeSince(before).size(), 1u);

    Field c({2, 2, 1, 1, Precision::F32, Filter::Nearest, "overwritten"});
    overwritten = c.serial();
    c = std::move(b);  // c's own texture is deleted, b's moves in
    const auto made = madeSince(before);
    ASSERT_EQ(made.size(), 1u) << "the texture moved over is gone, the moved one is listed once";
    EXPECT_EQ(made[0].name, "moving");
    EXPECT_EQ(made[0].serial, serial);
    EXPECT_FALSE(holdsSerial(overwritten));
    EXPECT_TRUE(holdsSerial(serial));
  }
  EXPECT_FALSE(holdsSerial(serial)) << "a destroyed field leaves the registry";
  EXPECT_TRUE(madeSince(before).empty());
}

TEST(Describe, ListsTheProbesFieldsAndBytesAndNotAFieldMadeAfterTheBuild) {
  sf::app::Registry params;
  const sf::app::Chapter chapter = probeChapter();
  sf::app::Session session(chapter, params, sf::app::Scene(), sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  const Field display({8, 1, 1, 1, Precision::F32, Filter::Nearest, "display_ramp"});  // like the colour bar's ramp

  const auto fields = session.solverFields();
  EXPECT_EQ(names(fields), (std::vector<std::string>{"value", "flow", "flow", "scratch"}));
  ASSERT_EQ(fields.size(), 4u);
  EXPECT_EQ(fields[1].format, std::string("RG16F"));
  EXPECT_EQ(fields[3].format, std::string("RGBA32F"));
  size_t total = 0;
  for (const auto& f : fields) total += f.bytes;
  EXPECT_EQ(total, kProbeBytes);

  const std::string text = session.describe();
  const size_t first = text.find("1. first"), second = text.find("2. second");
  EXPECT_NE(first, std::string::npos) << text;
  EXPECT_NE(second, std::string::npos) << text;
  EXPECT_LT(first, second) << "the passes in the order a step runs them\n" << text;
  EXPECT_NE(text.find("flow     5x3          RG16F             60"), std::string::npos) << text;
  EXPECT_NE(text.find("scratch  4x4x2        RGBA32F          512"), std::string::npos) << text;
  EXPECT_NE(text.find("total: 4 fields, 692 bytes"), std::string::npos) << text;
  EXPECT_EQ(text.find("display_ramp"), std::string::npos) << "a display texture is not the solver's\n" << text;
}

TEST(Describe, ARebuildReleasesTheOldSolversFields) {
  sf::app::Registry params;
  const sf::app::Chapter chapter = probeChapter();
  sf::app::Session session(chapter, params, sf::app::Scene(), sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  const auto old = session.solverFields();
  session.rebuild();
  for (const auto& f : old) EXPECT_FALSE(holdsSerial(f.serial)) << f.name << " of the old solver is still alive";
  EXPECT_EQ(session.solverFields().size(), 4u) << "the new solver's own";
}

TEST(Describe, TheCommandLinePrintsItAndExitsZero) {
  const std::string argv0 = "field_probe", flag = "--describe";
  std::vector<char*> argv = {const_cast<char*>(argv0.c_str()), const_cast<char*>(flag.c_str())};
  testing::internal::CaptureStdout();
  const int code = sf::app::run(int(argv.size()), argv.data(), probeChapter());
  const std::string out = testing::internal::GetCapturedStdout();
  sf::test::context().makeCurrent();  // run() made and dropped its own headless context
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("total: 4 fields, 692 bytes"), std::string::npos) << out;
  EXPECT_NE(out.find("Not listed:"), std::string::npos) << "it says what it leaves out\n" << out;
}

TEST(Describe, WithAnOutputFlagIsBadInput) {
  const std::string argv0 = "field_probe", flag = "--describe", png = "--png", file = "never.png";
  std::vector<char*> argv = {const_cast<char*>(argv0.c_str()), const_cast<char*>(flag.c_str()), const_cast<char*>(png.c_str()),
                             const_cast<char*>(file.c_str())};
  EXPECT_EQ(sf::app::run(int(argv.size()), argv.data(), probeChapter()), 2) << "--describe writes nothing: --png would be ignored";
  sf::test::context().makeCurrent();
}

// ---- the read budget (gl::Reads): each pass's texels a cell, as the solver declares them ----

namespace {

int g_liveReads = 1;  // what the probe's "live" pass reads, changed by the test

// Three passes that do nothing: "stencil" declares 5 texels a cell, "live" a function of a
// switch (g_liveReads), "silent" nothing.
class ReadsProbe final : public Probe {
 public:
  explicit ReadsProbe(const sf::app::Setup&) {
    passes_.add("stencil", [] {}, sf::gl::Reads{5});
    passes_.add("live", [] {}, sf::gl::Reads{[] { return g_liveReads; }});
    passes_.add("silent", [] {});
  }
};

}  // namespace

TEST(Describe, EachPassSaysTheTexelsACellReadsWhereItDeclaresThem) {
  sf::app::Registry params;
  const sf::app::Chapter chapter{"reads_probe", "declared reads", [](sf::app::Registry&) {},
                                 [](const sf::app::Setup& s) { return std::make_unique<ReadsProbe>(s); }, {}};
  sf::app::Session session(chapter, params, sf::app::Scene(), sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  g_liveReads = 1;
  std::string text = session.describe();
  EXPECT_NE(text.find("  1. stencil  reads 5 texels a cell\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  2. live  reads 1 texel a cell\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  3. silent\n"), std::string::npos) << "a pass that declares nothing says nothing\n" << text;
  EXPECT_NE(text.find("texelFetch one and a filtered texture() four"), std::string::npos) << "it says how it counts\n" << text;
  g_liveReads = 3;  // a live switch changes the branch a pass takes, and so its reads, without a rebuild
  text = session.describe();
  EXPECT_NE(text.find("  2. live  reads 3 texels a cell\n"), std::string::npos) << text;
}

TEST(Describe, WithoutADeclaredBudgetItPrintsNoReadsNote) {
  sf::app::Registry params;
  const sf::app::Chapter chapter = probeChapter();
  sf::app::Session session(chapter, params, sf::app::Scene(), sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  const std::string text = session.describe();
  EXPECT_EQ(text.find("reads"), std::string::npos) << text;
}

// ---- read budgets per particle and of buffer values (gl::Reads' parts) ----

namespace {

int g_crowd = 3;  // what the probe's "search" pass reads for each particle of a bin, changed by the test

// "move" reads 8 texels and 4 buffer values a particle; "splat" 2 buffer values a cell, 28
// texels a particle and 11 + g_crowd buffer values a particle, and no texel a cell (a part at
// zero); "idle" declares zero texels a particle only.
class ParticleReadsProbe final : public Probe {
 public:
  explicit ParticleReadsProbe(const sf::app::Setup&) {
    using sf::gl::Reads;
    passes_.add("move", [] {}, Reads{8, Reads::Particle}.plus(Reads{4, Reads::Particle, Reads::BufferValues}));
    passes_.add("splat", [] {},
                Reads{0}.plus(Reads{2, Reads::Cell, Reads::BufferValues}).plus(Reads{28, Reads::Particle}).plus(
                    Reads{[] { return 11 + g_crowd; }, Reads::Particle, Reads::BufferValues}));
    passes_.add("idle", [] {}, Reads{0, Reads::Particle});
  }
};

}  // namespace

TEST(Describe, APassOverParticlesSaysWhatAParticleReadsAndOfWhat) {
  sf::app::Registry params;
  const sf::app::Chapter chapter{"particle_reads_probe", "declared reads a particle", [](sf::app::Registry&) {},
                                 [](const sf::app::Setup& s) { return std::make_unique<ParticleReadsProbe>(s); }, {}};
  sf::app::Session session(chapter, params, sf::app::Scene(), sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  g_crowd = 3;
  std::string text = session.describe();
  EXPECT_NE(text.find("  1. move  reads 8 texels a particle, 4 buffer values a particle\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  2. splat  reads 2 buffer values a cell, 28 texels a particle, 14 buffer values a particle\n"), std::string::npos)
      << "the parts in order, cells first, texels before buffer values, a part at zero left out\n" << text;
  EXPECT_NE(text.find("  3. idle  reads 0 texels a particle\n"), std::string::npos) << "a budget of zero still says so\n" << text;
  EXPECT_NE(text.find("one element of a storage buffer, or one float of a vertex attribute"), std::string::npos)
      << "it says what a buffer value is\n" << text;
  g_crowd = 40;  // a count that follows the data (a bin's crowd) is asked again each time
  text = session.describe();
  EXPECT_NE(text.find("28 texels a particle, 51 buffer values a particle\n"), std::string::npos) << text;
}

TEST(Describe, ABudgetOfTexelsACellAloneNeedsNoWordOnParticles) {
  sf::app::Registry params;
  const sf::app::Chapter chapter{"reads_probe", "declared reads", [](sf::app::Registry&) {},
                                 [](const sf::app::Setup& s) { return std::make_unique<ReadsProbe>(s); }, {}};
  sf::app::Session session(chapter, params, sf::app::Scene(), sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  const std::string text = session.describe();
  EXPECT_EQ(text.find("a particle"), std::string::npos) << "chapters 01-03 print as they did\n" << text;
  EXPECT_EQ(text.find("buffer value"), std::string::npos) << text;
}
