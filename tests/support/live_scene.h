// What the live-reload tests of chapter 10 share (tests/10_scenes/live_test.cpp at the Session,
// tests/window/scenes_test.cpp in the window): the smoke scene they start from and edit, and a
// save made as an editor makes it. Header-only: the window tests do not link sf_test_support.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>

#include "app/files.h"

namespace sf::test {

// Chapter 03's smoke with every effect but fire, its vorticity's curl the field an untick frees.
inline const char* const kLiveSmokeScene = R"(solver = "smoke"
effects = ["smoke", "temperature", "buoyancy", "vorticity"]

[params]
resolution = 32
smoke_resolution = 64
nu = 5e-3

[[emitter]]
x = 0.5
y = 0.1
radius = 0.1
)";

// Writes `text` over the scene and moves its time stamp on, as an editor's save does (two saves
// within the file system's time resolution would otherwise look like one).
inline void saveAsAnEditorDoes(const std::filesystem::path& file, const std::string& text) {
  const auto before = std::filesystem::last_write_time(file);
  app::writeFileAtomically(file, text);
  std::filesystem::last_write_time(file, before + std::chrono::seconds(2));
}

}  // namespace sf::test
