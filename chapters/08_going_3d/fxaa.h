// Chapter 08's FXAA pass: fast approximate anti-aliasing (Timothy Lottes, "FXAA", NVIDIA, 2009)
// of an RGBA picture field, drawn into the framebuffer that is bound: the ray caster's picture,
// whose silhouettes come out as the steps of a staircase, smoothed along its edges before it is
// shown. shaders/08_going_3d/fxaa.frag says the algorithm step by step, the course's own code;
// its CPU twin is fxaaPixel (ray_caster_cpu.h, with the constants both use).
//
// It works on luma alone (0.299 r + 0.587 g + 0.114 b): a pixel whose four neighbours' luma
// range is below the contrast threshold is left exactly as it is, so flat and gently shaded
// regions pass through unchanged; on an edge the pixel is resampled a fraction of a pixel across
// the edge, the fraction from how far along the staircase's step the pixel lies.
#pragma once

#include <functional>
#include <vector>

#include "gl/field.h"
#include "gl/pass.h"
#include "gl/shader.h"

namespace going3d {

class Fxaa {
 public:
  explicit Fxaa(const sf::gl::ShaderLibrary& shaders);

  // Draws `colour`, smoothed, into the bound framebuffer's viewport (each fragment takes the
  // picture's pixel under it: a viewport of the picture's size gives pixel for pixel).
  void draw(const sf::gl::Field& colour);
  // Adds the pass "fxaa" that draws colour() at each run.
  void addPass(sf::gl::PassList& passes, std::function<const sf::gl::Field*()> colour);
  std::vector<sf::gl::Program*> programs() { return {&program_}; }

 private:
  sf::gl::Program program_;
};

}  // namespace going3d
