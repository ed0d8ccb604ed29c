#include "app/scene.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "app/errors.h"
#include "app/text.h"
#include "gl/paths.h"

namespace sf::app {

Scene::Scene() : table_(std::make_shared<toml::table>()) {}

Scene Scene::load(const std::filesystem::path& given) {
  // A relative path is tried from the working directory, then from the source tree, so the
  // paths the book and the README print work from anywhere.
  std::filesystem::path file = given;
  if (!std::filesystem::is_regular_file(file)) {
    const auto fromRoot = sourceRoot() / given;
    if (given.is_absolute() || !std::filesystem::is_regular_file(fromRoot)) {
      // The places searched, each once: run from the source tree, the two are the same folder.
      std::string searched = std::filesystem::current_path().string();
      if (std::filesystem::weakly_canonical(sourceRoot()) != std::filesystem::weakly_canonical(std::filesystem::current_path()))
        searched += " and " + sourceRoot().string();
      throw UsageError("scene file not found: " + given.string() + (given.is_absolute() ? "" : " (looked in " + searched + ")"));
    }
    file = fromRoot;
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw UsageError("scene file cannot be read: " + file.string());
  return parse(text.str(), file);
}

namespace {

// "line:column" of byte `at` of `text` (columns count characters, as toml++'s messages do).
std::string lineColumn(std::string_view text, size_t at) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') line += 1, column = 1;
    else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++column;  // not a UTF-8 continuation byte
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

bool outsideAscii(char c) { return static_cast<unsigned char>(c) >= 0x80; }

// Where a character outside ASCII stands outside a string or a comment, which TOML never allows,
// or right after a multi-line string's line-ending backslash (npos when nowhere). toml++ 3.3.0,
// the one Debian 12 ships, asks its table of Unicode whitespace about such a character and, for
// many (U+00A1 to U+0499 among them: Greek letters, degree and power signs), reaches a point it
// marks unreachable: undefined behaviour (marzer/tomlplusplus issues 190 and 295, mended after
// 3.3.0). Found by the scene fuzzer; refusing them first gives the error a correct parser gives.
size_t unsafeCharacter(std::string_view text, bool* afterBackslash) {
  enum State { Code, Comment, Basic, Literal, MultiBasic, MultiLiteral } state = Code;
  const auto at = [&](size_t i, std::string_view s) { return text.substr(i, s.size()) == s; };
  const auto blank = [&](size_t j, bool newlines) {
    return text[j] == ' ' || text[j] == '\t' || text[j] == '\r' || (newlines && text[j] == '\n');
  };
  // A quote opens a string only where a key or a value can begin (after a newline, a key's '=',
  // '[', ',', '{' or a dotted key's '.'): inside a bare word toml++ reads it as part of the word
  // and asks about every character after it (the scene fuzzer's `x = ab"""` followed by a Greek
  // letter). A key's '=' and '.' come before the statement's first '=' (since the last newline,
  // '{' or ','); one after it is part of a value (the fuzzer's `n = 64<control bytes>='''`).
  char before = '\n';      // the code's last character that was not a space or a tab
  bool inKey = true;        // no '=' yet since the last newline, '{' or ','
  bool keysEquals = false;  // `before` is an '=' or a '.' met in a key
  const auto canOpen = [&] {
    return before == '\n' || ((before == '=' || before == '.') && keysEquals) || before == '[' || before == ',' || before == '{';
  };
  // A UTF-8 byte order mark first (some editors write one) is TOML's to skip, and safe.
  for (size_t i = at(0, "\xEF\xBB\xBF") ? 3 : 0; i < text.size(); ++i) {
    const char c = text[i];
    switch (state) {
      case Code:
        if (outsideAscii(c)) return *afterBackslash = false, i;
        if (c == '#') state = Comment;
        else if (canOpen() && at(i, "\"\"\"")) state = MultiBasic, i += 2;
        else if (canOpen() && at(i, "'''")) state = MultiLiteral, i += 2;
        else if (canOpen() && c == '"') state = Basic;
        else if (canOpen() && c == '\'') state = Literal;
        if (c != ' ' && c != '\t') before = c, keysEquals = (c == '=' || c == '.') && inKey;
        if (c == '=') inKey = false;
        if (c == '\n' || c == '{' || c == ',') inKey = true;
        if (state != Code) before = 'q';  // after a string: what follows it begins no value
        break;
      case Comment:
        if (c == '\n') state = Code, before = '\n', inKey = true;
        break;
      case Basic:
        if (c == '\\') ++i;
        else if (c == '"' || c == '\n') state = Code, before = c, inKey = inKey || c == '\n';
        break;
      case Literal:
        if (c == '\'' || c == '\n') state = Code, before = c, inKey = inKey || c == '\n';
        break;
      case MultiBasic:
        if (c == '\\') {
          // A line-ending backslash: the whitespace and newlines after it are left out.
          size_t j = i + 1;
          while (j < text.size() && blank(j, false)) ++j;
          if (j < text.size() && text[j] == '\n') {
            while (j < text.size() && blank(j, true)) ++j;
            if (j < text.size() && outsideAscii(text[j])) return *afterBackslash = true, j;
            i = j - 1;
          } else {
            ++i;  // an escape: the character after it is the string's
          }
        } else if (at(i, "\"\"\"")) {
          while (i + 1 < text.size() && text[i + 1] == '"') ++i;  // up to two more quotes are the string's
          state = Code;
        }
        break;
      case MultiLiteral:
        if (at(i, "'''")) {
          while (i + 1 < text.size() && text[i + 1] == '\'') ++i;
          state = Code;
        }
        break;
    }
  }
  return std::string_view::npos;
}

}  // namespace

Scene Scene::parse(std::string_view text, const std::filesystem::path& file) {
  bool afterBackslash = false;
  const size_t unsafe = unsafeCharacter(text, &afterBackslash);
  if (unsafe != std::string_view::npos)
    throw UsageError(file.string() + ":" + lineColumn(text, unsafe) + ": " +
                     (afterBackslash ? "a character outside ASCII right after a line-ending backslash, which the TOML "
                                       "reader (toml++ 3.3.0) cannot read safely: begin that line with another character"
                                     : "a character outside ASCII outside a string or a comment (TOML allows them only "
                                       "there)"));
  Scene s;
  s.file_ = file;
  try {
    s.table_ = std::make_shared<toml::table>(toml::parse(text, file.string()));
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw UsageError(file.string() + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) + ": " +
                     std::string(e.description()));
  }
  return s;
}

std::string Scene::where(const toml::node& node) const {
  const auto& b = node.source().begin;
  return file_.string() + ":" + std::to_string(b.line) + ":" + std::to_string(b.column);
}

void Scene::fail(const toml::node& node, const std::string& message) const {
  throw UsageError(where(node) + ": " + message);
}

void Scene::applyParams(Registry& params) const {
  const toml::node* node = table_->get("params");
  if (!node) return;
  const toml::table* t = node->as_table();
  if (!t) fail(*node, "[params] must be a table");
  for (const auto& [key, value] : *t) {
    // The TOML type must be the parameter's: dt = "0.01" is a string, not a number.
    const std::string name(key.str());
    const ParamType type = params.has(name) ? params.param(name).type : ParamType::Float;
    const bool fits = (type == ParamType::Bool && value.is_boolean()) || (type == ParamType::Choice && value.is_string()) ||
                      (type == ParamType::Int && value.is_integer()) || (type == ParamType::Float && value.is_number());
    if (params.has(name) && !fits) {
      const char* want = type == ParamType::Bool ? "true or false" : type == ParamType::Choice ? "a string (one of " : type == ParamType::Int ? "a whole number" : "a number";
      fail(value, "parameter " + name + " needs " + want + (type == ParamType::Choice ? params.param(name).rangeText() + ")" : ""));
    }
    std::string text;
    if (auto b = value.as_boolean()) text = b->get() ? "true" : "false";
    else if (auto i = value.as_integer()) text = std::to_string(i->get());
    else if (auto f = value.as_floating_point()) {
      std::ostringstream s;
      s.precision(17);
      s << f->get();
      text = s.str();
    }
    else if (auto s = value.as_string()) text = s->get();
    else fail(value, "parameter " + std::string(key.str()) + " needs a number, bool or string");
    try {
      params.set(std::string(key.str()), text);
    } catch (const UsageError& e) {
      fail(value, e.what());
    }
  }
}

void Scene::checkSections(const std::vector<std::string>& known) const {
  for (const auto& [key, value] : *table_) {
    const std::string k(key.str());
    if (k == "params" || std::find(known.begin(), known.end(), k) != known.end()) continue;
    std::string valid = "params";
    for (const auto& n : known) valid += ", " + n;
    fail(value, "unknown section '" + k + "' (this chapter reads: " + valid + ")");
  }
}

void Scene::checkKeys(const toml::table& t, const std::vector<std::string>& allowed) const {
  for (const auto& [key, value] : t) {
    const std::string k(key.str());
    if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
    std::string valid;
    for (const auto& a : allowed) valid += (valid.empty() ? "" : ", ") + a;
    fail(value, "unknown key '" + k + "' (did you mean '" + nearest(k, allowed) + "'?); here the keys are: " + valid);
  }
}

double Scene::number(const toml::table& t, const std::string& key, double fallback) const {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  double v = 0;
  if (auto i = n->as_integer()) v = double(i->get());
  else if (auto f = n->as_floating_point()) v = f->get();
  else fail(*n, "'" + key + "' must be a number");
  if (!std::isfinite(v)) fail(*n, "'" + key + "' must be a finite number");
  // The chapters hand these to the GPU as floats, where a larger value becomes infinite.
  if (!fitsFloat(v)) fail(*n, "'" + key + "' = " + format("%g", v) + " is beyond float range " + floatRangeText() + " (the GPU reads it as a float)");
  return v;
}

double Scene::positive(const toml::table& t, const std::string& key, double fallback) const {
  const double v = number(t, key, fallback);
  if (!(v > 0)) fail(*t.get(key), "'" + key + "' must be above zero");
  return v;
}

std::string Scene::string(const toml::table& t, const std::string& key, const std::string& fallback) const {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  if (auto s = n->as_string()) return s->get();
  fail(*n, "'" + key + "' must be a string");
}

}  // namespace sf::app
