// Chapter 08's ray caster on the GPU: a full-screen pass draws a picture of any 3D gl::Field
// (one channel of it holds the density) seen from the orbit camera (camera.h), into an RGBA
// picture field, by one of two looks:
//   smoke   emission and absorption front to back with early termination, lit by one light
//           through a light volume ("light volume (smoke)"), then the view march reads that
//           transmittance once a sample (raycast_smoke.frag). The light volume is made by the
//           sweep (light_volume = sweep, the default: one draw a layer across the light's
//           dominant axis, each carrying the transmittance of the layer before it,
//           raycast_light_sweep.frag, O(n^3)) or by the march (light_volume = march: a volume
//           pass marches light_steps steps from every cell centre, raycast_light.frag,
//           O(n^3 light_steps)); it holds the density beside the light, (T, rho) a texel, so
//           that a view sample reads both in one trilinear sample;
//   liquid  the first crossing of an iso-level, refined by bisection, shaded from the density's
//           gradient with a fresnel term towards a sky colour, beside the solids (the terrain and
//           the stone, from their signed distances) in depth order (raycast_liquid.frag).
// ray_caster_cpu.h states both marches (and holds their CPU twins, castSmoke and castLiquid);
// raycast.glsl has the parts they share (the camera's ray, the cube's slab, the trilinear sample).
//
// How a program uses it: declareRenderParameters beside declareCameraParameters; one RayCaster
// for its fluid's look; addPass puts the picture into the pass list the program draws with,
// "light volume (smoke)" and "ray cast (smoke)", or "ray cast (liquid)", so their GPU time shows
// beside the step's passes; then
// Fxaa (fxaa.h) draws the picture, smoothed, into the framebuffer. Nothing here knows a solver.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "app/params.h"
#include "camera.h"
#include "gl/field.h"
#include "gl/handle.h"
#include "gl/pass.h"
#include "gl/shader.h"
#include "ray_caster_cpu.h"

namespace going3d {

enum class Look { Smoke, Liquid };
Look parseLook(const std::string& name);  // "smoke" | "liquid"
const char* name(Look look);

// ray_steps (the paper's 64), smoke_sigma, light_volume (sweep | march), light_steps, light_yaw and
// light_pitch (degrees: the direction the light comes from), iso_level, bisections, fxaa (bool).
// Read live, every picture.
void declareRenderParameters(sf::app::Registry& params);
// RenderSettings with those parameters in place of its defaults (the colours stay the defaults).
RenderSettings renderSettingsFrom(const sf::app::Registry& params);

// What one picture is made from; addPass asks for it at every run.
struct Frame {
  const sf::gl::Field* volume = nullptr;  // 3D
  int channel = 0;                        // of volume: the density
  OrbitCamera camera;
  RenderSettings settings;
  sf::gl::Field* target = nullptr;        // RGBA, the picture's size
  // The liquid's solids: sets obstacle3d.glsl's uniforms (u_hasTerrain, u_bumps, u_stone, ...) on
  // the program in use for the shapes to draw (volume_view.h's bindSolids); empty: none.
  std::function<void(const sf::gl::Program&)> solids;
};

class RayCaster {
 public:
  RayCaster(const sf::gl::ShaderLibrary& shaders, Look look);

  // Draws the picture into frame.target now (the smoke: its light volume first).
  void draw(const Frame& frame);
  // The smoke's light volume alone, and the view march alone (it reads the light volume the last
  // drawLight left); draw is the two. drawLight does nothing without shadows (light_steps 0).
  void drawLight(const Frame& frame);
  void drawView(const Frame& frame);
  // Adds the passes that draw frame() at each run: "light volume (smoke)" (when shadows is true)
  // and "ray cast (smoke)", or "ray cast (liquid)".
  void addPass(sf::gl::PassList& passes, std::function<Frame()> frame, bool shadows = true);
  // An upper bound on the texels one pixel reads (8 a trilinear sample), as the settings stand;
  // and those the light volume reads a cell.
  int readsPerPixel(const RenderSettings& settings) const;
  int lightReadsPerCell(const RenderSettings& settings) const;

  Look look() const { return look_; }
  const char* passName() const;
  static constexpr const char* kLightPassName = "light volume (smoke)";
  // The last light volume drawn: (T_light, density) at the density's cell centres (RG32F; none
  // before the first smoke picture with shadows), its x, y, z the density's axes lightAxes()
  // (the sweep's, sweepAxes; the march's are the density's own, {0, 1, 2}).
  const sf::gl::Field& lightVolume() const { return light_; }
  const std::array<int, 3>& lightAxes() const { return lightAxes_; }
  // T_light of the last light volume read back, at the density's cells in the density's axes.
  sf::cpu::Volume downloadLight() const;
  // Its programs, for the solver's hot reload (GridSolver::morePrograms).
  std::vector<sf::gl::Program*> programs();

 private:
  void sweepLight(const Frame& frame);
  void marchLight(const Frame& frame);
  void makeLightVolume(const sf::gl::Field& volume, const std::array<int, 3>& axes);

  Look look_;
  sf::gl::Program program_;   // the liquid's; the smoke's without shadows
  sf::gl::Program shadowed_;  // the smoke's with shadows (SHADOWS: it reads the light volume)
  sf::gl::Program lightPass_, sweepPass_;  // the smoke's only: the march's volume pass, the sweep's layer
  sf::gl::Field light_;
  std::array<int, 3> lightAxes_{0, 1, 2};
  // The sweep's carried layer (ping-pong, T of the layer before) and one framebuffer per layer
  // of the light volume, each with its carried side (sweep order k writes carry_[k % 2]).
  sf::gl::Field carry_[2];
  std::vector<sf::gl::Framebuffer> layerTargets_;
  int sweepSign_ = 0;  // +1: the first layer is the last along the axis (the light comes from +c)
};

}  // namespace going3d
