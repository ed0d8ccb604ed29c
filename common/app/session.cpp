#include "app/session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "app/errors.h"
#include "app/files.h"
#include "gl/canvas.h"

namespace sf::app {

void applyScene(const Chapter& chapter, const Scene& scene, Registry& params, const std::vector<std::string>& sets) {
  std::vector<std::string> sections = chapter.sceneSections;
  if (!chapter.effects.empty()) sections.push_back("effects");
  applySceneEffects(scene, chapter.effects, params, chapter.sceneNamesEveryNeed);  // a chapter without effects: says it has none
  scene.checkSections(sections);
  scene.applyParams(params);
  for (const auto& s : sets) params.assign(s);
}

Session::Session(const Chapter& chapter, Registry& params, Scene scene, gl::ShaderLibrary shaders,
                 std::uint64_t seed, gl::Context& context)
    : chapter_(chapter), params_(params), scene_(std::move(scene)), shaders_(std::move(shaders)),
      seed_(seed), context_(context) {
  sceneTime_ = sceneTimeNow();
  rebuild();
}

std::filesystem::file_time_type Session::sceneTimeNow() const {
  std::error_code ignored;  // a file being saved may be missing for a moment: no time, no change
  return scene_.empty() ? std::filesystem::file_time_type{} : std::filesystem::last_write_time(scene_.file(), ignored);
}

bool Session::sceneFileChanged() const {
  const auto now = sceneTimeNow();
  return !scene_.empty() && now != std::filesystem::file_time_type{} && now != sceneTime_;
}

std::string Session::reloadScene() {
  sceneTime_ = sceneTimeNow();  // one try per change: a broken file is not read again until it changes
  Scene fresh;
  Registry params;
  try {
    fresh = Scene::load(scene_.file());
    chapter_.declareAll(params);
    applyScene(chapter_, fresh, params, sceneSets_);
  } catch (const std::exception& e) {
    sceneError_ = std::string("scene file: ") + e.what() + " (the last good scene runs on)";
    return sceneError_;  // the running solver goes on
  }
  const Registry lastGood = params_;
  Scene lastScene = scene_;
  params_ = params;
  scene_ = fresh;
  try {
    rebuild();
    sceneError_.clear();
    return "";
  } catch (const std::exception& e) {
    params_ = lastGood;
    scene_ = lastScene;
    rebuild();  // the last good scene built before; it builds again
    sceneError_ = std::string("scene file: ") + e.what() + " (the last good scene runs again)";
    return sceneError_;
  }
}

void Session::rebuild() {
  // Two effects that cannot run together (EffectSpec::conflicts): refused before the running solver goes.
  if (const std::string why = conflictAmong(chapter_.effects, params_); !why.empty()) throw UsageError(why);
  sim_.reset();  // release the old fields before allocating new ones
  firstSolverField_ = gl::fieldsMadeSoFar() + 1;
  sim_ = chapter_.create(Setup{params_, shaders_, scene_, seed_, context_.info()});
  lastSolverField_ = gl::fieldsMadeSoFar();
  steps_ = 0;
  time_ = 0;
  realtime_.reset();
  stiffnessClock_.reset();
  chosen_.reset();
  if (const std::string why = stiffnessRefusal(); !why.empty()) {
    sim_.reset();
    throw UsageError(why);
  }
  nonFinite_.clear();
  finiteAt_ = 0;
  lookEvery_ = 1;
  const cpu::Diagnostics d = sim_->diagnose();
  mass0_ = d.mass;
  note(d);  // a start that is already non-finite (a value too large for the texture)
}

void Session::step() {
  const auto start = std::chrono::steady_clock::now();
  sim_->step();
  time_ += sim_->dt();  // the step just taken: a solver may choose its dt in step() (dt = auto)
  ++steps_;
  sim_->passes().collect(false);
  stepSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  realtime_.add(sim_->dt(), stepSeconds_);
  chooseStiffnessIfDue();
}

std::string Session::stiffnessRefusal() const {
  if (!params_.has("stiffness") || params_.choice("stiffness") != "realtime") return "";
  const StiffnessModel model = sim_->stiffness();
  if (!model.dtAt) return "stiffness = realtime: this solver has no stiffness k to choose";
  return model.refusal.empty() ? "" : "stiffness = realtime: " + model.refusal;
}

std::string Session::refuseLive(const Registry& params) const {
  if (std::string why = sim_->refuseLive(params); !why.empty()) return why;
  return stiffnessRefusal();
}

void Session::chooseStiffnessIfDue() {
  if (!params_.has("stiffness") || params_.choice("stiffness") != "realtime") {
    if (chosen_ || stiffnessClock_.chosen()) stiffnessClock_.reset();
    chosen_.reset();
    return;
  }
  stiffnessClock_.add(stepSeconds_);
  const double budget = 1.0 / (params_.has("fps") ? params_.number("fps") : 60.0);
  const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  double cost = 0;
  if (!stiffnessRefusal().empty() || !stiffnessClock_.due(now, budget, &cost)) return;
  StiffnessModel model = sim_->stiffness();
  model.speedScale = std::max(model.speedScale, lastLook_.max_speed);
  chosen_ = chooseStiffness(cost, budget, model);
  const Param& k = params_.param("k");
  params_.setNumber("k", std::clamp(chosen_->k, k.min, k.max));
}

bool Session::watch(bool now) {
  if (!nonFinite_.empty() || (!now && steps_ - finiteAt_ < lookEvery_)) return false;
  const auto start = std::chrono::steady_clock::now();
  const cpu::Diagnostics d = sim_->diagnose();
  const double look = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Look every step while a look costs under a twentieth of a step; otherwise as often as that
  // budget allows, but at least every kLookAtLeastEvery steps, so that a blow-up is said within
  // that many steps of its start however cheap a step is against a read-back (a small grid on a
  // loaded machine: the window's run would otherwise go on for thousands of steps unsaid).
  lookEvery_ = std::clamp(long(std::ceil(20 * look / std::max(stepSeconds_, 1e-9))), 1L, kLookAtLeastEvery);
  return note(d);
}

bool Session::note(const cpu::Diagnostics& d) {
  lastLook_ = d;
  if (!nonFinite_.empty()) return false;
  if (d.nan_count == 0) {
    finiteAt_ = steps_;
    return false;
  }
  // Which fields, and how many of their values: the dumps hold every field the solver has.
  std::string where;
  for (const cpu::NamedArray& a : sim_->fields()) {
    const long bad = long(std::count_if(a.data.begin(), a.data.end(), [](float v) { return !std::isfinite(v); }));
    if (bad > 0) where += (where.empty() ? "" : ", ") + std::to_string(bad) + (where.empty() ? " values of " : " of ") + a.name;
  }
  if (where.empty()) where = std::to_string(d.nan_count) + " values";
  std::ostringstream s;
  s << "step " << steps_ << ": the run went non-finite (" << where << ")";
  if (finiteAt_ < steps_ - 1) s << "; it was finite at step " << finiteAt_;
  s << ": see the stability notes on this chapter's book page";
  nonFinite_ = s.str();
  return true;
}

// At least 512 pixels high: a grid's cells enlarged, a picture already that tall (chapter 08's
// ray cast, drawn at its own size) as it is.
int Session::defaultScale() const { return std::max(1, int(std::ceil(512.0 / sim_->pictureHeight()))); }

std::vector<std::uint8_t> Session::renderPixels(int scale, int* width, int* height, gl::ColormapUse* used) {
  gl::Canvas canvas(sim_->pictureWidth() * scale, sim_->pictureHeight() * scale);
  canvas.bind();
  const gl::ColormapUse drawn = sim_->draw();
  if (used) *used = drawn;
  *width = canvas.width();
  *height = canvas.height();
  return canvas.read();
}

void Session::checkPngOptions(const PngOptions& options, int scale) {
  if (options.colorbar) {
    // The picture as the run would end on, drawn once now: a display that colours by no value
    // has no bar, and the user hears it before the run rather than after it.
    int width = 0, height = 0;
    gl::ColormapUse used;
    renderPixels(scale, &width, &height, &used);
    if (!used.drawn) throw UsageError(noColorbar(used));
  }
  if (!options.cropped) return;
  pixelsOf(options.crop, sim_->width() * scale, sim_->height() * scale, sim_->width() * sim_->dx(), sim_->height() * sim_->dx(),
           scale / sim_->dx(), "--crop");
}

std::string Session::noColorbar(const gl::ColormapUse& used) {
  return "--colorbar: " + (used.look.empty() ? std::string("this picture") : used.look) +
         " colours by no one value, so it has no colour bar; choose a display that does (--list-params lists them)";
}

void Session::drawColorbarRamp(const gl::ColormapUse& used, int columns) {
  if (!colorbarDisplay_) colorbarDisplay_ = std::make_unique<gl::Program>(gl::Program::fullscreen(shaders_, "lib/display.frag"));
  if (!colorbarRamp_ || colorbarRamp_->spec().width != columns) colorbarRamp_ = std::make_unique<gl::Field>(gl::FieldSpec{columns, 1});
  std::vector<float> values(static_cast<size_t>(columns));
  for (int x = 0; x < columns; ++x) values[size_t(x)] = used.min + (used.max - used.min) * (x + 0.5f) / columns;
  colorbarRamp_->upload(values);
  // A picture that used the colormap's [mapFrom, 1] only: the same values reach the same colours
  // when the map's bottom is moved below min by mapFrom / (1 - mapFrom) of the range.
  const float below = used.mapFrom > 0 ? (used.max - used.min) * used.mapFrom / (1 - used.mapFrom) : 0.0f;
  gl::drawColormap(*colorbarDisplay_, *colorbarRamp_, 0, used.min - below, used.max, used.colormap);
}

ColorbarLegend Session::legendOf(const gl::ColormapUse& used, int pictureWidth) {
  ColorbarLegend legend;
  const double unit = used.unit != 0 ? used.unit : 1;
  legend.min = float(used.min / unit);
  legend.max = float(used.max / unit);
  legend.label = used.label;
  legend.range = used.range;
  legend.left = int(std::lround(used.left * pictureWidth));
  legend.right = std::max(legend.left + 1, int(std::lround(used.right * pictureWidth)));
  return legend;
}

void Session::writePng(const std::string& path, int scale, const PngOptions& options) {
  Picture picture;
  gl::ColormapUse used;
  picture.rgba = renderPixels(scale, &picture.width, &picture.height, &used);
  if (options.cropped)
    picture = crop(picture, options.crop, sim_->width() * sim_->dx(), sim_->height() * sim_->dx(), scale / sim_->dx(), "--crop");
  if (options.colorbar) {
    if (!used.drawn) throw UsageError(noColorbar(used));  // checkPngOptions says it before the run
    // The bar is the display shader's own output for a ramp of values from min to max, one
    // per column it covers, so it cannot disagree with the field's colours.
    const ColorbarLegend legend = legendOf(used, picture.width);
    const int columns = legend.right - legend.left;
    gl::Canvas canvas(columns, 1);
    canvas.bind();
    drawColorbarRamp(used, columns);
    appendColorbar(picture, canvas.read(), legend);
  }
  app::writePng(path, picture.width, picture.height, picture.rgba);
}

namespace {
const char* const kColumns[] = {"step", "t", "dt", "mass", "mass_drift", "max_speed", "cfl",
                                "kinetic_energy", "divergence_l2", "nan_count", "gpu_ms", "realtime_factor"};
}

std::string Session::statsHeader() {
  std::ostringstream s;
  s << "# chapter " << chapter_.id << "\n";
  for (const auto& p : params_.all()) s << "# param " << p.name << "=" << p.text() << "\n";
  std::string sep;
  for (const char* c : kColumns) s << sep << c, sep = ",";
  for (const auto& [name, value] : sim_->diagnose().extra) s << "," << name;
  s << "\n";
  return s.str();
}

std::string Session::statsRow() {
  const cpu::Diagnostics d = sim_->diagnose();
  note(d);
  sim_->passes().collect(true);  // exact timings for the row (the read-back stalled anyway)
  const double drift = mass0_ != 0 ? (d.mass - mass0_) / mass0_ : d.mass - mass0_;
  std::ostringstream s;
  s.precision(9);
  s << steps_ << "," << time_ << "," << sim_->dt() << "," << d.mass << "," << drift << "," << d.max_speed << ","
    << d.max_speed * sim_->dt() / sim_->dx() << "," << d.kinetic_energy << "," << d.divergence_l2 << ","
    << d.nan_count << "," << (steps_ ? sim_->passes().totalMs() : 0.0) << "," << realtime_.overall();
  for (const auto& [name, value] : d.extra) s << "," << value;
  s << "\n";
  return s.str();
}

std::vector<gl::LiveField> Session::solverFields() const {
  std::vector<gl::LiveField> out;
  for (const gl::LiveField& f : gl::liveFields())
    if (f.serial >= firstSolverField_ && f.serial <= lastSolverField_) out.push_back(f);
  return out;
}

std::string Session::describe() const {
  std::ostringstream s;
  s << chapter_.id << ": the solver these parameters and this scene build\n\npasses, in the order each step runs them:\n";
  const auto& passes = sim_->passes().passes();
  for (size_t k = 0; k < passes.size(); ++k)
    s << "  " << k + 1 << ". " << passes[k].name << (passes[k].by.empty() ? "" : "  (" + passes[k].by + ")")
      << (passes[k].reads.declared() ? "  " + gl::readsNote(passes[k]) : "") << "\n";
  if (passes.empty()) s << "  (none)\n";
  if (std::any_of(passes.begin(), passes.end(), [](const gl::Pass& p) { return p.reads.declared(); }))
    s << "  (reads N texels a cell: the most texels one cell of the pass's target reads in a step, each\n"
         "  texelFetch one and a filtered texture() four; declared by the solver, and counted from the\n"
         "  shaders it runs by a test's instrument, tests/support/read_count.h)\n";
  const auto perParticleOrBuffer = [](const gl::Pass& p) {
    return std::any_of(p.reads.parts.begin(), p.reads.parts.end(),
                       [](const gl::Reads::Part& r) { return r.per == gl::Reads::Particle || r.of == gl::Reads::BufferValues; });
  };
  if (std::any_of(passes.begin(), passes.end(), perParticleOrBuffer))
    s << "  (a particle: the most one particle's vertex, geometry or compute invocation reads; where a\n"
         "  pass searches (the gather's scan and sum), the most times one bin's or one particle's value is\n"
         "  read; a buffer value: one element of a storage buffer, or one float of a vertex attribute)\n";
  if (!chapter_.effects.empty() && !sim_->runsChapterEffects())
    s << "\neffects: none (this solver runs none of the chapter's effects, which another of its solvers takes)\n";
  if (!chapter_.effects.empty() && sim_->runsChapterEffects()) {
    // Which effects those passes come from, and which are left out (app/effects.h).
    const std::vector<std::string> active = activeEffects(chapter_.effects, params_);
    std::string running, off;
    for (const EffectSpec& e : chapter_.effects) {
      if (std::find(active.begin(), active.end(), e.name) == active.end()) {
        off += (off.empty() ? "" : ", ") + e.name;
        continue;
      }
      const std::string by = neededBy(chapter_.effects, params_, e.name);
      running += (running.empty() ? "" : ", ") + e.name + (by.empty() ? "" : " (needed by " + by + ")");
    }
    s << "\neffects running: " << (running.empty() ? "(none)" : running) << "\neffects off: " << (off.empty() ? "(none)" : off) << "\n";
  }

  const std::vector<gl::LiveField> fields = solverFields();
  size_t total = 0, nameWidth = 4;
  for (const auto& f : fields) total += f.bytes, nameWidth = std::max(nameWidth, f.name.empty() ? 9 : f.name.size());
  auto size = [](const gl::LiveField& f) {
    return std::to_string(f.width) + "x" + std::to_string(f.height) + (f.depth > 1 ? "x" + std::to_string(f.depth) : "");
  };
  auto row = [&](const std::string& name, const std::string& sz, const std::string& format, const std::string& bytes, const std::string& by) {
    s << "  " << std::left << std::setw(int(nameWidth)) << name << "  " << std::setw(11) << sz << "  " << std::setw(8) << format
      << "  " << std::right << std::setw(10) << bytes << (by.empty() ? "" : "  (" + by + ")") << "\n";
  };
  s << "\nfields the solver allocated (GPU textures; a ping-pong pair is two fields of one name; in parentheses the\n"
       "effect whose construction made it, as the passes name theirs):\n";
  row("name", "size", "format", "bytes", "");
  for (const auto& f : fields) row(f.name.empty() ? "(unnamed)" : f.name, size(f), f.format, std::to_string(f.bytes), effectThatMade(f.serial));
  char mib[32];
  std::snprintf(mib, sizeof mib, "%.2f MiB", double(total) / (1024.0 * 1024.0));
  s << "  total: " << fields.size() << " field" << (fields.size() == 1 ? "" : "s") << ", " << total << " bytes (" << mib << ")\n";
  const std::vector<Simulation::BufferUse> buffers = sim_->buffers();
  if (!buffers.empty()) {
    size_t bufferBytes = 0, bufferWidth = 4;
    for (const auto& b : buffers) bufferBytes += b.bytes, bufferWidth = std::max(bufferWidth, b.name.size());
    s << "\nstorage buffers the solver allocated (4-byte elements):\n";
    s << "  " << std::left << std::setw(int(bufferWidth)) << "name" << "  " << std::right << std::setw(10) << "elements" << "  "
      << std::setw(10) << "bytes" << "\n";
    for (const auto& b : buffers)
      s << "  " << std::left << std::setw(int(bufferWidth)) << b.name << "  " << std::right << std::setw(10) << b.elements << "  "
        << std::setw(10) << b.bytes << "\n";
    std::snprintf(mib, sizeof mib, "%.2f MiB", double(bufferBytes) / (1024.0 * 1024.0));
    s << "  total: " << buffers.size() << " buffer" << (buffers.size() == 1 ? "" : "s") << ", " << bufferBytes << " bytes (" << mib << ")\n";
  }
  s << "\nNot listed: the textures the program makes only to show the field (the colour bar's ramp, the PNG\n"
       "and window canvases, the panel's font); they are not the solver's, and --describe makes none.\n";
  return s.str();
}

}  // namespace sf::app
