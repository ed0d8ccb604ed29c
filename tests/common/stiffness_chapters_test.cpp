// The chapters' side of stiffness = realtime (app/stiffness.h): each solver's StiffnessModel is
// its own dt rule (the dtAt of the k it runs at is the dt it takes), and a run with the choice
// on sets k from the budget, steps at the dt the choice said, keeps the floor (Mach <= 1 at the
// scene's speed) and stays finite. Chapter 02's pulse, chapter 03's plume, chapter 05's dam
// break, on small grids.
#include <gtest/gtest.h>

#include <cmath>

#include "app/session.h"
#include "density_pressure.h"
#include "gl/paths.h"
#include "one_pass_smoke.h"
#include "pic_flip.h"
#include "support/gl_environment.h"

namespace {

struct Case {
  const char* name;
  sf::app::Chapter (*chapter)();
  const char* scene;  // under chapters/, "" for the solver's own start
  std::vector<std::string> sets;
};
// How ctest lists a case: by its name, not its bytes.
void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

class ChapterStiffness : public ::testing::TestWithParam<Case> {
 protected:
  void start(const std::vector<std::string>& more) {
    const Case& c = GetParam();
    chapter = c.chapter();
    chapter.declareAll(params);
    sf::app::Scene scene;
    if (*c.scene) {
      scene = sf::app::Scene::load((sf::sourceRoot() / "chapters" / c.scene).string());
      sf::app::applySceneEffects(scene, chapter.effects, params);
      scene.applyParams(params);
    }
    for (const auto& s : c.sets) params.assign(s);
    for (const auto& s : more) params.assign(s);
    session = std::make_unique<sf::app::Session>(chapter, params, scene, sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  }
  sf::app::Chapter chapter;
  sf::app::Registry params;
  std::unique_ptr<sf::app::Session> session;
};

}  // namespace

TEST_P(ChapterStiffness, TheModelsDtAtTheRunningKIsTheDtTheSolverTakes) {
  start({});
  for (int k = 0; k < 5; ++k) {
    session->step();
    const sf::app::StiffnessModel m = session->sim().stiffness();
    ASSERT_TRUE(bool(m.dtAt)) << "a solver with a stiffness says so";
    EXPECT_TRUE(m.refusal.empty()) << m.refusal;
    const double dt = session->sim().dt();
    EXPECT_NEAR(m.dtAt(params.number("k")), dt, 1e-6 * dt) << "step " << session->steps();
    EXPECT_GT(m.dtAt(params.number("k") / 4), m.dtAt(params.number("k")) * (1 + 1e-6)) << "a softer k takes a longer step";
  }
  params.assign("timestep=manual");
  EXPECT_NE(session->sim().stiffness().refusal.find("timestep = manual"), std::string::npos);
  EXPECT_EQ(session->refuseLive(params), "") << "stiffness is manual: nothing refused";
  params.assign("stiffness=realtime");
  EXPECT_NE(session->refuseLive(params).find("stiffness = realtime"), std::string::npos) << session->refuseLive(params);
}

TEST_P(ChapterStiffness, ARunWithTheChoiceStepsAtTheChosenDtKeepsTheFloorAndStaysFinite) {
  start({"stiffness=realtime"});
  const double k0 = params.number("k");
  for (int k = 0; k < 8 && !session->stiffnessChoice(); ++k) session->step();
  const sf::app::StiffnessChoice* c = session->stiffnessChoice();
  ASSERT_NE(c, nullptr) << "a choice after the clock's warm-up steps";
  const sf::app::StiffnessChoice chosen = *c;
  EXPECT_FLOAT_EQ(float(params.number("k")), float(chosen.k)) << "the parameter k was set (from " << k0 << ")";
  EXPECT_GE(chosen.k, chosen.kFloor);
  session->step();
  const double dt = session->sim().dt();
  EXPECT_NEAR(dt, chosen.dt, 1e-3 * chosen.dt) << "the solver steps at the dt the choice said";
  EXPECT_TRUE(chosen.realtime() || chosen.bound != sf::app::StiffnessChoice::Bound::Budget);
  for (int k = 0; k < 40; ++k) session->step();
  EXPECT_TRUE(session->watch(true) == false && session->nonFinite().empty()) << session->nonFinite();
  double mach = -1;
  for (const auto& [name, value] : session->sim().diagnose().extra)
    if (name == "mach") mach = value;
  EXPECT_GE(mach, 0);
  // The floor: c at least the scene's speed when chosen (the liquid's a fall through the box,
  // which 50 steps of a few ms do not reach; the gases' the max|u| then, which they keep).
  EXPECT_LE(mach, 1.0) << "k = " << chosen.k << ", floor " << chosen.kFloor;
}

INSTANTIATE_TEST_SUITE_P(
    Chapters, ChapterStiffness,
    ::testing::Values(Case{"gas", density_pressure::chapter, "02_density_pressure/scenes/pulse.toml", {"resolution=32"}},
                      Case{"smoke", one_pass_smoke::chapter, "", {"resolution=32", "smoke_resolution=32"}},
                      Case{"liquid", pic_flip::chapter, "05_pic_flip_liquid/scenes/dam_break_small.toml", {"resolution=32"}}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });
