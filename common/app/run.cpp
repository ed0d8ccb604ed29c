// The chapter program: command line (DESIGN §4), then the headless loop or the window.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <set>
#include <sstream>
#include <unistd.h>

#include "app/errors.h"
#include "app/files.h"
#include "app/manifest.h"
#include "app/session.h"
#include "app/text.h"
#include "app/window.h"
#include "gl/gl.h"
#include "gl/paths.h"

namespace fs = std::filesystem;

namespace sf::app {

namespace {

struct Options {
  bool headless = false;
  long steps = -1;  // -1: 100 headless, unlimited in the window
  double until = -1;  // >= 0: run headless until the simulated time reaches it
  std::vector<std::string> sets;
  std::string scene, png, frames, stats, dump, screenshot;
  int every = 10;
  int scale = 0;  // 0: Session::defaultScale()
  bool colorbar = false;
  std::string crop;  // "x0,y0,x1,y1" in domain units; "" for the whole domain
  std::uint64_t seed = 1;
  bool listParams = false;
  bool describe = false;
  std::string learner;  // "": the reference shaders; "true" (--learner) or "all" (--learner=all)
  bool allowNonFinite = false;
  bool full = false;  // without --scene: the default scene even on a software renderer
};

// The reference shaders, or for --learner[=all] the learner's files as learnerShaders() resolves them.
gl::ShaderLibrary shadersFor(const Chapter& chapter, const std::string& learner) {
  if (learner.empty()) return gl::ShaderLibrary::reference();
  return learnerShaders(chapter.id, learner == "all" ? LearnerScope::All : LearnerScope::Chapter);
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// The .npy files an earlier dump's fields.json in `dir` lists.
std::set<std::string> dumpedBefore(const fs::path& dir) {
  std::set<std::string> files;
  std::ifstream in(dir / "fields.json");
  std::stringstream text;
  text << in.rdbuf();
  static const std::regex entry(R"re("file": "([^"/\\]+\.npy)")re");
  const std::string s = text.str();
  for (std::sregex_iterator it(s.begin(), s.end(), entry), end; it != end; ++it) files.insert((*it)[1]);
  return files;
}

// DIR/<field>.npy for each field, and DIR/fields.json saying what they are. The fields of an
// earlier dump into the same folder that this one does not write are removed, so the folder
// never mixes two runs.
void writeDump(Session& session, const fs::path& dir) {
  std::set<std::string> stale = dumpedBefore(dir);
  std::ostringstream meta;
  meta.precision(17);
  meta << "{\n  \"chapter\": " << jsonString(session.chapter().id) << ",\n  \"step\": " << session.steps()
       << ",\n  \"t\": " << session.time() << ",\n  \"dx\": " << session.sim().dx()
       << ",\n  \"layout\": \"float32, C order; 2D fields are [y, x] with y = 0 the bottom row (cell centres at ((i + 0.5) dx, (j + 0.5) dx)); particle arrays are [N, 2] (3D: [N, 3]), axes particle,component, one row per particle (x, y[, z]): positions in domain units, velocities in domain units per second\",\n  \"fields\": [";
  std::string sep = "\n";
  for (const auto& a : session.sim().fields()) {
    writeNpy(dir / (a.name + ".npy"), a);
    stale.erase(a.name + ".npy");
    meta << sep << "    {\"name\": " << jsonString(a.name) << ", \"file\": " << jsonString(a.name + ".npy") << ", \"axes\": "
         << jsonString(a.axes) << ", \"shape\": [";
    for (size_t k = 0; k < a.shape.size(); ++k) meta << (k ? ", " : "") << a.shape[k];
    meta << "]}";
    sep = ",\n";
  }
  meta << "\n  ],\n  \"params\": {";
  sep = "\n";
  for (const auto& p : session.params().all()) {
    meta << sep << "    " << jsonString(p.name) << ": " << jsonString(p.text());
    sep = ",\n";
  }
  meta << "\n  }\n}\n";
  writeFileAtomically(dir / "fields.json", meta.str());
  for (const auto& f : stale) fs::remove(dir / f);
}

// Whether a file can be created in `dir` ("" is the working folder): made and removed again,
// since permission bits do not tell (root may write anywhere, except where it may not: /proc).
bool canCreateFileIn(const fs::path& dir) {
  const fs::path probe = (dir.empty() ? fs::path(".") : dir) / (".sf-probe" + std::to_string(::getpid()));
  const bool ok = std::ofstream(probe).is_open();
  std::error_code ec;
  fs::remove(probe, ec);
  return ok;
}

// The output places, made ready before the run rather than found wanting after it: a folder
// that cannot be made or written into, or a file path that is a folder, is bad input (exit 2).
void prepareOutputs(const Options& o) {
  // `given` is what the flag named: the folder itself, or a file to be written into it.
  auto folder = [](const fs::path& dir, const char* flag, const std::string& given) {
    std::error_code ec;
    if (!dir.empty()) fs::create_directories(dir, ec);
    if (ec || (!dir.empty() && !fs::is_directory(dir)))
      throw UsageError(std::string(flag) + " " + given + ": cannot make the folder " + dir.string() + (ec ? " (" + ec.message() + ")" : ""));
    if (!canCreateFileIn(dir))
      throw UsageError(std::string(flag) + " " + given + ": cannot write into the folder " + (dir.empty() ? fs::current_path() : dir).string());
  };
  for (const auto& [file, flag] : {std::pair{o.png, "--png"}, std::pair{o.stats, "--stats"}, std::pair{o.screenshot, "--screenshot"}}) {
    if (file.empty()) continue;
    if (fs::is_directory(file)) throw UsageError(std::string(flag) + " " + file + ": is a folder, not a file");
    folder(fs::path(file).parent_path(), flag, file);
  }
  if (!o.frames.empty()) folder(o.frames, "--frames", o.frames);
  if (!o.dump.empty()) folder(o.dump, "--dump", o.dump);
}

// The progress line's live figures (the panel's): the realtime factor so far, and the density
// error and Mach (or Froude) of the last look at the state, where the chapter reports them.
std::string liveFigures(const Session& session) {
  std::string s = format("  realtime %.3g", session.realtime().overall());
  for (const auto& [name, label] : {std::pair{"density_error", "density error"}, std::pair{"mach", "Mach"}, std::pair{"froude", "Froude"}})
    for (const auto& [column, value] : session.lastLook().extra)
      if (column == name) s += format("  %s %.3g", label, value);
  return s;
}

int runHeadless(Session& session, const Options& o) {
  const bool byTime = o.until >= 0;
  const long steps = o.steps < 0 ? 100 : o.steps;
  // --until T stops at the step that ends nearest to T (dt may change from step to step).
  auto more = [&] {
    return byTime ? session.time() + 0.5 * session.sim().dt() < o.until : session.steps() < steps;
  };
  const int scale = o.scale > 0 ? o.scale : session.defaultScale();
  if ((o.colorbar || !o.crop.empty()) && o.png.empty() && o.frames.empty())
    throw UsageError(std::string(o.colorbar ? "--colorbar" : "--crop") + " changes the PNGs, and none was asked for: add --png FILE or --frames DIR");
  PngOptions picture;
  picture.colorbar = o.colorbar;
  if (!o.crop.empty()) {
    picture.cropped = true;
    picture.crop = parseDomainRect(o.crop, "--crop");
  }
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  if ((!o.png.empty() || !o.frames.empty()) && long(std::max(session.sim().pictureWidth(), session.sim().pictureHeight())) * scale > maxSize)
    throw UsageError("--scale " + std::to_string(scale) + ": a picture of " + std::to_string(session.sim().pictureWidth() * long(scale)) +
                     " pixels across is more than this GPU's " + std::to_string(maxSize));
  if (picture.cropped || picture.colorbar) session.checkPngOptions(picture, scale);  // before the run, not after it
  prepareOutputs(o);
  const bool progress = ::isatty(2);
  std::string stats;
  if (!o.stats.empty()) stats = session.statsHeader() + session.statsRow();
  auto frame = [&](long n) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06ld.png", n);
    session.writePng((fs::path(o.frames) / name).string(), scale, picture);
  };
  if (const std::string s = session.sim().status(); !s.empty())
    std::fprintf(stderr, "%s: %s\n", session.chapter().id.c_str(), s.c_str());
  if (session.params().has("pace") && session.params().choice("pace") == "realtime")
    std::fprintf(stderr, "%s: pace = realtime keeps a window level with the clock; headless there is none to keep up with: the run "
                 "steps as fast as it can, and its realtime factor measures the same\n", session.chapter().id.c_str());
  if (!o.frames.empty()) frame(0);
  const auto start = std::chrono::steady_clock::now();
  bool blewUp = false, said = false;  // the run went non-finite (Session::watch): said once; it ends there
  auto sayBlowUp = [&] {
    if (said || session.nonFinite().empty()) return;
    said = true;
    blewUp = !o.allowNonFinite;
    std::fprintf(stderr, "%s%s: %s\n", progress ? "\n" : "", session.chapter().id.c_str(), session.nonFinite().c_str());
  };
  for (long n = 1; more() && !blewUp; ++n) {
    session.step();
    // The watch looks every step, or every K-th when a look costs more than a twentieth of a step
    // (a loaded machine); the last step is always looked at.
    if (o.stats.empty()) session.watch(!more());
    else stats += session.statsRow();  // the row's read-back watches too
    sayBlowUp();
    if (!o.frames.empty() && n % o.every == 0) frame(n);
    if (progress && (n % 10 == 0 || !more())) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::string figures = liveFigures(session);
      if (byTime)
        std::fprintf(stderr, "\r%s: t = %.4g/%.4g s  %.2f ms/step%s  ", session.chapter().id.c_str(), session.time(), o.until,
                     1e3 * s / n, figures.c_str());
      else
        std::fprintf(stderr, "\r%s: step %ld/%ld  %.2f ms/step%s  ", session.chapter().id.c_str(), n, steps, 1e3 * s / n,
                     figures.c_str());
    }
  }
  if (progress) std::fprintf(stderr, "\n");
  if (!o.stats.empty()) writeFileAtomically(o.stats, stats);
  if (!o.png.empty()) session.writePng(o.png, scale, picture);
  if (!o.dump.empty()) writeDump(session, o.dump);
  std::vector<std::string> wrote;
  if (!o.png.empty()) wrote.push_back(o.png);
  if (!o.frames.empty()) wrote.push_back(o.frames + "/ (every " + std::to_string(o.every) + " steps)");
  if (!o.stats.empty()) wrote.push_back(o.stats);
  if (!o.dump.empty()) wrote.push_back((fs::path(o.dump) / "").string());
  std::string list;
  for (const auto& w : wrote) list += (list.empty() ? " wrote " : ", ") + w;
  // The realtime factor: simulated seconds per wall second of stepping (the stats' last
  // realtime_factor), what the run would need to be multiplied by to keep up with the clock.
  const std::string pace = session.steps() ? format(", %.3g simulated s per wall s", session.realtime().overall()) : "";
  std::fprintf(stderr, "%s: %ld steps, t = %.4g s%s%s\n", session.chapter().id.c_str(), session.steps(), session.time(), pace.c_str(),
               list.c_str());
  if (const StiffnessChoice* c = session.stiffnessChoice())
    std::fprintf(stderr, "%s: stiffness realtime chose k = %.4g (%s): c = %.4g domain/s, dt = %.4g s, expected factor %.3g\n",
                 session.chapter().id.c_str(), c->k, boundName(c->bound), c->c, c->dt, c->expectedFactor);
  if (wrote.empty())
    std::fprintf(stderr, "%s: nothing written; ask for --png FILE, --stats FILE, --dump DIR or --frames DIR\n", session.chapter().id.c_str());
  if (blewUp) {
    std::fprintf(stderr, "%s: stopped at step %ld, where it went non-finite (exit code %d; --allow-nonfinite runs on)\n",
                 session.chapter().id.c_str(), session.steps(), kExitNonFinite);
    return kExitNonFinite;
  }
  return 0;
}

// "--every 0": a plain message rather than CLI11's range with three hundred digits.
CLI::Validator atLeast(double min) {
  return CLI::Validator(
      [min](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !(v >= min)) return "must be a number >= " + std::to_string(long(min)) + ", not '" + text + "'";
        return std::string();
      },
      ">=" + std::to_string(long(min)));
}

bool haveDisplay() {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (w && *w);
}

}  // namespace

int run(int argc, char** argv, const Chapter& chapter) {
  Registry params;
  chapter.declareAll(params);
  Options o;
  CLI::App cli{chapter.id + " — " + chapter.title};
  cli.add_flag("--headless", o.headless, "run without a window (EGL), then write the outputs asked for");
  auto* stepsOption = cli.add_option("--steps", o.steps, "time steps to run (default 100 headless; in a window: pause after N)")->check(atLeast(0));
  cli.add_option("--until", o.until, "headless: run until the simulated time reaches T seconds (e.g. one period of a flow)")
      ->check(atLeast(0))->excludes(stepsOption)->type_name("T");
  cli.add_option("--set", o.sets, "set a parameter: --set name=value (repeatable; see --list-params)");
  cli.add_option("--scene", o.scene, "scene file (TOML) with [params] and the chapter's initial state");
  cli.add_option("--png", o.png, "write the final frame as a PNG");
  cli.add_option("--screenshot", o.screenshot, "window: after --steps N (default 0), write the whole window, panel included, as a PNG and exit")
      ->type_name("FILE");
  cli.add_option("--frames", o.frames, "write every K-th frame (see --every) as DIR/frame_NNNNNN.png");
  cli.add_option("--every", o.every, "K for --frames (default 10)")->check(atLeast(1));
  cli.add_option("--scale", o.scale, "PNG pixels per grid cell (default: at least 512 pixels across)")->check(atLeast(1));
  cli.add_flag("--colorbar", o.colorbar, "PNGs get a colour bar under the picture: the colormap from its min to its max, the field and its unit (exit 2 for a display that colours by no value)");
  cli.add_option("--crop", o.crop, "PNGs show only this part of the domain, in domain units (the domain is [0, 1] across)")
      ->type_name("X0,Y0,X1,Y1");
  cli.add_option("--stats", o.stats, "write one CSV row per step (columns in book/00-hello-grid.md)");
  cli.add_option("--dump", o.dump, "write the fields at the end as DIR/<name>.npy (float32) and DIR/fields.json");
  cli.add_option("--seed", o.seed, "random seed of the scene's random parts (default 1)")->check(atLeast(0));
  auto* listOption = cli.add_flag("--list-params", o.listParams, "list the parameters with their ranges and units, then exit");
  cli.add_flag("--describe", o.describe,
               "build the solver from the scene and --set values (headless), list its passes in order and the fields it "
               "allocated (name, size, format, bytes) with their total, then exit")
      ->excludes(listOption)
      ->excludes(stepsOption)
      ->excludes("--until")
      ->excludes("--png")
      ->excludes("--screenshot")
      ->excludes("--frames")
      ->excludes("--stats")
      ->excludes("--dump");
  // A flag that takes a value only with '=' (--learner=all), so that `--learner --steps 1` stays
  // a flag; CLI11 gives a flag given alone the value "true".
  cli.add_flag("--learner", o.learner,
               "use your shaders from exercises/ in place of the reference ones: this chapter's exercises, and another "
               "chapter's only where you changed its stub; --learner=all takes every stub (the files are named when the "
               "run starts)")
      ->type_name("[=all]")
      ->check(CLI::Validator(
          [](std::string& v) { return v == "true" || v == "all" ? std::string() : "takes no value, or =all, not '" + v + "'"; }, ""));
  cli.add_flag("--allow-nonfinite", o.allowNonFinite,
               "a run that goes non-finite runs on to the end and exits 0 (without it, it stops there and exits 3)");
  cli.add_flag("--full", o.full,
               "without --scene: the chapter's full-size default scene even on a software renderer (llvmpipe: no GPU), "
               "where a small variant of it runs otherwise")
      ->excludes("--scene");
  if (const int code = parseCommandLine(cli, argc, argv); code >= 0) return code;

  return exitCodeOf([&] {
    // Declared defaults, then the scene's `effects` list, then its [params], then --set: each
    // later one can change what an earlier one chose. `file` "": the solver's own initial state.
    const Registry declared = params;
    Scene scene;
    auto configure = [&](const std::string& file) {
      params = declared;
      scene = file.empty() ? Scene() : Scene::load(file);
      applyScene(chapter, scene, params, o.sets);
    };
    // Without --scene, the chapter's own main scene when it names one (its shapes and [params]).
    // Read before any context is made, so that a bad --set is said before a window opens.
    configure(!o.scene.empty() ? o.scene : chapter.defaultScene.empty() ? "" : (sourceRoot() / chapter.defaultScene).string());
    // On a software renderer the default gives way to its small variant (Chapter::smallScene),
    // said in one line; the renderer is known once a context is made, so each mode below asks
    // its own context before the solver is built on it.
    std::string smallNote, smallHow;  // "no GPU (llvmpipe): running X.toml", "; --full ... default"
    auto chooseScene = [&](const gl::Context& context) {
      const gl::ContextInfo& info = context.info();
      if (!o.scene.empty() || o.full || chapter.smallScene.empty() || !info.softwareRenderer()) return;
      configure((sourceRoot() / chapter.smallScene).string());
      const std::string full = chapter.defaultScene.empty() ? "" : " (or --scene " + chapter.defaultScene + ")";
      smallNote = "no GPU (" + info.renderer.substr(0, info.renderer.find(' ')) + "): running " +
                  fs::path(chapter.smallScene).filename().string();
      smallHow = "; --full" + full + " for the full-size default";
    };
    // The note with the grid the solver was built on.
    auto sayNote = [&](Session& session) {
      if (smallNote.empty()) return;
      const int depth = session.sim().depth();
      std::fprintf(stderr, "%s: %s (%dx%d%s cells)%s\n", chapter.id.c_str(), smallNote.c_str(), session.sim().width(),
                   session.sim().height(), depth > 1 ? ("x" + std::to_string(depth)).c_str() : "", smallHow.c_str());
    };
    if (o.listParams) {  // after the scene and --set: it shows the values this run would use
      if (o.scene.empty() && !o.full && !chapter.smallScene.empty()) {  // which needs the renderer
        chooseScene(*gl::Context::headless());
        if (!smallNote.empty()) std::fprintf(stderr, "%s: %s%s\n", chapter.id.c_str(), smallNote.c_str(), smallHow.c_str());
      }
      std::cout << params.describe();
      return 0;
    }

    if (o.describe) {  // on a headless context, display or not: it draws nothing and runs no step
      auto context = gl::Context::headless();
      chooseScene(*context);
      Session session(chapter, params, std::move(scene), shadersFor(chapter, o.learner), o.seed, *context);
      sayNote(session);
      std::cout << session.describe();
      return 0;
    }

    const bool window = !o.headless && haveDisplay();
    if (!o.headless && !window) std::fprintf(stderr, "%s: no display, running headless\n", chapter.id.c_str());
    // The window writes no files: asking for them there would silently get nothing.
    if (window)
      for (const auto& [given, flag] : {std::pair{!o.png.empty(), "--png"}, std::pair{!o.stats.empty(), "--stats"},
                                        std::pair{!o.dump.empty(), "--dump"}, std::pair{!o.frames.empty(), "--frames"},
                                        std::pair{o.until >= 0, "--until"}, std::pair{o.colorbar, "--colorbar"},
                                        std::pair{!o.crop.empty(), "--crop"}})
        if (given) throw UsageError(std::string(flag) + " is for headless runs: add --headless");
    if (!window && !o.screenshot.empty())
      throw UsageError("--screenshot writes the window, panel included" + std::string(o.headless ? "" : ", and there is no display") +
                       ": run without --headless on a display (or under xvfb-run -a), or use --png for the field alone");
    if (window) prepareOutputs(o);  // a --screenshot place that cannot be written, before the window opens
    auto context = window ? gl::Context::window(Window::kWidth, Window::kHeight, chapter.id + " — " + chapter.title) : gl::Context::headless();
    chooseScene(*context);
    Session session(chapter, params, std::move(scene), shadersFor(chapter, o.learner), o.seed, *context);
    sayNote(session);
    if (!o.learner.empty()) std::fprintf(stderr, "%s: --learner: %s\n", chapter.id.c_str(), describeLearnerFiles(session.shaders()).c_str());
    session.setSceneSets(o.sets);  // a hot reload of the scene file applies them again
    if (!window) return runHeadless(session, o);
    return runWindow(session, o.steps, o.screenshot);
  });
}

}  // namespace sf::app
