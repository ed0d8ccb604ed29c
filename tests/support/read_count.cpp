#include "support/read_count.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "gl/paths.h"
#include "support/run_command.h"

namespace sf::test {

namespace fs = std::filesystem;

namespace {

// Included right after #version (and any #extension the shader asks for) of every shader:
// nothing before it reads. GLSL's preprocessor does not expand a macro inside its own expansion,
// so the wrappers call the real texelFetch and texture.
const char* kImages = R"(// Counting every read (tests/support/read_count.h).
#extension GL_ARB_shader_image_load_store : require
#extension GL_ARB_shading_language_420pack : require
layout(r32ui, binding = 7) uniform coherent uimage3D sf_cellTexels;
layout(r32ui, binding = 6) uniform coherent uimage3D sf_cellValues;
layout(r32ui, binding = 5) uniform coherent uimage2D sf_particleTexels;
layout(r32ui, binding = 4) uniform coherent uimage2D sf_particleValues;
ivec2 sf_particleAt(int p) { return ivec2(p % 1024, p / 1024); }
)";

// Texel reads of 2D and 3D fields, counted by the stage's sf_countReads: a filtered texture()
// the four texels of its bilinear footprint, or the eight of its trilinear one.
const char* kTexelWrappers = R"(vec4 sf_texelFetch(sampler2D s, ivec2 c, int lod) { sf_countReads(1u); return texelFetch(s, c, lod); }
vec4 sf_texture(sampler2D s, vec2 p) { sf_countReads(4u); return texture(s, p); }
vec4 sf_texelFetch(sampler3D s, ivec3 c, int lod) { sf_countReads(1u); return texelFetch(s, c, lod); }
vec4 sf_texture(sampler3D s, vec3 p) { sf_countReads(8u); return texture(s, p); }
#define texelFetch sf_texelFetch
#define texture sf_texture
)";

// The particle of a vertex shader's invocation: gl_VertexID, except where each particle is one
// instance of a strip.
const std::set<std::string> kInstanced = {"04_splatting/splat_quad.vert"};

// Where a compute shader's reads are counted. `values`: its storage buffer reads, at the
// invocation's particle ("particle") or cell ("cell"), or at the cell of the bin whose element is
// read ("bin": the scan, whose threads each run over a run of bins). `samplers`: each buffer
// texture it reads, at the bin ("bin") or particle ("particle") whose texel it is (the gather's
// sum, each of whose invocations runs over the records of the bins around it).
struct ComputeRule {
  std::string values;
  std::map<std::string, std::string> samplers;
};
const std::map<std::string, ComputeRule> kComputeRules = {
    {"04_splatting/splat_atomics.comp", {"particle", {}}},
    {"04_splatting/resolve.comp", {"cell", {}}},
    {"04_splatting/gather_count.comp", {"particle", {}}},
    {"04_splatting/gather_scan.comp", {"bin", {}}},
    {"04_splatting/gather_scatter.comp", {"particle", {}}},
    {"04_splatting/gather_order.comp", {"particle", {}}},
    {"04_splatting/gather_sum.comp", {"", {{"u_offsets", "bin"}, {"u_records", "particle"}, {"u_masses", "particle"}}}},
    {"08_going_3d/splat3d_atomics.comp", {"particle", {}}},
    {"08_going_3d/splat3d_resolve.comp", {"cell", {}}},
};

std::string countAt(const std::string& where, const std::string& image, const std::string& index) {
  if (where == "particle") return "imageAtomicAdd(sf_particle" + image + ", sf_particleAt(" + index + "), 1u)";
  if (where == "cell") return "imageAtomicAdd(sf_cell" + image + ", ivec3(gl_GlobalInvocationID), 1u)";  // z = 0 in 2D
  if (where == "bin")
    return "imageAtomicAdd(sf_cell" + image + ", ivec3((" + index + ") % u_cells, (" + index + ") / u_cells, 0), 1u)";
  throw std::logic_error("read_count: no such place to count at: " + where);
}

std::string fileText(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool identifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The words a text uses `name` as (a whole identifier).
int uses(const std::string& text, const std::string& name) {
  int n = 0;
  for (size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1))
    if ((at == 0 || !identifierChar(text[at - 1])) && (at + name.size() >= text.size() || !identifierChar(text[at + name.size()]))) ++n;
  return n;
}

// The storage buffers' arrays a file declares, one a line as the course writes them
// ("layout(std430, binding = 0) readonly buffer Positions { float positions[]; };"): name -> type.
const std::regex kStorageArray(R"(buffer\s+\w+\s*\{\s*(\w+)\s+(\w+)\s*\[\s*\]\s*;\s*\}\s*;)");

// Every read of an element of `names` rewritten as sf_read_NAME(index): not a write (followed by
// an assignment), nor an atomic's argument.
std::string rewriteStorageReads(const std::string& text, const std::set<std::string>& names) {
  std::string out;
  size_t i = 0;
  const size_t n = text.size();
  while (i < n) {
    if (!identifierChar(text[i]) || (i > 0 && identifierChar(text[i - 1]))) {
      out += text[i++];
      continue;
    }
    size_t end = i;
    while (end < n && identifierChar(text[end])) ++end;
    const std::string word = text.substr(i, end - i);
    size_t open = end;
    while (open < n && text[open] == ' ') ++open;
    if (!names.count(word) || open >= n || text[open] != '[') {
      out += word;
      i = end;
      continue;
    }
    size_t close = open + 1;
    for (int depth = 1; close < n; ++close) {
      if (text[close] == '[') ++depth;
      if (text[close] == ']' && --depth == 0) break;
    }
    const std::string index = text.substr(open + 1, close - open - 1);
    if (close >= n || index.find_first_not_of(" \t") == std::string::npos) {  // a declaration "name[]"
      out += text.substr(i, std::min(close + 1, n) - i);
      i = close + 1;
      continue;
    }
    const std::string inner = rewriteStorageReads(index, names);
    size_t after = close + 1;
    while (after < n && std::isspace(static_cast<unsigned char>(text[after]))) ++after;
    const bool assigned = after < n && ((text[after] == '=' && (after + 1 >= n || text[after + 1] != '=')) ||
                                        (after + 1 < n && std::string("+-*/").find(text[after]) != std::string::npos && text[after + 1] == '='));
    size_t before = out.size();
    while (before > 0 && std::isspace(static_cast<unsigned char>(out[before - 1]))) --before;
    bool atomic = false;
    if (before > 0 && out[before - 1] == '(') {
      size_t start = before - 1;
      while (start > 0 && identifierChar(out[start - 1])) --start;
      atomic = out.compare(start, 6, "atomic") == 0;
    }
    out += assigned || atomic ? word + "[" + inner + "]" : "sf_read_" + word + "(" + inner + ")";
    i = close + 1;
  }
  return out;
}

// After each storage array's declaration: that it is declared, its type, and its reader's
// prototype (the reader is defined at the end of each compute shader, where the rule's place
// can use the shader's uniforms).
std::string declareStorageReaders(const std::string& text) {
  std::string out;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    out += line + "\n";
    std::smatch m;
    if (std::regex_search(line, m, kStorageArray)) {
      const std::string type = m[1], name = m[2];
      out += "#define SF_HAS_" + name + "\n#define SF_TYPE_" + name + " " + type + "\n" + type + " sf_read_" + name + "(int i);\n";
    }
  }
  return out;
}

// The storage arrays any shader declares.
std::set<std::string> storageArrays(const fs::path& shaders) {
  std::set<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(shaders)) {
    const std::string text = fileText(entry.path());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), kStorageArray); it != std::sregex_iterator(); ++it)
      names.insert((*it)[2]);
  }
  return names;
}

// Where the prelude goes: after #version and the #extension lines (with their #if) that follow
// it, which must come before any declaration.
size_t preludeAt(const std::string& text) {
  const size_t version = text.find("#version");
  size_t at = text.find('\n', version) + 1;
  bool extension = false;  // an #extension seen, whose #endif the prelude follows too
  for (size_t scan = at; scan < text.size();) {
    const size_t eol = std::min(text.find('\n', scan), text.size());
    std::string line = text.substr(scan, eol - scan);
    line.erase(0, std::min(line.size(), line.find_first_not_of(" \t")));
    const auto starts = [&](const char* s) { return line.rfind(s, 0) == 0; };
    if (!(line.empty() || starts("//") || starts("#if") || starts("#else") || starts("#elif") || starts("#endif") || starts("#extension")))
      break;
    if (starts("#extension")) extension = true;
    if (starts("#extension") || (extension && starts("#endif"))) at = eol + 1;
    scan = eol + 1;
  }
  return std::min(at, text.size());
}

std::string withPrelude(const std::string& text, const std::string& prelude) {
  std::string out = text;
  out.insert(preludeAt(out), prelude);
  return out;
}

// A fragment's cell: (x, y) from gl_FragCoord and z from the layer a layered pass drew it into
// (gl_Layer, 0 where no geometry shader sets it: every 2D pass).
std::string instrumentFragment(const std::string& text) {
  return withPrelude(text, std::string("#extension GL_ARB_fragment_layer_viewport : require\n") + kImages +
                               "void sf_countReads(uint n) { imageAtomicAdd(sf_cellTexels, ivec3(ivec2(gl_FragCoord.xy), gl_Layer), n); }\n" +
                               kTexelWrappers);
}

std::string instrumentGeometry(const std::string& text) {
  return withPrelude(text, std::string(kImages) +
                               "void sf_countReads(uint n) { imageAtomicAdd(sf_particleTexels, sf_particleAt(gl_PrimitiveIDIn), n); }\n" +
                               kTexelWrappers);
}

// A vertex shader: its texels at its particle, and the floats of the attributes it uses, each
// invocation (main renamed, and called by a main that counts them first).
std::string instrumentVertex(const std::string& name, const std::string& text) {
  const std::string particle = kInstanced.count(name) ? "gl_InstanceID" : "gl_VertexID";
  static const std::regex attribute(R"(^\s*layout\s*\(\s*location\s*=\s*\w+\s*\)\s*in\s+(float|vec2|vec3|vec4)\s+(\w+)\s*;)");
  const std::string code = std::regex_replace(text, std::regex("//[^\n]*"), "");  // a word in a comment is no use
  std::string body;
  int attributes = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    body += line + "\n";
    std::smatch m;
    if (!std::regex_search(line, m, attribute) || uses(code, m[2]) < 2) continue;  // declared, never used: not fetched
    const std::string type = m[1];
    const int floats = type == "float" ? 1 : type[3] - '0';
    body += "#define SF_ATTRIBUTE_" + std::to_string(attributes++) + " " + std::to_string(floats) + "u\n";
  }
  const std::regex main(R"(void\s+main\s*\(\s*\))");
  if (!std::regex_search(body, main)) return text;
  body = std::regex_replace(body, main, "void sf_main()");
  body += "\nvoid main() {\n    uint sf_floats = 0u;\n";
  for (int k = 0; k < attributes; ++k)
    body += "#ifdef SF_ATTRIBUTE_" + std::to_string(k) + "\n    sf_floats += SF_ATTRIBUTE_" + std::to_string(k) + ";\n#endif\n";
  body += "    imageAtomicAdd(sf_particleValues, sf_particleAt(" + particle + "), sf_floats);\n    sf_main();\n}\n";
  return withPrelude(body, std::string(kImages) + "void sf_countReads(uint n) { imageAtomicAdd(sf_particleTexels, sf_particleAt(" +
                               particle + "), n); }\n" + kTexelWrappers);
}

// A compute shader, by its rule: storage reads through sf_read_NAME, buffer textures through
// sf_fetch_NAME, each counted where the rule says. A shader without a rule, or one that samples a
// texture the rule does not name, is refused at build time.
std::string instrumentCompute(const std::string& name, const std::string& text, const std::set<std::string>& arrays) {
  const auto rule = kComputeRules.find(name);
  if (rule == kComputeRules.end())
    return "#version 430 core\n#error \"tests/support/read_count.cpp has no counting rule for " + name + "\"\n";
  std::string body = declareStorageReaders(rewriteStorageReads(text, arrays));
  std::string prelude = kImages;
  if (!rule->second.values.empty())
    prelude += "#define SF_READ_VALUE(i) " +
               countAt(rule->second.values, "Values", rule->second.values == "bin" ? "i" : "int(gl_GlobalInvocationID.x)") + "\n";
  std::string tail = "\n";
  for (const auto& [sampler, where] : rule->second.samplers) {
    static const std::regex declared(R"(uniform\s+(i|u)?samplerBuffer\s+(\w+)\s*;)");
    std::string out;
    std::istringstream lines(body);
    for (std::string line; std::getline(lines, line);) {
      out += line + "\n";
      std::smatch m;
      if (std::regex_search(line, m, declared) && m[2] == sampler) {
        const std::string type = std::string(m[1]) + "vec4";
        out += "#define SF_HAS_SAMPLER_" + sampler + "\n" + type + " sf_fetch_" + sampler + "(int i);\n";
        tail += "#ifdef SF_HAS_SAMPLER_" + sampler + "\n" + type + " sf_fetch_" + sampler + "(int i) { " +
                countAt(where, "Texels", "i") + "; return texelFetch(" + sampler + ", i); }\n#endif\n";
      }
    }
    body = std::regex_replace(out, std::regex("texelFetch\\(\\s*" + sampler + "\\s*,"), "sf_fetch_" + sampler + "(");
  }
  // What is left unread by a wrapper would go uncounted: refuse it.
  const std::string code = std::regex_replace(body, std::regex("//[^\n]*"), "");
  if (std::regex_search(code, std::regex(R"(\b(texelFetch|texture|imageLoad)\s*\()")))
    throw std::logic_error("read_count: " + name + " reads a texture or image that its counting rule does not name");
  for (const std::string& a : arrays)
    tail += "#ifdef SF_HAS_" + a + "\nSF_TYPE_" + a + " sf_read_" + a + "(int i) { SF_READ_VALUE(i); return " + a + "[i]; }\n#endif\n";
  return withPrelude(body, prelude) + tail;
}

}  // namespace

gl::ShaderLibrary countingLibrary() {
  const fs::path shaders = sf::sourceRoot() / "shaders";
  const fs::path root = scratchDir();
  const std::set<std::string> arrays = storageArrays(shaders);
  for (const auto& entry : fs::recursive_directory_iterator(shaders)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = fs::relative(entry.path(), shaders).generic_string(), ext = entry.path().extension().string();
    const std::string text = fileText(entry.path());
    std::string counted;
    if (ext == ".glsl") {
      if (!std::regex_search(text, kStorageArray)) continue;  // included as it is
      counted = declareStorageReaders(rewriteStorageReads(text, arrays));
    } else if (text.find("#version") == std::string::npos) {
      continue;
    } else if (ext == ".frag") {
      counted = instrumentFragment(text);
    } else if (ext == ".vert") {
      counted = instrumentVertex(name, text);
    } else if (ext == ".geom") {
      counted = instrumentGeometry(text);
    } else if (ext == ".comp") {
      counted = instrumentCompute(name, text, arrays);
    } else {
      continue;
    }
    writeText(root / name, counted);
  }
  return gl::ShaderLibrary({root, shaders});
}

ReadCounter::ReadCounter(int width, int height, int particles, int depth)
    : width_(width), height_(height), depth_(depth), particleRows_((particles + kParticlesAcross - 1) / kParticlesAcross) {
  glGenTextures(4, textures_.data());
  for (int k = 0; k < 4; ++k) {
    if (k < 2) {
      glBindTexture(GL_TEXTURE_3D, textures_[size_t(k)]);
      glTexStorage3D(GL_TEXTURE_3D, 1, GL_R32UI, width, height, depth);
    } else {
      glBindTexture(GL_TEXTURE_2D, textures_[size_t(k)]);
      glTexStorage2D(GL_TEXTURE_2D, 1, GL_R32UI, kParticlesAcross, particleRows_);
    }
  }
  clear();
}

ReadCounter::~ReadCounter() { glDeleteTextures(4, textures_.data()); }

void ReadCounter::clear() {
  const GLuint zero = 0;
  for (int k = 0; k < 4; ++k) {
    glClearTexImage(textures_[size_t(k)], 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    glBindImageTexture(GLuint(kUnit - k), textures_[size_t(k)], 0, k < 2 ? GL_TRUE : GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);  // cells: every layer
  }
}

unsigned ReadCounter::most(gl::Reads::Unit per, gl::Reads::Kind of) const {
  glMemoryBarrier(GL_ALL_BARRIER_BITS);
  const int k = readKind(per, of);
  const bool cells = per == gl::Reads::Cell;
  std::vector<GLuint> counts(cells ? size_t(width_) * size_t(height_) * size_t(depth_) : size_t(kParticlesAcross) * size_t(particleRows_));
  const GLenum target = cells ? GL_TEXTURE_3D : GL_TEXTURE_2D;
  glBindTexture(target, textures_[size_t(k)]);
  glGetTexImage(target, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, counts.data());
  return counts.empty() ? 0u : *std::max_element(counts.begin(), counts.end());
}

std::string readKindName(int kind) {
  static const char* names[kReadKinds] = {"texels a cell", "buffer values a cell", "texels a particle", "buffer values a particle"};
  return names[kind];
}

std::vector<PassReads> countReads(const gl::PassList& passes, ReadCounter& counter) {
  std::vector<PassReads> out;
  for (const gl::Pass& p : passes.passes()) {
    counter.clear();
    const long draws = gl::drawCount();
    p.run();
    PassReads r{p.name, p.texelsRead(), 0, {}, {}, gl::drawCount() - draws};
    for (const gl::Reads::Unit per : {gl::Reads::Cell, gl::Reads::Particle})
      for (const gl::Reads::Kind of : {gl::Reads::Texels, gl::Reads::BufferValues}) {
        r.declaredOf[size_t(readKind(per, of))] = p.reads.of(per, of);
        r.countedOf[size_t(readKind(per, of))] = counter.most(per, of);
      }
    r.counted = r.countedOf[0];
    out.push_back(r);
  }
  return out;
}

std::vector<PassReads> countStepReads(app::Simulation& sim) {
  ReadCounter counter(4 * sim.width(), 4 * sim.height());  // a finer scalar grid fits too
  return countReads(sim.passes(), counter);
}

std::vector<PassReads> countVolumeStepReads(app::Simulation& sim) {
  ReadCounter counter(sim.width(), sim.height(), 1 << 18, sim.width());
  return countReads(sim.passes(), counter);
}

void expectDeclaredAsCounted(const std::vector<PassReads>& reads, const std::string& label) {
  EXPECT_FALSE(reads.empty()) << label << ": no pass";
  for (const PassReads& p : reads) {
    if (p.declaredOf[0] < 0) {
      ADD_FAILURE() << label << ": pass '" << p.name << "' declares no read budget, and its shaders read " << p.countedOf[0]
                    << " texels a cell, " << p.countedOf[1] << " buffer values a cell, " << p.countedOf[2] << " texels a particle, "
                    << p.countedOf[3] << " buffer values a particle";
      continue;
    }
    const bool skipped = p.draws == 0 && std::all_of(p.countedOf.begin(), p.countedOf.end(), [](unsigned n) { return n == 0; });
    if (skipped) continue;
    for (int k = 0; k < kReadKinds; ++k)
      EXPECT_EQ(p.declaredOf[size_t(k)], int(p.countedOf[size_t(k)]))
          << label << ": pass '" << p.name << "' declares " << p.declaredOf[size_t(k)] << " " << readKindName(k)
          << ", and its shaders read " << p.countedOf[size_t(k)];
  }
}

}  // namespace sf::test
