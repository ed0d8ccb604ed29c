#include "app/session.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/files.h"
#include "gl/canvas.h"

namespace sf::app {

Session::Session(const Chapter& chapter, Registry& params, Scene scene, gl::ShaderLibrary shaders,
                 std::uint64_t seed, gl::Context& context)
    : chapter_(chapter), params_(params), scene_(std::move(scene)), shaders_(std::move(shaders)),
      seed_(seed), context_(context) {
  rebuild();
}

void Session::rebuild() {
  sim_.reset();  // release the old fields before allocating new ones
  sim_ = chapter_.create(Setup{params_, shaders_, scene_, seed_, context_.info()});
  steps_ = 0;
  time_ = 0;
  mass0_ = sim_->diagnose().mass;
}

void Session::step() {
  sim_->step();
  time_ += sim_->dt();  // the step just taken: a solver may choose its dt in step() (dt = auto)
  ++steps_;
  sim_->passes().collect(false);
}

int Session::defaultScale() const { return std::max(1, int(std::ceil(512.0 / sim_->width()))); }

std::vector<std::uint8_t> Session::renderPixels(int scale, int* width, int* height) {
  gl::Canvas canvas(sim_->width() * scale, sim_->height() * scale);
  canvas.bind();
  sim_->draw();
  *width = canvas.width();
  *height = canvas.height();
  return canvas.read();
}

void Session::writePng(const std::string& path, int scale) {
  int w = 0, h = 0;
  auto px = renderPixels(scale, &w, &h);
  app::writePng(path, w, h, px);
}

namespace {
const char* const kColumns[] = {"step", "t", "dt", "mass", "mass_drift", "max_speed", "cfl",
                                "kinetic_energy", "divergence_l2", "nan_count", "gpu_ms"};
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
  sim_->passes().collect(true);  // exact timings for the row (the read-back stalled anyway)
  const double drift = mass0_ != 0 ? (d.mass - mass0_) / mass0_ : d.mass - mass0_;
  std::ostringstream s;
  s.precision(9);
  s << steps_ << "," << time_ << "," << sim_->dt() << "," << d.mass << "," << drift << "," << d.max_speed << ","
    << d.max_speed * sim_->dt() / sim_->dx() << "," << d.kinetic_energy << "," << d.divergence_l2 << ","
    << d.nan_count << "," << (steps_ ? sim_->passes().totalMs() : 0.0);
  for (const auto& [name, value] : d.extra) s << "," << value;
  s << "\n";
  return s.str();
}

}  // namespace sf::app
