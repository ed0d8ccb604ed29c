// The one pass with one piece removed at a time, for the benchmark's read-budget rows (bench.cpp,
// OUT/03-reads.csv): what bounds the pass shows as what each removal saves, set beside the reads
// it saves. Each ablation is an edit of one_pass.frag's text (a find that must occur exactly
// once, as tools/mutants' edits), written to a scratch shader root in front of the library's, so
// the solver runs it as its own pass with its own uniforms; the shipped shader has no switch for it.
//   reread        the pass as it was before its read budget: the neighbours read twice (once
//                 for the velocity, once for the density) and the backtrace's first velocity
//                 sampled bilinearly at the cell centre: 21 reads
//   no-midpoint   the backtrace's midpoint skipped (one Euler step with the cell's own u): 9
//   no-fetch      no backtrace and no semi-Lagrangian fetch: the state carried is the cell's own: 5
//   no-pressure   no equation of state and no pressure force: the same 13 reads, less arithmetic
//   no-viscosity  no Laplacian of u: the same 13 reads
// Their read counts are declared here and counted by tests/03_one_pass_smoke/read_count_test.cpp.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gl/shader.h"

namespace one_pass_smoke {

struct ShaderEdit {
  std::string find, replace;
};

struct Ablation {
  std::string name;  // the bench's config is "one-pass-" + name
  std::vector<ShaderEdit> edits;
  int reads;         // texels a cell the edited pass reads
};

const std::vector<Ablation>& onePassAblations();

// `lib` with "03_one_pass_smoke/one_pass.frag" (as `lib` finds it) edited, from a fresh folder
// under `scratch` in front of `lib`'s roots. Throws std::logic_error when a find text does not
// occur exactly once (the shader changed: the ablation must follow it).
sf::gl::ShaderLibrary ablated(const sf::gl::ShaderLibrary& lib, const Ablation& ablation, const std::filesystem::path& scratch);

}  // namespace one_pass_smoke
