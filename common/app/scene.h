// Scene files (TOML): a [params] table that sets registry parameters, plus tables that the
// chapter reads itself (initial shapes, sources...). Every error names file:line:column.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "app/params.h"

namespace sf::app {

class Scene {
 public:
  Scene();  // an empty scene: no file, nothing set
  // Throws UsageError "file:line:column: reason" for a malformed file. A relative path that is
  // not found from the working directory is looked up in the source tree.
  static Scene load(const std::filesystem::path& file);
  // The same from the text of a scene, `file` naming it in messages (the scene fuzzer's way in).
  static Scene parse(std::string_view text, const std::filesystem::path& file);

  // Sets each key of [params]; an unknown name or a bad value is reported at its line.
  void applyParams(Registry& params) const;
  // Reports top-level tables other than [params] and `known`.
  void checkSections(const std::vector<std::string>& known) const;

  const toml::table& table() const { return *table_; }
  const std::filesystem::path& file() const { return file_; }
  bool empty() const { return file_.empty(); }

  // "file:line:column" of a node, for the chapter's own error messages.
  std::string where(const toml::node& node) const;
  [[noreturn]] void fail(const toml::node& node, const std::string& message) const;
  // Reports a key of `t` that is not in `allowed`, at its line, with the nearest allowed one:
  // a misspelt key must not fall back silently to a default.
  void checkKeys(const toml::table& t, const std::vector<std::string>& allowed) const;
  // A number (integer or float) within float's range under `key` of `t` (the GPU reads it as a
  // float), or `fallback` when the key is absent.
  double number(const toml::table& t, const std::string& key, double fallback) const;
  // The same, and it must be above zero (a size, a radius).
  double positive(const toml::table& t, const std::string& key, double fallback) const;
  std::string string(const toml::table& t, const std::string& key, const std::string& fallback) const;

 private:
  std::filesystem::path file_;
  std::shared_ptr<toml::table> table_;
};

}  // namespace sf::app
