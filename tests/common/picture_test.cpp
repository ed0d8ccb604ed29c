// The --png extras on their own pixels: the crop keeps exactly the pixels of the rectangle, and
// the colour bar is the given colours from left to right with its three labels under it.
#include <gtest/gtest.h>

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
  appendColorbar(p, bar, 0.0f, 2.0f);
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
