// Every chapter's default window run moves where a learner can see it, on the machine the tests
// run on (without a GPU: llvmpipe, where chapters 03, 05, 06 and 07 pick their small scenes).
// The program is started as a learner starts it, with no flag at all, on the virtual display this
// binary runs under (xvfb-run, see CMakeLists.txt), whose screen Xvfb keeps in a file (-fbdir:
// DIR/Xvfb_screen0, an XWD image it updates as it draws). The test reads that screen
// kFirstShot seconds after the start and again kInterval seconds later and looks at the field's
// part of the window (left of the panel, whose numbers change by themselves): at least
// kMovedShare of its pixels must have changed by more than kChanged of 255 in some channel.
//
// The times: the first look once the window is up and its shaders are built (a second or two on
// a quiet llvmpipe), the second 10 s later, so that the picture is seen moving within 15 s of
// the start and a case takes about 15 s of the suite's wall time.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "app/window.h"
#include "support/run_command.h"

using sf::app::Window;

namespace {

constexpr double kFirstShot = 4;    // seconds after the program starts
constexpr double kInterval = 10;    // seconds between the two shots
constexpr int kChanged = 24;        // of 255, in the channel that changed most
// Of the field's pixels (900 x 800): 0.5 % is a patch of 60 x 60 pixels, about a tenth of the
// box's width across, the size of the small plume's head as it forms.
constexpr double kMovedShare = 0.005;

// The screen Xvfb keeps in its -fbdir file, as 8-bit RGB rows from the top; empty when the
// file cannot be read or is not the 24/32-bit TrueColor XWD image Xvfb writes.
struct Screen {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  std::string failure;
  const std::uint8_t* at(int x, int y) const { return &rgb[3 * (size_t(y) * width + x)]; }
};

std::uint32_t bigEndian(const std::vector<char>& b, size_t offset) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v = v << 8 | std::uint8_t(b[offset + k]);
  return v;
}

Screen readScreen(const std::string& file) {
  Screen s;
  std::ifstream in(file, std::ios::binary);
  std::vector<char> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (b.size() < 100) {
    s.failure = "cannot read " + file + " (is the display Xvfb with -fbdir?)";
    return s;
  }
  // XWDFileHeader: 25 big-endian 32-bit fields; the colormap's entries (12 bytes each) follow
  // the header, then the rows.
  const std::uint32_t headerSize = bigEndian(b, 0), width = bigEndian(b, 16), height = bigEndian(b, 20);
  const std::uint32_t byteOrder = bigEndian(b, 28), bitsPerPixel = bigEndian(b, 44), bytesPerLine = bigEndian(b, 48);
  const std::uint32_t masks[3] = {bigEndian(b, 56), bigEndian(b, 60), bigEndian(b, 64)};
  const std::uint32_t colours = bigEndian(b, 76);
  const size_t start = size_t(headerSize) + 12 * size_t(colours);
  if (bitsPerPixel != 32 || start + size_t(bytesPerLine) * height > b.size()) {
    s.failure = file + ": not a 32-bit XWD screen of the size its header says";
    return s;
  }
  s.width = int(width), s.height = int(height);
  s.rgb.resize(size_t(3) * width * height);
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 0; x < width; ++x) {
      const size_t p = start + size_t(y) * bytesPerLine + 4 * x;
      std::uint32_t pixel = 0;
      for (int k = 0; k < 4; ++k)  // byteOrder 0: least significant byte first
        pixel |= std::uint32_t(std::uint8_t(b[p + k])) << (8 * (byteOrder == 0 ? k : 3 - k));
      for (int c = 0; c < 3; ++c) {
        std::uint32_t m = masks[c], v = pixel & m;
        while (m && !(m & 1)) m >>= 1, v >>= 1;
        s.rgb[3 * (size_t(y) * width + x) + c] = std::uint8_t(m ? v * 255 / m : 0);
      }
    }
  return s;
}

// A program running in the background, ended (SIGTERM) when this goes out of scope.
class Background {
 public:
  Background(const std::string& command, const std::string& log) {
    pid_ = ::fork();
    if (pid_ == 0) {
      const std::string line = "exec " + command + " >" + log + " 2>&1";
      ::execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
  }
  ~Background() {
    if (pid_ <= 0 || !running()) return;
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  bool running() {
    if (done_) return false;
    int status = 0;
    done_ = ::waitpid(pid_, &status, WNOHANG) == pid_;
    return !done_;
  }

 private:
  pid_t pid_ = -1;
  bool done_ = false;
};

// The shot as a binary PPM (P6), for a look at a failure.
void writePpm(const Screen& s, const std::string& file) {
  std::ofstream out(file, std::ios::binary);
  out << "P6\n" << s.width << " " << s.height << "\n255\n";
  out.write(reinterpret_cast<const char*>(s.rgb.data()), std::streamsize(s.rgb.size()));
}

void sleepFor(double seconds) { std::this_thread::sleep_for(std::chrono::duration<double>(seconds)); }

class Motion : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(Motion, TheDefaultWindowRunMovesWithinSeconds) {
  const char* fb = std::getenv("SF_XVFB_SCREEN");
  ASSERT_TRUE(fb && *fb) << "SF_XVFB_SCREEN: the -fbdir file of the display (CMakeLists.txt sets it)";
  const std::string dir = sf::test::scratchDir(), log = dir + "/run.log";
  Background run(sf::test::program(GetParam()), log);
  sleepFor(kFirstShot);
  ASSERT_TRUE(run.running()) << GetParam() << " ended before the first shot:\n" << sf::test::readText(log);
  const Screen first = readScreen(fb);
  sleepFor(kInterval);
  ASSERT_TRUE(run.running()) << GetParam() << " ended before the second shot:\n" << sf::test::readText(log);
  const Screen second = readScreen(fb);
  ASSERT_TRUE(first.failure.empty()) << first.failure;
  ASSERT_TRUE(second.failure.empty()) << second.failure;
  ASSERT_EQ(first.width, Window::kWidth) << "the screen is the window's size (CMakeLists.txt), so the window fills it";
  ASSERT_EQ(first.height, Window::kHeight);
  writePpm(first, dir + "/first.ppm");
  writePpm(second, dir + "/second.ppm");

  // The field's part: everything left of the panel.
  const int fieldWidth = Window::kWidth - int(Window::kPanelWidth);
  long moved = 0, lit = 0;
  for (int y = 0; y < first.height; ++y)
    for (int x = 0; x < fieldWidth; ++x) {
      int change = 0, light = 0;
      for (int c = 0; c < 3; ++c) {
        change = std::max(change, std::abs(int(first.at(x, y)[c]) - int(second.at(x, y)[c])));
        light = std::max(light, int(second.at(x, y)[c]));
      }
      moved += change > kChanged;
      lit += light > kChanged;
    }
  const long field = long(fieldWidth) * first.height;
  const double share = double(moved) / double(field);
  std::printf("%s: %.2f %% of the field's %ld pixels changed by more than %d/255 in %g s (%.1f %% of them lit at the second shot)\n",
              GetParam(), 100 * share, field, kChanged, kInterval, 100.0 * lit / field);
  EXPECT_GT(lit, 0) << "the field is black: was it drawn? (the shots: " << dir << "/first.ppm, second.ppm) the run said:\n"
                    << sf::test::readText(log);
  EXPECT_GE(share, kMovedShare) << GetParam() << "'s picture stood still between " << kFirstShot << " s and "
                                << kFirstShot + kInterval << " s (the shots: " << dir << "/first.ppm, second.ppm); the run said:\n"
                                << sf::test::readText(log);
}

// One ctest entry per chapter (CMakeLists.txt filters by the name after the slash).
INSTANTIATE_TEST_SUITE_P(EveryChapter, Motion,
                         ::testing::Values("ch00_hello_grid", "ch01_advection", "ch02_density_pressure", "ch03_one_pass_smoke",
                                           "ch04_splatting", "ch05_pic_flip_liquid", "ch06_shallow_water", "ch07_obstacles"),
                         [](const ::testing::TestParamInfo<const char*>& info) { return std::string(info.param); });
