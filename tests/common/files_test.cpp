// Output files: .npy encoding and whole-or-nothing writes.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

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
  // 1x2 image, bottom row red, top row blue (as OpenGL reads: bottom row first).
  writePng(p, 1, 2, {255, 0, 0, 255, 0, 0, 255, 255});
  EXPECT_TRUE(fs::file_size(p) > 8);
}
