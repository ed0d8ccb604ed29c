// Chapter 08's checks:
//   08.1  compositeSample() (raycast_composite.glsl), run inside the smoke's ray caster
//         (going3d::RayCaster, shaders/08_going_3d/raycast_smoke.frag) on two volumes, every
//         pixel's colour and opacity against the CPU twin going3d::castSmoke: a lit, lopsided
//         puff of smoke (the light reaching each sample differs, so the compositing order shows)
//         and a dense cube where each step lets 0.4 of the light through (the march must stop at
//         the first sample below kOpaque). Each mistake is the twin with its compositing replaced
//         by the mistaken one, so the report names the one the learner's pictures match.
//   08.2  sampleVolume() (sample_volume.glsl), run inside the smoke's scalar transport
//         (advect_scalar_3d.frag: the RK2 backtrace through a velocity read by sampleVolume, then
//         the scalar read by it at the departure point) on a lopsided scalar carried by a flow that
//         sends backtraces beyond the walls, every cell against the twin going3d::advectScalar;
//         each mistake is the same step with the sample made the mistaken way.
//   08.3  splatLayer() and layerCentreZ() (splat3d_layer.glsl), run inside the liquid's
//         rasterizer splat (going3d::Splatter3d, splat3d.geom asks them where each of a
//         particle's squares goes) on particles spread unevenly over a 12^3 grid, the walls
//         included, every cell's four sums against the twin's direct sum going3d::splatDirect3d;
//         each mistake is the splat with its layers chosen the mistaken way (the rasterizer's
//         squares modelled cell by cell: a layer an invocation, its cells weighed from its z).
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "check.h"
#include "gl/volume.h"
#include "smoke_3d_cpu.h"
#include "ray_caster.h"
#include "ray_caster_cpu.h"
#include "splat_3d.h"
#include "splat_3d_cpu.h"
#include "splatting_cpu.h"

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
  const cpu::Volume light = going3d::lightVolume(s.density, s.settings);  // once for the picture
  for (int j = 0; j < s.height; ++j)
    for (int i = 0; i < s.width; ++i) {
      const Eigen::Vector4f p =
          going3d::castSmoke(s.density, light, s.camera.rayThrough(i + 0.5f, j + 0.5f, s.width, s.height), s.settings, composite);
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

// ---- 08.2 the trilinear sample ------------------------------------------------------------

// How a wrong sample reads a volume at p (in cells).
enum class Sample { Trilinear, Nearest, NoHalfCell, ZWithYWeight, NoClamp, NoZBlend };

float sampleThe(Sample how, const cpu::Volume& f, float x, float y, float z) {
  if (how == Sample::Trilinear) return cpu::sampleTrilinear(f, x, y, z);
  if (how == Sample::Nearest) return f.clamped(int(std::floor(x)), int(std::floor(y)), int(std::floor(z)));
  const float half = how == Sample::NoHalfCell ? 0.0f : 0.5f;
  const float qx = x - half, qy = y - half, qz = z - half;
  const float bx = std::floor(qx), by = std::floor(qy), bz = std::floor(qz);
  const float fx = qx - bx, fy = qy - by, fz = how == Sample::NoZBlend ? 0.0f : qz - bz;
  const int i = int(bx), j = int(by), k = int(bz);
  auto at = [&](int a, int b, int c) {
    const bool outside = a < 0 || b < 0 || c < 0 || a >= f.nx || b >= f.ny || c >= f.nz;
    return how == Sample::NoClamp && outside ? 0.0f : f.clamped(a, b, c);
  };
  auto mix = [](float a, float b, float t) { return a * (1.0f - t) + b * t; };
  const float a = mix(at(i, j, k), at(i + 1, j, k), fx), b = mix(at(i, j + 1, k), at(i + 1, j + 1, k), fx);
  const float d = mix(at(i, j, k + 1), at(i + 1, j, k + 1), fx), e = mix(at(i, j + 1, k + 1), at(i + 1, j + 1, k + 1), fx);
  return mix(mix(a, b, fy), mix(d, e, fy), how == Sample::ZWithYWeight ? fy : fz);
}

// One scalar step of advect_scalar_3d.frag with the sample made `how`: the backtrace's midpoint
// velocity and the departure point's scalar both read that way. A volume as a grid, (z, y) rows.
cpu::Grid advectedWith(Sample how, const cpu::Volume& q, const going3d::Gas3& g, float h) {
  cpu::Grid out(q.nz * q.ny, q.nx);
  for (int k = 0; k < q.nz; ++k)
    for (int j = 0; j < q.ny; ++j)
      for (int i = 0; i < q.nx; ++i) {
        const float p[3] = {i + 0.5f, j + 0.5f, k + 0.5f};
        const float mid[3] = {p[0] - 0.5f * h * g.u(i, j, k), p[1] - 0.5f * h * g.v(i, j, k), p[2] - 0.5f * h * g.w(i, j, k)};
        const float um[3] = {sampleThe(how, g.u, mid[0], mid[1], mid[2]), sampleThe(how, g.v, mid[0], mid[1], mid[2]),
                             sampleThe(how, g.w, mid[0], mid[1], mid[2])};
        out(k * q.ny + j, i) = sampleThe(how, q, p[0] - h * um[0], p[1] - h * um[1], p[2] - h * um[2]);
      }
  return out;
}

cpu::Grid asGrid(const cpu::Volume& v) {
  cpu::Grid g(v.nz * v.ny, v.nx);
  for (int k = 0; k < v.nz; ++k)
    for (int j = 0; j < v.ny; ++j)
      for (int i = 0; i < v.nx; ++i) g(k * v.ny + j, i) = v(i, j, k);
  return g;
}

// [listing check-sample-volume]
CheckResult checkSampleVolume(const gl::ShaderLibrary& shaders) {
  // 10^3 cells: a lopsided scalar (different along each axis, so a swapped weight shows) and a
  // flow that carries the gas about 1.3 cells a step towards the walls at the corner (so the
  // backtraces from the far walls start beyond them and the clamp shows).
  const int n = 10;
  cpu::Volume q(n, n, n);
  going3d::Gas3 gas = going3d::uniformGas(n, 1.0f);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const float x = (i + 0.5f) / n, y = (j + 0.5f) / n, z = (k + 0.5f) / n;
        q(i, j, k) = 0.4f + 0.3f * x + 0.5f * y * y + 0.8f * z * z * z + 0.2f * std::sin(6.0f * x * y);
        gas.u(i, j, k) = 0.9f + 0.3f * std::sin(3.0f * y), gas.v(i, j, k) = -0.6f + 0.2f * z, gas.w(i, j, k) = 0.7f - 0.3f * x;
      }
  const float h = 1.3f;  // dt / dx: cells a step per domain/s
  gl::Field scalar({n, n, n, 1, gl::Precision::F32, gl::Filter::Nearest, "check scalar"});
  scalar.upload(std::vector<float>(q.values.data(), q.values.data() + q.values.size()));
  gl::Field state({n, n, n, 4, gl::Precision::F32, gl::Filter::Nearest, "check state"});
  state.upload(going3d::stateTexels(gas, 1.0f));
  gl::Field target({n, n, n, 1, gl::Precision::F32, gl::Filter::Nearest, "check transported"});
  const gl::Program pass = gl::volumeProgram(shaders, "08_going_3d/advect_scalar_3d.frag");
  pass.use();
  pass.texture("u_field", 0, scalar.texture(), GL_TEXTURE_3D);
  pass.texture("u_state", 1, state.texture(), GL_TEXTURE_3D);
  pass.set("u_h", h);
  pass.set("u_keep", 1.0f);  // carried only: nothing cools
  gl::drawVolume(target);
  cpu::Volume got(n, n, n);
  const std::vector<float> texels = target.download();
  for (size_t c = 0; c < texels.size(); ++c) got.values[Eigen::Index(c)] = texels[c];
  const cpu::Grid expected = asGrid(going3d::advectScalar(q, gas, h));
  auto made = [&](Sample how) { return [&, how](const cpu::Grid&) { return advectedWith(how, q, gas, h); }; };
  const std::vector<Mistake> mistakes = {
      {"the nearest cell, not a blend: the field jumps from cell to cell. Blend the eight cell centres\n"
       "      around p, each weighted by how near p is to it along each axis.", made(Sample::Nearest)},
      {"no half-cell shift: the cell centres are at i + 0.5, so the blend starts from p - 0.5. Without\n"
       "      it the whole field is read half a cell off along every axis.", made(Sample::NoHalfCell)},
      {"the last blend, between the two z layers, is weighted by the y fraction: each axis blends with\n"
       "      its own fraction (x, then y, then z).", made(Sample::ZWithYWeight)},
      {"no blend along z: only the layer below p is read, as a bilinear sample would in 2D. Blend the\n"
       "      layer below and the layer above by the z fraction.", made(Sample::NoZBlend)},
      {"the cells beyond the walls are read as they come (texelFetch outside the texture is undefined,\n"
       "      here zero): read every cell with fetchClamped3, so that beyond a wall the field is the wall's.",
       made(Sample::NoClamp)},
  };
  // The same float steps as the twin up to the order of a few multiplications: within 1e-5 of
  // values below 2; every mistake differs by 1e-2 or more in many cells.
  return judge("one step of the smoke's transport on 10^3 cells, read through your sampleVolume", asGrid(got), expected, 1e-5f,
               mistakes);
}
// [/listing]

// ---- 08.3 the layer index of the layered splat ---------------------------------------------

// Where a splat's squares go: the layer of invocation m (0 .. 2 reach) of a particle at c (in
// cells) on an n^3 grid, and the z its cells are weighed from.
struct LayerRule {
  std::function<int(const float c[3], int m, int reach, int n)> layer;
  std::function<float(int layer, int n)> z;
};

// The rasterizer splat (splat3d.geom and .frag) with its layers chosen by `rule`: for each
// invocation whose layer lies in the grid and whose z the ball reaches, every cell of that layer
// with W3 > 0 at its 3D distance from the particle (the square drawn there holds all of them).
going3d::Splat3d splatByLayers(const LayerRule& rule, const going3d::Points& x, const going3d::Points& u, going3d::Kernel kernel,
                               float l, int n) {
  going3d::Splat3d s{cpu::Volume(n, n, n), cpu::Volume(n, n, n), cpu::Volume(n, n, n), cpu::Volume(n, n, n)};
  const int reach = int(std::ceil(l));
  for (Eigen::Index p = 0; p < x.rows(); ++p) {
    const float c[3] = {x(p, 0) * float(n), x(p, 1) * float(n), x(p, 2) * float(n)};
    for (int m = 0; m <= 2 * reach; ++m) {
      const int layer = rule.layer(c, m, reach, n);
      if (layer < 0 || layer >= n) continue;
      const float z = rule.z(layer, n), dz = z - c[2];
      if (l * l - dz * dz <= 0) continue;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const float dx = float(i) + 0.5f - c[0], dy = float(j) + 0.5f - c[1];
          const float w = going3d::kernelW3d(kernel, std::sqrt(dx * dx + dy * dy + dz * dz), l);
          if (w <= 0) continue;
          s.weight(i, j, layer) += w;
          s.momentumU(i, j, layer) += w * u(p, 0), s.momentumV(i, j, layer) += w * u(p, 1), s.momentumW(i, j, layer) += w * u(p, 2);
        }
    }
  }
  return s;
}

Components splatComponents(const going3d::Splat3d& s) {
  return {asGrid(s.weight), asGrid(s.momentumU), asGrid(s.momentumV), asGrid(s.momentumW)};
}

// [listing check-splat-layer]
CheckResult checkSplatLayer(const gl::ShaderLibrary& shaders) {
  // 12^3 cells, l = 3 (7 layers a particle): 40 particles spread unevenly (x, y and z drawn from
  // different ranges, so that a layer taken from another axis shows), 6 of them within a cell of
  // the bottom or the top wall (their support crosses it), each with its own velocity.
  const int n = 12;
  const float l = 3;
  const going3d::Kernel kernel = going3d::Kernel::Exponential;
  std::mt19937 random(83);
  std::uniform_real_distribution<float> across(0.05f, 0.95f), low(0.1f, 0.6f), speed(-1, 1), wall(0, 1.0f / n);
  going3d::Points x(40, 3), u(40, 3);
  for (Eigen::Index p = 0; p < x.rows(); ++p) {
    x(p, 0) = across(random), x(p, 1) = low(random), x(p, 2) = 1.0f - std::sqrt(across(random));
    if (p < 3) x(p, 2) = wall(random);
    if (p >= 3 && p < 6) x(p, 2) = 1.0f - wall(random);
    for (int a = 0; a < 3; ++a) u(p, a) = speed(random);
  }
  // The splat's fragments weigh by chapter 04's kernel, exercise 04.1: the course's own here.
  const WithReferenceFiles isolated(shaders, {"04_splatting/kernel.glsl"});
  going3d::Splatter3d splatter(isolated.library(), n, gl::Precision::F32, splatting::AtomicsSupport{});
  gl::ParticleSet particles(gl::ParticleSpec{size_t(x.rows()), 3, {}, "check particles"});
  particles.upload(x, u);
  going3d::Splat3dOptions options;
  options.method = going3d::Method::Rasterizer, options.kernel = kernel, options.radius = l;
  splatter.accumulate(particles, options);
  const Components got = splatComponents(splatter.readSplat());
  const Components expected = splatComponents(going3d::splatDirect3d(x, u, kernel, l, n));

  const auto fromOwn = [](const float c[3], int, int, int) { return int(std::floor(c[2])); };
  const auto around = [](int axis) {
    return [axis](const float c[3], int m, int reach, int) { return int(std::floor(c[axis])) - reach + m; };
  };
  const auto centre = [](int layer, int) { return float(layer) + 0.5f; };
  const auto layerNumber = [](int layer, int) { return float(layer); };
  const auto made = [&](LayerRule rule) { return [&, rule] { return splatComponents(splatByLayers(rule, x, u, kernel, l, n)); }; };
  const std::string backToFront =
      "back to front: the layers counted from the far wall. Layer 0 is the z slice nearest z = 0, the 3D\n"
      "      texture's first; layer k holds the cells (i, j, k).";
  const std::vector<ComponentMistake> mistakes = {
      {"every invocation draws into the particle's own layer, its cells weighed from z = layer: the support's\n"
       "      other layers get nothing. Give each invocation its own layer, from REACH below the particle's to\n"
       "      REACH above, and weigh a layer's cells from their centres.",
       made({fromOwn, layerNumber})},
      {"every invocation draws into the particle's own layer: that layer gets 2 REACH + 1 squares and the\n"
       "      support's other layers none. Invocation m takes the m-th layer from REACH below the particle's own.",
       made({fromOwn, centre})},
      {"an axis swapped: the layer comes from the particle's y. The layers of a 3D texture are its z slices:\n"
       "      take the layer from z.",
       made({around(1), centre})},
      {"an axis swapped: the layer comes from the particle's x. The layers of a 3D texture are its z slices:\n"
       "      take the layer from z.",
       made({around(0), centre})},
      {backToFront, made({[](const float c[3], int m, int reach, int cells) { return cells - 1 - (int(std::floor(c[2])) - reach + m); },
                          centre})},
      {backToFront, made({around(2), [](int layer, int cells) { return float(cells - layer) - 0.5f; }})},
      {"no half-cell offset in z: layer k's cells have their centres at z = k + 1/2, and weighed from z = k\n"
       "      every weight is that of a cell half a cell lower.",
       made({around(2), layerNumber})},
      {"the layers start at the particle's own: the support below it gets nothing. Start REACH layers below.",
       made({[](const float c[3], int m, int, int) { return int(std::floor(c[2])) + m; }, centre})},
  };
  // Float sums of the same terms in another order, and the GPU's exp, accurate to a few ulps:
  // within 1e-5 of sums below 0.5 (W3(0) = 0.049 at l = 3). Every mistake moves weights of 1e-3
  // and more, in many cells.
  return judgeComponents("the rasterizer splat of 40 particles on 12^3 cells, l = 3, its layers from your splatLayer",
                         {"weight", "momentum u", "momentum v", "momentum w"}, got, expected, 1e-5f, mistakes);
}
// [/listing]

const bool registered = registerCheck("front-to-back", checkComposite) && registerCheck("trilinear-sample", checkSampleVolume) &&
                        registerCheck("splat-layer", checkSplatLayer);

}  // namespace
}  // namespace sf::exercises
