#include "support/read_count.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gl/paths.h"
#include "support/run_command.h"

namespace sf::test {

namespace fs = std::filesystem;

namespace {

// Included right after #version (and the defines) of every fragment shader: nothing before it
// reads a texel. GLSL's preprocessor does not expand a macro inside its own expansion, so the
// wrappers call the real texelFetch and texture.
const char* kPrelude = R"(// Counting every texel read (tests/support/read_count.h).
#extension GL_ARB_shader_image_load_store : require
#extension GL_ARB_shading_language_420pack : require
layout(r32ui, binding = 7) uniform coherent uimage2D sf_readCount;
void sf_countReads(uint n) { imageAtomicAdd(sf_readCount, ivec2(gl_FragCoord.xy), n); }
vec4 sf_texelFetch(sampler2D s, ivec2 c, int lod) { sf_countReads(1u); return texelFetch(s, c, lod); }
vec4 sf_texture(sampler2D s, vec2 p) { sf_countReads(4u); return texture(s, p); }
#define texelFetch sf_texelFetch
#define texture sf_texture
)";

std::string fileText(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

gl::ShaderLibrary countingLibrary() {
  const fs::path shaders = sf::sourceRoot() / "shaders";
  const fs::path root = scratchDir();
  writeText(root / "sf_count_reads.glsl", kPrelude);
  for (const auto& entry : fs::recursive_directory_iterator(shaders)) {
    if (entry.path().extension() != ".frag") continue;
    std::string text = fileText(entry.path());
    const size_t version = text.find("#version");
    if (version == std::string::npos) continue;
    const size_t eol = text.find('\n', version);
    text.insert(eol + 1, "#include \"sf_count_reads.glsl\"\n");
    writeText(root / fs::relative(entry.path(), shaders), text);
  }
  return gl::ShaderLibrary({root, shaders});
}

ReadCounter::ReadCounter(int width, int height) : width_(width), height_(height) {
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_R32UI, width, height);
  clear();
}

ReadCounter::~ReadCounter() { glDeleteTextures(1, &texture_); }

void ReadCounter::clear() {
  const std::vector<GLuint> zeros(size_t(width_) * size_t(height_), 0u);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width_, height_, GL_RED_INTEGER, GL_UNSIGNED_INT, zeros.data());
  glBindImageTexture(kUnit, texture_, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
}

unsigned ReadCounter::most() const {
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  std::vector<GLuint> counts(size_t(width_) * size_t(height_));
  glBindTexture(GL_TEXTURE_2D, texture_);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, counts.data());
  return counts.empty() ? 0u : *std::max_element(counts.begin(), counts.end());
}

std::vector<PassReads> countReads(const gl::PassList& passes, ReadCounter& counter) {
  std::vector<PassReads> out;
  for (const gl::Pass& p : passes.passes()) {
    counter.clear();
    p.run();
    out.push_back({p.name, p.texelsRead(), counter.most()});
  }
  return out;
}

void expectDeclaredAsCounted(const std::vector<PassReads>& reads, const std::string& label) {
  EXPECT_FALSE(reads.empty()) << label << ": no pass";
  for (const PassReads& p : reads)
    EXPECT_EQ(p.declared, int(p.counted)) << label << ": pass '" << p.name << "' declares " << p.declared
                                          << " texels a cell (-1: none declared), and its shaders read " << p.counted;
}

}  // namespace sf::test
