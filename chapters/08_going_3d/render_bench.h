// Chapter 08's bench rows for the pictures (the chapter's bench, bench08, calls renderTable and
// writes the table beside its step timings): what a picture costs and what its steps buy.
//   config "raycast-smoke" / "raycast-liquid": the ray caster at 16, 32, 64 and 128 steps (ray_steps),
//          each row with its GPU and wall ms a picture and its image error against the same
//          picture at kReferenceSteps steps: error_rms and error_max over every pixel's RGBA (the
//          accuracy-versus-time curve of rendering); a smoke picture is its light volume and its
//          view march together;
//   config "light-volume": the smoke's light volume alone, by the sweep (the default; steps: the
//          layers it sweeps), the share of each smoke picture that does not grow with ray_steps;
//          "light-volume-march": the same by the march from every cell (steps: light_steps);
//   config "fxaa": FXAA over the 64-step smoke picture.
// The volumes are analytic (volumes below): a smoke puff of a few gaussian blobs and a pool with a
// drop above it, on a cubic grid of `grid` cells (64 full, 32 quick), seen from the default camera
// at 512 x 384 pixels (128 x 96 quick). Notes print the 64-step smoke picture's wall ms and its
// light volume's (and the march's, against the sweep's), and the target for llvmpipe: that picture at 512 x 384 in at most
// kTargetMs, met or missed (quick runs print the ms at their size and say they are quick).
// Nothing here is asserted by a test except the table's shape (timings are never judged).
#pragma once

#include "app/bench.h"
#include "cpu/volume.h"

namespace going3d {

constexpr int kReferenceSteps = 512;
constexpr double kTargetMs = 100;

// The bench's volumes, n^3 cells, density at the cell centres.
sf::cpu::Volume smokePuff(int n);
sf::cpu::Volume poolWithDrop(int n);

sf::app::bench::Table renderTable(sf::app::bench::Bench& b);

}  // namespace going3d
