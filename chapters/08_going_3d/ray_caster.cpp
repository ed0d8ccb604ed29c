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
  p.addInt("light_steps", 16, 0, 256, "", "steps of the light volume's march from each cell centre to the light (0: no shadows)");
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
  const float yaw = p.f("light_yaw") * 3.14159265f / 180, pitch = p.f("light_pitch") * 3.14159265f / 180;
  s.towardsLight = Eigen::Vector3f(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  s.isoLevel = p.f("iso_level");
  s.bisections = p.i("bisections");
  return s;
}

RayCaster::RayCaster(const sf::gl::ShaderLibrary& shaders, Look look)
    : look_(look),
      program_(Program::fullscreen(shaders, look == Look::Smoke ? "08_going_3d/raycast_smoke.frag" : "08_going_3d/raycast_liquid.frag")) {
  if (look == Look::Smoke) lightPass_ = sf::gl::volumeProgram(shaders, "08_going_3d/raycast_light.frag");
}

std::vector<Program*> RayCaster::programs() {
  if (look_ == Look::Smoke) return {&program_, &lightPass_};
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
  const sf::gl::Field& v = *f.volume;
  if (light_.width() != v.width() || light_.height() != v.height() || light_.depth() != v.depth() || !light_.texture())
    light_ = sf::gl::Field({v.width(), v.height(), v.depth(), 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "light volume"});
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

  f.target->bindAsTarget();
  program_.use();
  program_.set("u_eye", eye.x(), eye.y(), eye.z());
  program_.set("u_forward", forward.x(), forward.y(), forward.z());
  program_.set("u_right", right.x(), right.y(), right.z());
  program_.set("u_up", up.x(), up.y(), up.z());
  program_.set("u_pictureSize", float(w), float(h));
  program_.texture("u_volume", 0, f.volume->texture(), GL_TEXTURE_3D);
  program_.set("u_channel", f.channel);
  program_.set("u_steps", s.steps);
  program_.set("u_ambient", s.ambient);
  program_.set("u_lightColour", s.lightColour.x(), s.lightColour.y(), s.lightColour.z());
  program_.set("u_background", s.background.x(), s.background.y(), s.background.z());
  program_.set("u_towardsLight", light.x(), light.y(), light.z());
  if (look_ == Look::Smoke) {
    const bool shadows = s.lightSteps > 0;
    if (shadows && !light_.texture()) throw std::logic_error("RayCaster::drawView: no light volume drawn yet (drawLight first)");
    program_.set("u_shadows", int(shadows));
    program_.texture("u_light", 1, shadows ? light_.texture() : f.volume->texture(), GL_TEXTURE_3D);
    program_.set("u_sigma", s.sigma);
    program_.set("u_smokeColour", s.smokeColour.x(), s.smokeColour.y(), s.smokeColour.z());
  } else {
    program_.set("u_bisections", s.bisections);
    program_.set("u_iso", s.isoLevel);
    program_.set("u_fresnelF0", s.fresnelF0);
    program_.set("u_liquidColour", s.liquidColour.x(), s.liquidColour.y(), s.liquidColour.z());
    program_.set("u_horizon", s.horizon.x(), s.horizon.y(), s.horizon.z());
    program_.set("u_zenith", s.zenith.x(), s.zenith.y(), s.zenith.z());
    program_.set("u_terrainColour", s.terrainColour.x(), s.terrainColour.y(), s.terrainColour.z());
    program_.set("u_stoneColour", s.stoneColour.x(), s.stoneColour.y(), s.stoneColour.z());
    program_.set("u_hasTerrain", 0), program_.set("u_hasStone", 0), program_.set("u_bumpCount", 0);
    if (f.solids) f.solids(program_);
  }
  sf::gl::drawFullscreenBound();
}

namespace {
constexpr int kTrilinear = 8;  // texels a trilinear sample reads
}

int RayCaster::readsPerPixel(const RenderSettings& s) const {
  if (look_ == Look::Smoke) return s.steps * (1 + (s.lightSteps > 0 ? 1 : 0)) * kTrilinear;  // density and light
  return (s.steps + 1 + s.bisections + 6) * kTrilinear;  // the march, the bisection, the gradient
}

int RayCaster::lightReadsPerCell(const RenderSettings& s) const { return look_ == Look::Smoke ? s.lightSteps * kTrilinear : 0; }

void RayCaster::addPass(sf::gl::PassList& passes, std::function<Frame()> frame, bool shadows) {
  auto settingsNow = [frame] { return frame().settings; };
  if (look_ == Look::Smoke && shadows)
    passes.add(kLightPassName, [this, frame] { drawLight(frame()); },
               sf::gl::Reads(std::function<int()>([this, settingsNow] { return lightReadsPerCell(settingsNow()); })));
  passes.add(passName(), [this, frame] { drawView(frame()); },
             sf::gl::Reads(std::function<int()>([this, settingsNow] { return readsPerPixel(settingsNow()); })));
}

}  // namespace going3d
