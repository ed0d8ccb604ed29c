#include "gl/shader.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "gl/paths.h"

namespace fs = std::filesystem;

namespace sf::gl {

ShaderLibrary::ShaderLibrary(std::vector<fs::path> roots) : roots_(std::move(roots)) {}

ShaderLibrary ShaderLibrary::reference() { return ShaderLibrary({sourceRoot() / "shaders"}); }

ShaderLibrary ShaderLibrary::learner() {
  return ShaderLibrary({sourceRoot() / "exercises", sourceRoot() / "shaders"});
}

void ShaderLibrary::requireInFirstRoot(const std::string& name, const std::string& why) {
  requiredInFirst_[name] = why;
  skippedInFirst_.erase(name);
}

void ShaderLibrary::skipFirstRoot(const std::string& name, const std::string& why) {
  skippedInFirst_[name] = why;
  requiredInFirst_.erase(name);
}

fs::path ShaderLibrary::find(const std::string& name) const {
  auto found = [&](const fs::path& p) {
    if (std::find(found_->begin(), found_->end(), p) == found_->end()) found_->push_back(p);
    return p;
  };
  if (auto it = requiredInFirst_.find(name); it != requiredInFirst_.end() && !roots_.empty()) {
    const fs::path p = roots_.front() / name;
    if (!fs::is_regular_file(p)) throw ShaderError(p.string() + " is missing: " + it->second);
    return found(p);
  }
  const bool skipFirst = skippedInFirst_.count(name) > 0;
  std::string tried;
  for (const auto& root : roots_) {
    if (skipFirst && &root == &roots_.front()) continue;
    fs::path p = root / name;
    if (fs::is_regular_file(p)) return found(p);
    tried += "\n  " + p.string();
  }
  throw ShaderError("shader '" + name + "' not found; searched:" + tried);
}

namespace {

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw ShaderError("cannot read shader " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Mesa (22.x at least) reports semantic errors, such as an undeclared name, with source-string
// number 0 whatever #line said, though it keeps the line that #line set; only syntax errors come
// with the right number. So the line number alone must say which file a message is about: line
// N of source string S is given to the compiler as line S * kLinesPerFile + N, and the source
// number is set too, for the compilers that report it faithfully.
constexpr long kLinesPerFile = 100000;

std::string lineDirective(long line, int index) {
  return "#line " + std::to_string(index * kLinesPerFile + line) + " " + std::to_string(index) + "\n";
}

struct Expander {
  const ShaderLibrary& lib;
  std::vector<fs::path>* opened;  // may be null
  ExpandedSource out;
  std::set<fs::path> included;  // each file once, like #pragma once

  // A file the source needs, found or not: hot reload watches them all, so that fixing a
  // misspelt #include (or creating the missing file) triggers the next build.
  void need(const fs::path& p) {
    if (opened) opened->push_back(p);
  }
  fs::path find(const std::string& name) {
    try {
      return lib.find(name);
    } catch (const ShaderError&) {
      if (!lib.roots().empty()) need(lib.roots().front() / name);
      throw;
    }
  }

  void expand(const fs::path& file, const std::map<std::string, std::string>* defines,
              const std::vector<std::string>& stack) {
    const int index = static_cast<int>(out.files.size());
    need(file);
    out.files.push_back(file);
    included.insert(file);
    static const std::regex includeLine(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
    std::istringstream in(readFile(file));
    std::string line;
    int number = 0;
    // #line N S: the next line is line N of source string S (GLSL 3.30 and later).
    if (index > 0) out.text += lineDirective(1, index);
    while (std::getline(in, line)) {
      if (++number >= kLinesPerFile)
        throw ShaderError(file.string() + ": more than " + std::to_string(kLinesPerFile - 1) + " lines, too long to map errors back");
      if (!line.empty() && line.back() == '\r') line.pop_back();
      std::smatch m;
      if (std::regex_match(line, m, includeLine)) {
        const std::string name = m[1];
        for (const auto& s : stack)
          if (s == name) throw ShaderError(file.string() + ":" + std::to_string(number) + ": #include cycle through '" + name + "'");
        fs::path child;
        try {
          child = find(name);
        } catch (const ShaderError& e) {
          throw ShaderError(file.string() + ":" + std::to_string(number) + ": " + e.what());
        }
        if (!included.count(child)) {
          auto next = stack;
          next.push_back(name);
          expand(child, nullptr, next);
        }
        out.text += lineDirective(number + 1, index);
        continue;
      }
      out.text += line + "\n";
      // The defines go right after #version (which only comments may precede), wherever it is.
      if (defines && line.find_first_not_of(" \t") != std::string::npos &&
          line.compare(line.find_first_not_of(" \t"), 8, "#version") == 0) {
        for (const auto& [k, v] : *defines) out.text += "#define " + k + " " + v + "\n";
        out.text += lineDirective(number + 1, index);
        defines = nullptr;
      }
    }
  }
};

}  // namespace

ExpandedSource expandIncludes(const ShaderLibrary& lib, const std::string& name,
                              const std::map<std::string, std::string>& defines, std::vector<fs::path>* opened) {
  Expander e{lib, opened, {}, {}};
  e.expand(e.find(name), &defines, {name});
  return std::move(e.out);
}

std::string mapCompilerLog(const std::string& log, const std::vector<fs::path>& files) {
  // Source-string number and line, in the three common log dialects.
  static const std::regex mesa(R"(^(\d+):(\d+)\(\d+\):)");       // 0:12(3): error: ...
  static const std::regex nvidia(R"(^(\d+)\((\d+)\)\s*:)");      // 0(12) : error C0000: ...
  static const std::regex amd(R"(^(ERROR|WARNING): (\d+):(\d+):)");  // ERROR: 0:12: ...
  std::istringstream in(log);
  std::string line, out;
  // The file and its line, from the line number alone (see kLinesPerFile): the source number
  // a compiler reports is not to be trusted.
  auto where = [&](const std::string& lineText) {
    const long n = std::stol(lineText);
    const size_t i = static_cast<size_t>(n / kLinesPerFile);
    const std::string file = i < files.size() ? files[i].string() : "<source " + std::to_string(i) + ">";
    return file + ":" + std::to_string(n % kLinesPerFile);
  };
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, mesa) || std::regex_search(line, m, nvidia)) {
      out += where(m[2]) + ":" + m.suffix().str() + "\n";
    } else if (std::regex_search(line, m, amd)) {
      out += where(m[3]) + ": " + m[1].str() + ":" + m.suffix().str() + "\n";
    } else if (!line.empty()) {
      out += line + "\n";
    }
  }
  return out;
}

Program::Program(const ShaderLibrary& lib, ProgramSources sources)
    : lib_(lib), sources_(std::move(sources)) {
  id_ = build();
}

Program Program::compute(const ShaderLibrary& lib, const std::string& name,
                         std::map<std::string, std::string> defines) {
  ProgramSources s;
  s.compute = name;
  s.defines = std::move(defines);
  return Program(lib, std::move(s));
}

Program Program::fullscreen(const ShaderLibrary& lib, const std::string& fragment,
                            std::map<std::string, std::string> defines) {
  ProgramSources s;
  s.vertex = "lib/fullscreen.vert";
  s.fragment = fragment;
  s.defines = std::move(defines);
  return Program(lib, std::move(s));
}

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

Program::Program(Program&& o) noexcept { *this = std::move(o); }

Program& Program::operator=(Program&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteProgram(id_);
    lib_ = std::move(o.lib_);
    sources_ = std::move(o.sources_);
    id_ = o.id_;
    o.id_ = 0;
    error_ = std::move(o.error_);
    files_ = std::move(o.files_);
    stamps_ = std::move(o.stamps_);
    locations_ = std::move(o.locations_);
  }
  return *this;
}

namespace {
// The compiler's or linker's log of a shader or program object.
template <typename GetIv, typename GetLog>
std::string infoLog(GLuint object, GetIv getiv, GetLog getLog) {
  GLint len = 0;
  getiv(object, GL_INFO_LOG_LENGTH, &len);
  std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
  getLog(object, len, nullptr, log.data());
  return log.c_str();
}
}  // namespace

GLuint Program::build() {
  struct Stage {
    GLenum type;
    const std::string* name;
  };
  const Stage stages[] = {{GL_VERTEX_SHADER, &sources_.vertex},
                          {GL_GEOMETRY_SHADER, &sources_.geometry},
                          {GL_FRAGMENT_SHADER, &sources_.fragment},
                          {GL_COMPUTE_SHADER, &sources_.compute}};
  std::vector<fs::path> files;
  std::vector<GLuint> shaders;
  auto cleanup = [&] {
    for (GLuint s : shaders) glDeleteShader(s);
  };
  GLuint program = glCreateProgram();
  try {
    for (const auto& st : stages) {
      if (st.name->empty()) continue;
      ExpandedSource src = expandIncludes(lib_, *st.name, sources_.defines, &files);
      GLuint sh = glCreateShader(st.type);
      shaders.push_back(sh);
      const char* text = src.text.c_str();
      glShaderSource(sh, 1, &text, nullptr);
      glCompileShader(sh);
      GLint ok = 0;
      glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
      if (!ok)
        throw ShaderError("shader " + *st.name + " does not compile:\n" +
                          mapCompilerLog(infoLog(sh, glGetShaderiv, glGetShaderInfoLog), src.files));
      glAttachShader(program, sh);
    }
    if (!sources_.feedback.empty()) {
      std::vector<const char*> names;
      for (const auto& v : sources_.feedback) names.push_back(v.c_str());
      glTransformFeedbackVaryings(program, GLsizei(names.size()), names.data(), GL_SEPARATE_ATTRIBS);
    }
    glLinkProgram(program);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok)
      throw ShaderError("program (" + sources_.vertex + " " + sources_.geometry + " " + sources_.fragment + " " +
                        sources_.compute + ") does not link:\n" + infoLog(program, glGetProgramiv, glGetProgramInfoLog));
  } catch (...) {
    cleanup();
    glDeleteProgram(program);
    // Remember the files even on failure, so that hot reload retries when any of them changes.
    files_ = files;
    stamps_.clear();
    for (const auto& f : files_) stamps_.push_back(fs::exists(f) ? fs::last_write_time(f) : fs::file_time_type{});
    throw;
  }
  cleanup();
  files_ = files;
  stamps_.clear();
  for (const auto& f : files_) stamps_.push_back(fs::last_write_time(f));
  locations_.clear();
  return program;
}

bool Program::reloadIfChanged() {
  bool changed = false;
  for (size_t i = 0; i < files_.size(); ++i) {
    std::error_code ec;
    auto t = fs::last_write_time(files_[i], ec);
    if (ec || t != stamps_[i]) changed = true;
  }
  if (!changed) return false;
  try {
    GLuint fresh = build();
    if (id_) glDeleteProgram(id_);
    id_ = fresh;
    error_.clear();
    return true;
  } catch (const ShaderError& e) {
    error_ = e.what();  // the last good program stays in id_
    return false;
  }
}

std::string reloadChanged(const std::vector<Program*>& programs) {
  std::string errors;
  for (Program* p : programs) {
    p->reloadIfChanged();
    errors += p->error();
  }
  return errors;
}

GLint Program::location(const char* name) const {
  auto it = locations_.find(name);
  if (it != locations_.end()) return it->second;
  GLint loc = glGetUniformLocation(id_, name);
  locations_[name] = loc;
  return loc;
}

void Program::set(const char* n, float v) const { glUniform1f(location(n), v); }
void Program::set(const char* n, int v) const { glUniform1i(location(n), v); }
void Program::set(const char* n, float x, float y) const { glUniform2f(location(n), x, y); }
void Program::set(const char* n, float x, float y, float z) const { glUniform3f(location(n), x, y, z); }
void Program::set(const char* n, float x, float y, float z, float w) const { glUniform4f(location(n), x, y, z, w); }
void Program::setInts(const char* n, int x, int y) const { glUniform2i(location(n), x, y); }

void Program::set(const char* n, const float* values, int count, int components) const {
  switch (components) {
    case 1: glUniform1fv(location(n), count, values); break;
    case 2: glUniform2fv(location(n), count, values); break;
    case 3: glUniform3fv(location(n), count, values); break;
    case 4: glUniform4fv(location(n), count, values); break;
    default: throw std::invalid_argument(std::string("Program::set: ") + n + " needs 1 to 4 components");
  }
}
void Program::setInts(const char* n, const int* values, int count) const { glUniform1iv(location(n), count, values); }
void Program::setMatrix4(const char* n, const float* columnMajor) const { glUniformMatrix4fv(location(n), 1, GL_FALSE, columnMajor); }

void Program::texture(const char* name, int unit, GLuint tex, GLenum target) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(target, tex);
  glUniform1i(location(name), unit);
}

}  // namespace sf::gl
