#include "app/manifest.h"

#include <cstdint>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "app/errors.h"
#include "app/text.h"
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

namespace {

std::string readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

std::uint32_t rotateRight(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

// A name (relative to its root) and the index of the root that holds `file`; -1 for none.
int rootOf(const gl::ShaderLibrary& shaders, const fs::path& file, std::string* name) {
  for (size_t r = 0; r < shaders.roots().size(); ++r) {
    const fs::path rel = file.lexically_relative(shaders.roots()[r]);
    if (rel.empty() || *rel.begin() == "..") continue;
    *name = rel.generic_string();
    return int(r);
  }
  return -1;
}

}  // namespace

std::string sha256Hex(const std::string& bytes) {
  static const std::uint32_t k[64] = {
      0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5, 0xd807aa98, 0x12835b01,
      0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc,
      0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147,
      0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
      0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116, 0x1e376c08,
      0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3, 0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208,
      0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};
  std::uint32_t h[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  // The message, a 1 bit, zeros up to 56 bytes modulo 64, and its length in bits (big-endian).
  std::string m = bytes + '\x80';
  while (m.size() % 64 != 56) m += '\0';
  const std::uint64_t bits = std::uint64_t(bytes.size()) * 8;
  for (int i = 7; i >= 0; --i) m += char((bits >> (8 * i)) & 0xff);
  for (size_t block = 0; block < m.size(); block += 64) {
    std::uint32_t w[64];
    for (int t = 0; t < 16; ++t) {
      w[t] = 0;
      for (int b = 0; b < 4; ++b) w[t] = (w[t] << 8) | std::uint8_t(m[block + 4 * t + b]);
    }
    for (int t = 16; t < 64; ++t) {
      const std::uint32_t s0 = rotateRight(w[t - 15], 7) ^ rotateRight(w[t - 15], 18) ^ (w[t - 15] >> 3);
      const std::uint32_t s1 = rotateRight(w[t - 2], 17) ^ rotateRight(w[t - 2], 19) ^ (w[t - 2] >> 10);
      w[t] = w[t - 16] + s0 + w[t - 7] + s1;
    }
    std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
    for (int t = 0; t < 64; ++t) {
      const std::uint32_t t1 = hh + (rotateRight(e, 6) ^ rotateRight(e, 11) ^ rotateRight(e, 25)) + ((e & f) ^ (~e & g)) + k[t] + w[t];
      const std::uint32_t t2 = (rotateRight(a, 2) ^ rotateRight(a, 13) ^ rotateRight(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
      hh = g, g = f, f = e, e = d + t1, d = c, c = b, b = a, a = t1 + t2;
    }
    const std::uint32_t add[8] = {a, b, c, d, e, f, g, hh};
    for (int i = 0; i < 8; ++i) h[i] += add[i];
  }
  std::string hex;
  for (std::uint32_t word : h) hex += format("%08x", word);
  return hex;
}

std::map<std::string, std::string> loadStubHashes(const fs::path& file) {
  std::map<std::string, std::string> hashes;
  std::ifstream in(file);
  static const std::regex entry(R"(^([0-9a-f]{64}) [ *](.+)$)");
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty()) continue;
    std::smatch m;
    if (!std::regex_match(line, m, entry))
      throw UsageError(file.string() + ":" + std::to_string(number) +
                       ": expected '<64 hex digits>  <path>' as sha256sum writes it (tools/stub-hashes --write rewrites the file)");
    hashes[m[2]] = m[1];
  }
  return hashes;
}

gl::ShaderLibrary learnerShaders(const std::string& chapter, LearnerScope scope, const fs::path& root) {
  gl::ShaderLibrary shaders({root / "exercises", root / "shaders"});
  // The manifest's file exercises/P stands in for shaders/P: the name P, looked up in exercises/.
  const std::string referenceRoot = "shaders/";
  const Manifest manifest = Manifest::load(root / "exercises" / "exercises.toml");
  const auto stubs = loadStubHashes(root / "exercises" / "stubs.sha256");
  for (const auto& x : manifest.entries()) {
    if (x.reference.rfind(referenceRoot, 0) != 0) continue;  // not a shader: nothing to stand in for
    const std::string name = x.reference.substr(referenceRoot.size());
    shaders.label(name, x.id);
    const bool runningChapter = chapter == x.chapter || chapter.rfind(x.chapter + "_", 0) == 0;
    if (scope == LearnerScope::All || runningChapter) {
      shaders.requireInFirstRoot(name, "it is your file for exercise " + x.id + ", which --learner uses in place of " +
                                           x.reference + "; restore it (git checkout -- " + x.file +
                                           ") or run without --learner");
      continue;
    }
    // Another chapter's exercise: the learner's file only when they have changed the stub. A
    // stub without a shipped hash counts as changed (tests/exercises checks that every stub has
    // one), and so does a stub whose line endings an editor rewrote.
    const fs::path mine = shaders.roots().front() / name;
    if (!fs::is_regular_file(mine)) {
      shaders.skipFirstRoot(name, "no file");
      continue;
    }
    const auto shipped = stubs.find(x.file);
    if (shipped != stubs.end() && shipped->second == sha256Hex(readBytes(mine))) shaders.skipFirstRoot(name, "unchanged stub");
  }
  return shaders;
}

gl::ShaderLibrary learnerShaders(const std::string& chapter, LearnerScope scope) {
  return learnerShaders(chapter, scope, sourceRoot());
}

std::string describeLearnerFiles(const gl::ShaderLibrary& shaders) {
  if (shaders.roots().size() < 2) return "";
  const fs::path& mine = shaders.roots().front();
  const auto labelled = [&](const std::string& name, const std::string& text) {
    const auto it = shaders.labels().find(name);
    return it == shaders.labels().end() ? text : text + " (" + it->second + ")";
  };
  std::string yours, reference;
  for (const auto& f : shaders.found()) {
    std::string name;
    const int root = rootOf(shaders, f, &name);
    if (root == 0) {
      yours += (yours.empty() ? "" : ", ") + labelled(name, (mine.filename() / name).generic_string());
    } else if (const auto skipped = shaders.skippedInFirstRoot().find(name); root > 0 && skipped != shaders.skippedInFirstRoot().end()) {
      const auto id = shaders.labels().find(name);
      reference += (reference.empty() ? "" : ", ") + (id == shaders.labels().end() ? "" : id->second + " ") +
                   fs::path(name).filename().string() + " (" + skipped->second + ")";
    }
  }
  if (yours.empty() && reference.empty()) return "none of your files in " + mine.string() + " is used by these programs";
  return "yours: " + (yours.empty() ? std::string("none") : yours) + (reference.empty() ? "" : "; reference: " + reference);
}

}  // namespace sf::app
