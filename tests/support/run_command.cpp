#include "support/run_command.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>
#include <gtest/gtest.h>
#include <sys/wait.h>

namespace sf::test {

CommandResult runCommand(const std::string& command) {
  CommandResult r;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

void expectRefused(const std::string& command, const std::vector<std::string>& reasons) {
  const CommandResult r = runCommand(command);
  EXPECT_EQ(r.exitCode, 2) << command << "\n" << r.output;
  for (const std::string& reason : reasons)
    EXPECT_NE(r.output.find(reason), std::string::npos) << command << ": the reason '" << reason << "' is missing from\n" << r.output;
}

std::string program(const std::string& name) { return std::string(SF_BIN_DIR) + "/" + name; }

std::string scratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "scratch";
  for (char& c : name)
    if (c == '/') c = '_';
  // Named after the build too, so that two checkouts testing at once keep out of each other's way,
  // and after the test binary, since two binaries can hold tests of the same name
  // (Cli.UnknownShapeKindIsReportedAtItsLine in chapters 00 and 01) that a parallel ctest runs at once.
  const std::string build = std::to_string(std::hash<std::string>{}(SF_BIN_DIR) % 100000);
  std::error_code error;
  const std::string binary = std::filesystem::read_symlink("/proc/self/exe", error).filename().string();
  auto dir = std::filesystem::temp_directory_path() / ("sf-test-" + build + "-" + binary + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

std::string scratchFile(const std::string& name, const std::string& text) {
  const std::string path = scratchDir() + "/" + name;
  writeText(path, text);
  return path;
}

}  // namespace sf::test
