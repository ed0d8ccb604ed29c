// build/bin/exercises: checks your solutions, prints the hints, lists what is solved.
//   exercises check NN|ID   run the checks of chapter NN (or one exercise, e.g. 00.1) on your files
//   exercises hint NN|ID    the next hint of each exercise (--all: every hint; --reset: start over)
//   exercises list          every chapter and its exercises, solved or not
// Exit code: 0 when every exercise checked passes, 1 when one fails, 2 for bad input.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include "app/errors.h"
#include "check.h"
#include "gl/context.h"
#include "gl/paths.h"

namespace fs = std::filesystem;
using sf::app::UsageError;
using sf::exercises::Exercise;

namespace {

const char* kUsage =
    "usage: exercises check NN|ID   check your solutions (chapter NN, or one exercise such as 00.1)\n"
    "       exercises hint NN|ID    the next hint (--all: every hint, --reset: start again)\n"
    "       exercises list          the chapters and their exercises, solved or not\n";

// Chapter number -> folder name, from chapters/NN_name of the source tree.
std::map<std::string, std::string> chapterFolders() {
  std::map<std::string, std::string> out;
  const fs::path dir = sf::sourceRoot() / "chapters";
  if (!fs::is_directory(dir)) return out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && name.size() > 3 && std::isdigit(name[0]) && std::isdigit(name[1]) && name[2] == '_')
      out[name.substr(0, 2)] = name;
  }
  return out;
}

// The exercises an argument names: one id, or every exercise of a chapter.
std::vector<Exercise> select(const std::vector<Exercise>& all, const std::string& arg) {
  std::vector<Exercise> out;
  for (const auto& x : all)
    if (x.id == arg || x.chapter == arg) out.push_back(x);
  if (!out.empty() || chapterFolders().count(arg)) return out;
  std::string known;
  for (const auto& x : all) known += " " + x.id;
  std::string chapters;
  for (const auto& [nn, folder] : chapterFolders()) chapters += " " + nn;
  throw UsageError("no chapter or exercise '" + arg + "'; chapters:" + chapters + "; exercises:" + known);
}

// A headless context for the checks, made at the first need and ended by main() before it
// returns, while everything it needs is there. A function's static, as it was, ends it during
// exit, after statics made before it: gl/context.cpp's count of display users, which it read
// once destroyed (a use after free AddressSanitizer found; that count is now never destroyed).
std::unique_ptr<sf::gl::Context> checksContext;
void needContext() {
  if (!checksContext) checksContext = sf::gl::Context::headless();
}

// Indents every line of `text` by `pad`.
std::string indent(const std::string& text, const std::string& pad) {
  std::string out;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    out += pad + text.substr(start, end - start) + "\n";
    start = end + 1;
  }
  return out;
}

// The learner library falls back to shaders/ for files exercises/ lacks: without this, a
// deleted or renamed stub would be "solved" by the reference answer.
bool learnerFileExists(const Exercise& x) { return std::filesystem::is_regular_file(sf::sourceRoot() / x.file); }

int check(const std::vector<Exercise>& exercises, const std::vector<Exercise>& all) {
  for (const auto& x : exercises)
    if (!learnerFileExists(x))
      throw UsageError(x.id + ": your file " + x.file + " is missing (restore the stub with: git checkout -- " + x.file + ")");
  needContext();
  const auto learner = sf::gl::ShaderLibrary::learner();
  int solved = 0;
  for (const auto& x : exercises) {
    std::cout << x.id << "  " << x.title << "  (your file: " << x.file << ")\n"
              << "      expected: " << x.expected << "\n";
    const auto alone = sf::exercises::judgedAlone(x, all, learner);
    const auto result = sf::exercises::runCheck(x.check, alone.library());
    std::cout << indent(result.report, "      ");
    if (result.passed) {
      ++solved;
      std::cout << "      => solved\n\n";
    } else {
      std::cout << "      => not solved yet (stuck? ./course hint " << x.id << ")\n\n";
    }
  }
  std::cout << "summary: " << solved << " of " << exercises.size() << " exercise" << (exercises.size() == 1 ? "" : "s")
            << " solved\n";
  return solved == int(exercises.size()) ? 0 : 1;
}

// How many hints of each exercise the learner has seen, kept in exercises/.hints-seen (ignored by
// git), one "ID COUNT" a line, so that each ./course hint gives the next tier. Deleting the file,
// or ./course hint NN --reset, starts again from the first hint.
fs::path hintsSeenFile() { return sf::sourceRoot() / "exercises" / ".hints-seen"; }

std::map<std::string, int> readHintsSeen() {
  std::map<std::string, int> seen;
  std::ifstream in(hintsSeenFile());
  std::string id;
  int count = 0;
  while (in >> id >> count) seen[id] = count;
  return seen;  // a missing or damaged file: nothing seen yet
}

// Written whole (a temporary file, then renamed). A course folder that cannot be written still
// shows its hints; it only cannot move on to the next one, and says so.
void writeHintsSeen(const std::map<std::string, int>& seen) {
  const fs::path file = hintsSeenFile(), tmp = file.string() + ".tmp";
  bool written;
  {
    std::ofstream out(tmp);
    for (const auto& [id, count] : seen)
      if (count > 0) out << id << " " << count << "\n";
    written = bool(out);
  }
  std::error_code error;
  if (written) fs::rename(tmp, file, error);
  if (!written || error) {
    fs::remove(tmp, error);
    std::cerr << "note: cannot write " << file.string() << ", so the next ./course hint shows the same hint again\n";
  }
}

enum class HintMode { Next, All, Reset };

int hint(const std::vector<Exercise>& exercises, HintMode mode) {
  auto seen = readHintsSeen();
  for (const auto& x : exercises) {
    const int tiers = int(x.hints.size());
    if (mode == HintMode::Reset) {
      seen.erase(x.id);
      std::cout << x.id << "  hints reset: the next ./course hint " << x.id << " shows the first again\n";
      continue;
    }
    std::cout << x.id << "  " << x.title << "  (your file: " << x.file << ")\n"
              << "      expected: " << x.expected << "\n\n";
    if (mode == HintMode::All) {
      for (int k = 0; k < tiers; ++k)
        std::cout << "      hint " << k + 1 << " of " << tiers << "\n" << indent(x.hints[k], "      ") << "\n";
      continue;
    }
    const int shown = std::min(seen[x.id] + 1, tiers);
    seen[x.id] = shown;
    std::cout << "      hint " << shown << " of " << tiers << "\n" << indent(x.hints[shown - 1], "      ");
    if (shown < tiers)
      std::cout << "      (still stuck? ./course hint " << x.id << " again for hint " << shown + 1 << ", which gives away more)\n\n";
    else
      std::cout << "      (that was the last hint; ./course hint " << x.id << " --all shows every one, --reset starts again)\n\n";
  }
  if (mode != HintMode::All) writeHintsSeen(seen);
  return 0;
}

int list(const std::vector<Exercise>& all) {
  needContext();
  const auto learner = sf::gl::ShaderLibrary::learner();
  std::map<std::string, std::string> chapters = chapterFolders();
  for (const auto& x : all) chapters.emplace(x.chapter, x.chapter);  // an exercise without its folder still shows
  std::cout << "chapter / exercise   status     (solved: its check passes with your file)\n";
  for (const auto& [nn, folder] : chapters) {
    std::cout << folder << "   (./course run " << nn << ")\n";
    int count = 0;
    for (const auto& x : all) {
      if (x.chapter != nn) continue;
      ++count;
      const char* status = "missing ";
      if (learnerFileExists(x)) {
        const auto alone = sf::exercises::judgedAlone(x, all, learner);
        status = sf::exercises::runCheck(x.check, alone.library()).passed ? "solved  " : "unsolved";
      }
      std::cout << "  " << x.id << "  " << status << "  " << x.title << "  (" << x.file << ")\n";
    }
    if (count == 0) std::cout << "  (no exercises)\n";
  }
  return 0;
}

int run(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return args.empty() ? sf::app::kExitUsage : 0;
  }
  const std::string& command = args[0];
  const auto all = sf::exercises::loadManifest(sf::exercises::manifestPath());
  if (command == "list" && args.size() == 1) return list(all);
  // hint takes one option, before or after the chapter: --all or --reset.
  std::vector<std::string> rest(args.begin() + 1, args.end());
  HintMode mode = HintMode::Next;
  if (command == "hint")
    for (auto it = rest.begin(); it != rest.end();) {
      if (*it == "--all" || *it == "--reset") {
        if (mode != HintMode::Next) throw UsageError("hint takes --all or --reset, not both");
        mode = *it == "--all" ? HintMode::All : HintMode::Reset;
        it = rest.erase(it);
      } else {
        ++it;
      }
    }
  if ((command == "check" || command == "hint") && rest.size() == 1) {
    const auto chosen = select(all, rest[0]);
    if (chosen.empty()) {
      std::cout << "chapter " << rest[0] << " has no exercises.\n";
      return 0;
    }
    return command == "check" ? check(chosen, all) : hint(chosen, mode);
  }
  throw UsageError(std::string("bad command line\n") + kUsage);
}

}  // namespace

int main(int argc, char** argv) {
  const int code = sf::app::exitCodeOf([&] { return run(std::vector<std::string>(argv + 1, argv + argc)); });
  checksContext.reset();
  return code;
}
