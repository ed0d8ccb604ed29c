#include "app/manifest.h"

#include <set>

#include "app/errors.h"
#include "gl/paths.h"

namespace fs = std::filesystem;

namespace sf::app {

Manifest Manifest::load(const fs::path& file) {
  Manifest m;
  m.toml_ = Scene::load(file);  // a TOML file whose errors name file:line:column
  const toml::node* list = m.toml_.table().get("exercise");
  if (!list || !list->as_array()) throw UsageError(file.string() + ": no [[exercise]] entries");
  std::set<std::string> ids;
  for (const auto& item : *list->as_array()) {
    const toml::table* t = item.as_table();
    if (!t) m.toml_.fail(item, "each [[exercise]] must be a table");
    ManifestEntry e;
    e.table = t;
    e.id = m.required(e, "id");
    e.chapter = m.required(e, "chapter");
    if (e.id.rfind(e.chapter + ".", 0) != 0) m.toml_.fail(*t, "id '" + e.id + "' must start with its chapter, '" + e.chapter + ".'");
    if (!ids.insert(e.id).second) m.toml_.fail(*t, "a second exercise with id '" + e.id + "'");
    e.file = m.required(e, "file");
    e.reference = m.required(e, "reference");
    m.entries_.push_back(std::move(e));
  }
  return m;
}

std::string Manifest::required(const ManifestEntry& entry, const char* key) const {
  std::string v = toml_.string(*entry.table, key, "");
  if (v.empty()) toml_.fail(*entry.table, std::string("this exercise needs a non-empty '") + key + "'");
  return v;
}

fs::path manifestPath() { return sourceRoot() / "exercises" / "exercises.toml"; }

gl::ShaderLibrary learnerShaders() {
  gl::ShaderLibrary shaders = gl::ShaderLibrary::learner();
  // The manifest's file exercises/P stands in for shaders/P: the name P, looked up in exercises/.
  const std::string referenceRoot = "shaders/";
  const Manifest manifest = Manifest::load(manifestPath());
  for (const auto& x : manifest.entries()) {
    if (x.reference.rfind(referenceRoot, 0) != 0) continue;  // not a shader: nothing to stand in for
    shaders.requireInFirstRoot(x.reference.substr(referenceRoot.size()),
                               "it is your file for exercise " + x.id + ", which --learner uses in place of " +
                                   x.reference + "; restore it (git checkout -- " + x.file +
                                   ") or run without --learner");
  }
  return shaders;
}

std::string describeLearnerFiles(const gl::ShaderLibrary& shaders) {
  if (shaders.roots().size() < 2) return "";
  const fs::path& mine = shaders.roots().front();
  std::string list;
  for (const auto& f : shaders.found()) {
    const fs::path rel = f.lexically_relative(mine);
    if (rel.empty() || *rel.begin() == "..") continue;  // a reference shader
    list += (list.empty() ? "" : ", ") + (mine.filename() / rel).string();
  }
  if (list.empty()) return "none of your files in " + mine.string() + " is used by these programs";
  return "your files in use in place of the reference shaders: " + list;
}

}  // namespace sf::app
