// The output contract of every chapter program (DESIGN §4, book/00-hello-grid.md) on a grid that
// can tell: 5 cells wide and 3 high, so a swapped shape, a transposed or flipped dump or picture
// cannot pass, with known values (negative ones among them) and a dt that changes every step.
// The program is sf::app::run itself, with a small probe chapter in place of a real one; the
// files are read back with the tests' own readers.
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <regex>

#include "app/session.h"
#include "cpu/points.h"
#include "gl/field.h"
#include "gl/pass.h"
#include "support/csv.h"
#include "support/gl_environment.h"
#include "support/npy.h"
#include "support/png.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using sf::cpu::Grid;

namespace {

constexpr int kWidth = 5, kHeight = 3;
constexpr double kDx = 1.0 / kWidth;            // the domain is [0, 1] across its width
constexpr float kFlowU = 0.3f, kFlowV = -0.4f;  // |u| = 0.5 everywhere

// The probe's cells at the start: value(x, y) = x + 5y - 5, so -5 at the bottom left, 9 at the
// top right, negative along the bottom row; their sum is 30.
float startValue(int x, int y) { return float(x + kWidth * y - 5); }

// A solver with nothing to solve: each step adds 1 to the middle cell (so the mass grows by dx²
// a step) and step n takes dt = n * base, as a solver choosing its dt each step would.
class Probe final : public sf::app::Simulation {
 public:
  explicit Probe(const sf::app::Setup& s)
      : base_(s.params.number("dt")), dt_(base_), value_(kHeight, kWidth), u_(Grid::Constant(kHeight, kWidth, kFlowU)),
        v_(Grid::Constant(kHeight, kWidth, kFlowV)), field_({kWidth, kHeight, 1, 1, sf::gl::Precision::F32}),
        display_(sf::gl::Program::fullscreen(s.shaders, "lib/display.frag")) {
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) value_(y, x) = startValue(x, y);
    field_.upload(value_);
  }
  void step() override {
    dt_ = base_ * double(++taken_);
    value_(1, 2) += 1;
    field_.upload(value_);
  }
  double dt() const override { return dt_; }
  double dx() const override { return kDx; }
  int width() const override { return kWidth; }
  int height() const override { return kHeight; }
  // Grey (colormap 1) from -5 (black) to 9 (white): the start's coldest and hottest cells.
  sf::gl::ColormapUse draw() override { return sf::gl::drawColormap(display_, field_, 0, -5.0f, 9.0f, 1); }
  sf::gl::PassList& passes() override { return passes_; }
  std::vector<sf::cpu::NamedArray> fields() override {
    // Three particles, so that a particle array's [N, 2] shape cannot pass for [2, N].
    sf::cpu::Points x(3, 2);
    x << 0.1f, 0.2f, 0.3f, 0.4f, 0.5f, -0.6f;
    return {sf::cpu::NamedArray::fromGrid("value", value_), sf::cpu::NamedArray::fromGrid("u", u_), sf::cpu::namedPoints("particles_x", x)};
  }
  sf::cpu::Diagnostics diagnose() override { return sf::cpu::diagnose(value_, &u_, &v_, kDx); }

 private:
  double base_, dt_;
  long taken_ = 0;
  Grid value_, u_, v_;
  sf::gl::Field field_;
  sf::gl::Program display_;
  sf::gl::PassList passes_;
};

sf::app::Chapter probeChapter() {
  return {"probe", "a 5 x 3 grid of known values",
          [](sf::app::Registry& p) { p.addFloat("dt", 0.01, 1e-4, 1, "s", "dt of step n is n times this"); },
          [](const sf::app::Setup& s) { return std::make_unique<Probe>(s); },
          {}};
}

// The chapter program's run() on the probe, in this process; it makes its own context, so the
// shared one is made current again afterwards.
int runProbe(std::vector<std::string> args) {
  args.insert(args.begin(), "probe");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  const int code = sf::app::run(int(argv.size()), argv.data(), probeChapter());
  sf::test::context().makeCurrent();
  return code;
}

struct Rgb {
  int r, g, b;
};
Rgb pixel(const sf::test::Png& png, int x, int row) {
  const unsigned char* p = png.at(x, row);
  return {p[0], p[1], p[2]};
}

}  // namespace

// Each test runs the probe into its own scratch folder (ctest runs the tests in parallel
// processes, so they cannot share one run); a run of a 5 x 3 grid costs a context, ~0.1 s.
class IoContract : public ::testing::Test {
 protected:
  static constexpr int kSteps = 4, kScale = 4;
  void SetUp() override {
    dir_ = sf::test::scratchDir();
    ASSERT_EQ(runProbe({"--headless", "--steps", std::to_string(kSteps), "--scale", std::to_string(kScale), "--dump",
                        (dir_ / "dump").string(), "--stats", (dir_ / "stats.csv").string(), "--png", (dir_ / "last.png").string()}),
              0);
  }
  // The probe's middle cell after `steps` steps; every other cell keeps its start value.
  static float expected(int x, int y, int steps) { return startValue(x, y) + (x == 2 && y == 1 ? float(steps) : 0.0f); }
  fs::path dir_;
};

TEST_F(IoContract, DumpIsRowMajorYThenXWithRowZeroAtTheBottom) {
  const sf::test::Npy value = sf::test::loadNpy(dir_ / "dump/value.npy");
  EXPECT_EQ(value.descr, "<f4");
  EXPECT_FALSE(value.fortranOrder);
  ASSERT_EQ(value.shape, (std::vector<size_t>{kHeight, kWidth})) << "[rows = y, columns = x]";
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) EXPECT_EQ(value.at(size_t(y), size_t(x)), expected(x, y, kSteps)) << "cell x = " << x << ", y = " << y;
  EXPECT_EQ(value.at(0, 0), -5.0f) << "[0, 0] is the bottom-left cell";
  EXPECT_EQ(value.at(2, 4), 9.0f) << "[2, 4] is the top-right cell";
}

TEST_F(IoContract, FieldsJsonDescribesEachFileShapeAndAxes) {
  const std::string json = sf::test::readText(dir_ / "dump/fields.json");
  for (const char* name : {"value", "u"}) {
    const std::regex entry(std::string(R"(\{"name": ")") + name + R"(", "file": ")" + name +
                           R"(\.npy", "axes": "y,x", "shape": \[3, 5\]\})");
    EXPECT_TRUE(std::regex_search(json, entry)) << name << " in\n" << json;
    EXPECT_EQ(sf::test::loadNpy(dir_ / "dump" / (std::string(name) + ".npy")).shape, (std::vector<size_t>{3, 5})) << name;
  }
  EXPECT_NE(json.find("y = 0 the bottom row"), std::string::npos) << json;
  // Particle arrays (DESIGN §4): [N, 2], one row per particle, described like the grids.
  EXPECT_TRUE(std::regex_search(json, std::regex(R"(\{"name": "particles_x", "file": "particles_x\.npy", "axes": "particle,component", "shape": \[3, 2\]\})")))
      << json;
  EXPECT_NE(json.find("particle arrays are [N, 2]"), std::string::npos) << json;
  const sf::test::Npy particles = sf::test::loadNpy(dir_ / "dump/particles_x.npy");
  ASSERT_EQ(particles.shape, (std::vector<size_t>{3, 2}));
  EXPECT_EQ(particles.at(1, 0), 0.3f) << "row 1 is the second particle, column 0 its x";
  EXPECT_EQ(particles.at(2, 1), -0.6f);
  EXPECT_NE(json.find("\"step\": 4"), std::string::npos) << json;
  EXPECT_NE(json.find("\"dx\": 0.2"), std::string::npos) << json;
}

TEST_F(IoContract, PngShowsTheBottomLeftCellAtTheBottomLeft) {
  const sf::test::Png png = sf::test::loadPng(dir_ / "last.png");
  ASSERT_FALSE(png.rgba.empty()) << png.failure;
  const int w = png.width, h = png.height;
  EXPECT_EQ(w, kWidth * kScale);
  EXPECT_EQ(h, kHeight * kScale);
  // Grey levels 255 (v + 5) / 14, as 8 bits: the GPU may round either way (±1).
  auto grey = [](float v) { return 255.0 * (v + 5) / 14; };
  const struct {
    const char* where;
    int x, row;  // in the PNG, whose row 0 is the top
    float value;
  } corners[] = {{"bottom left", 0, h - 1, -5}, {"bottom right", w - 1, h - 1, -1}, {"top left", 0, 0, 5}, {"top right", w - 1, 0, 9}};
  for (const auto& c : corners) {
    const Rgb p = pixel(png, c.x, c.row);
    EXPECT_NEAR(p.r, grey(c.value), 1.0) << c.where;
    EXPECT_EQ(p.r, p.g) << c.where;
    EXPECT_EQ(p.r, p.b) << c.where;
  }
}

TEST_F(IoContract, StatsColumnsAgreeWithEachOtherAndWithTheKnownField) {
  const sf::test::Csv stats = sf::test::readCsv(dir_ / "stats.csv");
  const auto step = stats.numbers("step"), t = stats.numbers("t"), dt = stats.numbers("dt"), mass = stats.numbers("mass"),
             drift = stats.numbers("mass_drift"), speed = stats.numbers("max_speed"), cfl = stats.numbers("cfl"),
             energy = stats.numbers("kinetic_energy"), divergence = stats.numbers("divergence_l2"),
             nans = stats.numbers("nan_count"), gpu = stats.numbers("gpu_ms"), realtime = stats.numbers("realtime_factor");
  ASSERT_EQ(step.size(), size_t(kSteps + 1)) << "the initial state and one row per step";
  EXPECT_EQ(stats.comments.front(), "chapter probe");
  EXPECT_NE(std::find(stats.comments.begin(), stats.comments.end(), "param dt=0.01"), stats.comments.end());
  // The CSV holds 9 significant digits: relations hold to a few parts in 1e9 of the values.
  const double digits = 1e-8;
  const double mass0 = 30 * kDx * kDx;  // the start's values sum to 30 (the bottom row is negative)
  for (int n = 0; n <= kSteps; ++n) {
    SCOPED_TRACE("row " + std::to_string(n));
    EXPECT_EQ(step[n], n);
    // dt: step n took n * 0.01 s (row 0: the step about to be taken); t: their running sum.
    EXPECT_NEAR(dt[n], 0.01 * std::max(n, 1), digits);
    EXPECT_NEAR(t[n], n == 0 ? 0.0 : t[n - 1] + dt[n], digits);
    EXPECT_NEAR(t[n], 0.01 * n * (n + 1) / 2, digits);
    // mass: the signed sum of value * dx², the middle cell 1 heavier each step.
    EXPECT_NEAR(mass[n], (30 + n) * kDx * kDx, digits);
    EXPECT_NEAR(drift[n], (mass[n] - mass[0]) / mass[0], digits);
    EXPECT_NEAR(drift[n], (mass[n] - mass0) / mass0, digits);
    // The flow (0.3, -0.4): |u| = 0.5 in fp32, uniform (no divergence); cfl = |u| dt / dx.
    EXPECT_NEAR(speed[n], 0.5, 1e-7);
    EXPECT_NEAR(cfl[n], speed[n] * dt[n] / kDx, digits);
    // kinetic energy: the sum of ½ ρ |u|² dx² with ρ the value field, ½ · 0.25 · mass here.
    EXPECT_NEAR(energy[n], 0.125 * mass[n], 1e-7);
    EXPECT_EQ(divergence[n], 0);
    EXPECT_EQ(nans[n], 0);
  }
  EXPECT_EQ(gpu[0], 0) << "no passes have run at row 0";
  // realtime_factor: simulated seconds per wall second of stepping so far: none at row 0, then
  // positive and finite (how fast the machine is, the test cannot know).
  EXPECT_EQ(realtime[0], 0) << "no step has run at row 0";
  for (int n = 1; n <= kSteps; ++n) EXPECT_TRUE(std::isfinite(realtime[n]) && realtime[n] > 0) << "row " << n << ": " << realtime[n];
}

TEST(IoContractProbe, UnwritablePngIsBadInput) {
  EXPECT_EQ(runProbe({"--headless", "--steps", "1", "--png", "/proc/probe.png"}), 2);
}
