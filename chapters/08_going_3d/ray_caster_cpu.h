// Chapter 08's pictures on the CPU: the settings of the ray caster and of FXAA, and the CPU twins
// of their passes (ray_caster.h, fxaa.h), for a handful of rays or a small picture, written as
// plainly as the math in float like the shaders (shaders/08_going_3d/raycast.glsl, fxaa.frag).
//
// The ray march. A ray enters and leaves the unit cube at t0 < t1 (slab intersection: per axis
// the interval between its two planes, the intersection of the three; t0 >= 0 when the eye is
// inside); `steps` samples cut [t0, t1] into equal steps of h = (t1 - t0) / steps, however long
// the chord. A sample is trilinear over the cell centres with cells beyond the walls clamped to
// the nearest (the volume's `clamped`), a position x in domain units being x n in cells.
//  smoke   emission and absorption, front to back, at the steps' midpoints: a sample of density
//          rho gives alpha = 1 - exp(-sigma rho h), colour += T alpha c(x), T *= 1 - alpha, until
//          T < kOpaque (nothing behind shows). c(x) = smokeColour (ambient + lightColour
//          T_light(x)), T_light the light volume's trilinear sample at x (lightVolume below: by
//          the sweep, the default, or by the march from every cell).
//          Out: rgb = colour + T background, a = 1 - T (the smoke's opacity).
//  liquid  the first surface of the liquid (the density's iso-level) or of a solid, refined by
//          bisection, shaded: the liquid with a diffuse term and Schlick's fresnel term towards
//          a sky colour, a solid in its colour (castLiquid below). Out: a = 1 on a surface; a
//          ray that misses gives rgb = background, a = 0.
// FXAA: fxaa.h says the algorithm; its constants are below.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <vector>

#include "camera.h"
#include "cpu/volume.h"

namespace going3d {

// Below this transmittance the march stops: less than an 8-bit picture's last step shows.
constexpr float kOpaque = 1.0f / 256.0f;

struct RenderSettings {
  int steps = 64;               // samples along each ray (the paper's 64)
  Eigen::Vector3f background{0.05f, 0.06f, 0.08f};
  Eigen::Vector3f towardsLight{0.4f, 0.8f, 0.45f};  // unit after normalisation (lightDirection())
  Eigen::Vector3f lightColour{1.0f, 0.97f, 0.9f};
  float ambient = 0.25f;
  // smoke
  float sigma = 8;              // absorption per unit density per domain unit
  Eigen::Vector3f smokeColour{0.72f, 0.72f, 0.74f};  // lit fully (ambient + light) it stays below 1
  int lightSteps = 16;          // the march's steps; 0: no shadows (either way)
  // How the light volume is made (the parameter light_volume; lightVolume below): Sweep carries
  // the transmittance layer to layer along the light (one step a layer, O(n^3)); March marches
  // lightSteps steps from every cell (O(n^3 lightSteps)).
  enum class LightMethod { Sweep, March } lightMethod = LightMethod::Sweep;
  // liquid
  float isoLevel = 0.5f;        // in the field's own units (rho / rho0 for a splatted liquid)
  int bisections = 6;
  Eigen::Vector3f liquidColour{0.1f, 0.35f, 0.6f};
  Eigen::Vector3f horizon{0.75f, 0.8f, 0.85f}, zenith{0.25f, 0.45f, 0.8f};
  float fresnelF0 = 0.02f;      // water's reflectance at normal incidence
  Eigen::Vector3f terrainColour{0.42f, 0.36f, 0.26f}, stoneColour{0.55f, 0.53f, 0.5f};  // the solids

  Eigen::Vector3f lightDirection() const { return towardsLight.normalized(); }
};

// A picture as the GPU reads it back: RGBA texels, row by row from the bottom, x fastest.
struct Picture {
  Picture() = default;
  Picture(int width, int height, const Eigen::Vector4f& fill = Eigen::Vector4f::Zero());
  int width = 0, height = 0;
  std::vector<float> rgba;  // width * height * 4
  Eigen::Vector4f at(int x, int y) const;           // clamped to the picture
  void set(int x, int y, const Eigen::Vector4f& v);
};

// The ray's entry and exit of the unit cube (t0 clamped to 0); false when it misses.
bool enterCube(const Ray& ray, float* t0, float* t1);
// The trilinear sample at p (in cells), cells beyond the volume clamped: sf::cpu::sampleTrilinear.
float sampleTrilinear(const sf::cpu::Volume& v, const Eigen::Vector3f& cells);
// The same at x in domain units.
float sampleAt(const sf::cpu::Volume& v, const Eigen::Vector3f& x);

// One sample composited front to back (raycast_composite.glsl's compositeSample): colour +=
// T alpha emitted, T *= 1 - alpha; false once T < kOpaque (the march stops).
bool compositeFrontToBack(Eigen::Vector3f& colour, float& transmittance, float alpha, const Eigen::Vector3f& emitted);
// The compositing castSmoke uses: exercise 08.1's check passes the mistakes it names instead.
using Composite = std::function<bool(Eigen::Vector3f& colour, float& transmittance, float alpha, const Eigen::Vector3f& emitted)>;

// The light march from x (domain units) to the cube's exit towards the light: lightSteps midpoint
// steps, T_light = exp(-sigma sum rho h_light) (lightSteps = 0: no shadows, T_light = 1).
float lightMarch(const sf::cpu::Volume& density, const Eigen::Vector3f& x, const RenderSettings& s);
// The sweep's axes for a light direction: {a, b, c}, c the axis along which the light travels
// furthest (the largest |l_c|, the first of equals), a < b the other two. The sweep's layers are
// cut across c; the GPU's light volume stores its texels with the density's axes a, b, c as its
// x, y, z, so that each layer is one layer of its texture.
std::array<int, 3> sweepAxes(const Eigen::Vector3f& towardsLight);
// The light volume by the sweep (raycast_light_sweep.frag's twin): the layers across c from the
// one nearest the light; from a cell's centre x the light reaches the next layer's plane after
// toNext = 1 / (n_c |l_c|) at y = x + toNext l, where the layer before is read bilinearly
// (between its cell centres), T(x) = T_previous(y) exp(-sigma rho(x + toNext l / 2) toNext);
// where the light does not cross the layer before between its centres (the first layer, a ray
// that leaves the cube first, or one that crosses it in the half cell beside a wall) it comes
// from outside: T = exp(-sigma rho(x + t1 l / 2) t1), t1 the chord to its exit. One density
// sample a cell's spacing along the light, where the march takes lightSteps over the chord; the
// bilinear blend of T in each layer (a numerical diffusion of the shadow) is what it adds.
sf::cpu::Volume lightSweep(const sf::cpu::Volume& density, const RenderSettings& s);
// The light volume (the pass "light volume (smoke)"), once a picture: lightSweep, or with
// LightMethod::March lightMarch at every cell centre; the view march reads it trilinearly where a
// light march from each sample took lightSteps samples (castSmokeLitByMarch keeps that march,
// the picture before the light volume).
sf::cpu::Volume lightVolume(const sf::cpu::Volume& density, const RenderSettings& s);

// The smoke's ray through `density` lit through `light` (lightVolume's; unread when lightSteps is 0).
Eigen::Vector4f castSmoke(const sf::cpu::Volume& density, const sf::cpu::Volume& light, const Ray& ray, const RenderSettings& s,
                          const Composite& composite = compositeFrontToBack);
// The same, making the light volume first: for a handful of rays (a picture's worth of rays makes
// lightVolume once and calls the above).
Eigen::Vector4f castSmoke(const sf::cpu::Volume& density, const Ray& ray, const RenderSettings& s,
                          const Composite& composite = compositeFrontToBack);
// The smoke lit by a light march from every sample (lightMarch at the sample itself): what the
// ray caster drew before its light volume, the reference the light volume's picture is held to.
Eigen::Vector4f castSmokeLitByMarch(const sf::cpu::Volume& density, const Ray& ray, const RenderSettings& s);
// The solids the liquid's picture draws (chapter 08's terrain and stone): each shape's signed
// distance at x (domain units, < 0 inside) and its outward normal there; an empty function is a
// shape the scene does not have. volume_view.h's solidsOf makes them from the liquid's obstacles.
struct SolidSample {
  float phi = 1e30f;
  Eigen::Vector3f normal = Eigen::Vector3f::UnitY();
};
struct Solids {
  std::function<SolidSample(const Eigen::Vector3f&)> terrain, stone;
};
// The liquid's ray: samples at t0 + i h, i = 0..steps; the first inside the union of the liquid
// and the solids (rho >= isoLevel or phi < 0) after one outside brackets the surface,
// `bisections` halvings refine it, the hit is the final bracket's middle (a ray entering inside
// hits the wall at t0): whichever surface is nearer the eye hides the other. Where the bracket's
// inner end is inside a solid the hit is the nearer solid's, shaded colour (ambient + max(n.l, 0)
// lightColour), n its distance's gradient. Otherwise the liquid's: n = -grad rho / |grad rho|
// (centred differences one cell apart), a diffuse term, then Schlick's fresnel F = F0 + (1 -
// F0)(1 - n.v)^5 blending towards an environment colour (a sky gradient from horizon to zenith by
// the reflected ray's height).
Eigen::Vector4f castLiquid(const sf::cpu::Volume& density, const Ray& ray, const RenderSettings& s, const Solids& solids = {});

// FXAA's constants (fxaa.frag has the same): an edge is treated where the local luma range
// exceeds max(kFxaaContrastMin, kFxaaContrast * the largest luma); kFxaaSearch one-pixel steps
// each way along it; kFxaaSubpix the most the sub-pixel blend may take.
constexpr float kFxaaContrast = 0.125f, kFxaaContrastMin = 0.0312f, kFxaaSubpix = 0.75f;
constexpr int kFxaaSearch = 12;
float luma(const Eigen::Vector4f& colour);
// FXAA of one pixel of `in`, and of the whole picture.
Eigen::Vector4f fxaaPixel(const Picture& in, int x, int y);
Picture fxaa(const Picture& in);

}  // namespace going3d
