// The course's exercises as the manifest exercises/exercises.toml lists them, and --learner,
// which puts the learner's files from exercises/ in place of the reference shaders they stand
// for. The chapter programs need only which file stands for which; the exercise system
// (exercises/check.h) reads the other keys of each entry through Manifest::required.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/scene.h"
#include "gl/shader.h"

namespace sf::app {

struct ManifestEntry {
  std::string id;         // "00.1": chapter, then its number within the chapter
  std::string chapter;    // "00"
  std::string file;       // what the learner edits, relative to the source root (exercises/...)
  std::string reference;  // the file it stands in for (shaders/...), the same path below its root
  const toml::table* table = nullptr;  // the whole [[exercise]] (owned by the Manifest)
};

class Manifest {
 public:
  // Reads every [[exercise]] and its id, chapter, file and reference; throws UsageError
  // "file:line:column: reason" when one is missing or malformed, or when two share an id.
  static Manifest load(const std::filesystem::path& file);
  const std::vector<ManifestEntry>& entries() const { return entries_; }
  // The non-empty string under `key` of an entry; UsageError at the entry's line otherwise.
  std::string required(const ManifestEntry& entry, const char* key) const;
  const Scene& toml() const { return toml_; }

 private:
  Scene toml_;
  std::vector<ManifestEntry> entries_;
};

// exercises/exercises.toml of the source tree (sf::sourceRoot()).
std::filesystem::path manifestPath();

// gl::ShaderLibrary::learner() (exercises/ in front of shaders/) in which every exercise's file
// is required: a missing one is an error naming it, not a fall-back to the reference answer.
gl::ShaderLibrary learnerShaders();

// For a library with the learner's roots: "your files in use ...: exercises/...", naming the files
// of its first root that the programs built from it have used (the learner's files that stand in
// for reference shaders). "" for a library with one root (the reference shaders).
std::string describeLearnerFiles(const gl::ShaderLibrary& shaders);

}  // namespace sf::app
