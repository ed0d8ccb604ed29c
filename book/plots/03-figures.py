"""Chapter 03's figures cited in its prose ({fig:03:NAME}): the benchmark's solvers against one
another at 128² in fp32 (step time, divergence, enstrophy kept over the fixed run), and each
effect's cost and the memory it takes on the smoke scene's grids (bench/03.csv); what
vorticity confinement adds to the plume's enstrophy (data/03-plume-vorticity-*.csv); the default
plume's step and how far and how viscously its gas moves (data/03-plume-start.csv and
data/03-plume-128.csv); and the cubic fetch's overshoot, from its weights."""
from prose import figures, percent

f = figures()
rows = f.table(f"{f.bench}/03.csv")


def row(config, size=None, precision="fp32"):
    for r in rows:
        if r["config"] == config and (size is None or r["size"] == size) and r["precision"] == precision:
            return r
    raise SystemExit(f"bench/03.csv has no row {config} {size} {precision}")


one, split = row("one-pass", 128), row("split", 128)
f.add("one_pass_ms", one["step_ms"])
f.add("split_ms", split["step_ms"])
f.add("split_passes", split["passes"])
f.add("split_draws", split["draws"])
f.add("jacobi40_ms", row("jacobi-40", 128)["step_ms"])
f.add("one_pass_divergence", one["divergence_l2"])
f.add("split_divergence", split["divergence_l2"])
for n in (10, 40):
    f.add(f"jacobi{n}_divergence_cut", split["divergence_l2"] / row(f"jacobi-{n}", 128)["divergence_l2"])
f.add("one_pass_enstrophy_kept", one["enstrophy_retained"])
f.add("split_enstrophy_kept", split["enstrophy_retained"])
f.add("fixed_run_time", one["run_time"])


def implied_nu(r):
    """The viscosity a vortex run's energy decay implies: E = E0 exp(-4 pi^2 nu t)."""
    import math
    return -math.log(r["ke_retained"]) / (4 * math.pi ** 2 * r["run_time"])


f.add("implied_nu_bilinear", implied_nu(one))
f.add("implied_nu_cubic", implied_nu(row("one-pass-cubic", 128)))

# The effects on the smoke scene's grids (256² velocity, 512² scalars).
bare = row("bare")
f.add("bare_ms", bare["step_ms"])
for effect in ("smoke", "temperature", "buoyancy", "vorticity", "fire"):
    f.add(f"{effect}_ms", row("+" + effect)["effect_ms"])
mib = 1024 * 1024
f.add("scalar_mib", (row("+smoke")["texture_bytes"] - bare["texture_bytes"]) / mib)
f.add("state_mib_fp32", row("one-pass", 256)["texture_bytes"] / mib)
f.add("state_mib_fp16", row("one-pass", 256, "fp16")["texture_bytes"] / mib)
# Vorticity confinement: the plume's enstrophy after 250 steps with it and without.
with_, without = (f.table(f"{f.data}/03-plume-vorticity-{v}.csv")[-1]["enstrophy"] for v in ("true", "false"))
f.add("enstrophy_with", with_)
f.add("enstrophy_without", without)
f.add("confinement_raises_percent", percent(with_ / without - 1))

# The default plume's step (the first row of its stats at 256², data/03-plume-start.csv), and how
# fast the gas of the figure's plume moves over its 3 s (data/03-plume-128.csv: 128² velocity, the
# same dt): the fraction of a 256² cell it crosses in a step at most, and the fetch's viscosity
# |u| dx / 2 at that speed on 256², against the chapter's nu.
start = f.table(f"{f.data}/03-plume-start.csv")[0]
inputs = f.params(f"{f.data}/03-plume-start.csv")
default_dx = 1 / float(inputs["resolution"])
plume_speed = max(row["max_speed"] for row in f.table(f"{f.data}/03-plume-128.csv"))
f.add("default_dt", start["dt"])
f.add("steps300_seconds", 300 * start["dt"])  # what `--steps 300` of the default plume simulates
f.add("default_nu", float(inputs["nu"]))
f.add("plume_max_speed", plume_speed)
f.add("plume_cells_per_step", plume_speed * start["dt"] / default_dx)
fetch_nu = plume_speed * default_dx / 2
f.add("plume_fetch_nu", fetch_nu)
f.add("plume_viscosity_factor", (float(inputs["nu"]) + fetch_nu) / float(inputs["nu"]))

# The Catmull-Rom fetch's overshoot at a jump: 1 minus its outer weight (f^3 - f^2) / 2 at its
# most negative over the fraction f (at f = 2/3: 2/27 of the jump).
f.add("cubic_overshoot_percent", percent(-min((k / 3000) ** 3 - (k / 3000) ** 2 for k in range(3001)) / 2))


def compressibility_figures(f):
    """What compressibility buys (the page's last section, bench/03-compressibility.csv): the
    k sweep's fitted real-time k and what it costs, and the vortex's accuracy figures."""
    from prose import plot_module  # here, so that this section stays in its own function

    plot_module("compressibility").add_vortex_figures(f, "03")


compressibility_figures(f)
# What bounds the one pass on the machine that built the book, from the read budget's rows
# (bench/03-reads.csv): the version without the backtrace's fetches reads a fraction of the
# texels; if its time falls less than halfway towards that fraction, the reads are not what the
# pass waits on.
reads = {r["config"]: r for r in f.table(f"{f.bench}/03-reads.csv")}
no_fetch = reads["one-pass-no-fetch"]
time_saved, reads_saved = 1 - no_fetch["time_vs_one_pass"], 1 - no_fetch["reads_vs_one_pass"]
f.add("one_pass_bound", "its arithmetic more than its reads" if time_saved < reads_saved / 2 else "its reads")
f.add("no_fetch_time_saved", percent(time_saved))
f.add("no_fetch_reads_saved", percent(reads_saved))

f.write()
