// Chapter 10: one program for every solver of the course, built from a scene file alone. The
// scene's top-level `solver` picks the chapter whose solver runs; the rest of the scene goes to
// that chapter as if run there, its `effects` list deciding which fields and passes are built
// (app/effects.h), and nothing else: a scene here names every effect it runs, needs included.
//
//   solver          chapter that runs it
//   gas             02  chapter 02's split gas (density, pressure, viscosity; no effects today)
//   smoke           07  chapter 03's one-pass smoke, with chapter 07's obstacles as an effect
//   liquid          07  chapter 05's PIC/FLIP liquid, with chapter 07's obstacles as an effect
//   shallow_water   06  chapter 06's particles on a ground
//   smoke_3d        08  chapter 08's 3D one-pass smoke with passive particles
//   liquid_3d       08  chapter 08's 3D liquid with its terrain and stone
//
// main.cpp reads `solver` before the parameters are declared (solverOf), since each solver
// declares its own. The gallery (scenes/*.toml, small variants in scenes/small/) is the paper's
// figures and a few compositions; tests/10_scenes checks that each builds exactly what it names.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/simulation.h"

namespace scenes {

enum class Solver { Gas, Smoke, Liquid, ShallowWater, Smoke3D, Liquid3D };

struct SolverEntry {
  const char* name;     // as the scene names it: "smoke"
  Solver solver;
  const char* chapter;  // the folder of the chapter whose solver runs: "07_obstacles"
};
// Every solver a scene may name, in syllabus order.
const std::vector<SolverEntry>& solvers();

// The scene run without --scene (and its small variant on a software renderer), relative to the
// course folder.
extern const char* const kDefaultScene;
extern const char* const kSmallScene;

// The solver the scene file names: its top-level `solver`. A missing or unknown one throws
// sf::app::UsageError at its line (file:line:column), with the list of solvers.
Solver solverOf(const sf::app::Scene& scene);
// The same for the scene a command line runs (--scene FILE, or kDefaultScene without one).
Solver solverOf(int argc, char** argv);

// The chapter as the framework runs it: the named solver's chapter, under chapter 10's name and
// default scenes, reading `solver` in place of that chapter's `fluid`, its scenes naming every
// effect they run (Chapter::sceneNamesEveryNeed).
sf::app::Chapter chapter(Solver solver);

// A scene as the program reads it, for the bench, the tests and the exercise: its chapter, its
// parameters (declared, then the scene's effects list, its [params], then `sets`) and the scene.
// Throws sf::app::UsageError for bad input, as the program exits 2. A Session is built from the
// three (it keeps references to the chapter and the parameters: keep this alive beside it).
struct Configured {
  sf::app::Chapter chapter;
  sf::app::Registry params;
  sf::app::Scene scene;
};
Configured configure(const std::filesystem::path& file, const std::vector<std::string>& sets = {});

// The gallery: every scene of scenes/ (the full size) by name ("candle"), sorted; its small
// variant is scenes/small/<name>.toml. Paths under the course folder (sf::sourceRoot()).
std::vector<std::string> gallery();
std::filesystem::path galleryScene(const std::string& name, bool small);

}  // namespace scenes
