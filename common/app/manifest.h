// The course's exercises as the manifest exercises/exercises.toml lists them, and --learner,
// which puts the learner's files from exercises/ in place of the reference shaders they stand
// for: the running chapter's, and another chapter's only where the learner has changed its stub
// (exercises/stubs.sha256 holds the shipped stubs' hashes). The chapter programs need only which
// file stands for which; the exercise system (exercises/check.h) reads the other keys of each
// entry through Manifest::required.
#pragma once

#include <filesystem>
#include <map>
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

// What --learner takes from exercises/. Chapter (plain --learner): the learner's file of every
// exercise of the running chapter, and of another chapter's exercise only where that file is
// no longer the shipped stub (exercises/stubs.sha256 says what each stub was); an untouched
// stub of another chapter gives way to the reference, which a later chapter's programs include
// (chapter 06 includes chapter 04's normalise.glsl). All (--learner=all, for a teacher): every
// exercise's file, stub or not.
enum class LearnerScope { Chapter, All };

// gl::ShaderLibrary::learner() (exercises/ in front of shaders/) resolved per exercise for a run
// of `chapter` ("06_shallow_water": the manifest's chapter "06", then "_" and a name): each
// exercise file --learner takes is required (a missing one is an error naming it, not a
// fall-back to the reference answer), each it leaves is skipped in exercises/ (its reference is
// used) with the reason. Files of exercises/ that no exercise names stay in front of shaders/.
// The choice is made once, when the run starts: hot reload re-reads the files chosen, so an
// earlier chapter's stub edited during a run counts from the next run on. `root` is the course
// folder holding exercises/ and shaders/.
gl::ShaderLibrary learnerShaders(const std::string& chapter, LearnerScope scope,
                                 const std::filesystem::path& root);
gl::ShaderLibrary learnerShaders(const std::string& chapter, LearnerScope scope);  // root: sourceRoot()

// One line for a library with the learner's roots, naming what the programs built from it have
// used: "yours: exercises/06_shallow_water/height_force.glsl (06.1), ...; reference: 04.2
// normalise.glsl (unchanged stub)". "" for a library with one root (the reference shaders).
std::string describeLearnerFiles(const gl::ShaderLibrary& shaders);

// The shipped stubs' hashes: exercises/stubs.sha256 in `sha256sum` format ("<64 hex>  <path>",
// the path relative to the course folder), as tools/stub-hashes --write writes it. Path -> hex;
// empty when the file is missing. A malformed line is a UsageError at file:line.
std::map<std::string, std::string> loadStubHashes(const std::filesystem::path& file);
// SHA-256 (FIPS 180-4) of `bytes`, as 64 lowercase hex digits, the form sha256sum prints.
std::string sha256Hex(const std::string& bytes);

}  // namespace sf::app
