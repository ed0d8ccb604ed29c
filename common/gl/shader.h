// GLSL programs loaded from the shaders/ tree, with #include, errors reported at the line of
// the original file, and hot reload.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "gl/gl.h"

namespace sf::gl {

// A shader that does not compile or link, or cannot be found. what() is ready to print:
// each compiler message starts with "file:line:".
struct ShaderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Where shader sources come from: a list of root folders, searched in order, so that a learner's
// folder (exercises/) can stand in front of the reference shaders/ for the files it has.
class ShaderLibrary {
 public:
  ShaderLibrary() = default;
  explicit ShaderLibrary(std::vector<std::filesystem::path> roots);
  // shaders/ of the source tree, found whatever the working directory (see paths.h).
  static ShaderLibrary reference();
  // exercises/ in front of shaders/: the learner's version of every file they have one of.
  static ShaderLibrary learner();

  // The file for a name such as "lib/sampling.glsl"; throws ShaderError naming every path tried.
  std::filesystem::path find(const std::string& name) const;
  const std::vector<std::filesystem::path>& roots() const { return roots_; }

  // A name that only the first root may give: when it is missing there, find() throws
  // ShaderError "<first root>/<name> is missing: <why>" rather than fall back to a later root.
  // (--learner requires the exercises' files, so that a deleted one is not silently replaced
  // by the reference answer.)
  void requireInFirstRoot(const std::string& name, const std::string& why);
  // A name the first root may not give: find() looks for it in the later roots only, as if the
  // first lacked it. (--learner passes over another chapter's exercise file that is still the
  // shipped stub.) `why` is kept for the messages that say which file a run used.
  void skipFirstRoot(const std::string& name, const std::string& why);
  // The names given to skipFirstRoot, with their reasons.
  const std::map<std::string, std::string>& skippedInFirstRoot() const { return skippedInFirst_; }
  // What a name stands for, for the messages that list the files a run used (--learner: the
  // exercise's id, "04.2"); find() does not read it.
  void label(const std::string& name, const std::string& text) { labels_[name] = text; }
  const std::map<std::string, std::string>& labels() const { return labels_; }
  // Every file find() has returned, in the order first found, for this library and its copies
  // (the programs built from it keep one): the files a run uses.
  const std::vector<std::filesystem::path>& found() const { return *found_; }

 private:
  std::vector<std::filesystem::path> roots_;
  std::map<std::string, std::string> requiredInFirst_;  // name -> why
  std::map<std::string, std::string> skippedInFirst_;   // name -> why
  std::map<std::string, std::string> labels_;           // name -> what it stands for
  std::shared_ptr<std::vector<std::filesystem::path>> found_ = std::make_shared<std::vector<std::filesystem::path>>();
};

// A source with its #includes expanded. Each file gets a GLSL source-string number S through
// #line, and its line N is numbered S * 100000 + N, so that every compiler message can be
// mapped back to file:line, even from a compiler that reports the wrong source number.
struct ExpandedSource {
  std::string text;
  std::vector<std::filesystem::path> files;  // index = source-string number in #line
};

// `defines` are inserted right after #version as "#define NAME VALUE". `opened`, when given,
// receives every file the source needs, even when expansion fails (a missing file is named by
// its path in the first root): what hot reload must watch.
ExpandedSource expandIncludes(const ShaderLibrary& lib, const std::string& name,
                              const std::map<std::string, std::string>& defines = {},
                              std::vector<std::filesystem::path>* opened = nullptr);

// Rewrites "0:12(3): error" (Mesa), "0(12) : error" (NVIDIA) and "ERROR: 0:12:" (AMD) into
// "path/file.glsl:12: error"; line 200012 is line 12 of files[2] (see ExpandedSource).
std::string mapCompilerLog(const std::string& log, const std::vector<std::filesystem::path>& files);

struct ProgramSources {
  std::string vertex, fragment, geometry, compute;  // shader names; empty = stage absent
  std::map<std::string, std::string> defines;
  // Transform-feedback varyings of the vertex (or geometry) stage, each captured into a buffer
  // of its own, in this order (gl::ParticleSet::update); empty = no transform feedback.
  std::vector<std::string> feedback;
};

class Program {
 public:
  Program() = default;
  Program(const ShaderLibrary& lib, ProgramSources sources);  // throws ShaderError
  static Program compute(const ShaderLibrary& lib, const std::string& name,
                         std::map<std::string, std::string> defines = {});
  // The usual pass: a full-screen triangle and a fragment shader.
  static Program fullscreen(const ShaderLibrary& lib, const std::string& fragment,
                            std::map<std::string, std::string> defines = {});
  ~Program();
  Program(Program&& other) noexcept;
  Program& operator=(Program&& other) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  GLuint id() const { return id_; }
  void use() const { glUseProgram(id_); }

  // Recompiles when a file it was built from changed on disk. On failure the last good
  // program keeps running and error() says why; returns true when a new program was installed.
  bool reloadIfChanged();
  const std::string& error() const { return error_; }
  const std::vector<std::filesystem::path>& files() const { return files_; }

  // Uniform setters (the program must be in use). Unknown names are ignored, as GL does,
  // because the compiler removes uniforms a shader does not read.
  void set(const char* name, float v) const;
  void set(const char* name, int v) const;
  void set(const char* name, float x, float y) const;
  void set(const char* name, float x, float y, float z) const;
  void set(const char* name, float x, float y, float z, float w) const;
  void setInts(const char* name, int x, int y) const;
  // A uniform array: `count` elements of `components` (1..4) floats each (float[], vec2[], ...),
  // or `count` ints (int[]), from the start of the array.
  void set(const char* name, const float* values, int count, int components) const;
  void setInts(const char* name, const int* values, int count) const;
  // A mat4 from 16 floats in column-major order (Eigen's default, GL's own).
  void setMatrix4(const char* name, const float* columnMajor) const;
  // Binds a texture to `unit` and points the sampler uniform at it.
  void texture(const char* name, int unit, GLuint texture, GLenum target = GL_TEXTURE_2D) const;

 private:
  GLint location(const char* name) const;
  GLuint build();  // compiles sources_; throws ShaderError

  ShaderLibrary lib_;
  ProgramSources sources_;
  GLuint id_ = 0;
  std::string error_;
  std::vector<std::filesystem::path> files_;
  std::vector<std::filesystem::file_time_type> stamps_;
  mutable std::map<std::string, GLint> locations_;
};

// Hot reload for a solver's programs: reloads those whose files changed and returns their
// errors, one after the other ("" when every program compiles).
std::string reloadChanged(const std::vector<Program*>& programs);

}  // namespace sf::gl
