// Chapter 08's bench rows for the pictures, run quick in this process: one row per look and
// steps, the light volume's (by the sweep and by the march) and FXAA's; the image error against the 512-step reference falling as the steps grow.
// Timings are only checked to be numbers a timer could give, never judged.
#include <gtest/gtest.h>

#include <map>

#include "ray_caster_cpu.h"
#include "render_bench.h"
#include "support/gl_environment.h"

using namespace going3d;
namespace bench = sf::app::bench;

TEST(RenderBench, RowsForEachStepsAndFxaa) {
  sf::gl::Context& context = sf::test::context();
  const sf::gl::ShaderLibrary shaders = sf::gl::ShaderLibrary::reference();
  bench::Options options;
  options.quick = true, options.warmup = 0, options.repeats = 1;
  bench::Bench b{options, context, shaders};
  const bench::Table table = renderTable(b);

  std::map<std::string, size_t> column;
  for (size_t c = 0; c < table.columns().size(); ++c) column[table.columns()[c]] = c;
  for (const char* name : {"config", "grid", "width", "height", "steps", "render_ms", "render_wall_ms", "error_rms", "error_max"})
    ASSERT_TRUE(column.count(name)) << "column " << name;
  auto number = [&](const std::vector<bench::Cell>& row, const char* name) { return std::get<double>(row[column[name]]); };

  std::map<std::string, std::vector<const std::vector<bench::Cell>*>> byConfig;
  for (const auto& row : table.rows()) byConfig[std::get<std::string>(row[column["config"]])].push_back(&row);
  ASSERT_EQ(byConfig.size(), 5u);
  for (const char* config : {"raycast-smoke", "raycast-liquid"}) {
    const auto& rows = byConfig[config];
    ASSERT_EQ(rows.size(), 4u) << config;
    const double steps[] = {16, 32, 64, 128};
    for (size_t k = 0; k < rows.size(); ++k) {
      EXPECT_EQ(number(*rows[k], "steps"), steps[k]);
      EXPECT_GT(number(*rows[k], "render_wall_ms"), 0);
      EXPECT_GE(number(*rows[k], "render_ms"), 0);
      EXPECT_GE(number(*rows[k], "error_max"), number(*rows[k], "error_rms"));
    }
    // The smoke's error falls as the steps grow (its midpoint rule converges); the liquid's is
    // a hit or a miss at a few silhouette pixels, so only its largest and smallest are compared.
    if (std::string(config) == "raycast-smoke") {
      for (size_t k = 1; k < rows.size(); ++k) EXPECT_LT(number(*rows[k], "error_rms"), number(*rows[k - 1], "error_rms"));
    }
    EXPECT_LT(number(*rows.back(), "error_rms"), number(*rows.front(), "error_rms")) << config;
  }
  ASSERT_EQ(byConfig["light-volume"].size(), 1u);
  EXPECT_EQ(number(*byConfig["light-volume"][0], "steps"), number(*byConfig["light-volume"][0], "grid")) << "the sweep's steps: its layers";
  EXPECT_GT(number(*byConfig["light-volume"][0], "render_wall_ms"), 0);
  ASSERT_EQ(byConfig["light-volume-march"].size(), 1u);
  EXPECT_EQ(number(*byConfig["light-volume-march"][0], "steps"), RenderSettings().lightSteps) << "the march's steps: light_steps";
  EXPECT_GT(number(*byConfig["light-volume-march"][0], "render_wall_ms"), 0);
  ASSERT_EQ(byConfig["fxaa"].size(), 1u);
  EXPECT_GT(number(*byConfig["fxaa"][0], "render_wall_ms"), 0);
  ASSERT_FALSE(table.notes().empty());
  EXPECT_NE(table.notes()[0].find("target 64-step smoke ray cast"), std::string::npos);
  bool printsTheMs = false;
  for (const std::string& note : table.notes()) printsTheMs |= note.find("of which its light volume") != std::string::npos;
  EXPECT_TRUE(printsTheMs) << "a note prints the 64-step smoke picture's ms and its light volume's";
}
