// The benchmark framework's table and statistics (no timings are asserted anywhere).
#include <gtest/gtest.h>

#include "app/bench.h"

using namespace sf::app::bench;

TEST(BenchTable, CsvHasHeaderRowsAndQuotesWhereNeeded) {
  Table t({"scheme", "ms"});
  t.add({std::string("semi-lagrangian"), 1.25});
  t.add({std::string("a,b \"c\""), 1e-7});
  EXPECT_EQ(t.csv(), "scheme,ms\nsemi-lagrangian,1.25\n\"a,b \"\"c\"\"\",1e-07\n");
}

TEST(BenchTable, RowOfTheWrongLengthIsRejected) {
  Table t({"a", "b"});
  EXPECT_THROW(t.add({1.0}), std::logic_error);
  EXPECT_THROW(t.add({1.0, 2.0, 3.0}), std::logic_error);
}

TEST(BenchTable, TextAlignsColumns) {
  Table t({"size", "ms"});
  t.add({256.0, 0.5});
  t.add({1024.0, 12.25});
  const std::string text = t.text();
  std::vector<size_t> lengths;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line))
    if (!line.empty()) lengths.push_back(line.size());
  ASSERT_GE(lengths.size(), 3u) << text;
  for (size_t n : lengths) EXPECT_EQ(n, lengths.front()) << text;
}

TEST(BenchStatistics, MedianIgnoresOneOutlier) {
  EXPECT_DOUBLE_EQ(median({1, 2, 3, 100}), 2.5);
  EXPECT_DOUBLE_EQ(median({5, 1, 3}), 3);
  EXPECT_THROW(median({}), std::logic_error);
}
