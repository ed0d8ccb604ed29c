// Chapter 08's 3D splat benchmark rows (splat_3d_bench.h), run at a size far below the
// benchmark's so that the test takes a moment: one row per method the context has, each with
// the columns the chapter's benchmark writes and timings a timer could give (never judged).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "splat_3d_bench.h"
#include "splatter.h"
#include "support/gl_environment.h"

namespace bench = sf::app::bench;

TEST(SplatBench, OneTimedRowPerMethodAndSize) {
  bench::Options options;
  options.quick = true, options.warmup = 0, options.repeats = 1;
  const sf::gl::ShaderLibrary shaders = sf::gl::ShaderLibrary::reference();
  bench::Bench b{options, sf::test::context(), shaders};
  const bench::Table table = going3d::splat3dBenchTable(b, {{"tiny-a", 12, 300}, {"tiny-b", 16, 1000}});
  const std::vector<std::string> columns = {"config", "grid", "particles", "method", "radius", "splat_ms", "splat_wall_ms",
                                            "ns_per_particle", "normalise_ms"};
  ASSERT_EQ(table.columns(), columns);
  const splatting::AtomicsSupport atomics = splatting::atomicsSupport(sf::test::context().info());
  std::set<std::string> methods = {"rasterizer"};
  if (atomics.floatAdd) methods.insert("atomics-float");
  if (atomics.compute && !atomics.floatAdd) methods.insert("atomics-fixed");
  ASSERT_EQ(table.rows().size(), 2 * methods.size());
  for (const auto& row : table.rows()) {
    EXPECT_TRUE(methods.count(std::get<std::string>(row[3]))) << std::get<std::string>(row[3]);
    EXPECT_GT(std::get<double>(row[6]), 0) << "splat_wall_ms";
    EXPECT_GE(std::get<double>(row[5]), 0) << "splat_ms";
    EXPECT_GE(std::get<double>(row[8]), 0) << "normalise_ms";
  }
  EXPECT_EQ(table.notes().size(), 2u) << "a note a size, naming the fastest method";
  const auto sizes = going3d::splatBenchSizes(false);
  ASSERT_EQ(sizes.size(), 2u);
  EXPECT_EQ(sizes[0].grid, 48);
  EXPECT_EQ(sizes[0].particles, 16384);
  EXPECT_EQ(sizes[1].grid, 96);
  EXPECT_EQ(sizes[1].particles, 125000);
  EXPECT_EQ(going3d::splatBenchSizes(true).size(), 1u) << "quick runs time the smaller size alone";
}
