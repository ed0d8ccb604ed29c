// The chapter 03 benchmark runs, names the device, has the rows and columns the book's table reads
// and prints the three targets; what it counts is checked against what the solver must be (one
// pass is one draw, jacobi-N adds N draws to split's, a yardstick is one draw, the texture bytes
// of the state), and its accuracy columns are those of a flow that barely decays in 0.05 s. Its k
// sweep (03-compressibility.csv) reads as the issue asks, as chapter 02's.
// Timings are written, never judged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "support/bench.h"
#include "support/csv.h"

TEST(Bench03, QuickRunHasTheRowsColumnsAndTargets) {
  const sf::test::QuickBench bench = sf::test::runQuickBench("bench03_one_pass_smoke", "03.csv");
  ASSERT_EQ(bench.run.exitCode, 0) << bench.run.output;
  const sf::test::Csv& csv = bench.csv;
  const std::string& text = bench.text;
  for (const char* column : {"config", "size", "smoke_size", "precision", "effects", "passes", "draws", "texture_bytes", "step_ms",
                             "step_wall_ms", "steps_per_s", "effect_ms", "run_time", "run_steps", "ke_retained",
                             "enstrophy_retained", "divergence_l2", "look_ms"})
    ASSERT_TRUE(csv.has(column)) << column << " missing:\n" << text;
  for (const char* target : {"one-pass / stencil-5 at 256^2 <= 2", "smoke-scene (256^2 + 512^2 smoke) >= 60 steps/s",
                             "jacobi-40 / one-pass at 256^2 >= 10"})
    EXPECT_NE(text.find(target), std::string::npos) << target << "\n" << text;

  const auto config = csv.text("config"), size = csv.text("size"), precision = csv.text("precision"), draws = csv.text("draws"),
             stepMs = csv.text("step_ms"), bytes = csv.text("texture_bytes"), ke = csv.text("ke_retained"),
             enstrophy = csv.text("enstrophy_retained"), smokeSize = csv.text("smoke_size"), effects = csv.text("effects"),
             effectMs = csv.text("effect_ms"), lookMs = csv.text("look_ms");
  std::map<std::string, size_t> row;  // "config/size/precision" -> row
  for (size_t k = 0; k < config.size(); ++k) {
    const std::string key = config[k] + "/" + size[k] + "/" + precision[k];
    ASSERT_FALSE(row.count(key)) << "two rows " << key << "\n" << text;
    row[key] = k;
    EXPECT_GT(std::stod(stepMs[k]), 0) << key;
  }
  auto at = [&](const std::string& key) {
    EXPECT_TRUE(row.count(key)) << key << " missing\n" << text;
    return row.count(key) ? row.at(key) : 0;
  };
  for (const std::string n : {"128", "256"})
    for (const std::string p : {"fp32", "fp16"}) {
      const std::string tail = "/" + n + "/" + p;
      const double cells = std::stod(n) * std::stod(n), texel = p == "fp32" ? 16 : 8;  // RGBA
      for (const char* onePass : {"one-pass", "one-pass-cubic"}) {  // the cubic fetch: the same draw and state
        EXPECT_EQ(std::stod(draws[at(onePass + tail)]), 1) << onePass << tail;
        EXPECT_EQ(std::stod(bytes[at(onePass + tail)]), 2 * cells * texel) << "the state ping-pong" << tail;
      }
      for (const char* yardstick : {"copy", "stencil-5"}) {
        EXPECT_EQ(std::stod(draws[at(yardstick + tail)]), 1) << yardstick << tail;
        EXPECT_EQ(std::stod(bytes[at(yardstick + tail)]), cells * texel) << yardstick << " reads one state texture" << tail;
      }
      const double split = std::stod(draws[at("split" + tail)]);
      for (int m : {10, 20, 40})
        EXPECT_EQ(std::stod(draws[at("jacobi-" + std::to_string(m) + tail)]), split + m + 2)
            << "split's draws, a divergence, m iterations and a projection" << tail;
    }
  // The fixed runs (quick: 0.05 s at 128^2): a smooth vortex at nu = 6e-4 keeps its energy to
  // exp(-4 nu pi^2 t) = 0.9988 (exact decay), less what each scheme's numerical viscosity takes,
  // and fp16 rounding: between 0.9 and 1 for every solver (measured 0.96-0.997).
  for (const std::string c : {"one-pass", "one-pass-cubic", "split", "jacobi-10", "jacobi-20", "jacobi-40"})
    for (const std::string p : {"fp32", "fp16"}) {
      const size_t k = at(c + "/128/" + p);
      for (const auto* column : {&ke, &enstrophy}) {
        const double retained = std::stod((*column)[k]);
        EXPECT_GT(retained, 0.9) << c << " " << p;
        EXPECT_LE(retained, 1.0 + 1e-6) << c << " " << p << ": a closed box at rest on its walls makes no energy";
      }
      EXPECT_EQ(smokeSize[k], "-") << "the gas alone has no smoke grid";
      EXPECT_EQ(effects[k], "-");
    }
  // The cubic fetch smears less than bilinear, so the vortex keeps more of its energy (measured
  // 0.99877 against 0.99859 in fp32 over 0.05 s: the viscosity its decay implies 6.1e-4 against
  // bilinear's 7.0e-4, for nu = 6e-4).
  EXPECT_GT(std::stod(ke[at("one-pass-cubic/128/fp32")]), std::stod(ke[at("one-pass/128/fp32")]))
      << "the cubic fetch should keep more of the vortex's energy than bilinear";
  EXPECT_NE(text.find("viscosity the vortex's energy decay implies"), std::string::npos) << text;

  // The effect rows: each its own effect and what it needs, on the 512^2 smoke grid, with its cost.
  const std::map<std::string, std::string> running = {{"+smoke", "smoke"},
                                                      {"+temperature", "temperature"},
                                                      {"+buoyancy", "smoke+temperature+buoyancy"},
                                                      {"+vorticity", "vorticity"},
                                                      {"+fire", "smoke+temperature+fire"},
                                                      {"smoke-scene", "smoke+temperature+buoyancy+vorticity"}};
  for (const auto& [c, names] : running) {
    const size_t k = at(c + "/256/fp32");
    EXPECT_EQ(effects[k], names) << c;
    EXPECT_EQ(smokeSize[k], "512") << c;
    EXPECT_NE(effectMs[k], "-") << c;
    // The look's cost beside the step's, where there is smoke or heat to draw (vorticity alone has none).
    if (c == "+vorticity") EXPECT_EQ(lookMs[k], "-") << c;
    else EXPECT_GT(std::stod(lookMs[k]), 0) << c;
  }
  EXPECT_EQ(std::stod(draws[at("bare/256/fp32")]), 1);
  EXPECT_EQ(lookMs[at("bare/256/fp32")], "-") << "the bare gas has no look";
  EXPECT_EQ(lookMs[at("one-pass/256/fp32")], "-") << "the gas rows time no picture";
  EXPECT_TRUE(bench.noted("the look: a 512^2 picture of the smoke scene took ")) << text;

  const sf::test::Csv passes = sf::test::readCsv(bench.dir + "/03-passes.csv");
  for (const char* column : {"config", "size", "precision", "pass", "pass_ms"}) EXPECT_TRUE(passes.has(column)) << column;
  const auto passNames = passes.text("pass");
  EXPECT_NE(std::find(passNames.begin(), passNames.end(), "one pass"), passNames.end());
  EXPECT_NE(std::find(passNames.begin(), passNames.end(), "jacobi"), passNames.end());
  sf::test::expectVortexSweep(bench, "03");
}

TEST(Bench03, BadFlagIsUsageError) {
  EXPECT_EQ(sf::test::runCommand(sf::test::program("bench03_one_pass_smoke") + " --repeats 0").exitCode, 2);
}

// The read budget's rows (readBudgetRows in bench.cpp): the one pass with one piece removed at
// a time, each one draw on the state ping-pong, and OUT/03-reads.csv with each row's texels a
// cell as the solver and the ablations declare them (the read-budget tests count them), their
// ratios to the one pass's, and the note that sets one-pass / stencil-5 in time beside reads.
TEST(Bench03, QuickRunHasTheReadBudgetRows) {
  const sf::test::QuickBench bench = sf::test::runQuickBench("bench03_one_pass_smoke", "03.csv");
  ASSERT_EQ(bench.run.exitCode, 0) << bench.run.output;
  const auto config = bench.csv.text("config"), draws = bench.csv.text("draws"), size = bench.csv.text("size");
  for (const std::string ablation : {"reread", "no-midpoint", "no-fetch", "no-pressure", "no-viscosity"}) {
    const auto k = std::find(config.begin(), config.end(), "one-pass-" + ablation) - config.begin();
    ASSERT_LT(size_t(k), config.size()) << "one-pass-" << ablation << " missing\n" << bench.text;
    EXPECT_EQ(std::stod(draws[k]), 1) << ablation;
    EXPECT_EQ(size[k], "256") << ablation;
  }
  EXPECT_TRUE(bench.noted("read budget: one-pass / stencil-5 at 256^2 is ")) << bench.text;

  const sf::test::Csv csv = sf::test::readCsv(std::filesystem::path(bench.dir) / "03-reads.csv");
  std::string shown;
  for (const auto& r : csv.rows) shown += r.at(0) + "\n";
  const auto name = csv.text("config"), texels = csv.text("reads"), ratio = csv.text("reads_vs_one_pass"),
             time = csv.text("time_vs_one_pass");
  const std::map<std::string, double> expected = {{"one-pass", 13}, {"one-pass-reread", 21}, {"one-pass-no-midpoint", 9},
                                                  {"one-pass-no-fetch", 5}, {"one-pass-no-pressure", 13},
                                                  {"one-pass-no-viscosity", 13}, {"stencil-5", 5}, {"copy", 1}};
  ASSERT_EQ(name.size(), expected.size()) << shown;
  for (size_t k = 0; k < name.size(); ++k) {
    ASSERT_TRUE(expected.count(name[k])) << name[k] << "\n" << shown;
    EXPECT_EQ(std::stod(texels[k]), expected.at(name[k])) << name[k];
    EXPECT_NEAR(std::stod(ratio[k]), expected.at(name[k]) / 13, 1e-3) << name[k];
    EXPECT_GT(std::stod(time[k]), 0) << name[k];
  }
  EXPECT_EQ(std::stod(time[0]), 1) << "the first row is the one pass itself\n" << shown;

  // The per-pass list says what each pass reads too.
  const sf::test::Csv passes = sf::test::readCsv(bench.dir + "/03-passes.csv");
  const auto pass = passes.text("pass"), passReads = passes.text("reads"), passConfig = passes.text("config");
  for (size_t k = 0; k < pass.size(); ++k) {
    EXPECT_NE(passReads[k], "-") << pass[k] << ": every pass of chapter 03 declares its reads";
    if (pass[k] == "one pass") {
      EXPECT_EQ(passReads[k], passConfig[k] == "one-pass-cubic" ? "29" : "13") << passConfig[k];
    }
  }
}
