// The --png extras on their own pixels: the crop keeps exactly the pixels of the rectangle, and
// the colour bar is the given colours from left to right with its three labels under it, then
// the field's name; and the display range a bar states when it is taken from the field.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "app/errors.h"
#include "app/picture.h"

using namespace sf::app;

namespace {
// A picture whose every pixel says where it is: red = column, green = row (bottom-up).
Picture coordinates(int w, int h) {
  Picture p{w, h, std::vector<std::uint8_t>(size_t(w) * h * 4)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* px = &p.rgba[(size_t(y) * w + x) * 4];
      px[0] = std::uint8_t(x), px[1] = std::uint8_t(y), px[2] = 7, px[3] = 255;
    }
  return p;
}
const std::uint8_t* at(const Picture& p, int x, int yFromBottom) { return &p.rgba[(size_t(yFromBottom) * p.width + x) * 4]; }
}  // namespace

TEST(Crop, KeepsTheRectangleInDomainUnits) {
  // A domain 1 x 0.5 drawn at 100 pixels per unit: 100 x 50 pixels.
  const Picture p = coordinates(100, 50);
  const Picture c = crop(p, parseDomainRect("0.25,0.1,0.75,0.4", "--crop"), 1.0, 0.5, 100.0, "--crop");
  ASSERT_EQ(c.width, 50);
  ASSERT_EQ(c.height, 30);
  EXPECT_EQ(at(c, 0, 0)[0], 25);  // the rectangle's bottom-left pixel is the domain's (0.25, 0.1)
  EXPECT_EQ(at(c, 0, 0)[1], 10);
  EXPECT_EQ(at(c, 49, 29)[0], 74);
  EXPECT_EQ(at(c, 49, 29)[1], 39);
}

TEST(Crop, OutsideTheDomainOrMalformedIsBadInput) {
  const Picture p = coordinates(100, 50);
  EXPECT_THROW(crop(p, parseDomainRect("0,0,1,0.6", "--crop"), 1.0, 0.5, 100.0, "--crop"), UsageError);
  EXPECT_THROW(parseDomainRect("0.5,0,0.25,1", "--crop"), UsageError);  // x0 > x1
  EXPECT_THROW(parseDomainRect("0,0,1", "--crop"), UsageError);
  EXPECT_THROW(parseDomainRect("0,0,1,x", "--crop"), UsageError);
}

TEST(Colorbar, LabelsAreShortNumbers) {
  EXPECT_EQ(colorbarLabel(0.0f), "0");
  EXPECT_EQ(colorbarLabel(0.5f), "0.5");
  EXPECT_EQ(colorbarLabel(1000.0f), "1e3");
  EXPECT_EQ(colorbarLabel(-2.5e-5f), "-2.5e-5");
}

TEST(Colorbar, IsTheGivenColoursUnderThePictureWithThreeLabels) {
  const int w = 256, h = 64;
  Picture p = coordinates(w, h);
  std::vector<std::uint8_t> bar(size_t(w) * 4);
  for (int x = 0; x < w; ++x) bar[4 * x] = std::uint8_t(x), bar[4 * x + 1] = 100, bar[4 * x + 2] = 200, bar[4 * x + 3] = 255;
  ColorbarLegend legend;
  legend.min = 0.0f, legend.max = 2.0f;
  appendColorbar(p, bar, legend);
  ASSERT_GT(p.height, h);
  ASSERT_EQ(p.rgba.size(), size_t(w) * p.height * 4);
  const int added = p.height - h;
  // The picture is unchanged, above the new rows.
  EXPECT_EQ(at(p, 17, added + 5)[0], 17);
  EXPECT_EQ(at(p, 17, added + 5)[1], 5);
  // Some row of the new strip is the bar: every column its given colour.
  int barRows = 0;
  for (int y = 0; y < added; ++y) {
    bool isBar = true;
    for (int x = 0; x < w && isBar; ++x) isBar = at(p, x, y)[0] == x && at(p, x, y)[1] == 100 && at(p, x, y)[2] == 200;
    barRows += isBar;
  }
  EXPECT_GT(barRows, 0) << "no row of the strip is the bar's colours";
  // Below the bar, dark label pixels near the left edge, the middle and the right edge (the
  // labels "0", "1" and "2"), and white between them.
  auto darkIn = [&](int x0, int x1) {
    int n = 0;
    for (int y = 0; y < added; ++y)
      for (int x = x0; x < x1; ++x) n += at(p, x, y)[0] < 60 && at(p, x, y)[1] < 60 && at(p, x, y)[2] < 60;
    return n;
  };
  EXPECT_GT(darkIn(0, 16), 0) << "no label at the left end";
  EXPECT_GT(darkIn(w / 2 - 8, w / 2 + 8), 0) << "no label in the middle";
  EXPECT_GT(darkIn(w - 16, w), 0) << "no label at the right end";
  EXPECT_EQ(darkIn(40, w / 2 - 30), 0) << "ink between the labels";
}

namespace {
// Rows of the strip under the picture (bottom-up indices) with dark ink in columns [x0, x1).
std::vector<int> inkRows(const Picture& p, int added, int x0, int x1) {
  std::vector<int> rows;
  for (int y = 0; y < added; ++y)
    for (int x = x0; x < x1; ++x)
      if (at(p, x, y)[0] < 60 && at(p, x, y)[1] < 60 && at(p, x, y)[2] < 60) {
        rows.push_back(y);
        break;
      }
  return rows;
}
}  // namespace

TEST(Colorbar, NamesItsFieldUnderTheNumbersAndItsRangesSource) {
  const int w = 512, h = 32;
  std::vector<std::uint8_t> bar(size_t(w) * 4, 128);
  Picture plain = coordinates(w, h), named = coordinates(w, h);
  ColorbarLegend legend;
  legend.min = -3, legend.max = 3;
  appendColorbar(plain, bar, legend);
  legend.label = "curl (1/s)";
  legend.range = "p98 of |curl|";
  appendColorbar(named, bar, legend);
  EXPECT_GT(named.height, plain.height) << "a line more for the name";
  // Between the numbers at the ends (columns 60 .. 200 hold none), ink only on the name's line, at the left.
  EXPECT_TRUE(inkRows(plain, plain.height - h, 60, 200).empty());
  const std::vector<int> name = inkRows(named, named.height - h, 0, 60);
  ASSERT_FALSE(name.empty()) << "no name under the bar";
  EXPECT_LT(name.front(), inkRows(named, named.height - h, 0, 8).back()) << "the name is below the numbers";
  // The range's source ends at the right edge, on the name's line.
  EXPECT_FALSE(inkRows(named, named.height - h, w - labelWidth("p98 of |curl|", 1), w).empty());
}

TEST(Colorbar, TextIsTheBuiltInFontWithRho) {
  // ProggyClean advances 7 pixels a character; ρ is drawn at the same advance.
  EXPECT_EQ(labelWidth("abc", 1), 21);
  EXPECT_EQ(labelWidth("ρ/ρ0", 2), 4 * 7 * 2);
}

TEST(Colorbar, CoversOnlyTheColumnsItColours) {
  const int w = 200, h = 20;
  Picture p = coordinates(w, h);
  std::vector<std::uint8_t> bar(size_t(w / 2) * 4, 0);
  for (size_t k = 0; k < bar.size(); k += 4) bar[k + 1] = 200, bar[k + 3] = 255;  // green
  ColorbarLegend legend;
  legend.left = w / 2, legend.right = w;
  appendColorbar(p, bar, legend);
  int greenLeft = 0, greenRight = 0;
  for (int y = 0; y < p.height - h; ++y)
    for (int x = 0; x < w; ++x) (x < w / 2 ? greenLeft : greenRight) += at(p, x, y)[1] == 200 && at(p, x, y)[0] == 0;
  EXPECT_EQ(greenLeft, 0) << "the bar leaves the half it does not colour white";
  EXPECT_GT(greenRight, 0);
}

TEST(PercentileRange, SymmetricIsTheMagnitudesPercentile) {
  // The magnitudes 1 .. 100, each once, with signs alternating, and two wild cells: p98 of the
  // 102 magnitudes by linear interpolation at rank 0.98 * 101 = 98.98 of the sorted 1 .. 100, 1e6, 1e6.
  std::vector<float> v;
  for (int k = 1; k <= 100; ++k) v.push_back(k % 2 ? float(k) : -float(k));
  v.push_back(1e6f), v.push_back(-1e6f);
  const ValueRange r = percentileRange(v.data(), v.size(), 0.98, true);
  EXPECT_NEAR(r.max, 99.98f, 1e-3f);
  EXPECT_EQ(r.min, -r.max);
  EXPECT_EQ(percentileName(0.98), "p98");
}

TEST(PercentileRange, OfAKnownDistribution) {
  // A standard normal sample: p2 and p98 are -+2.054 (the normal's quantiles), within the sample's error.
  std::mt19937 rng(7);
  std::normal_distribution<float> normal(0, 1);
  std::vector<float> v(200000);
  for (float& x : v) x = normal(rng);
  const ValueRange r = percentileRange(v.data(), v.size(), 0.98, false);
  EXPECT_NEAR(r.min, -2.054f, 0.03f);
  EXPECT_NEAR(r.max, 2.054f, 0.03f);
  // |x| of a normal: p98 is the normal's 99th percentile, 2.326.
  EXPECT_NEAR(percentileRange(v.data(), v.size(), 0.98, true).max, 2.326f, 0.03f);
}

TEST(PercentileRange, SkipsNonFiniteValuesAndWidensAFlatField) {
  std::vector<float> v(50, 0.0f);
  v[3] = std::numeric_limits<float>::quiet_NaN();
  v[4] = std::numeric_limits<float>::infinity();
  const ValueRange zero = percentileRange(v.data(), v.size(), 0.98, true);
  EXPECT_EQ(zero.min, -1.0f);
  EXPECT_EQ(zero.max, 1.0f);
  std::vector<float> spot(500, 0.0f);
  spot[7] = -4.0f;  // zero but in one cell of 500: p98 is 0, and that cell shows at the end of the map
  EXPECT_EQ(percentileRange(spot.data(), spot.size(), 0.98, true).max, 4.0f);
  std::vector<float> flat(10, 2.0f);
  const ValueRange two = percentileRange(flat.data(), flat.size(), 0.98, false);
  EXPECT_EQ(two.min, 1.5f);
  EXPECT_EQ(two.max, 2.5f);
}
