// The full-volume pass (gl/volume.h): one draw writes every cell of every layer of a 3D field,
// each fragment is told its own cell (i, j, k) and its centre's z, k + 0.5; a box draw writes
// its box's cells alone, told the same; and the trilinear
// sample of lib/volume_sampling.glsl reproduces a linear field exactly between centres and holds
// the edge value beyond the walls (the clamp), the independent answer for the 3D fetch.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gl/paths.h"
#include "gl/volume.h"
#include "support/gl_environment.h"

using namespace sf::gl;

namespace {

// The test's own fragments first, then the course's shaders (lib/volume.vert, .geom, .glsl).
ShaderLibrary library() { return ShaderLibrary({sf::sourceRoot() / "tests/common/shaders", sf::sourceRoot() / "shaders"}); }

// Counts the cells of an RGBA field written by volume_index.frag that do not hold what `expected`
// says: (i, j, k, k + 0.5) where it returns true, the fill -1 where false; reports the first few.
template <typename Written>
int wrongCells(const Field& f, Written expected) {
  const std::vector<float> t = f.download();
  int wrong = 0;
  for (int k = 0; k < f.depth(); ++k)
    for (int j = 0; j < f.height(); ++j)
      for (int i = 0; i < f.width(); ++i) {
        const size_t at = 4 * ((size_t(k) * f.height() + j) * f.width() + i);
        const bool written = expected(i, j, k);
        const float want[4] = {written ? float(i) : -1, written ? float(j) : -1, written ? float(k) : -1, written ? k + 0.5f : -1};
        if (std::equal(want, want + 4, t.begin() + long(at))) continue;
        if (wrong++ < 5)
          ADD_FAILURE() << "cell (" << i << ", " << j << ", " << k << ") holds (" << t[at] << ", " << t[at + 1] << ", " << t[at + 2] << ", "
                        << t[at + 3] << "); expected " << (written ? "(i, j, k, k + 0.5): written" : "-1: untouched");
      }
  return wrong;
}

TEST(VolumePass, EveryCellOfEveryLayerIsWrittenAndToldItsOwnCell) {
  sf::test::context();
  const int nx = 5, ny = 4, nz = 6;  // unequal sides: an axis swapped shows
  Field f(FieldSpec{nx, ny, nz, 4, Precision::F32, Filter::Nearest, "index"});
  f.fill(-1, -1, -1, -1);
  Program p = volumeProgram(library(), "volume_index.frag");
  p.use();
  const long before = volumeDrawCount();
  drawVolume(f);
  EXPECT_EQ(volumeDrawCount() - before, 1) << "one instanced draw for the whole volume";
  EXPECT_EQ(wrongCells(f, [](int, int, int) { return true; }), 0) << "cells wrong of " << nx * ny * nz;
}

// A box draw writes its cells, each told its own (i, j, k), and leaves every other cell as it was;
// a box reaching past the field is clipped to it, and one wholly outside draws nothing.
TEST(VolumePass, ABoxDrawWritesItsCellsAndNoOther) {
  sf::test::context();
  const int nx = 7, ny = 5, nz = 6;
  Field f(FieldSpec{nx, ny, nz, 4, Precision::F32, Filter::Nearest, "index"});
  f.fill(-1, -1, -1, -1);
  Program p = volumeProgram(library(), "volume_index.frag");
  p.use();
  const CellBox box{2, -3, 1, 5, 3, 9};  // x 2..4, y 0..2 (clipped below), z 1..5 (clipped above)
  drawVolumeBox(p, f, box);
  const long before = volumeDrawCount();
  drawVolumeBox(p, f, CellBox{0, 0, nz, nx, ny, nz + 2});  // beyond the last layer: nothing
  EXPECT_EQ(volumeDrawCount() - before, 0) << "an empty box issues no draw";
  EXPECT_EQ(wrongCells(f, [](int i, int j, int k) { return i >= 2 && i < 5 && j < 3 && k >= 1; }), 0) << "cells wrong of " << nx * ny * nz;
  // The program's next whole-volume draw starts at layer 0 again.
  f.fill(-1, -1, -1, -1);
  drawVolume(f);
  EXPECT_EQ(wrongCells(f, [](int, int, int) { return true; }), 0) << "a whole-volume draw after the box's";
}

// f(x, y, z) = 1 + 2x - 3y + 0.5z at the centres (in cells): trilinear interpolation is exact for
// a linear field between centres; beyond the outer centres the clamp holds the edge cell's value.
TEST(VolumePass, TrilinearSampleIsExactForALinearFieldAndClampsAtTheWalls) {
  sf::test::context();
  const int n = 6;
  auto linear = [](double x, double y, double z) { return 1 + 2 * x - 3 * y + 0.5 * z; };
  std::vector<float> values;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) values.push_back(float(linear(i + 0.5, j + 0.5, k + 0.5)));
  Field field(FieldSpec{n, n, n, 1, Precision::F32});
  field.upload(values);
  Field out(FieldSpec{n, n, n, 1, Precision::F32});
  Program p = volumeProgram(library(), "volume_sample.frag");
  const float offset[3] = {0.3f, -0.45f, 0.7f};
  p.use();
  p.texture("u_field", 0, field.texture(), GL_TEXTURE_3D);
  p.set("u_offset", offset[0], offset[1], offset[2]);
  drawVolume(out);
  const std::vector<float> got = out.download();
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        // Each coordinate clamped to the outer centres, where the clamped fetch holds the edge.
        auto inside = [n](double c) { return std::clamp(c, 0.5, n - 0.5); };
        const double want = linear(inside(i + 0.5 + offset[0]), inside(j + 0.5 + offset[1]), inside(k + 0.5 + offset[2]));
        const float v = got[(size_t(k) * n + j) * n + i];
        ASSERT_NEAR(v, want, 2e-5 * 16) << "cell (" << i << ", " << j << ", " << k << ")";
      }
}

}  // namespace
