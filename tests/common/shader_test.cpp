// Shader loading: #include, line mapping of compiler errors, search paths, hot reload.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <thread>

#include "gl/field.h"
#include "gl/pass.h"
#include "gl/paths.h"
#include "gl/shader.h"
#include "support/gl_environment.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using namespace sf::gl;

namespace {

using sf::test::writeText;

const char* kHeader = "#version 410 core\n";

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
  writeText(dir / "lib/broken.glsl", "// a comment\nfloat f() {\n  return undeclared_name;\n}\n");
  writeText(dir / "main.frag", std::string(kHeader) + "// line 2\n#include \"lib/broken.glsl\"\nout vec4 c;\nvoid main() { c = vec4(f()); }\n");
  try {
    Program::fullscreen(ShaderLibrary({dir, sf::sourceRoot() / "shaders"}), "main.frag");
    FAIL() << "expected a compile error";
  } catch (const ShaderError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find((dir / "lib/broken.glsl").string() + ":3:"), std::string::npos) << msg;
  }
}

TEST(Shader, CompileErrorInTheMainFileAfterAnIncludeKeepsItsLine) {
  const fs::path dir = sf::test::scratchDir();
  writeText(dir / "lib/ok.glsl", "float g() {\n  return 2.0;\n}\n");
  // Line 5 of main.frag has the error, after a three-line include.
  writeText(dir / "main.frag", std::string(kHeader) + "#include \"lib/ok.glsl\"\nout vec4 c;\nvoid main() {\n  c = vec4(g() + nope);\n}\n");
  try {
    Program::fullscreen(ShaderLibrary({dir, sf::sourceRoot() / "shaders"}), "main.frag");
    FAIL() << "expected a compile error";
  } catch (const ShaderError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "main.frag").string() + ":5:"), std::string::npos) << e.what();
  }
}

TEST(Shader, MapsTheLogDialectsOfThreeVendors) {
  const std::vector<fs::path> files = {"main.frag", "lib/x.glsl"};
  EXPECT_EQ(mapCompilerLog("1:7(12): error: `y' undeclared\n", files), "lib/x.glsl:7: error: `y' undeclared\n");
  EXPECT_EQ(mapCompilerLog("0(3) : error C1008: undefined variable\n", files), "main.frag:3: error C1008: undefined variable\n");
  EXPECT_EQ(mapCompilerLog("ERROR: 1:9: 'z' : undeclared identifier\n", files), "lib/x.glsl:9: ERROR: 'z' : undeclared identifier\n");
}

TEST(Shader, MissingShaderListsEveryPathSearched) {
  const fs::path a = sf::test::scratchDir(), b = a / "second";
  try {
    ShaderLibrary({a, b}).find("nowhere/missing.frag");
    FAIL();
  } catch (const ShaderError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find((a / "nowhere/missing.frag").string()), std::string::npos) << msg;
    EXPECT_NE(msg.find((b / "nowhere/missing.frag").string()), std::string::npos) << msg;
  }
}

TEST(Shader, MissingIncludeNamesTheIncludingLine) {
  const fs::path dir = sf::test::scratchDir();
  writeText(dir / "main.frag", std::string(kHeader) + "\n#include \"lib/absent.glsl\"\n");
  try {
    expandIncludes(ShaderLibrary({dir}), "main.frag");
    FAIL();
  } catch (const ShaderError& e) {
    EXPECT_NE(std::string(e.what()).find("main.frag:3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lib/absent.glsl"), std::string::npos) << e.what();
  }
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
