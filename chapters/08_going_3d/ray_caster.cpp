#include "ray_caster.h"

#include <cmath>
#include <stdexcept>

#include "app/errors.h"
#include "gl/volume.h"

namespace going3d {

using sf::gl::Field;
using sf::gl::Program;

Look parseLook(const std::string& s) {
  if (s == "smoke") return Look::Smoke;
  if (s == "liquid") return Look::Liquid;
  throw sf::app::UsageError("unknown look '" + s + "' (smoke | liquid)");
}

const char* name(Look look) { return look == Look::Smoke ? "smoke" : "liquid"; }

void declareRenderParameters(sf::app::Registry& p) {
  p.addInt("ray_steps", 64, 1, 1024, "", "samples along each pixel's ray through the cube (the paper's 64)");
  p.addFloat("smoke_sigma", 8, 0, 1000, "1/(density domain)", "the smoke's absorption per unit density per domain unit");
  p.addChoice("light_volume", "sweep", {"sweep", "march"},
              "how the smoke's light volume is made: sweep carries the light layer to layer along its dominant axis (one step a "
              "layer, O(n^3)); march marches light_steps steps from every cell (O(n^3 light_steps))");
  p.addInt("light_steps", 16, 0, 256, "", "steps of the light volume's march from each cell centre to the light (light_volume = march; 0: no shadows, either way)");
  p.addFloat("light_yaw", 40, -180, 180, "degrees", "where the light comes from: its turn about the vertical");
  p.addFloat("light_pitch", 55, -89, 89, "degrees", "where the light comes from: its height above the horizon");
  p.addFloat("iso_level", 0.5, 0, 100, "field units", "the liquid's surface: where its density crosses this level");
  p.addInt("bisections", 6, 0, 30, "", "halvings of the step that brackets the liquid's surface");
  p.addBool("fxaa", true, "smooth the picture's edges by FXAA");
}

RenderSettings renderSettingsFrom(const sf::app::Registry& p) {
  RenderSettings s;
  s.steps = p.i("ray_steps");
  s.sigma = p.f("smoke_sigma");
  s.lightSteps = p.i("light_steps");
  s.lightMethod = p.choice("light_volume") == "march" ? RenderSettings::LightMethod::March : RenderSettings::LightMethod::Sweep;
  const float yaw = p.f("light_yaw") * 3.14159265f / 180, pitch = p.f("light_pitch") * 3.14159265f / 180;
  s.towardsLight = Eigen::Vector3f(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  s.isoLevel = p.f("iso_level");
  s.bisections = p.i("bisections");
  return s;
}

RayCaster::RayCaster(const sf::gl::ShaderLibrary& shaders, Look look)
    : look_(look),
      program_(Program::fullscreen(shaders, look == Look::Smoke ? "08_going_3d/raycast_smoke.frag" : "08_going_3d/raycast_liquid.frag")) {
  if (look == Look::Smoke) {
    shadowed_ = Program::fullscreen(shaders, "08_going_3d/raycast_smoke.frag", {{"SHADOWS", "1"}});
    lightPass_ = sf::gl::volumeProgram(shaders, "08_going_3d/raycast_light.frag");
    sweepPass_ = Program::fullscreen(shaders, "08_going_3d/raycast_light_sweep.frag");
  }
}

std::vector<Program*> RayCaster::programs() {
  if (look_ == Look::Smoke) return {&program_, &shadowed_, &lightPass_, &sweepPass_};
  return {&program_};
}

const char* RayCaster::passName() const { return look_ == Look::Smoke ? "ray cast (smoke)" : "ray cast (liquid)"; }

namespace {
void checkFrame(const Frame& f) {
  if (!f.volume || !f.target) throw std::logic_error("RayCaster::draw without a volume or a target");
  if (!f.volume->is3D()) throw std::logic_error("RayCaster::draw: the volume is not a 3D field");
}
}  // namespace

void RayCaster::draw(const Frame& f) {
  drawLight(f);
  drawView(f);
}

void RayCaster::drawLight(const Frame& f) {
  checkFrame(f);
  const RenderSettings& s = f.settings;
  if (look_ != Look::Smoke || s.lightSteps == 0) return;
  if (s.lightMethod == RenderSettings::LightMethod::Sweep) sweepLight(f);
  else marchLight(f);
}

// The light volume for `volume` with its x, y, z along the density's `axes` (RG32F: T, rho).
void RayCaster::makeLightVolume(const sf::gl::Field& v, const std::array<int, 3>& axes) {
  const int n[3] = {v.width(), v.height(), v.depth()};
  const int w = n[axes[0]], h = n[axes[1]], d = n[axes[2]];
  if (light_.texture() && light_.width() == w && light_.height() == h && light_.depth() == d && axes == lightAxes_) return;
  light_ = sf::gl::Field({w, h, d, 2, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "light volume"});
  lightAxes_ = axes;
  layerTargets_.clear();
}

// [listing light-sweep-host]
// The sweep: one draw a layer of the light volume, from the layer nearest the light, each into
// its layer and the carried side that the next one reads (GL 4.1 has no reading of a texture's
// other layer while drawing into one of its layers: the carried layer is a 2D field of its own).
void RayCaster::sweepLight(const Frame& f) {
  const RenderSettings& s = f.settings;
  const sf::gl::Field& v = *f.volume;
  const Eigen::Vector3f light = s.lightDirection();
  const std::array<int, 3> axes = sweepAxes(light);
  const int sign = light[axes[2]] > 0 ? 1 : -1;
  makeLightVolume(v, axes);
  const int w = light_.width(), h = light_.height(), layers = light_.depth();
  if (carry_[0].width() != w || carry_[0].height() != h || !carry_[0].texture())
    for (int c = 0; c < 2; ++c) carry_[c] = sf::gl::Field({w, h, 1, 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "light layer"});
  if (int(layerTargets_.size()) != layers || sweepSign_ != sign) {
    layerTargets_.clear();
    for (int k = 0; k < layers; ++k) {  // sweep order k: layer r, writing carry_[k % 2]
      const int r = sign > 0 ? layers - 1 - k : k;
      sf::gl::Framebuffer target = sf::gl::Framebuffer::make();
      glBindFramebuffer(GL_FRAMEBUFFER, target.id());
      glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, light_.texture(), 0, r);
      glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, carry_[k % 2].texture(), 0);
      const GLenum both[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
      glDrawBuffers(2, both);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("RayCaster: the light sweep's layer framebuffer is incomplete");
      layerTargets_.push_back(std::move(target));
    }
    sweepSign_ = sign;
  }
  sweepPass_.use();
  sweepPass_.texture("u_volume", 0, v.texture(), GL_TEXTURE_3D);
  sweepPass_.set("u_channel", f.channel);
  sweepPass_.set("u_sigma", s.sigma);
  sweepPass_.set("u_towardsLight", light.x(), light.y(), light.z());
  glUniform3i(glGetUniformLocation(sweepPass_.id(), "u_axes"), axes[0], axes[1], axes[2]);
  glViewport(0, 0, w, h);
  for (int k = 0; k < layers; ++k) {
    glBindFramebuffer(GL_FRAMEBUFFER, layerTargets_[size_t(k)].id());
    sweepPass_.set("u_layer", sign > 0 ? layers - 1 - k : k);
    sweepPass_.texture("u_previous", 1, carry_[(k + 1) % 2].texture(), GL_TEXTURE_2D);  // unread for k = 0
    sf::gl::drawFullscreenBound();
  }
}
// [/listing]

// The march: a volume pass over the density's own axes.
void RayCaster::marchLight(const Frame& f) {
  const RenderSettings& s = f.settings;
  const sf::gl::Field& v = *f.volume;
  makeLightVolume(v, {0, 1, 2});
  const Eigen::Vector3f light = s.lightDirection();
  lightPass_.use();
  lightPass_.texture("u_volume", 0, v.texture(), GL_TEXTURE_3D);
  lightPass_.set("u_channel", f.channel);
  lightPass_.set("u_lightSteps", s.lightSteps);
  lightPass_.set("u_sigma", s.sigma);
  lightPass_.set("u_towardsLight", light.x(), light.y(), light.z());
  sf::gl::drawVolume(light_);
}

void RayCaster::drawView(const Frame& f) {
  checkFrame(f);
  const RenderSettings& s = f.settings;
  const int w = f.target->width(), h = f.target->height();
  const float tanHalf = std::tan(0.5f * f.camera.fovDegrees * 3.14159265f / 180), aspect = float(w) / float(h);
  const Eigen::Vector3f eye = f.camera.eye(), forward = f.camera.forward();
  const Eigen::Vector3f right = tanHalf * aspect * f.camera.right(), up = tanHalf * f.camera.up();
  const Eigen::Vector3f light = s.lightDirection();

  const bool shadows = look_ == Look::Smoke && s.lightSteps > 0;
  if (shadows && !light_.texture()) throw std::logic_error("RayCaster::drawView: no light volume drawn yet (drawLight first)");
  const Program& program = shadows ? shadowed_ : program_;
  f.target->bindAsTarget();
  program.use();
  program.set("u_eye", eye.x(), eye.y(), eye.z());
  program.set("u_forward", forward.x(), forward.y(), forward.z());
  program.set("u_right", right.x(), right.y(), right.z());
  program.set("u_up", up.x(), up.y(), up.z());
  program.set("u_pictureSize", float(w), float(h));
  program.texture("u_volume", 0, f.volume->texture(), GL_TEXTURE_3D);
  program.set("u_channel", f.channel);
  program.set("u_steps", s.steps);
  program.set("u_ambient", s.ambient);
  program.set("u_lightColour", s.lightColour.x(), s.lightColour.y(), s.lightColour.z());
  program.set("u_background", s.background.x(), s.background.y(), s.background.z());
  program.set("u_towardsLight", light.x(), light.y(), light.z());
  if (look_ == Look::Smoke) {
    if (shadows) {
      program.texture("u_light", 1, light_.texture(), GL_TEXTURE_3D);
      glUniform3i(glGetUniformLocation(program.id(), "u_lightAxes"), lightAxes_[0], lightAxes_[1], lightAxes_[2]);
    }
    program.set("u_sigma", s.sigma);
    program.set("u_smokeColour", s.smokeColour.x(), s.smokeColour.y(), s.smokeColour.z());
  } else {
    program.set("u_bisections", s.bisections);
    program.set("u_iso", s.isoLevel);
    program.set("u_fresnelF0", s.fresnelF0);
    program.set("u_liquidColour", s.liquidColour.x(), s.liquidColour.y(), s.liquidColour.z());
    program.set("u_horizon", s.horizon.x(), s.horizon.y(), s.horizon.z());
    program.set("u_zenith", s.zenith.x(), s.zenith.y(), s.zenith.z());
    program.set("u_terrainColour", s.terrainColour.x(), s.terrainColour.y(), s.terrainColour.z());
    program.set("u_stoneColour", s.stoneColour.x(), s.stoneColour.y(), s.stoneColour.z());
    program.set("u_hasTerrain", 0), program.set("u_hasStone", 0), program.set("u_bumpCount", 0);
    if (f.solids) f.solids(program_);
  }
  sf::gl::drawFullscreenBound();
}

namespace {
constexpr int kTrilinear = 8;  // texels a trilinear sample reads
}

int RayCaster::readsPerPixel(const RenderSettings& s) const {
  if (look_ == Look::Smoke) return s.steps * kTrilinear;  // the density, or the light volume's (T, rho)
  return (s.steps + 1 + s.bisections + 6) * kTrilinear;  // the march, the bisection, the gradient
}

// The sweep: the midpoint's trilinear sample, the layer before's bilinear one, the cell's
// density; the march: its steps' samples and the cell's density.
int RayCaster::lightReadsPerCell(const RenderSettings& s) const {
  if (look_ != Look::Smoke || s.lightSteps == 0) return 0;
  if (s.lightMethod == RenderSettings::LightMethod::Sweep) return kTrilinear + 4 + 1;
  return s.lightSteps * kTrilinear + 1;
}

sf::cpu::Volume RayCaster::downloadLight() const {
  const int n[3] = {light_.width(), light_.height(), light_.depth()};
  int size[3];
  for (int a = 0; a < 3; ++a) size[lightAxes_[size_t(a)]] = n[a];
  sf::cpu::Volume out(size[0], size[1], size[2]);
  const std::vector<float> texels = light_.download();  // (T, rho) a texel, x fastest
  for (int r = 0; r < n[2]; ++r)
    for (int q = 0; q < n[1]; ++q)
      for (int p = 0; p < n[0]; ++p) {
        int cell[3];
        cell[lightAxes_[0]] = p, cell[lightAxes_[1]] = q, cell[lightAxes_[2]] = r;
        out(cell[0], cell[1], cell[2]) = texels[2 * ((size_t(r) * n[1] + q) * n[0] + p)];
      }
  return out;
}

void RayCaster::addPass(sf::gl::PassList& passes, std::function<Frame()> frame, bool shadows) {
  auto settingsNow = [frame] { return frame().settings; };
  if (look_ == Look::Smoke && shadows)
    passes.add(kLightPassName, [this, frame] { drawLight(frame()); },
               sf::gl::Reads(std::function<int()>([this, settingsNow] { return lightReadsPerCell(settingsNow()); })));
  passes.add(passName(), [this, frame] { drawView(frame()); },
             sf::gl::Reads(std::function<int()>([this, settingsNow] { return readsPerPixel(settingsNow()); })));
}

}  // namespace going3d
