// Chapter 08's check:
//   08.1  compositeSample() (raycast_composite.glsl), run inside the smoke's ray caster
//         (going3d::RayCaster, shaders/08_going_3d/raycast_smoke.frag) on two volumes, every
//         pixel's colour and opacity against the CPU twin going3d::castSmoke: a lit, lopsided
//         puff of smoke (the light reaching each sample differs, so the compositing order shows)
//         and a dense cube where each step lets 0.4 of the light through (the march must stop at
//         the first sample below kOpaque). Each mistake is the twin with its compositing replaced
//         by the mistaken one, so the report names the one the learner's pictures match.
#include <cmath>
#include <string>
#include <vector>

#include "check.h"
#include "ray_caster.h"
#include "ray_caster_cpu.h"

namespace sf::exercises {
namespace {

using Eigen::Vector3f;
using going3d::Composite;

// The learner's pictures and the twin's, w x h pixels, as (red, green, blue, opacity) grids.
struct Scene {
  std::string what;
  cpu::Volume density;
  going3d::OrbitCamera camera;
  going3d::RenderSettings settings;
  int width = 32, height = 24;
};

Components pictureOnGpu(const gl::ShaderLibrary& shaders, const Scene& s) {
  going3d::RayCaster caster(shaders, going3d::Look::Smoke);
  gl::Field volume(gl::FieldSpec{s.density.nx, s.density.ny, s.density.nz, 1, gl::Precision::F32, gl::Filter::Nearest, "check density"});
  volume.upload(std::vector<float>(s.density.values.data(), s.density.values.data() + s.density.values.size()));
  gl::Field target(gl::FieldSpec{s.width, s.height, 1, 4, gl::Precision::F32, gl::Filter::Nearest, "check picture"});
  going3d::Frame frame;
  frame.volume = &volume, frame.camera = s.camera, frame.settings = s.settings, frame.target = &target;
  caster.draw(frame);
  const std::vector<float> texels = target.download();
  Components c(4, cpu::Grid(s.height, s.width));
  for (int j = 0; j < s.height; ++j)
    for (int i = 0; i < s.width; ++i)
      for (int k = 0; k < 4; ++k) c[k](j, i) = texels[(size_t(j) * s.width + i) * 4 + k];
  return c;
}

Components pictureOnCpu(const Scene& s, const Composite& composite) {
  Components c(4, cpu::Grid(s.height, s.width));
  for (int j = 0; j < s.height; ++j)
    for (int i = 0; i < s.width; ++i) {
      const Eigen::Vector4f p =
          going3d::castSmoke(s.density, s.camera.rayThrough(i + 0.5f, j + 0.5f, s.width, s.height), s.settings, composite);
      for (int k = 0; k < 4; ++k) c[k](j, i) = p[k];
    }
  return c;
}

Scene litPuff() {
  Scene s{"a lit, lopsided puff of smoke", cpu::Volume(16, 16, 16), {}, {}};
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i) {
        const float x = (i + 0.5f) / 16, y = (j + 0.5f) / 16, z = (k + 0.5f) / 16;
        s.density(i, j, k) = 1.5f * std::exp(-((x - 0.4f) * (x - 0.4f) + (y - 0.6f) * (y - 0.6f) + (z - 0.65f) * (z - 0.65f)) / 0.03f) +
                             0.7f * std::exp(-((x - 0.62f) * (x - 0.62f) + (y - 0.38f) * (y - 0.38f) + (z - 0.35f) * (z - 0.35f)) / 0.05f);
      }
  s.settings.sigma = 6;
  return s;
}

// Seen along -z, each of the 64 steps of the cube's length lets 0.4 of the light through.
Scene denseCube() {
  Scene s{"a dense cube, each step letting 0.4 of the light through", cpu::Volume(8, 8, 8, 1.0f), {}, {}};
  s.camera.yawDegrees = 0, s.camera.pitchDegrees = 0, s.camera.distance = 2.5f, s.camera.fovDegrees = 20;
  s.settings.steps = 64, s.settings.lightSteps = 0;
  s.settings.sigma = float(-64 * std::log(0.4));
  s.width = 16, s.height = 12;
  return s;
}

// The common mistakes, each as the compositing a learner would write.
std::vector<std::pair<std::string, Composite>> compositingMistakes() {
  const float opaque = going3d::kOpaque;
  return {
      {"the sample adds nothing and the march stops at once: the smoke is invisible. Add the sample's light,\n"
       "      let it absorb, and go on while light still gets through.",
       [](Vector3f&, float&, float, const Vector3f&) { return false; }},
      {"back-to-front order: each sample is laid over what the ray has gathered (colour = alpha emitted +\n"
       "      (1 - alpha) colour), as if it stood in front of it. Marching from the eye, a new sample is behind\n"
       "      everything gathered so far: its light reaches the eye only through the transmittance in front.",
       [opaque](Vector3f& c, float& t, float a, const Vector3f& e) {
         c = a * e + (1 - a) * c;
         t *= 1 - a;
         return t >= opaque;
       }},
      {"no early termination: the march goes on when almost no light gets through any more. Return false once\n"
       "      the transmittance is below kOpaque.",
       [](Vector3f& c, float& t, float a, const Vector3f& e) {
         c += t * a * e;
         t *= 1 - a;
         return true;
       }},
      {"a sample's light is not dimmed by the smoke in front of it: multiply what it adds by the transmittance.",
       [opaque](Vector3f& c, float& t, float a, const Vector3f& e) {
         c += a * e;
         t *= 1 - a;
         return t >= opaque;
       }},
      {"the transmittance is updated before the colour: the sample dims its own light. Add its light with the\n"
       "      transmittance of the smoke in front of it, then let it absorb.",
       [opaque](Vector3f& c, float& t, float a, const Vector3f& e) {
         t *= 1 - a;
         c += t * a * e;
         return t >= opaque;
       }},
      {"the transmittance never falls: every sample absorbs alpha of the light behind it, so it multiplies by 1 - alpha.",
       [opaque](Vector3f& c, float& t, float a, const Vector3f& e) {
         c += t * a * e;
         return t >= opaque;
       }},
      {"the march stops after the first sample with smoke: return whether to go on (true while light gets through).",
       [](Vector3f& c, float& t, float a, const Vector3f& e) {
         c += t * a * e;
         t *= 1 - a;
         return false;
       }},
  };
}

CheckResult checkComposite(const gl::ShaderLibrary& shaders) {
  std::vector<CheckResult> cases;
  for (const Scene& scene : {litPuff(), denseCube()}) {
    const Components got = pictureOnGpu(shaders, scene);
    const Components expected = pictureOnCpu(scene, going3d::compositeFrontToBack);
    std::vector<ComponentMistake> mistakes;
    for (const auto& m : compositingMistakes()) {
      const Composite wrong = m.second;
      mistakes.push_back({m.first, [&scene, wrong] { return pictureOnCpu(scene, wrong); }});
    }
    // Both sides sum the same products in fp32 along at most 64 samples (each with its light
    // march): a few ulps of colours of order 1. 1e-4; stopping too late changes the dense cube's
    // opacity by 1.6e-3, and every other mistake by more.
    cases.push_back(judgeComponents(scene.what, {"red", "green", "blue", "opacity"}, got, expected, 1e-4f, mistakes));
  }
  return combine(cases);
}

const bool registered = registerCheck("front-to-back", checkComposite);

}  // namespace
}  // namespace sf::exercises
