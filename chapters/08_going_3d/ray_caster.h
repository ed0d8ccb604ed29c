// Chapter 08's ray caster on the GPU: a full-screen pass draws a picture of any 3D gl::Field
// (one channel of it holds the density) seen from the orbit camera (camera.h), into an RGBA
// picture field, by one of two looks:
//   smoke   emission and absorption front to back with early termination, lit by one light
//           through a light volume: a volume pass first marches from every cell centre to the
//           light (raycast_light.frag, "light volume (smoke)"), then the view march reads that
//           transmittance once a sample (raycast_smoke.frag);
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

#include <functional>
#include <string>
#include <vector>

#include "app/params.h"
#include "camera.h"
#include "gl/field.h"
#include "gl/pass.h"
#include "gl/shader.h"
#include "ray_caster_cpu.h"

namespace going3d {

enum class Look { Smoke, Liquid };
Look parseLook(const std::string& name);  // "smoke" | "liquid"
const char* name(Look look);

// ray_steps (the paper's 64), smoke_sigma, light_steps, light_yaw and light_pitch (degrees: the
// direction the light comes from), iso_level, bisections, fxaa (bool). Read live, every picture.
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
  // The last light volume drawn: T_light at the density's cell centres (R32F; none before the
  // first smoke picture with shadows).
  const sf::gl::Field& lightVolume() const { return light_; }
  // Its programs, for the solver's hot reload (GridSolver::morePrograms).
  std::vector<sf::gl::Program*> programs();

 private:
  Look look_;
  sf::gl::Program program_;
  sf::gl::Program lightPass_;  // the smoke's only
  sf::gl::Field light_;
};

}  // namespace going3d
