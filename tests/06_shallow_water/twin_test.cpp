// Chapter 06's CPU twins (shallow_water_cpu.cpp, ground.cpp) against answers that do not come from
// their code: the ground's formulas and a PNG written here, the seeded volume against the
// integral of the initial height in closed form, the force of a linear surface (-g times its
// slope) and of a lake at rest (zero), the normal of a plane, a uniform fill's height through the
// wall correction, the dam breaks' closed forms against their own conservation laws, the 1D
// solver against them (with its convergence order) and against sqrt(g H). No OpenGL: the GPU
// passes are judged against these twins by shallow_water_test.cpp. Suites are named Twin* so that
// `ctest -L ch06 -R Twin` runs them alone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/errors.h"
#include "app/files.h"
#include "shallow_water_cpu.h"
#include "support/error_message.h"
#include "support/run_command.h"

using namespace shallow_water;

namespace {

constexpr double kPi = 3.141592653589793;

sf::app::Scene sceneOf(const std::string& text) { return sf::app::Scene::load(sf::test::scratchFile("scene.toml", text)); }

// The message of the UsageError that reading `text` with `read` throws ("" if none).
template <typename Read>
std::string usageError(const std::string& text, Read read) {
  return sf::test::messageOf<sf::app::UsageError>([&] { read(sceneOf(text)); }, "");
}

// A plane s = a + px x + py y on the cell centres of an n x n grid.
Grid plane(int n, double a, double px, double py) {
  Grid s(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) s(j, i) = float(a + px * (i + 0.5) / n + py * (j + 0.5) / n);
  return s;
}

Ground bumpGround(double peak) {
  Ground b;
  b.kind = Ground::Bump;
  b.x = 0.4, b.y = 0.6, b.radius = 0.3, b.peak = peak;
  return b;
}

}  // namespace

// ---- the ground -------------------------------------------------------------------------------

TEST(TwinGround, EachKindFollowsItsFormula) {
  Ground flat = readGround(sceneOf("[ground]\nkind = \"flat\"\nheight = 0.03\n"));
  EXPECT_DOUBLE_EQ(groundAt(flat, 0.1, 0.9), 0.03);
  EXPECT_DOUBLE_EQ(groundAt(readGround(sceneOf("")), 0.3, 0.3), 0.0) << "no [ground]: flat at 0";

  Ground slope = readGround(sceneOf("[ground]\nkind = \"slope\"\nheight = 0.01\nrise = 0.2\n"));
  EXPECT_NEAR(groundAt(slope, 0.25, 0.7), 0.01 + 0.2 * 0.25, 1e-15);
  EXPECT_NEAR(groundAt(slope, 0.75, 0.1), 0.01 + 0.2 * 0.75, 1e-15) << "b depends on x only";

  Ground bump = readGround(sceneOf("[ground]\nkind = \"bump\"\nheight = 0.02\nx = 0.3\ny = 0.6\nradius = 0.2\npeak = 0.08\n"));
  EXPECT_NEAR(groundAt(bump, 0.3, 0.6), 0.02 + 0.08, 1e-15);
  // half the radius out, along y: (1 - 1/4)^2 of the peak
  EXPECT_NEAR(groundAt(bump, 0.3, 0.7), 0.02 + 0.08 * 0.5625, 1e-12);
  EXPECT_NEAR(groundAt(bump, 0.3 + 0.1 * std::sqrt(0.5), 0.6 + 0.1 * std::sqrt(0.5)), 0.02 + 0.08 * 0.5625, 1e-12);
  EXPECT_DOUBLE_EQ(groundAt(bump, 0.3, 0.81), 0.02) << "outside the radius: the base";

  // groundGrid reads the cell centres
  const Grid b = groundGrid(slope, 8);
  EXPECT_FLOAT_EQ(b(5, 3), float(0.01 + 0.2 * 3.5 / 8));
}

TEST(TwinGround, AnImageIsStretchedOverTheBoxTopRowAtTheTop) {
  // 2 x 2 grey pixels, written bottom-up (writePng's order): bottom row 0 and 51, top row 102 and 255.
  const std::string dir = sf::test::scratchDir();
  const std::vector<std::uint8_t> grey = {0, 51, 102, 255};
  std::vector<std::uint8_t> rgba;
  for (std::uint8_t v : grey)
    for (std::uint8_t c : {v, v, v, std::uint8_t(255)}) rgba.push_back(c);
  sf::app::writePng(dir + "/map.png", 2, 2, rgba);
  sf::test::writeText(dir + "/scene.toml", "[ground]\nkind = \"image\"\nfile = \"map.png\"\nheight = 0.01\nscale = 0.5\n");
  const Ground g = readGround(sf::app::Scene::load(dir + "/scene.toml"));
  // pixel centres at 1/4 and 3/4 of the box
  EXPECT_NEAR(groundAt(g, 0.25, 0.25), 0.01, 1e-7);
  EXPECT_NEAR(groundAt(g, 0.75, 0.25), 0.01 + 0.5 * 0.2, 1e-7);
  EXPECT_NEAR(groundAt(g, 0.25, 0.75), 0.01 + 0.5 * 0.4, 1e-7);
  EXPECT_NEAR(groundAt(g, 0.75, 0.75), 0.01 + 0.5 * 1.0, 1e-7);
  // bilinear between them: the middle is the mean of the four
  EXPECT_NEAR(groundAt(g, 0.5, 0.5), 0.01 + 0.5 * (0 + 0.2 + 0.4 + 1.0) / 4, 1e-6);
  // beyond the outer pixel centres: the edge pixel (clamped)
  EXPECT_NEAR(groundAt(g, 0.95, 0.95), 0.01 + 0.5, 1e-7);
}

TEST(TwinGround, BadInputNamesTheLine) {
  auto read = [](const sf::app::Scene& s) { readGround(s); };
  std::string e = usageError("[ground]\nkind = \"hill\"\n", read);
  EXPECT_NE(e.find("scene.toml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("\"slope\""), std::string::npos) << "lists the kinds: " << e;
  e = usageError("[ground]\nkind = \"bump\"\nradius = 0\n", read);
  EXPECT_NE(e.find("scene.toml:3:"), std::string::npos) << e;
  e = usageError("[ground]\nkind = \"slope\"\nrsie = 0.1\n", read);
  EXPECT_NE(e.find("rise"), std::string::npos) << "a misspelt key: " << e;
  e = usageError("[ground]\nkind = \"image\"\nfile = \"nowhere.png\"\n", read);
  EXPECT_NE(e.find("scene.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("nowhere.png"), std::string::npos) << e;
  // a file that is there but is not an image: stb's reason
  const std::string dir = sf::test::scratchDir();
  sf::test::writeText(dir + "/text.png", "this is not a picture\n");
  sf::test::writeText(dir + "/scene.toml", "[ground]\nkind = \"image\"\nfile = \"text.png\"\n");
  e.clear();
  try {
    readGround(sf::app::Scene::load(dir + "/scene.toml"));
  } catch (const sf::app::UsageError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("scene.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("text.png: "), std::string::npos) << "with stb's reason: " << e;
}

TEST(TwinGround, ReadPngGivesStbsReason) {
  const std::string dir = sf::test::scratchDir();
  sf::test::writeText(dir + "/bad.png", "no");
  try {
    sf::app::readPng(dir + "/bad.png");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.png: "), std::string::npos) << e.what();
  }
  // and reads back what writePng wrote, top row first
  sf::app::writePng(dir + "/ok.png", 1, 2, {10, 20, 30, 255, 40, 50, 60, 255});
  const sf::app::Image8 rgba = sf::app::readPng(dir + "/ok.png");
  ASSERT_EQ(rgba.pixels.size(), 8u);
  EXPECT_EQ(rgba.pixels[0], 40) << "row 0 of the file is the top: writePng's last row";
  EXPECT_EQ(rgba.pixels[4], 10);
}

// ---- the water --------------------------------------------------------------------------------

TEST(TwinWater, ALakeFillsUpToItsLevelAndShapesAddTheirHeight) {
  const Water w = readWater(sceneOf("[water]\nlevel = 0.1\n[[shape]]\nkind = \"box\"\nx = 0.25\ny = 0.5\nwidth = 0.5\nheight = 1.0\nvalue = 0.2\n"));
  EXPECT_DOUBLE_EQ(w.level, 0.1);
  ASSERT_EQ(w.shapes.size(), 1u);
  const Ground b = bumpGround(0.15);  // its top (0.15) stands above the lake (0.1)
  EXPECT_NEAR(initialHeight(w, b, 0.9, 0.1), 0.1, 1e-15) << "far from the bump: the level";
  EXPECT_NEAR(initialHeight(w, b, 0.4, 0.6), 0.2, 1e-15) << "the bump's top is dry: only the box";
  EXPECT_NEAR(initialHeight(w, b, 0.6, 0.6), std::max(0.1 - groundAt(b, 0.6, 0.6), 0.0), 1e-15);
  EXPECT_NEAR(initialHeight(w, b, 0.1, 0.1), 0.1 - groundAt(b, 0.1, 0.1) + 0.2, 1e-15);
  const Grid h = initialHeightGrid(w, b, 16);
  EXPECT_FLOAT_EQ(h(3, 12), float(initialHeight(w, b, 12.5 / 16, 3.5 / 16)));
  // no shapes and no level: no water (not chapter 01's default disk)
  const Water none = readWater(sceneOf(""));
  EXPECT_TRUE(none.shapes.empty());
  EXPECT_EQ(initialHeight(none, Ground{}, 0.5, 0.75), 0.0);
}

TEST(TwinWater, BadInputNamesTheLine) {
  auto read = [](const sf::app::Scene& s) { readWater(s); };
  std::string e = usageError("[[shape]]\nkind = \"disk\"\nx = 0.5\ny = 0.5\nradius = 0.1\nvalue = -0.1\n", read);
  EXPECT_NE(e.find("negative initial height"), std::string::npos) << e;
  EXPECT_NE(e.find("scene.toml:"), std::string::npos) << e;
  e = usageError("[water]\nlevel = -0.05\n", read);
  EXPECT_NE(e.find("scene.toml:2:"), std::string::npos) << e;
  e = usageError("[[shape]]\nkind = \"disk\"\nx = 0.95\ny = 0.5\nradius = 0.1\nvalue = 0.1\n", read);
  EXPECT_NE(e.find("outside"), std::string::npos) << e;
  e = usageError("[water]\nlevle = 0.1\n", read);
  EXPECT_NE(e.find("level"), std::string::npos) << e;
  // a box that ends on the walls is inside
  EXPECT_EQ(usageError("[[shape]]\nkind = \"box\"\nx = 0.25\ny = 0.5\nwidth = 0.5\nheight = 1.0\nvalue = 0.1\n", read), "");
}

// The particles carry the volume of the water they were seeded in: sum h_p A = the integral of h0,
// here a lake of level L over the bump: L - peak * pi R^2 / 3 (the bump's volume, the integral of
// (1 - q^2)^2 over the disk, 2 pi R^2 / 6), the bump wholly under water. Each particle samples h0
// at a uniform point of its lattice cell: stratified sampling of a smooth function, whose error is
// far below 1e-4 of the volume at 64 across.
TEST(TwinWater, SeededParticlesCarryTheIntegralOfTheInitialHeight) {
  Water w;
  w.level = 0.1;
  const Ground b = bumpGround(0.05);
  const ParticleState p = seedWater(w, b, 64, 7, 100000);
  ASSERT_EQ(p.positions.rows(), 64 * 64) << "a lake covering the box: one particle per lattice cell";
  const double exact = 0.1 - 0.05 * kPi * 0.3 * 0.3 / 3;
  EXPECT_NEAR(particleVolume(p.heights, 64), exact, 1e-4 * exact);
  for (Eigen::Index k = 0; k < p.positions.rows(); ++k) {
    ASSERT_NEAR(p.heights(k, 0), initialHeight(w, b, p.positions(k, 0), p.positions(k, 1)), 1e-7);
    ASSERT_EQ(p.velocities(k, 0), 0.0f);
    ASSERT_EQ(p.velocities(k, 1), 0.0f);
  }
  // one particle in each lattice cell
  std::vector<int> seen(64 * 64, 0);
  for (Eigen::Index k = 0; k < p.positions.rows(); ++k) seen[size_t(int(p.positions(k, 1) * 64) * 64 + int(p.positions(k, 0) * 64))]++;
  for (int c : seen) ASSERT_EQ(c, 1);

  // a dam: only where there is water, and its volume the box's
  Water dam;
  dam.shapes = {advection::Shape{}};
  dam.shapes[0].kind = advection::Shape::Box;
  dam.shapes[0].x = 0.125, dam.shapes[0].y = 0.5, dam.shapes[0].width = 0.25, dam.shapes[0].height = 1.0, dam.shapes[0].value = 0.3;
  const ParticleState d = seedWater(dam, Ground{}, 64, 3, 100000);
  EXPECT_EQ(d.positions.rows(), 16 * 64);
  EXPECT_NEAR(particleVolume(d.heights, 64), 0.3 * 0.25, 1e-6);
  EXPECT_LE(d.positions.col(0).maxCoeff(), 0.25f);
}

TEST(TwinWater, TooManyParticlesIsAUsageErrorNamingTheCount) {
  Water w;
  w.level = 0.1;
  const std::string msg = sf::test::messageOf<sf::app::UsageError>([&] { seedWater(w, Ground{}, 40, 1, 1000); }, "no exception");
  EXPECT_NE(msg.find("1600"), std::string::npos) << msg;
}

// ---- the wall correction ------------------------------------------------------------------------

// A uniform fill of height H, on a regular lattice (ppc = 4, at the midpoints of a 2 x 2
// sub-lattice of every cell), splatted with m = liquidMass(ppc) x H, times the wall correction,
// gives H in every cell, the corners included, to the quadrature's error: the interior's error is
// that of the lattice's sum of W against its integral (measured: +0.05 % exponential, 0.000 %
// cubic), and at the walls that of the lattice's sum of the cut kernel against wallFraction's
// 8 x 8 midpoint rule (measured, largest in a corner: +0.39 % exponential, +0.65 % cubic); 1 %
// is the bound. Without the correction an edge cell is 28-33 % short and a corner 48-55 %.
TEST(TwinWallCorrection, AUniformFillSplatsItsHeightEverywhere) {
  const int n = 24, side = 2;
  const float l = 3, H = 0.2f;
  std::vector<float> xy;
  for (int j = 0; j < n * side; ++j)
    for (int i = 0; i < n * side; ++i) xy.push_back((i + 0.5f) / (n * side)), xy.push_back((j + 0.5f) / (n * side));
  Points x(Eigen::Index(xy.size() / 2), 2);
  std::copy(xy.begin(), xy.end(), x.data());
  for (Kernel kernel : {Kernel::Exponential, Kernel::CubicSpline}) {
    const float m = pic_flip::liquidMass(kernel, l, double(side * side));
    const Grid raw = splatting::splatDirect(x, Points::Zero(x.rows(), 2), m * H, kernel, l, n).density;
    const Grid h = raw * wallCorrection(n, kernel, l);
    const float interior = raw(n / 2, n / 2);
    EXPECT_NEAR(interior, H, 1e-3 * H);
    EXPECT_NEAR(h(n / 2, 0), H, 1e-2 * H) << "at a wall";
    EXPECT_NEAR(h(0, 0), H, 1e-2 * H) << "in a corner";
    EXPECT_NEAR(h(1, n - 2), H, 1e-2 * H) << "near a corner";
    EXPECT_NEAR(h.maxCoeff(), H, 1e-2 * H);
    EXPECT_NEAR(h.minCoeff(), H, 1e-2 * H);
    EXPECT_LT(raw(n / 2, 0), 0.75f * H) << "the splat alone is short at a wall";
  }
}

// ---- the height force -------------------------------------------------------------------------

// A surface s = h + b that is a plane pushes every interior cell by -g times its slope, whatever
// the ground under it (here a bump: h = s - b); at a wall the mirror halves the difference.
TEST(TwinHeightForces, ALinearSurfaceGivesMinusGTimesItsSlope) {
  const int n = 32;
  const float dx = 1.0f / n, dt = 0.01f, g = 9.81f;
  const double px = 0.03, py = -0.05;
  const Grid s = plane(n, 0.2, px, py);
  const Grid b = groundGrid(bumpGround(0.05), n);
  const Grid h = s - b;
  Velocity u{Grid::Constant(n, n, 0.1f), Grid::Constant(n, n, -0.2f)};
  const Velocity out = heightForces(u, h, b, g, {0, 0}, dt, dx);
  for (int j = 1; j < n - 1; ++j)
    for (int i = 1; i < n - 1; ++i) {
      ASSERT_NEAR(out.u(j, i), 0.1 - dt * g * px, 2e-6) << i << "," << j;
      ASSERT_NEAR(out.v(j, i), -0.2 - dt * g * py, 2e-6) << i << "," << j;
    }
  // at the west wall the cell beyond is the edge cell itself: (s1 - s0) / 2dx, half the slope
  EXPECT_NEAR(out.u(n / 2, 0), 0.1 - dt * g * px / 2, 2e-6);
  EXPECT_NEAR(out.u(n / 2, n - 1), 0.1 - dt * g * px / 2, 2e-6);
  EXPECT_NEAR(out.v(0, n / 2), -0.2 - dt * g * py / 2, 2e-6);
  EXPECT_NEAR(out.v(n - 1, n / 2), -0.2 - dt * g * py / 2, 2e-6);
  EXPECT_NEAR(out.u(n / 2, n / 2 + 1), 0.1 - dt * g * px, 2e-6) << "the walls pass is not applied here";
}

TEST(TwinHeightForces, TheUserForceAddsDtFAndGravityScales) {
  const int n = 16;
  const Grid flat = Grid::Constant(n, n, 0.1f), b = Grid::Zero(n, n);
  Velocity u{Grid::Zero(n, n), Grid::Zero(n, n)};
  const Velocity f = heightForces(u, flat, b, 9.81f, {0.5f, -1.5f}, 0.02f, 1.0f / n);
  EXPECT_TRUE(((f.u - 0.01f).abs() < 1e-7f).all());
  EXPECT_TRUE(((f.v + 0.03f).abs() < 1e-7f).all());
  // twice g, twice the push
  const Grid s = plane(n, 0.1, 0.04, 0);
  const float du1 = heightForces(u, s, b, 1.0f, {0, 0}, 0.1f, 1.0f / n).u(5, 5);
  const float du2 = heightForces(u, s, b, 2.0f, {0, 0}, 0.1f, 1.0f / n).u(5, 5);
  EXPECT_NEAR(du1, -0.1 * 0.04, 1e-7);
  EXPECT_NEAR(du2, 2 * du1, 1e-7);
}

// Well balanced: a lake at rest over any ground (h = L - b where wet, h + b = L to rounding) feels
// no force, to the rounding of h + b: |du| <= dt g 2 ulp(L) / (2 dx).
TEST(TwinHeightForces, ALakeAtRestOverUnevenGroundStaysAtRest) {
  const int n = 48;
  const float dx = 1.0f / n, dt = 0.01f, g = 9.81f, L = 0.12f;
  Ground slope;
  slope.kind = Ground::Slope, slope.rise = 0.05;
  for (const Ground& ground : {bumpGround(0.05), slope}) {
    const Grid b = groundGrid(ground, n);
    const Grid h = (L - b).max(0.0f);
    const Velocity out = heightForces({Grid::Zero(n, n), Grid::Zero(n, n)}, h, b, g, {0, 0}, dt, dx);
    const float ulp = std::nextafter(L, 1.0f) - L;
    const float bound = dt * g * 2 * ulp / (2 * dx);
    EXPECT_LE(out.u.abs().maxCoeff(), bound);
    EXPECT_LE(out.v.abs().maxCoeff(), bound);
  }
}

// ---- the mesh normal ----------------------------------------------------------------------------

TEST(TwinMeshNormal, APlanesNormalIsThePlanesNormalAtAnyResolution) {
  const double px = 0.3, py = -0.7, scale = 2.5;
  const Eigen::Vector3f exact = Eigen::Vector3f(float(-scale * px), float(-scale * py), 1.0f).normalized();
  for (int n : {16, 64}) {
    const Grid s = plane(n, 0.1, px, py);
    for (auto [i, j] : {std::pair{3, 5}, std::pair{n / 2, n / 3}, std::pair{n - 2, 1}}) {
      const Eigen::Vector3f m = meshNormal(s, i, j, 1.0f / n, float(scale));
      EXPECT_NEAR(m.norm(), 1.0f, 1e-6f);
      EXPECT_NEAR((m - exact).norm(), 0.0f, 1e-5f) << n << ": " << m.transpose() << " vs " << exact.transpose();
    }
  }
  // flat: straight up
  const Eigen::Vector3f up = meshNormal(Grid::Constant(8, 8, 0.3f), 0, 7, 1.0f / 8, 3.0f);
  EXPECT_EQ(up, Eigen::Vector3f(0, 0, 1));
  // at the wall the mirror: a plane rising along x has half its slope in the edge cell
  const Grid s = plane(32, 0, 0.4, 0);
  const Eigen::Vector3f edge = meshNormal(s, 0, 10, 1.0f / 32, 1.0f);
  EXPECT_NEAR(edge.x() / edge.z(), -0.2f, 1e-5f);
}

// ---- the time step ------------------------------------------------------------------------------

TEST(TwinTimeStep, TheGravityWavesCflLimit) {
  EXPECT_NEAR(timeStepLimit(1.0 / 64, 9.81, 0.1, 0.0), (1.0 / 64) / std::sqrt(0.981), 1e-15);
  EXPECT_NEAR(timeStepLimit(0.01, 4.0, 0.25, 1.0), 0.01 / 2.0, 1e-15);
  EXPECT_TRUE(std::isinf(timeStepLimit(0.01, 9.81, 0.0, 0.0)));
}

TEST(TwinLiquidMass, AFractionOfAParticleACell) {
  for (Kernel k : {Kernel::Exponential, Kernel::CubicSpline})
    EXPECT_NEAR(pic_flip::liquidMass(k, 3, 0.25), 1.0 / (0.25 * 9 * splatting::kernelIntegral(k)), 1e-6);
}

// ---- the exact dam breaks ---------------------------------------------------------------------

namespace {

// The integral of h(x, t) over [a, b] by Simpson's rule on `n` intervals (even).
template <typename H>
double integrate(H h, double a, double b, int n = 20000) {
  const double step = (b - a) / n;
  double sum = h(a) + h(b);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4 : 2) * h(a + k * step);
  return sum * step / 3;
}

constexpr double kG = 9.81;

}  // namespace

// Ritter's fan against the conservation laws it must satisfy (not its own formula): the volume
// stays h0 x0 while the fan is inside the box; the front is at x0 + 2 t sqrt(g h0), where the depth
// falls to zero; the Riemann invariant u + 2 sqrt(g h) = 2 sqrt(g h0) across the fan; and
// h_t + (h u)_x = 0 at points inside it (centred differences, step 1e-5).
TEST(TwinRitter, ConservesVolumeAndItsFrontRunsAtTwiceTheWaveSpeed) {
  const double h0 = 0.1, x0 = 0.4, c0 = std::sqrt(kG * h0);
  for (double t : {0.05, 0.1, 0.2}) {
    const double v = integrate([&](double x) { return ritter(x, t, h0, x0, kG).h; }, 0, 1, 200000);
    EXPECT_NEAR(v, h0 * x0, 1e-6) << "t = " << t;
    const double front = x0 + 2 * t * c0;
    EXPECT_GT(ritter(front - 1e-6, t, h0, x0, kG).h, 0.0);
    EXPECT_LT(ritter(front - 1e-6, t, h0, x0, kG).h, 1e-9);
    EXPECT_EQ(ritter(front + 1e-6, t, h0, x0, kG).h, 0.0);
    EXPECT_NEAR(ritter(x0 - t * c0 - 1e-9, t, h0, x0, kG).h, h0, 1e-12) << "the fan's upstream end";
    EXPECT_NEAR(ritter(x0 - t * c0 + 1e-7, t, h0, x0, kG).h, h0, 1e-6) << "continuous there";
    for (double s : {-0.8, -0.3, 0.2, 0.9, 1.7}) {  // points of the fan, in units of c0 t
      const double x = x0 + s * c0 * t;
      const State1D a = ritter(x, t, h0, x0, kG);
      EXPECT_NEAR(a.u + 2 * std::sqrt(kG * a.h), 2 * c0, 1e-12);
      const double e = 1e-5;
      const double ht = (ritter(x, t + e, h0, x0, kG).h - ritter(x, t - e, h0, x0, kG).h) / (2 * e);
      const State1D r = ritter(x + e, t, h0, x0, kG), l = ritter(x - e, t, h0, x0, kG);
      const double qx = (r.h * r.u - l.h * l.u) / (2 * e);
      EXPECT_NEAR(ht + qx, 0.0, 1e-6 * c0 * h0 / (c0 * t)) << "mass at s = " << s;
    }
  }
  EXPECT_NEAR(ritter(0.45, 0.1, h0, x0, kG).h, 4 / (9 * kG) * std::pow(c0 - 0.05 / 0.2, 2), 1e-12) << "validation.md's formula";
}

namespace {
// Where Stoker's bore stands at time t: the largest x with h above the mean of its two sides.
double boreAt(double t, double hL, double hR, double x0) {
  double lo = x0, hi = 1e3;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (stoker(mid, t, hL, hR, x0, kG).h > hR * 1.0000001 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

// Stoker's wet bed: the bore found in the profile (where the depth drops to h_R) moves at a speed
// s with which the middle state (h_m, u_m) and the still water ahead satisfy both
// Rankine-Hugoniot conditions, s (h_m - h_R) = h_m u_m (mass) and s h_m u_m = h_m u_m^2 +
// g (h_m^2 - h_R^2) / 2 (momentum); the rarefaction meets the middle state continuously; the
// volume is conserved; and as h_R -> 0 the profile tends to Ritter's.
TEST(TwinStoker, TheBoreKeepsMassAndMomentumAndTheDryLimitIsRitter) {
  const double x0 = 0.5;
  for (double ratio : {0.5, 0.1, 0.02}) {
    const double hL = 0.1, hR = ratio * hL, t = 0.1;
    const double s1 = boreAt(t, hL, hR, x0), s2 = boreAt(2 * t, hL, hR, x0);
    const double speed = (s2 - s1) / t;
    EXPECT_NEAR(s1 - x0, speed * t, 1e-9) << "the bore starts at the dam";
    const State1D m = stoker(s1 - 1e-9, t, hL, hR, x0, kG);  // just behind it
    EXPECT_NEAR(stoker(s1 + 1e-9, t, hL, hR, x0, kG).h, hR, 1e-15);
    EXPECT_GT(m.h, hR);
    EXPECT_LT(m.h, hL);
    EXPECT_NEAR(speed * (m.h - hR), m.h * m.u, 1e-9) << "mass, h_R/h_L = " << ratio;
    EXPECT_NEAR(speed * m.h * m.u, m.h * m.u * m.u + 0.5 * kG * (m.h * m.h - hR * hR), 1e-9) << "momentum";
    // the rarefaction's tail is the middle state: u + 2c carried from the left
    const double cm = std::sqrt(kG * m.h), tail = x0 + (m.u - cm) * t;
    EXPECT_NEAR(stoker(tail - 1e-9, t, hL, hR, x0, kG).h, m.h, 1e-7);
    EXPECT_NEAR(m.u + 2 * cm, 2 * std::sqrt(kG * hL), 1e-9);
    const double v = integrate([&](double x) { return stoker(x, t, hL, hR, x0, kG).h; }, 0, 1, 200000);
    EXPECT_NEAR(v, hL * x0 + hR * (1 - x0), 2e-6 * hL) << "volume";
  }
  // h_R -> 0: Ritter's profile, away from the front
  const double hL = 0.1, t = 0.1;
  double worst = 0;
  for (double x = 0.2; x < 0.5 + 1.5 * std::sqrt(kG * hL) * t; x += 0.01)
    worst = std::max(worst, std::abs(stoker(x, t, hL, 1e-7 * hL, x0, kG).h - ritter(x, t, hL, x0, kG).h));
  EXPECT_LT(worst, 0.01 * hL);
}

// ---- the 1D finite-volume solver ------------------------------------------------------------

namespace {

Profile1D damBreak(int n, double hL, double hR, double x0) {
  Profile1D p{std::vector<double>(size_t(n)), std::vector<double>(size_t(n), 0.0)};
  for (int i = 0; i < n; ++i) p.h[i] = (i + 0.5) / n < x0 ? hL : hR;
  return p;
}

// The L1 distance between a profile and an exact h(x), sum |h_i - h(x_i)| dx.
template <typename Exact>
double l1(const Profile1D& p, Exact exact) {
  const int n = int(p.h.size());
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += std::abs(p.h[i] - exact((i + 0.5) / n));
  return sum / n;
}

double volume1D(const Profile1D& p) {
  double v = 0;
  for (double h : p.h) v += h;
  return v / double(p.h.size());
}

}  // namespace

// First-order HLL converges to both exact dam breaks in L1 (h against the closed form at the cell
// centres): the error falls with every doubling, at an observed order between 0.5 and 1.2
// (measured at 100, 200, 400 cells, t = 0.15 s: Ritter 9.8e-4, 6.4e-4, 4.0e-4, order 0.62 and
// 0.66; Stoker with h_R = 0.2 h_L 1.15e-3, 6.7e-4, 3.9e-4, order 0.77 and 0.79: first order where
// the solution is smooth, less at the jumps and kinks, which a first-order scheme smears over
// O(sqrt(dx)) for the bore and the dry front).
TEST(TwinSolve1D, ConvergesToRitterAndStoker) {
  const double h0 = 0.1, x0 = 0.4, t = 0.15;
  for (double hR : {0.0, 0.02}) {
    std::vector<double> errors;
    for (int n : {100, 200, 400}) {
      const Profile1D p = solve1D(damBreak(n, h0, hR, x0), {}, kG, t);
      errors.push_back(hR == 0 ? l1(p, [&](double x) { return ritter(x, t, h0, x0, kG).h; })
                               : l1(p, [&](double x) { return stoker(x, t, h0, hR, x0, kG).h; }));
    }
    for (size_t k = 1; k < errors.size(); ++k) {
      const double order = std::log2(errors[k - 1] / errors[k]);
      EXPECT_GT(order, 0.5) << "h_R = " << hR << ", errors " << errors[k - 1] << " -> " << errors[k];
      EXPECT_LT(order, 1.2) << "h_R = " << hR;
    }
    EXPECT_LT(errors.back(), 0.02 * h0 * (0.4 + 2 * t * std::sqrt(kG * h0))) << "h_R = " << hR << ": under 2 % of the moving water's size";
    std::printf("solve1D against %s: L1 %.3e %.3e %.3e at 100, 200, 400 cells\n", hR == 0 ? "ritter" : "stoker", errors[0], errors[1], errors[2]);
  }
}

// Well balanced: a lake at rest over a bump, the bump's top standing out of the water (a dry
// island, wet-dry faces on both sides), stays at rest to rounding for a whole second of
// simulated time.
TEST(TwinSolve1D, ALakeAtRestOverABumpWithAnIslandStaysAtRest) {
  const int n = 200;
  const double level = 0.1;
  std::vector<double> b(static_cast<size_t>(n));
  Profile1D p{std::vector<double>(size_t(n)), std::vector<double>(size_t(n), 0.0)};
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) / n, r = (x - 0.5) / 0.2;
    b[i] = r * r < 1 ? 0.15 * (1 - r * r) * (1 - r * r) : 0.0;
    p.h[i] = std::max(level - b[i], 0.0);
  }
  const Profile1D out = solve1D(p, b, kG, 1.0);
  for (int i = 0; i < n; ++i) {
    ASSERT_LT(std::abs(out.u[i]), 1e-12) << i;
    if (p.h[i] > 0) ASSERT_NEAR(out.h[i] + b[i], level, 1e-13) << i;
    else ASSERT_EQ(out.h[i], 0.0) << "the island stays dry at " << i;
  }
}

// Closed walls: a dam break over a bump sloshes for two seconds, reflecting off both walls, and the
// volume changes by rounding only.
TEST(TwinSolve1D, ConservesVolumeBetweenClosedWalls) {
  const int n = 150;
  std::vector<double> b(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) b[i] = 0.03 * std::exp(-std::pow(((i + 0.5) / n - 0.7) / 0.1, 2));
  Profile1D p = damBreak(n, 0.1, 0.0, 0.3);
  const double before = volume1D(p);
  const Profile1D out = solve1D(p, b, kG, 2.0);
  EXPECT_NEAR(volume1D(out), before, 1e-14);
  double moving = 0;
  for (double u : out.u) moving = std::max(moving, std::abs(u));
  EXPECT_GT(moving, 0.01) << "it is still sloshing";
  EXPECT_GT(out.h[size_t(n - 1)], 0.0) << "the water reached the far wall";
}

// A small bump of height on still water of depth H splits into two waves that travel at
// sqrt(g H) (linear theory; the bump's amplitude, 1e-3 H, shifts it by 3/2 of that, 0.15 %): the
// right-going crest, located by a parabola through the three highest cells, between two times.
TEST(TwinSolve1D, ASmallBumpsWaveTravelsAtSqrtGH) {
  const int n = 1000;
  const double H = 0.05, a = 1e-3 * H, c = std::sqrt(kG * H);
  Profile1D p{std::vector<double>(size_t(n)), std::vector<double>(size_t(n), 0.0)};
  for (int i = 0; i < n; ++i) p.h[i] = H + a * std::exp(-std::pow(((i + 0.5) / n - 0.3) / 0.02, 2));
  auto crest = [&](const Profile1D& q) {
    int k = n / 2;
    for (int i = int(0.32 * n); i < n - 1; ++i)
      if (q.h[i] > q.h[k]) k = i;
    const double y0 = q.h[k - 1], y1 = q.h[k], y2 = q.h[k + 1];
    return (k + 0.5 + 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2)) / n;
  };
  const double t1 = 0.2, t2 = 0.6;
  const double x1 = crest(solve1D(p, {}, kG, t1)), x2 = crest(solve1D(p, {}, kG, t2));
  const double speed = (x2 - x1) / (t2 - t1);
  EXPECT_NEAR(speed, c, 0.02 * c) << "crest at " << x1 << " and " << x2;
  std::printf("small bump: crest speed %.5f, sqrt(g H) %.5f (%+.2f %%)\n", speed, c, 100 * (speed / c - 1));
}

// ---- the 2D steps -----------------------------------------------------------------------------

namespace {

// Particles on a regular lattice (`across` x `across`, at the lattice cells' midpoints) in the
// columns x < xEnd, each carrying `height`: a dam of that height, or with xEnd = 1 a still lake.
ParticleState latticeWater(int across, double xEnd, float height) {
  std::vector<float> xy;
  for (int j = 0; j < across; ++j)
    for (int i = 0; i < across; ++i)
      if ((i + 0.5) / across < xEnd) xy.push_back((i + 0.5f) / across), xy.push_back((j + 0.5f) / across);
  ParticleState p;
  p.positions = Points(Eigen::Index(xy.size() / 2), 2);
  std::copy(xy.begin(), xy.end(), p.positions.data());
  p.velocities = Points::Zero(p.positions.rows(), 2);
  p.heights = Points::Constant(p.positions.rows(), 1, height);
  return p;
}

StepOptions particleOptions(int n, int across, float dt) {
  StepOptions o;
  const double perCell = (double(across) / n) * (double(across) / n);  // particles a cell
  o.mass = pic_flip::liquidMass(o.kernel, o.radius, perCell);
  o.dt = dt;
  return o;
}

}  // namespace

// A still lake of uniform height, pushed by a uniform force f for one step: the grid's new
// velocity is dt f wherever the surface is flat (the interior, farther than l from the walls), zero normal to the walls in the edge cells (the walls
// pass), and an interior particle takes it (PIC and FLIP agree from rest) and moves by dt^2 f.
TEST(TwinStepParticles, AForcePushesAStillLakeUniformly) {
  const int n = 24, across = 24;
  const float dt = 2e-3f, H = 0.05f;
  const Vec2 f = {10.0f, -5.0f};
  ParticleState p = latticeWater(across, 1.0, H);
  const ParticleState start = p;
  StepOptions o = particleOptions(n, across, dt);
  o.force = f;
  const Grid ground = Grid::Zero(n, n), corr = wallCorrection(n, o.kernel, o.radius);
  const StepResult r = stepParticles(p, ground, corr, o, n);
  for (int j = 4; j < n - 4; ++j)
    for (int i = 4; i < n - 4; ++i) {
      ASSERT_NEAR(r.height(j, i), H, 1e-2 * H);  // one particle a cell: the lattice's sum of W is +0.7 % of its integral
      ASSERT_NEAR(r.after.u(j, i), dt * f.x, 1e-3 * dt * f.x) << i << "," << j;
      ASSERT_NEAR(r.after.v(j, i), dt * f.y, 1e-3 * dt * std::abs(f.y)) << i << "," << j;
    }
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(r.after.u(k, 0), 0.0f);
    EXPECT_EQ(r.after.u(k, n - 1), 0.0f);
    EXPECT_EQ(r.after.v(0, k), 0.0f);
    EXPECT_EQ(r.after.v(n - 1, k), 0.0f);
  }
  EXPECT_EQ(r.before.u.abs().maxCoeff(), 0.0f) << "u^n of a lake at rest";
  const Eigen::Index mid = (across / 2) * across + across / 2;
  EXPECT_NEAR(p.velocities(mid, 0), dt * f.x, 1e-3 * dt * f.x);
  EXPECT_NEAR(p.velocities(mid, 1), dt * f.y, 1e-3 * dt * std::abs(f.y));
  EXPECT_NEAR(p.positions(mid, 0) - start.positions(mid, 0), dt * dt * f.x, 2e-3 * dt * dt * f.x + 1.2e-7);  // + 2 ulp of the position
  EXPECT_NEAR(p.positions(mid, 1) - start.positions(mid, 1), dt * dt * f.y, 2e-3 * dt * dt * std::abs(f.y) + 1.2e-7);
  EXPECT_TRUE((p.heights.array() == start.heights.array()).all()) << "a particle's height never changes";
}

// The splat's mass, m = liquidMass(ppc) with ppc = (particles_across / n)^2 the particles a cell:
// a lake of depth H seeded by seedWater splats H and the grid holds the lake's volume, with
// fewer particles than cells and with more (a mass made for (n / particles_across)^2, the cells a
// particle, would be off by 3.2 and 0.32). The means over many cells average the jitter's noise
// away (measured at 24 and 48 across on 32^2: the interior's mean +0.65 % and -0.10 %, the volume
// -0.07 % and -0.06 %).
TEST(TwinStepParticles, ALakeSplatsItsDepthWhateverTheParticlesACell) {
  const int n = 32;
  const float H = 0.1f;
  Water lake;
  lake.level = H;
  for (int across : {24, 48}) {
    ParticleState p = seedWater(lake, Ground{}, across, 11, 100000);
    const StepOptions o = particleOptions(n, across, 1e-4f);
    const StepResult r = stepParticles(p, Grid::Zero(n, n), wallCorrection(n, o.kernel, o.radius), o, n);
    const double interior = r.height.block(4, 4, n - 8, n - 8).cast<double>().mean();
    EXPECT_NEAR(interior, H, 0.01 * H) << across << " across";
    EXPECT_NEAR(volume(r.height, 1.0f / n), H, 0.01 * H) << across << " across";
    std::printf("lake of %d across on %d^2: interior mean %.5f, volume %.5f (H = %.2f)\n", across, n, interior,
                volume(r.height, 1.0f / n), double(H));
  }
}

// A dam break of particles: the particles' volume is the same number after every step (each keeps
// its h_p, none is lost), and the grid's volume sum h dx^2 (h = h_raw x the wall correction) stays
// within 2 % of it (measured: 1.13 % at 32^2, 32 across: one particle a cell splats 0.7 % high,
// and the correction, made for a uniform fill, does not give back a dam's corners exactly); the water moves downstream (+x).
TEST(TwinStepParticles, KeepsTheParticlesVolumeExactlyAndTheGridsClosely) {
  const int n = 32, across = 32;
  const float H = 0.1f;
  ParticleState p = latticeWater(across, 0.5, H);
  const double carried = particleVolume(p.heights, across);
  EXPECT_NEAR(carried, 0.5 * H, 1e-7);
  StepOptions o = particleOptions(n, across, 0.2f * float(timeStepLimit(1.0 / n, 9.81, H, 0)));
  const Grid ground = Grid::Zero(n, n), corr = wallCorrection(n, o.kernel, o.radius);
  double worst = 0;
  for (int s = 0; s < 20; ++s) {
    const StepResult r = stepParticles(p, ground, corr, o, n);
    ASSERT_EQ(particleVolume(p.heights, across), carried);
    worst = std::max(worst, std::abs(volume(r.height, 1.0f / n) / carried - 1));
  }
  EXPECT_LT(worst, 0.02);
  std::printf("particles' dam break: the grid's volume within %.3f %% of the particles'\n", 100 * worst);
  EXPECT_GT(p.velocities.col(0).mean(), 0.0f);
  EXPECT_GT(p.positions.col(0).maxCoeff(), 0.5f);
}

// The eulerian variant's conservative continuity keeps the volume to float rounding (the fluxes
// cancel between neighbours, and the walls' faces carry none), through a dam break that reaches
// the far wall, over a bump.
TEST(TwinStepEulerian, ConservativeContinuityConservesVolume) {
  const int n = 32;
  GridWater w{Grid::Zero(n, n), {Grid::Zero(n, n), Grid::Zero(n, n)}};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n / 3; ++i) w.h(j, i) = 0.1f;
  const Grid ground = groundGrid(bumpGround(0.02), n);
  StepOptions o;
  o.variant = Variant::Eulerian;
  o.dt = 0.3f * float(timeStepLimit(1.0 / n, 9.81, 0.1, 1.0));
  const double before = volume(w.h, 1.0f / n);
  for (int s = 0; s < 200; ++s) stepEulerian(w, ground, o);
  EXPECT_NEAR(volume(w.h, 1.0f / n), before, 1e-5 * before);
  EXPECT_GT(w.h.col(n - 1).mean(), 1e-3f) << "the water reached the far wall";
  EXPECT_TRUE(w.h.allFinite() && w.u.u.allFinite() && w.u.v.allFinite());
  EXPECT_GE(w.h.minCoeff(), 0.0f);
}

// The eulerian step advects the velocity before the forces act on it: a uniform depth moving with
// u = alpha (x - 1/2) (a linear ramp, v = 0) becomes, one step later and away from the walls,
// u* = alpha (x - 1/2) (1 - alpha dt + (alpha dt)^2 / 2): chapter 01's midpoint backtrace of a
// linear field, which its bilinear samples follow exactly. The depth stays uniform there (the
// ramp's divergence is uniform), so no force changes it.
TEST(TwinStepEulerian, AdvectsTheVelocityBeforeTheForces) {
  const int n = 32;
  const double alpha = 2.0;
  GridWater w{Grid::Constant(n, n, 0.1f), {Grid::Zero(n, n), Grid::Zero(n, n)}};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) w.u.u(j, i) = float(alpha * ((i + 0.5) / n - 0.5));
  StepOptions o;
  o.variant = Variant::Eulerian;
  o.dt = 0.01f;
  stepEulerian(w, Grid::Zero(n, n), o);
  const double a = alpha * o.dt, shrink = 1 - a + a * a / 2;
  for (int j = 0; j < n; ++j)
    for (int i = 3; i < n - 3; ++i) {
      ASSERT_NEAR(w.u.u(j, i), alpha * ((i + 0.5) / n - 0.5) * shrink, 2e-6) << i << "," << j;
      ASSERT_NEAR(w.u.v(j, i), 0.0, 1e-7) << i << "," << j;
    }
}

// A lake at rest over a bump stays at rest in the eulerian variant: u = 0 advects to 0, the
// continuity of u = 0 leaves h as it is, and the force on a flat surface is zero to rounding.
TEST(TwinStepEulerian, ALakeAtRestOverABumpStaysAtRest) {
  const int n = 32;
  const Grid ground = groundGrid(bumpGround(0.05), n);
  GridWater w{(0.1f - ground).max(0.0f), {Grid::Zero(n, n), Grid::Zero(n, n)}};
  const Grid h0 = w.h;
  StepOptions o;
  o.variant = Variant::Eulerian;
  o.dt = 2e-3f;
  for (int s = 0; s < 200; ++s) stepEulerian(w, ground, o);
  EXPECT_LT(w.u.u.abs().maxCoeff(), 1e-5f);
  EXPECT_LT(w.u.v.abs().maxCoeff(), 1e-5f);
  EXPECT_LT((w.h - h0).abs().maxCoeff(), 1e-6f);
  EXPECT_LT(surfaceDeviation(w.h, ground, 0.1, 1e-6), 1e-6);
}

// The eulerian variant against the 1D reference: a dam break uniform in y (h = 0.1 for x < 0.4 on a
// wet bed of 0.02) at t = 0.1 s; the row-averaged profile against solve1D's at the same cells and
// against Stoker, in L1 (measured about 3 % of the exact profile's L1 norm at 64^2).
TEST(TwinStepEulerian, ADamBreakFollowsTheOneDimensionalSolution) {
  const int n = 64;
  const double hL = 0.1, hR = 0.02, x0 = 0.4, tEnd = 0.1;
  GridWater w{Grid::Zero(n, n), {Grid::Zero(n, n), Grid::Zero(n, n)}};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) w.h(j, i) = float((i + 0.5) / n < x0 ? hL : hR);
  StepOptions o;
  o.variant = Variant::Eulerian;
  const int steps = int(std::ceil(tEnd / (0.4 * timeStepLimit(1.0 / n, 9.81, hL, 1.0))));
  o.dt = float(tEnd / steps);
  const Grid ground = Grid::Zero(n, n);
  for (int s = 0; s < steps; ++s) stepEulerian(w, ground, o);
  const Profile1D ref = solve1D(damBreak(n, hL, hR, x0), {}, kG, tEnd);
  double toRef = 0, toExact = 0, norm = 0;
  for (int i = 0; i < n; ++i) {
    const double h = w.h.col(i).cast<double>().mean(), exact = stoker((i + 0.5) / n, tEnd, hL, hR, x0, kG).h;
    toRef += std::abs(h - ref.h[i]) / n;
    toExact += std::abs(h - exact) / n;
    norm += exact / n;
  }
  std::printf("eulerian dam break: L1 to solve1D %.2f %%, to Stoker %.2f %%\n", 100 * toRef / norm, 100 * toExact / norm);
  EXPECT_LT(toRef, 0.05 * norm);
  EXPECT_LT(toExact, 0.05 * norm);
}

// ---- the measures -------------------------------------------------------------------------------

TEST(TwinMeasures, OnHandMadeGrids) {
  const int n = 8;
  const float dx = 1.0f / n;
  Grid h = Grid::Constant(n, n, 0.2f), b = Grid::Constant(n, n, 0.1f);
  EXPECT_NEAR(volume(h, dx), 0.2, 1e-7);
  Velocity u{Grid::Constant(n, n, 2.0f), Grid::Constant(n, n, -1.0f)};
  EXPECT_NEAR(kineticEnergy(h, u, dx), 0.5 * 0.2 * 5, 1e-6);
  EXPECT_NEAR(potentialEnergy(h, b, 10.0f, dx), 0.5 * 10 * (0.3 * 0.3 - 0.1 * 0.1), 1e-6);
  EXPECT_NEAR(potentialEnergy(h, Grid::Zero(n, n), 10.0f, dx), 0.5 * 10 * 0.04, 1e-6);
  Points hp = Points::Constant(100, 1, 0.3f);
  EXPECT_NEAR(particleVolume(hp, 10), 0.3, 1e-6);
  // the surface's worst departure from the level, over the wet cells only
  h(2, 5) = 0.25f;
  h(6, 1) = 0.0f;  // a dry cell whose surface (0.1) is far below the level: not counted
  EXPECT_NEAR(surfaceDeviation(h, b, 0.3, 1e-3), 0.05, 1e-6);
  // the front: the last column whose mean height is above `wet`
  Grid d = Grid::Zero(n, n);
  d.block(0, 0, n, 3) = 0.1f;
  d(4, 5) = 0.004f;  // one cell of column 5: mean 0.0005
  EXPECT_NEAR(frontX(d, 1e-3), 2.5 / n, 1e-12);
  EXPECT_NEAR(frontX(d, 1e-4), 5.5 / n, 1e-12);
  EXPECT_EQ(frontX(Grid::Zero(n, n), 1e-3), 0.0);
}
