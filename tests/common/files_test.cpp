// Output files: .npy encoding and whole-or-nothing writes.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

#include "app/files.h"
#include "support/csv.h"
#include "support/npy.h"
#include "support/png.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using namespace sf::app;

TEST(Npy, HeaderIsAlignedAndRoundTrips) {
  const fs::path p = fs::path(sf::test::scratchDir()) / "a.npy";
  sf::cpu::NamedArray a{"a", {2, 3}, {1, 2, 3, 4, 5, 6}, "y,x"};
  writeNpy(p, a);
  std::ifstream in(p, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t header = size_t(uint8_t(bytes[8])) | size_t(uint8_t(bytes[9])) << 8;
  EXPECT_EQ((10 + header) % 64, 0u) << "the data must start on a 64-byte boundary";
  EXPECT_NE(bytes.find("'shape': (2,3)"), std::string::npos);
  EXPECT_EQ(bytes.size(), 10 + header + 6 * 4);
  const auto back = readNpy(p);
  EXPECT_EQ(back.shape, a.shape);
  EXPECT_EQ(back.data, a.data);
}

TEST(Npy, NonSquareGridIsWrittenRowsFirstBottomRowFirst) {
  // A grid 5 cells wide and 3 high, each cell holding 10 y + x, read back with the tests' own
  // parser: shape [3, 5] ([y, x]) and the value of cell (x, y) at [y, x].
  sf::cpu::Grid g(3, 5);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) g(y, x) = float(10 * y + x);
  const fs::path p = fs::path(sf::test::scratchDir()) / "g.npy";
  writeNpy(p, sf::cpu::NamedArray::fromGrid("g", g));
  const sf::test::Npy back = sf::test::loadNpy(p);
  EXPECT_EQ(back.descr, "<f4");
  EXPECT_FALSE(back.fortranOrder);
  ASSERT_EQ(back.shape, (std::vector<size_t>{3, 5}));
  for (size_t y = 0; y < 3; ++y)
    for (size_t x = 0; x < 5; ++x) EXPECT_EQ(back.at(y, x), float(10 * y + x)) << "x = " << x << ", y = " << y;
  EXPECT_EQ(back.data[1], 1.0f) << "x is the fastest axis";
}

TEST(TestCsv, ColumnsAreFoundByNameWhereverTheyAre) {
  const auto csv = sf::test::parseCsv("# chapter x\n# param dt=0.1\nb,a,\"c,d\"\n1,2,\"say \"\"hi\"\", then\"\n3,4,x\n");
  EXPECT_EQ(csv.comments, (std::vector<std::string>{"chapter x", "param dt=0.1"}));
  EXPECT_EQ(csv.numbers("a"), (std::vector<double>{2, 4}));
  EXPECT_EQ(csv.numbers("b"), (std::vector<double>{1, 3}));
  EXPECT_EQ(csv.text("c,d"), (std::vector<std::string>{"say \"hi\", then", "x"}));
  EXPECT_THROW(csv.numbers("e"), std::runtime_error) << "a missing column is an error, not an empty one";
  EXPECT_THROW(csv.numbers("c,d"), std::runtime_error) << "text is not a number";
  EXPECT_THROW(sf::test::parseCsv("a,b\n1\n"), std::runtime_error) << "a short row";
}

TEST(Npy, OneAxisShapeHasTheTrailingComma) {
  EXPECT_NE(encodeNpy({3}, {1, 2, 3}).find("'shape': (3,)"), std::string::npos);
}

TEST(Files, FailedWriteLeavesNoPartialFile) {
  const fs::path dir = sf::test::scratchDir();
  fs::create_directories(dir / "target.png");  // a directory where the file should go
  EXPECT_THROW(writeFileAtomically(dir / "target.png", "bytes"), std::runtime_error);
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "target.png") << "leftover " << e.path();
}

TEST(Files, PngIsStoredTopDown) {
  const fs::path p = fs::path(sf::test::scratchDir()) / "img.png";
  // 2x3 pixels as OpenGL reads them, bottom row first: bottom row red, green; middle row grey;
  // top row blue, white. Decoded, a PNG's first row is its top.
  writePng(p, 2, 3, {255, 0, 0, 255, /**/ 0, 255, 0, 255,       //
                     128, 128, 128, 255, /**/ 128, 128, 128, 255,  //
                     0, 0, 255, 255, /**/ 255, 255, 255, 255});
  const sf::test::Png png = sf::test::loadPng(p);
  ASSERT_FALSE(png.rgba.empty()) << png.failure;
  EXPECT_EQ(png.width, 2);
  EXPECT_EQ(png.height, 3);
  auto at = [&](int x, int row) { return std::vector<int>(png.at(x, row), png.at(x, row) + 3); };
  EXPECT_EQ(at(0, 0), (std::vector<int>{0, 0, 255})) << "top left: blue";
  EXPECT_EQ(at(1, 0), (std::vector<int>{255, 255, 255})) << "top right: white";
  EXPECT_EQ(at(0, 2), (std::vector<int>{255, 0, 0})) << "bottom left: red";
  EXPECT_EQ(at(1, 2), (std::vector<int>{0, 255, 0})) << "bottom right: green";
}
