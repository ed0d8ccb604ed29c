#include "one_pass_ablations.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace one_pass_smoke {

namespace fs = std::filesystem;

const std::vector<Ablation>& onePassAblations() {
  static const std::vector<Ablation> all = {
      {"reread",
       {{"float re = east.z, rw = west.z, rn = north.z, rs = south.z;",
         "float re = mirroredTexel(u_state, c + EAST).z, rw = mirroredTexel(u_state, c + WEST).z;\n"
         "    float rn = mirroredTexel(u_state, c + NORTH).z, rs = mirroredTexel(u_state, c + SOUTH).z;"},
        {"backtrace(u_state, gl_FragCoord.xy, u, u_dt / u_dx)",
         "backtrace(u_state, gl_FragCoord.xy, sampleField(u_state, gl_FragCoord.xy).xy, u_dt / u_dx)"}},
       21},
      {"no-midpoint", {{"vec2 from = backtrace(u_state, gl_FragCoord.xy, u, u_dt / u_dx);",
                        "vec2 from = gl_FragCoord.xy - (u_dt / u_dx) * u;"}}, 9},
      {"no-fetch", {{"vec2 from = backtrace(u_state, gl_FragCoord.xy, u, u_dt / u_dx);", "vec2 from = gl_FragCoord.xy;"},
                    {"carried = sampleField(u_state, from);", "carried = here;"}}, 5},
      {"no-pressure", {{"+ u_dt * pressureForce(pe, pw, pn, ps, rhoNext, u_rho0, u_dx);", ";"}}, 13},
      {"no-viscosity", {{"vec2 next = carried.xy + u_alpha * laplacian", "vec2 next = carried.xy"}}, 13},
  };
  return all;
}

sf::gl::ShaderLibrary ablated(const sf::gl::ShaderLibrary& lib, const Ablation& ablation, const fs::path& scratch) {
  const std::string name = "03_one_pass_smoke/one_pass.frag";
  std::ifstream in(lib.find(name));
  std::ostringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  for (const ShaderEdit& e : ablation.edits) {
    const size_t at = s.find(e.find);
    if (at == std::string::npos || s.find(e.find, at + 1) != std::string::npos)
      throw std::logic_error("one-pass-" + ablation.name + ": the text to edit does not occur exactly once in " + name + ": " + e.find);
    s.replace(at, e.find.size(), e.replace);
  }
  static int serial = 0;
  const fs::path root = scratch / ("one-pass-" + ablation.name + "-" + std::to_string(++serial));
  fs::create_directories(root / "03_one_pass_smoke");
  std::ofstream(root / name) << s;
  std::vector<fs::path> roots = {root};
  roots.insert(roots.end(), lib.roots().begin(), lib.roots().end());
  return sf::gl::ShaderLibrary(roots);
}

}  // namespace one_pass_smoke
