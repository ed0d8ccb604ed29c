// The full-volume pass: how every 3D pass of the course runs a fragment shader once per cell of
// a 3D field, on the OpenGL 4.1 path (layered rendering; no compute needed).
//
// drawVolume(target) binds the target's layered framebuffer (Field::framebuffer attaches every
// layer) and draws one full-screen triangle per layer, instanced: lib/volume.vert numbers each
// instance, lib/volume.geom sends the instance's triangle to the layer of that number (gl_Layer)
// and hands the fragment its layer. A fragment shader of a volume program includes
// lib/volume.glsl and asks volumeCell() for its cell (i, j, k) and volumeCentre() for the cell's
// centre in cells, (i + 0.5, j + 0.5, k + 0.5), as gl_FragCoord.xy is in 2D; lib/volume_sampling.glsl
// reads a 3D field with the clamp at the walls (texelFetch) and trilinearly between centres.
//
// volumeProgram() builds such a program from a fragment file, as Program::fullscreen does in 2D.
//
// drawVolumeBox(program, target, box) runs the same program over a box of cells only: the layers
// z0 .. z1 - 1 (the instances start at lib/volume.vert's u_firstLayer) and, in each, the scissor
// of x0 .. x1 - 1, y0 .. y1 - 1. The other cells keep what they hold, so a pass that changes a
// small part of a volume (an emitter's ball) pays for that part, not for the n^3 cells.
#pragma once

#include <map>
#include <string>

#include "gl/field.h"
#include "gl/shader.h"

namespace sf::gl {

// A program of lib/volume.vert, lib/volume.geom and `fragment` (relative to the library's roots).
Program volumeProgram(const ShaderLibrary& lib, const std::string& fragment, std::map<std::string, std::string> defines = {});

// Runs the program in use once per cell of the 3D (or 2D: one layer) field `target`: binds its
// framebuffer, sets the viewport to a layer, and draws depth() instances of one triangle.
void drawVolume(Field& target);

// The cells [x0, x1) x [y0, y1) x [z0, z1) of a 3D field.
struct CellBox {
  int x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
};

// Runs `program` (in use) once per cell of `box` clipped to `target`, leaving the target's
// other cells as they are; nothing when the clipped box is empty.
void drawVolumeBox(const Program& program, Field& target, const CellBox& box);

// The layer draws drawVolume and drawVolumeBox have issued since the program started (one a
// call): a test takes the difference across a step to count a 3D solver's volume passes.
long volumeDrawCount();

}  // namespace sf::gl
