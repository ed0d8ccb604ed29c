// Chapter 00's benchmark: the diffusion pass against a plain copy of the same texture.
//
// A copy reads every texel once and writes it once: nothing can move a texture faster, so it
// is the memory limit of the device. The 5-point stencil reads five texels for each one it
// writes, but four of them are neighbours that the texture cache already holds, and its
// arithmetic is a handful of multiply-adds. diffuse_ms / copy_ms near 1 says the pass runs at
// the memory limit; well above 1, something else (fetches, arithmetic) is the bottleneck.
//
//   ./course bench 00            256^2, 512^2, 1024^2 at fp16 and fp32; writes build/bench/00.csv
//   ./course bench 00 --quick    128^2 and 256^2, 5 runs each: a few seconds
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/bench.h"
#include "diffusion_cpu.h"
#include "hello_grid.h"

namespace bench = sf::app::bench;

namespace {

// The chapter's solver, built as its program builds it, with a diffusivity that makes each
// step exactly one draw of diffuse.frag (alpha = D dt / dx^2 = 0.2, under the 1/4 limit), so
// that one step of the pass list compares with one copy.
struct Solver {
  sf::app::Registry params;
  sf::app::Scene scene;
  std::unique_ptr<hello::HelloGrid> grid;

  Solver(bench::Bench& b, int n, const std::string& precision) {
    hello::declareParameters(params);
    params.setNumber("resolution", n);
    params.set("precision", precision);
    const double dt = params.number("dt"), dx = 1.0 / n;
    params.setNumber("diffusivity", 0.2 * dx * dx / dt);
    if (hello::substeps(params.number("diffusivity"), dt, dx).count != 1)
      throw std::logic_error("bench00: the diffusivity chosen does not give one substep per step");
    grid = std::make_unique<hello::HelloGrid>(sf::app::Setup{params, b.shaders, scene, 1, b.context.info()});
  }
};

bench::Table measureAll(bench::Bench& b) {
  bench::Table table({"size", "precision", "diffuse_ms", "copy_ms", "ratio", "diffuse_wall_ms", "copy_wall_ms",
                      "Mcells_per_s", "copy_GB_per_s"});
  const std::vector<int> sizes = b.options.quick ? std::vector<int>{128, 256} : std::vector<int>{256, 512, 1024};
  const sf::gl::Program copy = sf::gl::Program::fullscreen(b.shaders, "lib/copy.frag");

  for (int n : sizes)
    for (const std::string precision : {"fp16", "fp32"}) {
      Solver solver(b, n, precision);
      // Exactly the work the chapter's step does: its "diffuse" pass, uniforms and ping-pong included.
      const bench::Timing diffuse = bench::measure(bench::findPass(solver.grid->passes(), "diffuse").run, b.options);

      sf::gl::Field& source = solver.grid->field();
      sf::gl::Field target(source.spec());
      const bench::Timing copied = bench::measure(
          [&] {
            copy.use();
            copy.texture("u_field", 0, source.texture());
            sf::gl::drawFullscreen(target);
          },
          b.options);

      const double cells = double(n) * n;
      const double bytesPerTexel = precision == "fp16" ? 2 : 4;  // one channel: R16F or R32F
      table.add({double(n), precision, diffuse.gpuMs, copied.gpuMs, diffuse.gpuMs / copied.gpuMs, diffuse.wallMs,
                 copied.wallMs, cells / (diffuse.gpuMs * 1e3),
                 // a copy moves each texel twice: read once, written once
                 2 * cells * bytesPerTexel / (copied.gpuMs * 1e6)});
    }
  return table;
}

}  // namespace

int main(int argc, char** argv) {
  return bench::run(argc, argv, {"00", "chapter 00, the diffusion pass against a plain copy"}, measureAll);
}
