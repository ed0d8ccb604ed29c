// libFuzzer target: the scene reader (app/scene.h) and the --set parser (Registry::assign) on
// arbitrary bytes. Built by clang++ with -fsanitize=fuzzer,address,undefined from the scene and
// parameter sources alone (no GL; tests/fuzz/CMakeLists.txt), run by tools/fuzz-scenes: a bounded
// run in the test suite (fuzz.scenes), longer ones by ./course fuzz scenes --minutes M.
//
// Each input is read twice: as a whole scene file (parsed, its [params] applied to a registry
// with a parameter of every type, the chapters' own tables read through Scene::number, positive,
// string and checkKeys as a chapter reads them) and line by line as --set assignments. Refusing
// an input (a UsageError, the learner's exit 2) is the right answer to most of them; what must
// never happen is a crash, a hang, another exception, or a value accepted outside its declared
// range (or float's, where every value ends up): those abort, and libFuzzer saves the input.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "app/errors.h"
#include "app/params.h"
#include "app/scene.h"

namespace {

using sf::app::Param;
using sf::app::ParamType;
using sf::app::Registry;
using sf::app::Scene;
using sf::app::UsageError;

// One parameter of each type, and ranges narrow, wide, negative and whole, as the chapters declare.
Registry registry() {
  Registry r;
  r.addFloat("nu", 6e-4, 0, 1, "domain^2/s", "viscosity");
  r.addFloat("gravity", -9.8, -100, 0, "domain/s^2", "a range below zero");
  r.addFloat("wide", 0, -1e30, 1e30, "", "a range near float's");
  r.addInt("resolution", 64, 16, 2048, "cells", "grid cells across").rebuilds();
  r.addInt("jacobi", 0, 0, 200, "", "iterations");
  r.addBool("vorticity", false, "a switch");
  r.addChoice("scheme", "semi-lagrangian", {"semi-lagrangian", "maccormack", "bfecc"}, "a choice");
  return r;
}

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz_scenes: %s\n", what.c_str());
  std::abort();
}

// What a registry may hold, whatever it was given: each value inside its declared range (within
// float's), whole for the whole types, a choice one of its choices.
void checkRegistry(const Registry& r) {
  for (const Param& p : r.all()) {
    const double v = p.value;
    if (!std::isfinite(v) || !sf::app::fitsFloat(v) || v < p.min || v > p.max)
      broken("accepted " + p.name + " = " + std::to_string(v) + " outside its range " + p.rangeText());
    if (p.type != ParamType::Float && v != std::floor(v)) broken("accepted a fraction for " + p.name);
    if (p.type == ParamType::Choice && p.choices.at(size_t(v)).empty()) broken("empty choice");
    (void)p.text();
  }
}

// A chapter's reading of its own tables: every key a number, a positive number or a string, as
// it may be asked for; each must come back finite and within float's range, or be refused.
void readTable(const Scene& scene, const toml::table& t, int depth) {
  if (depth > 4) return;
  for (const auto& [key, node] : t) {
    const std::string k(key.str());
    try {
      const double v = scene.number(t, k, 0);
      if (!std::isfinite(v) || !sf::app::fitsFloat(v)) broken("Scene::number accepted " + std::to_string(v));
      const double p = scene.positive(t, k, 1);
      if (!(p > 0) || !sf::app::fitsFloat(p)) broken("Scene::positive accepted " + std::to_string(p));
    } catch (const UsageError&) {
    }
    try {
      (void)scene.string(t, k, "");
    } catch (const UsageError&) {
    }
    (void)scene.where(node);
    if (const toml::table* inner = node.as_table()) readTable(scene, *inner, depth + 1);
    if (const toml::array* list = node.as_array())
      for (const toml::node& item : *list)
        if (const toml::table* inner = item.as_table()) readTable(scene, *inner, depth + 1);
  }
  try {
    scene.checkKeys(t, {"x", "y", "radius", "u", "v"});
  } catch (const UsageError&) {
  }
}

void readScene(std::string_view text) {
  Registry r = registry();
  try {
    const Scene scene = Scene::parse(text, "fuzz.toml");
    try {
      scene.applyParams(r);
    } catch (const UsageError&) {
    }
    checkRegistry(r);  // also after a refusal: what was set before it must be in range too
    try {
      scene.checkSections({"emitter", "shape"});
    } catch (const UsageError&) {
    }
    readTable(scene, scene.table(), 0);
  } catch (const UsageError&) {
  }
}

void readAssignments(std::string_view text) {
  Registry r = registry();
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    try {
      r.assign(std::string(text.substr(start, end - start)));
    } catch (const UsageError&) {
    }
    checkRegistry(r);
    start = end + 1;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // Anything thrown past these is a defect: an exception other than UsageError ends the run
  // (std::terminate), which libFuzzer reports as a crash with the input that caused it.
  readScene(text);
  readAssignments(text);
  return 0;
}
