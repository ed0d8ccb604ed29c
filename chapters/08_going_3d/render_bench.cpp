#include "render_bench.h"

#include <algorithm>
#include <cmath>

#include "app/text.h"
#include "fxaa.h"
#include "ray_caster.h"

namespace going3d {

namespace bench = sf::app::bench;
using sf::cpu::Volume;
using sf::gl::Field;
using sf::gl::FieldSpec;
using sf::gl::Precision;

namespace {

float gaussian(float x, float y, float z, float cx, float cy, float cz, float r) {
  const float d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz);
  return std::exp(-d2 / (r * r));
}

Field volumeField(const Volume& v) {
  Field f(FieldSpec{v.nx, v.ny, v.nz, 1, Precision::F32, sf::gl::Filter::Nearest, "bench density"});
  f.upload(std::vector<float>(v.values.data(), v.values.data() + v.values.size()));
  return f;
}

Field pictureField(int w, int h, const char* name) {
  return Field(FieldSpec{w, h, 1, 4, Precision::F32, sf::gl::Filter::Nearest, name});
}

// RMS and largest difference over every channel of two read-back pictures.
void imageError(const std::vector<float>& a, const std::vector<float>& b, double* rms, double* maxAbs) {
  double sum = 0, largest = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    const double d = std::abs(double(a[k]) - double(b[k]));
    sum += d * d, largest = std::max(largest, d);
  }
  *rms = std::sqrt(sum / double(a.size())), *maxAbs = largest;
}

}  // namespace

Volume smokePuff(int n) {
  return sf::cpu::sampledAtCentres(n, [](float x, float y, float z) {
    return 1.2f * gaussian(x, y, z, 0.5f, 0.35f, 0.5f, 0.18f) + 0.8f * gaussian(x, y, z, 0.42f, 0.6f, 0.55f, 0.14f) +
           0.6f * gaussian(x, y, z, 0.6f, 0.75f, 0.45f, 0.1f);
  });
}

Volume poolWithDrop(int n) {
  return sf::cpu::sampledAtCentres(n, [](float x, float y, float z) {
    const float pool = std::clamp(0.5f + (0.3f + 0.03f * std::sin(9 * x) * std::cos(7 * z) - y) * 12, 0.0f, 1.2f);
    const float r = std::sqrt((x - 0.55f) * (x - 0.55f) + (y - 0.65f) * (y - 0.65f) + (z - 0.45f) * (z - 0.45f));
    const float drop = std::clamp(0.5f + (0.12f - r) * 12, 0.0f, 1.2f);
    return std::max(pool, drop);
  });
}

bench::Table renderTable(bench::Bench& b) {
  const bool quick = b.options.quick;
  const int n = quick ? 32 : 64, w = quick ? 128 : 512, h = quick ? 96 : 384;
  bench::Table table({"config", "grid", "width", "height", "steps", "render_ms", "render_wall_ms", "error_rms", "error_max"});
  double smoke64Ms = 0, lightMs = 0;
  Field picture = pictureField(w, h, "bench picture"), reference = pictureField(w, h, "bench reference");

  for (Look look : {Look::Smoke, Look::Liquid}) {
    const Field volume = volumeField(look == Look::Smoke ? smokePuff(n) : poolWithDrop(n));
    RayCaster caster(b.shaders, look);
    Frame frame;
    frame.volume = &volume;
    frame.settings.steps = kReferenceSteps;
    frame.target = &reference;
    caster.draw(frame);
    const std::vector<float> truth = reference.download();
    frame.target = &picture;
    for (int steps : {16, 32, 64, 128}) {
      frame.settings.steps = steps;
      const bench::Timing t = bench::measure([&] { caster.draw(frame); }, b.options);
      double rms = 0, largest = 0;
      imageError(picture.download(), truth, &rms, &largest);
      table.add({std::string("raycast-") + name(look), double(n), double(w), double(h), double(steps), t.gpuMs, t.wallMs, rms, largest});
      if (look == Look::Smoke && steps == 64) smoke64Ms = t.wallMs;
    }
  }

  // The smoke's light volume alone: what each smoke picture above spends before its view march,
  // by the sweep (the default, "light-volume", steps: the layers it sweeps) and by the march
  // ("light-volume-march", steps: the default light_steps), in the same run.
  double marchMs = 0;
  for (RenderSettings::LightMethod method : {RenderSettings::LightMethod::Sweep, RenderSettings::LightMethod::March}) {
    const Field volume = volumeField(smokePuff(n));
    RayCaster caster(b.shaders, Look::Smoke);
    Frame frame;
    frame.volume = &volume;
    frame.target = &picture;
    frame.settings.lightMethod = method;
    const bool sweep = method == RenderSettings::LightMethod::Sweep;
    const bench::Timing t = bench::measure([&] { caster.drawLight(frame); }, b.options);
    table.add({std::string(sweep ? "light-volume" : "light-volume-march"), double(n), double(w), double(h),
               double(sweep ? n : frame.settings.lightSteps), t.gpuMs, t.wallMs, 0.0, 0.0});
    (sweep ? lightMs : marchMs) = t.wallMs;
  }

  // FXAA over the 64-step smoke picture, into a picture of its own size.
  {
    const Field volume = volumeField(smokePuff(n));
    RayCaster caster(b.shaders, Look::Smoke);
    Frame frame;
    frame.volume = &volume;
    frame.target = &picture;
    caster.draw(frame);
    Fxaa fxaa(b.shaders);
    Field smoothed = pictureField(w, h, "bench fxaa");
    const bench::Timing t = bench::measure([&] { smoothed.bindAsTarget(), fxaa.draw(picture); }, b.options);
    table.add({std::string("fxaa"), double(n), double(w), double(h), 0.0, t.gpuMs, t.wallMs, 0.0, 0.0});
  }

  if (quick) {
    table.note("target 64-step smoke ray cast at 512x384 <= 100 ms on llvmpipe: not measured by a quick run");
  } else {
    const bool llvmpipe = b.context.info().renderer.find("llvmpipe") != std::string::npos;
    table.note(bench::fmt("target 64-step smoke ray cast at 512x384 <= 100 ms on llvmpipe: %.4g ms (wall), ", smoke64Ms) +
               (smoke64Ms <= kTargetMs ? "met" : "missed") + (llvmpipe ? "" : " (renderer: " + b.context.info().renderer + ")"));
  }
  table.note(sf::app::format("64-step smoke ray cast at %dx%d on %d^3: %.4g ms (wall) a picture, of which its light volume %.4g ms "
                             "(the sweep; the march from every cell: %.4g ms, %.3g times the sweep's)",
                             w, h, n, smoke64Ms, lightMs, marchMs, lightMs > 0 ? marchMs / lightMs : 0.0));
  return table;
}

}  // namespace going3d
