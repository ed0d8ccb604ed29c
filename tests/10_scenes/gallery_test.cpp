// The gallery (chapters/10_scenes/scenes/), each scene's small variant, as chapter 10's program
// builds it (scenes::configure, a Session):
//
//   - it is the issue's list: eleven scenes, each with its small variant and its comment naming
//     the figure of the paper (or the composition) it stands for;
//   - exactly what it names: the effects running are the scene's list; every pass is the solver's
//     own ("core") or a listed effect's (its `by`), none twice in a step; the fields are those
//     written down below by hand for each scene, from the chapters (not read back from the code
//     under test): name, size, format, bytes, and whose --describe says each is (effectThatMade);
//   - removing an effect from a copy of the scene (and what needs it, as a scene must then drop
//     them too) removes exactly its passes and the fields written down as its, changes
//     something, and leaves every other line as it was.
//   Every field an effect needs is made in that effect's constructor (chapter 06's "wall
//   correction" by wall_correction, chapter 08's liquid "obstacle density" by obstacles), so each
//   is written down as its effect's, and removing the effect removes it.
//   - 50 steps headless stay finite (the watch finds nothing, and the last diagnostics are finite).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "app/session.h"
#include "gl/paths.h"
#include "scenes.h"
#include "support/gl_environment.h"
#include "support/run_command.h"

namespace fs = std::filesystem;

namespace {

// The issue's gallery, by the names its files have.
const std::vector<std::string> kGallery = {"candle",         "dam_break",          "dam_break_jacobi", "fire_moving_obstacle",
                                           "island_waves",   "liquid_3d_terrain",  "liquid_jet",       "pour_terrain",
                                           "smoke_3d_particles", "smoke_dye",      "smoke_grate"};

struct FieldRow {
  std::string name, size, format, by;
  size_t bytes = 0;
  bool operator<(const FieldRow& o) const { return std::tie(name, size, format, bytes, by) < std::tie(o.name, o.size, o.format, o.bytes, o.by); }
  bool operator==(const FieldRow& o) const { return !(*this < o) && !(o < *this); }
};
std::ostream& operator<<(std::ostream& s, const FieldRow& f) { return s << f.name << " " << f.size << " " << f.format << " " << f.bytes << " (" << f.by << ")"; }

struct PassRow {
  std::string name, by;
  bool operator==(const PassRow& o) const { return name == o.name && by == o.by; }
};
std::ostream& operator<<(std::ostream& s, const PassRow& p) { return s << p.name << " (" << p.by << ")"; }

// What a scene builds: its passes in order, its fields (sorted), the effects running.
struct Built {
  std::vector<PassRow> passes;
  std::vector<FieldRow> fields;
  std::vector<std::string> running;
};

Built build(const fs::path& file) {
  scenes::Configured c = scenes::configure(file);
  sf::app::Session session(c.chapter, c.params, c.scene, sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  Built b;
  for (const sf::gl::Pass& p : session.sim().passes().passes()) b.passes.push_back({p.name, p.by.empty() ? "core" : p.by});
  for (const sf::gl::LiveField& f : session.solverFields()) {
    const std::string by = sf::app::effectThatMade(f.serial);
    b.fields.push_back({f.name, std::to_string(f.width) + "x" + std::to_string(f.height) + "x" + std::to_string(f.depth), f.format,
                        by.empty() ? "core" : by, f.bytes});
  }
  std::sort(b.fields.begin(), b.fields.end());
  b.running = sf::app::activeEffects(c.chapter.effects, c.params);
  return b;
}

// The scene's `effects` list, as its file has it.
std::vector<std::string> listed(const fs::path& file) {
  const sf::app::Scene scene = sf::app::Scene::load(file);
  std::vector<std::string> out;
  if (const toml::array* a = scene.table().get_as<toml::array>("effects"))
    for (const toml::node& n : *a) out.push_back(n.value_or(std::string()));
  return out;
}

// A copy of the scene whose effects list is `effects`: the file's text with its `effects = [...]` line replaced.
fs::path withEffects(const fs::path& file, const std::vector<std::string>& effects) {
  std::string list;
  for (const auto& e : effects) list += (list.empty() ? "\"" : ", \"") + e + "\"";
  const std::string text = std::regex_replace(sf::test::readText(file), std::regex("\neffects = \\[[^\\]]*\\]"), "\neffects = [" + list + "]");
  return sf::test::scratchFile(file.filename().string(), text);
}

// A field of a small variant as written down: its row (with whose --describe says it is) and
// the effect whose removal removes it ("" for the solver's own).
struct Expected {
  FieldRow row;
  std::string removedWith;
};
std::vector<Expected> expectedFields(const std::string& scene);

std::vector<FieldRow> rowsOf(const std::vector<Expected>& expected, const std::set<std::string>& gone = {}) {
  std::vector<FieldRow> out;
  for (const Expected& e : expected)
    if (!gone.count(e.removedWith)) out.push_back(e.row);
  std::sort(out.begin(), out.end());
  return out;
}

std::string smallPath(const std::string& name) { return scenes::galleryScene(name, true).string(); }

}  // namespace

TEST(Gallery, IsTheIssuesListEachWithItsSmallVariantAndItsFigure) {
  EXPECT_EQ(scenes::gallery(), kGallery);
  for (const std::string& name : kGallery) {
    ASSERT_TRUE(fs::exists(scenes::galleryScene(name, true))) << name << ": no small variant in scenes/small/";
    const std::string text = sf::test::readText(scenes::galleryScene(name, false));
    EXPECT_TRUE(text.find("counterpart") != std::string::npos || text.find("composition") != std::string::npos)
        << name << ".toml: its opening comment says which figure of the paper (or which composition) it is";
  }
}

class Scene : public ::testing::TestWithParam<std::string> {};

TEST_P(Scene, BuildsExactlyTheEffectsItNames) {
  const fs::path file = smallPath(GetParam());
  const std::vector<std::string> names = listed(file);
  const Built b = build(file);
  EXPECT_EQ(b.running, names) << "the effects running are the scene's list, in the chapter's order";
  std::set<std::string> seen;
  for (const PassRow& p : b.passes) {
    EXPECT_TRUE(p.by == "core" || std::count(names.begin(), names.end(), p.by)) << "pass " << p << ": an effect the scene does not name";
    EXPECT_TRUE(seen.insert(p.name + "|" + p.by).second) << "pass " << p << " runs twice in a step";
  }
  for (const FieldRow& f : b.fields)
    EXPECT_TRUE(f.by == "core" || std::count(names.begin(), names.end(), f.by)) << "field " << f << ": an effect the scene does not name";
  EXPECT_EQ(b.fields, rowsOf(expectedFields(GetParam()))) << "the fields, by name, size, format, bytes and whose they are";
}

TEST_P(Scene, RemovingAnEffectRemovesItsPassesAndFieldsAndNothingElse) {
  const fs::path file = smallPath(GetParam());
  const std::vector<std::string> names = listed(file);
  const Built all = build(file);
  scenes::Configured c = scenes::configure(file);
  for (const std::string& removed : names) {
    // It and what needs it (transitively): a scene that drops smoke drops fire with it.
    std::set<std::string> gone = {removed};
    for (bool grew = true; grew;) {
      grew = false;
      for (const auto& spec : c.chapter.effects)
        for (const auto& need : spec.needs)
          if (gone.count(need) && std::count(names.begin(), names.end(), spec.name) && gone.insert(spec.name).second) grew = true;
    }
    std::vector<std::string> kept;
    for (const auto& e : names)
      if (!gone.count(e)) kept.push_back(e);
    const Built without = build(withEffects(file, kept));
    std::vector<PassRow> passes;
    for (const PassRow& p : all.passes)
      if (!gone.count(p.by)) passes.push_back(p);
    std::string what;
    for (const auto& g : gone) what += " " + g;
    EXPECT_EQ(without.passes, passes) << "without" << what << ": the passes are the others', in the same order";
    EXPECT_EQ(without.fields, rowsOf(expectedFields(GetParam()), gone)) << "without" << what << ": the others' fields, no more, no fewer";
    EXPECT_EQ(without.running, kept);
    EXPECT_TRUE(without.passes.size() < all.passes.size() || without.fields.size() < all.fields.size())
        << "without" << what << ": nothing changed, so the scene named an effect that builds nothing";
  }
}

TEST_P(Scene, RunsFiftyStepsFinite) {
  scenes::Configured c = scenes::configure(smallPath(GetParam()));
  sf::app::Session session(c.chapter, c.params, c.scene, sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  for (int k = 0; k < 50; ++k) {
    session.step();
    session.watch();
  }
  session.watch(true);
  EXPECT_EQ(session.nonFinite(), "") << GetParam();
  const sf::cpu::Diagnostics d = session.sim().diagnose();
  EXPECT_EQ(d.nan_count, 0);
  EXPECT_TRUE(std::isfinite(d.mass) && std::isfinite(d.max_speed) && std::isfinite(d.kinetic_energy)) << GetParam();
  EXPECT_GT(d.mass, 0) << GetParam() << ": something is there to move";
  EXPECT_EQ(session.steps(), 50);
}

INSTANTIATE_TEST_SUITE_P(Gallery, Scene, ::testing::ValuesIn(kGallery), [](const auto& info) { return info.param; });

namespace {

// A field of fp32 channels (every small variant runs fp32): texels x channels x 4 bytes.
Expected field(const std::string& name, int w, int h, int d, const char* format, int channels, const std::string& by,
               const std::string& removedWith) {
  return {{name, std::to_string(w) + "x" + std::to_string(h) + "x" + std::to_string(d), format, by,
           size_t(w) * size_t(h) * size_t(d) * size_t(channels) * 4},
          removedWith};
}
// The same, named the effect's that it is removed with ("core" for the solver's own).
Expected field(const std::string& name, int w, int h, int d, const char* format, int channels, const std::string& by) {
  return field(name, w, h, d, format, channels, by, by == "core" ? "" : by);
}
// A ping-pong pair: two fields of one name.
void pair(std::vector<Expected>& out, const Expected& e) { out.insert(out.end(), {e, e}); }

// Chapter 03's smoke through chapter 07 (small variants: 64^2 velocity, 128^2 smoke grid): the
// state (u, v, rho, 0) ping-pong; smoke and temperature ping-pong scalars on the smoke grid; the
// curl (vorticity); fuel (fire); the obstacle field (phi, gradient) ping-pong and, for a moving
// shape, its velocity (obstacles).
std::vector<Expected> smoke(const std::vector<std::string>& effects, bool moving) {
  std::vector<Expected> out;
  pair(out, field("state", 64, 64, 1, "RGBA32F", 4, "core"));
  auto has = [&](const char* e) { return std::count(effects.begin(), effects.end(), e) > 0; };
  if (has("smoke")) pair(out, field("smoke", 128, 128, 1, "R32F", 1, "smoke"));
  if (has("temperature")) pair(out, field("temperature", 128, 128, 1, "R32F", 1, "temperature"));
  if (has("vorticity")) out.push_back(field("curl", 64, 64, 1, "R32F", 1, "vorticity"));
  if (has("fire")) pair(out, field("fuel", 128, 128, 1, "R32F", 1, "fire"));
  if (has("obstacles")) pair(out, field("obstacle", 64, 64, 1, "RGBA32F", 4, "obstacles"));
  if (has("obstacles") && moving) out.push_back(field("obstacle velocity", 64, 64, 1, "RG32F", 2, "obstacles"));
  return out;
}

// Chapter 05's liquid through chapter 07 (64^2): the splat's target and the normalised grid, the
// new velocity ping-pong; rho_walls (wall_density); the divergence and the potential ping-pong
// (projection); the obstacle field (obstacles); the emitter makes no field.
std::vector<Expected> liquid(const std::vector<std::string>& effects) {
  std::vector<Expected> out = {field("splat", 64, 64, 1, "RGBA32F", 4, "core"), field("grid", 64, 64, 1, "RGBA32F", 4, "core")};
  pair(out, field("velocity new", 64, 64, 1, "RG32F", 2, "core"));
  auto has = [&](const char* e) { return std::count(effects.begin(), effects.end(), e) > 0; };
  if (has("wall_density")) out.push_back(field("wall density", 64, 64, 1, "R32F", 1, "wall_density"));
  if (has("projection")) {
    out.push_back(field("divergence", 64, 64, 1, "R32F", 1, "projection"));
    pair(out, field("phi", 64, 64, 1, "R32F", 1, "projection"));
  }
  if (has("obstacles")) pair(out, field("obstacle", 64, 64, 1, "RGBA32F", 4, "obstacles"));
  return out;
}

// Chapter 08's liquid (24^3): splat, grid, the new velocity ping-pong; rho_walls (wall_density);
// the obstacles' density (obstacles).
std::vector<Expected> liquid3d() {
  std::vector<Expected> out = {field("splat", 24, 24, 24, "RGBA32F", 4, "core"), field("grid", 24, 24, 24, "RGBA32F", 4, "core")};
  pair(out, field("velocity new", 24, 24, 24, "RGBA32F", 4, "core"));
  out.push_back(field("obstacle density", 24, 24, 24, "R32F", 1, "obstacles"));
  out.push_back(field("wall density", 24, 24, 24, "R32F", 1, "wall_density"));
  return out;
}

std::vector<Expected> expectedFields(const std::string& scene) {
  if (scene == "smoke_dye") return smoke({"smoke", "temperature", "buoyancy", "vorticity"}, false);
  if (scene == "candle") return smoke({"smoke", "temperature", "buoyancy", "vorticity", "fire", "emitters"}, false);
  if (scene == "smoke_grate") return smoke({"smoke", "temperature", "buoyancy", "obstacles"}, false);
  if (scene == "fire_moving_obstacle") return smoke({"smoke", "temperature", "buoyancy", "vorticity", "fire", "emitters", "obstacles"}, true);
  if (scene == "dam_break") return liquid({"wall_density"});
  if (scene == "dam_break_jacobi") return liquid({"wall_density", "projection"});
  if (scene == "pour_terrain") return liquid({"wall_density", "emitter", "obstacles"});
  if (scene == "liquid_jet" || scene == "liquid_3d_terrain") return liquid3d();
  if (scene == "island_waves") {
    // Chapter 06 (64^2): the ground's height, the surface h + h_ground with its gradient's
    // inputs, the splat and grid, the new velocity; the wall correction (wall_correction).
    std::vector<Expected> out = {field("ground", 64, 64, 1, "R32F", 1, "core"), field("surface", 64, 64, 1, "RG32F", 2, "core"),
                                 field("splat", 64, 64, 1, "RGBA32F", 4, "core"), field("grid", 64, 64, 1, "RGBA32F", 4, "core")};
    pair(out, field("velocity new", 64, 64, 1, "RG32F", 2, "core"));
    out.push_back(field("wall correction", 64, 64, 1, "R32F", 1, "wall_correction"));
    return out;
  }
  if (scene == "smoke_3d_particles") {
    // Chapter 08's smoke (24^3): the state ping-pong; smoke and temperature ping-pong scalars.
    std::vector<Expected> out;
    pair(out, field("state", 24, 24, 24, "RGBA32F", 4, "core"));
    pair(out, field("smoke", 24, 24, 24, "R32F", 1, "smoke"));
    pair(out, field("temperature", 24, 24, 24, "R32F", 1, "temperature"));
    return out;
  }
  ADD_FAILURE() << scene << ": no fields written down for it";
  return {};
}

}  // namespace
