// Output files: .npy encoding and whole-or-nothing writes.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <stb_image.h>

#include "app/files.h"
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
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load(p.c_str(), &w, &h, &n, 4);
  ASSERT_NE(px, nullptr) << stbi_failure_reason();
  EXPECT_EQ(w, 2);
  EXPECT_EQ(h, 3);
  auto at = [&](int x, int row) { return std::vector<int>(px + 4 * (row * w + x), px + 4 * (row * w + x) + 3); };
  EXPECT_EQ(at(0, 0), (std::vector<int>{0, 0, 255})) << "top left: blue";
  EXPECT_EQ(at(1, 0), (std::vector<int>{255, 255, 255})) << "top right: white";
  EXPECT_EQ(at(0, 2), (std::vector<int>{255, 0, 0})) << "bottom left: red";
  EXPECT_EQ(at(1, 2), (std::vector<int>{0, 255, 0})) << "bottom right: green";
  stbi_image_free(px);
}
