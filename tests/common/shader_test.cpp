// Shader loading: #include, line mapping of compiler errors, search paths, hot reload.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <sstream>
#include <thread>

#include "gl/field.h"
#include "gl/pass.h"
#include "gl/paths.h"
#include "gl/shader.h"
#include "support/error_message.h"
#include "support/gl_environment.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using namespace sf::gl;

namespace {

using sf::test::writeText;

const char* kHeader = "#version 410 core\n";

// The message of the ShaderError that `attempt` throws; `expected` when it throws none.
std::string shaderError(const std::string& expected, const std::function<void()>& attempt) {
  return sf::test::messageOf<ShaderError>(attempt, expected);
}

// `dir`'s main.frag, whose lib/ is `libFile` reading `libText` and whose body is `mainBody`
// (after the version line), built as a full-screen pass with shaders/ behind `dir`: the
// compiler's error, mapped.
std::string compileErrorOf(const fs::path& dir, const std::string& libFile, const std::string& libText, const std::string& mainBody) {
  writeText(dir / libFile, libText);
  writeText(dir / "main.frag", std::string(kHeader) + mainBody);
  return shaderError("expected a compile error", [&] { Program::fullscreen(ShaderLibrary({dir, sf::sourceRoot() / "shaders"}), "main.frag"); });
}

}  // namespace

TEST(Shader, IncludesAreExpandedOnceAndInOrder) {
  const fs::path dir = sf::test::scratchDir();
  writeText(dir / "lib/a.glsl", "float a() { return 1.0; }\n");
  writeText(dir / "lib/b.glsl", "#include \"lib/a.glsl\"\nfloat b() { return a() + 1.0; }\n");
  writeText(dir / "main.frag", std::string(kHeader) + "#include \"lib/a.glsl\"\n#include \"lib/b.glsl\"\nout vec4 c;\nvoid main() { c = vec4(b()); }\n");
  ExpandedSource src = expandIncludes(ShaderLibrary({dir}), "main.frag");
  ASSERT_EQ(src.files.size(), 3u);  // main, a, b: a only once
  EXPECT_EQ(src.files[1].filename(), "a.glsl");
  EXPECT_EQ(src.files[2].filename(), "b.glsl");
  EXPECT_EQ(src.text.find("float a()"), src.text.rfind("float a()")) << src.text;
  EXPECT_LT(src.text.find("float a()"), src.text.find("float b()"));
}

TEST(Shader, CompileErrorNamesTheIncludedFileAndItsLine) {
  const fs::path dir = sf::test::scratchDir();
  // The error (an undeclared name) is on line 3 of lib/broken.glsl.
  const std::string msg = compileErrorOf(dir, "lib/broken.glsl", "// a comment\nfloat f() {\n  return undeclared_name;\n}\n",
                                         "// line 2\n#include \"lib/broken.glsl\"\nout vec4 c;\nvoid main() { c = vec4(f()); }\n");
  EXPECT_NE(msg.find((dir / "lib/broken.glsl").string() + ":3:"), std::string::npos) << msg;
}

TEST(Shader, CompileErrorInTheMainFileAfterAnIncludeKeepsItsLine) {
  const fs::path dir = sf::test::scratchDir();
  // Line 5 of main.frag has the error, after a three-line include.
  const std::string msg = compileErrorOf(dir, "lib/ok.glsl", "float g() {\n  return 2.0;\n}\n",
                                         "#include \"lib/ok.glsl\"\nout vec4 c;\nvoid main() {\n  c = vec4(g() + nope);\n}\n");
  EXPECT_NE(msg.find((dir / "main.frag").string() + ":5:"), std::string::npos) << msg;
}

TEST(Shader, MapsTheLogDialectsOfThreeVendors) {
  // Line N of source string S reaches the compiler as line S * 100000 + N (see expandIncludes).
  const std::vector<fs::path> files = {"main.frag", "lib/x.glsl"};
  EXPECT_EQ(mapCompilerLog("1:100007(12): error: `y' undeclared\n", files), "lib/x.glsl:7: error: `y' undeclared\n");
  EXPECT_EQ(mapCompilerLog("0(3) : error C1008: undefined variable\n", files), "main.frag:3: error C1008: undefined variable\n");
  EXPECT_EQ(mapCompilerLog("ERROR: 1:100009: 'z' : undeclared identifier\n", files), "lib/x.glsl:9: ERROR: 'z' : undeclared identifier\n");
  // Mesa's semantic errors name source 0 whatever the file: the line number decides.
  EXPECT_EQ(mapCompilerLog("0:100007(5): error: `y' undeclared\n", files), "lib/x.glsl:7: error: `y' undeclared\n");
}

namespace {

// SF_ROOT pointed at `root` for the life of the object, then put back.
struct SourceRootOverride {
  explicit SourceRootOverride(const fs::path& root) {
    if (const char* old = std::getenv("SF_ROOT")) saved = old, hadOne = true;
    setenv("SF_ROOT", root.c_str(), 1);
  }
  ~SourceRootOverride() { hadOne ? setenv("SF_ROOT", saved.c_str(), 1) : unsetenv("SF_ROOT"); }
  std::string saved;
  bool hadOne = false;
};

// Builds chapter 00's diffusion pass (00_hello_grid/diffuse.frag, which includes
// lib/sampling.glsl and then 00_hello_grid/diffusion_stencil.glsl) with `stencilFile`, a copy of
// the course's stencil file, replaced by `stencil`; returns the compiler's messages, mapped.
std::string diffusionPassErrors(const fs::path& tree, const fs::path& stencilFile, const std::string& stencil,
                                const std::function<ShaderLibrary()>& library) {
  fs::copy(sf::sourceRoot() / "shaders", tree / "shaders", fs::copy_options::recursive);
  fs::copy(sf::sourceRoot() / "exercises", tree / "exercises", fs::copy_options::recursive);
  writeText(stencilFile, stencil);
  const SourceRootOverride root(tree);
  try {
    Program::fullscreen(library(), "00_hello_grid/diffuse.frag");
  } catch (const ShaderError& e) {
    return e.what();
  }
  return "(it compiled)";
}

// Every message line of `log` (those naming a file) names `file`:`line`, and there is one.
void expectEveryErrorAt(const std::string& log, const fs::path& file, int line) {
  const std::string at = file.string() + ":" + std::to_string(line) + ": ";
  std::istringstream in(log);
  int found = 0;
  for (std::string l; std::getline(in, l);) {
    if (l.find(".frag:") == std::string::npos && l.find(".glsl:") == std::string::npos) continue;  // the heading
    EXPECT_EQ(l.rfind(at, 0), 0u) << "expected at " << at << ", got: " << l;
    ++found;
  }
  EXPECT_GT(found, 0) << log;
}

// Line 4 of the stencil file holds the mistake.
const std::string kStencilHead = "// the stencil, broken on line 4\nfloat diffuse(sampler2D field, ivec2 c, float alpha) {\n"
                                 "    float u = fetchClamped(field, c).r;\n";
const std::string kSemantic = kStencilHead + "    return u + undeclared_name;\n}\n";
const std::string kSyntax = kStencilHead + "    return u +;\n}\n";

}  // namespace

TEST(Shader, ErrorsInAnIncludedReferenceFileNameItAndItsLine) {
  for (const std::string& stencil : {kSemantic, kSyntax}) {
    const fs::path tree = sf::test::scratchDir(), file = tree / "shaders/00_hello_grid/diffusion_stencil.glsl";
    expectEveryErrorAt(diffusionPassErrors(tree, file, stencil, &ShaderLibrary::reference), file, 4);
  }
}

TEST(Shader, ErrorsInALearnersFileNameItAndItsLine) {
  for (const std::string& stencil : {kSemantic, kSyntax}) {
    const fs::path tree = sf::test::scratchDir(), file = tree / "exercises/00_hello_grid/diffusion_stencil.glsl";
    expectEveryErrorAt(diffusionPassErrors(tree, file, stencil, &ShaderLibrary::learner), file, 4);
  }
}

TEST(Shader, MissingShaderListsEveryPathSearched) {
  const fs::path a = sf::test::scratchDir(), b = a / "second";
  const std::string msg = shaderError("expected an error for the missing shader", [&] { ShaderLibrary({a, b}).find("nowhere/missing.frag"); });
  EXPECT_NE(msg.find((a / "nowhere/missing.frag").string()), std::string::npos) << msg;
  EXPECT_NE(msg.find((b / "nowhere/missing.frag").string()), std::string::npos) << msg;
}

TEST(Shader, MissingIncludeNamesTheIncludingLine) {
  const fs::path dir = sf::test::scratchDir();
  writeText(dir / "main.frag", std::string(kHeader) + "\n#include \"lib/absent.glsl\"\n");
  const std::string msg = shaderError("expected an error for the missing include", [&] { expandIncludes(ShaderLibrary({dir}), "main.frag"); });
  EXPECT_NE(msg.find("main.frag:3:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("lib/absent.glsl"), std::string::npos) << msg;
}

TEST(Shader, EarlierRootsStandInFrontOfLaterOnes) {
  const fs::path mine = sf::test::scratchDir(), ref = mine / "ref";
  writeText(ref / "x.glsl", "reference\n");
  writeText(ref / "y.glsl", "reference y\n");
  writeText(mine / "x.glsl", "mine\n");
  ShaderLibrary lib({mine, ref});
  EXPECT_EQ(lib.find("x.glsl"), mine / "x.glsl");
  EXPECT_EQ(lib.find("y.glsl"), ref / "y.glsl");
}

TEST(Shader, ANameRequiredInTheFirstRootDoesNotFallBack) {
  const fs::path mine = sf::test::scratchDir(), ref = mine / "ref";
  writeText(ref / "x.glsl", "reference\n");
  writeText(ref / "y.glsl", "reference y\n");
  ShaderLibrary lib({mine, ref});
  lib.requireInFirstRoot("x.glsl", "the reason");
  EXPECT_EQ(shaderError("the reference was taken in place of the missing " + (mine / "x.glsl").string(), [&] { lib.find("x.glsl"); }),
            (mine / "x.glsl").string() + " is missing: the reason");
  writeText(mine / "x.glsl", "mine\n");
  EXPECT_EQ(lib.find("x.glsl"), mine / "x.glsl");
  EXPECT_EQ(lib.find("y.glsl"), ref / "y.glsl") << "names not required still fall back";
  // What was found, once each, shared with copies (the programs keep one).
  ShaderLibrary copy = lib;
  copy.find("x.glsl");
  EXPECT_EQ(lib.found(), (std::vector<fs::path>{mine / "x.glsl", ref / "y.glsl"}));
}

TEST(Shader, HotReloadKeepsTheLastGoodProgramOnError) {
  const fs::path dir = sf::test::scratchDir();
  const fs::path frag = dir / "main.frag";
  auto version = [&](const std::string& body) {
    writeText(frag, std::string(kHeader) + "out vec4 c;\nvoid main() { " + body + " }\n");
    // Make sure the modification time moves even on coarse file systems.
    fs::last_write_time(frag, fs::last_write_time(frag) + std::chrono::seconds(1));
  };
  version("c = vec4(0.25);");
  ShaderLibrary lib({dir, sf::sourceRoot() / "shaders"});
  Program p = Program::fullscreen(lib, "main.frag");
  Field target({4, 4, 1, 4});
  auto render = [&] {
    p.use();
    drawFullscreen(target);
    return target.download()[0];
  };
  EXPECT_FLOAT_EQ(render(), 0.25f);
  EXPECT_FALSE(p.reloadIfChanged());  // nothing changed

  version("c = vec4(broken);");
  EXPECT_FALSE(p.reloadIfChanged());
  EXPECT_NE(p.error().find("main.frag:3:"), std::string::npos) << p.error();
  EXPECT_FLOAT_EQ(render(), 0.25f) << "the last good program must keep running";

  version("c = vec4(0.75);");
  EXPECT_TRUE(p.reloadIfChanged());
  EXPECT_TRUE(p.error().empty());
  EXPECT_FLOAT_EQ(render(), 0.75f);
}

TEST(Shader, HotReloadRecoversFromAMisspeltInclude) {
  const fs::path dir = sf::test::scratchDir();
  writeText(dir / "lib/value.glsl", "float value() { return 0.5; }\n");
  const fs::path frag = dir / "main.frag";
  auto version = [&](const std::string& include) {
    writeText(frag, std::string(kHeader) + "#include \"" + include + "\"\nout vec4 c;\nvoid main() { c = vec4(value()); }\n");
    fs::last_write_time(frag, fs::last_write_time(frag) + std::chrono::seconds(2));
  };
  version("lib/value.glsl");
  ShaderLibrary lib({dir, sf::sourceRoot() / "shaders"});
  Program p = Program::fullscreen(lib, "main.frag");
  version("lib/valeu.glsl");  // misspelt: not found
  EXPECT_FALSE(p.reloadIfChanged());
  EXPECT_NE(p.error().find("lib/valeu.glsl"), std::string::npos) << p.error();
  version("lib/value.glsl");  // fixed: the main file must still be watched
  EXPECT_TRUE(p.reloadIfChanged()) << "files watched after the failure did not include main.frag";
  EXPECT_TRUE(p.error().empty()) << p.error();
}

TEST(Shader, DefinesFollowAVersionLineThatIsNotTheFirst) {
  const fs::path dir = sf::test::scratchDir();
  writeText(dir / "main.frag", "// a comment first\n#version 410 core\nout vec4 c;\nvoid main() { c = vec4(VALUE); }\n");
  ExpandedSource src = expandIncludes(ShaderLibrary({dir}), "main.frag", {{"VALUE", "0.25"}});
  EXPECT_NE(src.text.find("#version 410 core\n#define VALUE 0.25\n#line 3 0\n"), std::string::npos) << src.text;
  Program::fullscreen(ShaderLibrary({dir, sf::sourceRoot() / "shaders"}), "main.frag", {{"VALUE", "0.25"}});
}
