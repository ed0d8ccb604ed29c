"""Chapter 08's figures cited in its prose ({fig:08:NAME}): what a third dimension costs in cells,
bytes and support (from the grid sizes and the paper's radius, and the field list --describe
printed for the paper's 64^3 smoke, data/08-describe.txt), the mass the paper's smoke keeps in
fp16 with each storage of its density (data/08-fp16-*.csv, data/08-fp32.csv: the runs' stats), and
the benchmark's figures
(bench/08.csv, 08-render.csv and 08-splat.csv: quick mode, llvmpipe where the book was built)."""
import math
import re

from prose import figures

f = figures()

# Cells at the paper's sizes, against chapter 03's 256^2.
f.add("cells_64", 64 ** 3)
f.add("cells_96", 96 ** 3)
f.add("cells_256", 256 ** 2)
f.add("cells_ratio_64_256", 64 ** 3 / 256 ** 2)
# One RGBA fp16 field (8 bytes a texel) on 96^3, in MB (10^6 bytes).
f.add("field_mb_96_fp16", round(96 ** 3 * 8 / 1e6, 1))
# The splat's support at the paper's radius: a ball of radius l against a disc, (4/3 pi l^3) / (pi l^2).
f.add("support_ratio_l3", 4 * 3 / 3)
f.add("support_cells_l3", round(4 / 3 * math.pi * 3 ** 3))
# The paper's smoke as --describe lists it: the state field's bytes and the whole.
describe = open(f"{f.data}/08-describe.txt").read()
state = re.search(r"^\s*state\s+64x64x64\s+RGBA16F\s+(\d+)", describe, re.M)
total = re.search(r"total: (\d+) fields, (\d+) bytes", describe)
f.add("state_mib_64", int(state.group(1)) / 2 ** 20)
f.add("smoke_fields_64", int(total.group(1)))
f.add("smoke_mib_64", round(int(total.group(2)) / 2 ** 20, 2))
# The edge of the explicit sound step: sqrt 2 in 2D, 2 / sqrt 3 in 3D (page 02's analysis).
f.add("edge_3d", round(2 / math.sqrt(3), 3))

# The paper's smoke in fp16 for 1.5 s, the density stored whole and as its difference from rho0,
# and in fp32: what each run's mass had drifted by at its last step (stats column mass_drift).
runs = {name: f.table(f"{f.data}/08-{name}.csv")[-1] for name in ("fp16-whole", "fp16-difference", "fp32")}
whole_params = f.params(f"{f.data}/08-fp16-whole.csv")
f.add("fp16_grid", int(whole_params["resolution"]))
f.add("fp16_seconds", round(runs["fp16-whole"]["t"], 2))
f.add("fp16_whole_loss_percent", round(-100 * runs["fp16-whole"]["mass_drift"], 2))
f.add("fp16_difference_drift_ppm", round(1e6 * runs["fp16-difference"]["mass_drift"], 1))
f.add("fp32_drift_ppm", round(1e6 * runs["fp32"]["mass_drift"], 1))

# The benchmark.
bench = f.table(f"{f.bench}/08.csv")
row = lambda config: next(r for r in bench if r["config"] == config)
paper = row("smoke-64-100k")
f.add("paper_steps_per_s", paper["steps_per_s"])
f.add("paper_step_ms", paper["step_wall_ms"])
f.add("paper_render_ms", paper["render_ms"])
f.add("paper_one_pass_share_percent", round(100 * paper["one_pass_ms"] / paper["step_ms"]))
f.add("paper_transport_share_percent", round(100 * paper["transport_ms"] / paper["step_ms"]))
small = row("smoke-32")
f.add("smoke32_steps_per_s", small["steps_per_s"])

render = f.table(f"{f.bench}/08-render.csv")
ray = lambda look, steps: next(r for r in render if r["config"] == look and r["steps"] == steps)
f.add("render_grid", int(render[0]["grid"]))
f.add("render_size", f"{int(render[0]['width'])} × {int(render[0]['height'])}")
for look in ("smoke", "liquid"):
    for steps in (16, 64):
        r = ray(f"raycast-{look}", steps)
        f.add(f"{look}_{steps}_ms", r["render_ms"])
        f.add(f"{look}_{steps}_error", r["error_rms"])
f.add("smoke_16_to_64_error_ratio", ray("raycast-smoke", 16)["error_rms"] / ray("raycast-smoke", 64)["error_rms"])
f.add("fxaa_ms", next(r for r in render if r["config"] == "fxaa")["render_ms"])

splat = f.table(f"{f.bench}/08-splat.csv")
fastest = min((r for r in splat if r["config"] == "splat-48-16k"), key=lambda r: r["splat_wall_ms"])
f.add("splat48_fastest", fastest["method"])
f.add("splat48_fastest_ms", fastest["splat_wall_ms"])
f.write()
