"""Chapter 05's figures cited in its prose ({fig:05:NAME}): the energy the four PIC shares keep
at the end of the shortest run, and the surge front's distance from Martin & Moyce at the experiment's points before
the far wall. From the small dam break's stats (data/05-dam-r<r>.csv) and the experiment's table
in book/reference/validation.md, read as book/plots/05-martin-moyce.awk reads it; the step
dt = auto takes at 64² and at the paper's 256² (data/05-dam-full-start.csv), and the benchmark's
paper configuration split between the splat and the other passes (bench/05.csv)."""
import math
import statistics
import subprocess

from prose import at, figures, percent

f = figures()
energy = lambda row: row["particle_kinetic_energy"] + row["potential_energy"]
runs = {name: f.table(f"{f.data}/05-dam-r{r}.csv") for r, name in (("1", "pic"), ("0.5", "r0.5"), ("0.05", "paper"), ("0", "flip"))}
until = min(rows[-1]["t"] for rows in runs.values())  # the shortest run's end, for all four
f.add("energy_until", until)
for name, rows in runs.items():
    share = at(rows, "t", until, energy) / energy(rows[0])
    f.add(f"energy_{name}_kept", share)

# The scene's column: a = 0.25, g = 9.81 (as book/plots/05-dam-break.gp). Z = front_x / a at
# T = t sqrt(2 g / a); the experiment's points before the far wall (Z < 4).
a, g = 0.25, 9.81
rows = f.table(f"{f.data}/05-dam-r0.05.csv")
for row in rows:
    row["T"] = row["t"] * math.sqrt(2 * g / a)
experiment = subprocess.run(["awk", "-f", "book/plots/05-martin-moyce.awk", "book/reference/validation.md"],
                            check=True, capture_output=True, text=True).stdout.split()[1:]
points = [tuple(map(float, line.split(","))) for line in experiment]
points = [(T, Z) for T, Z in points if Z < 4 and T <= rows[-1]["T"]]
errors = []
for k, (T, Z) in enumerate(points, 1):
    error = percent(at(rows, "T", T, "front_x") / a / Z - 1)
    errors.append(error)
    f.add(f"front_T{k}", T)
    f.add(f"front_error{k}_percent", error)
f.add("front_points", len(points))
f.add("front_worst_percent", max(abs(e) for e in errors))
# The fullest cell: its count at the seeding and the largest the run reaches.
f.add("ppc_seeded", rows[0]["particles_per_cell_max"])
f.add("ppc_largest", max(row["particles_per_cell_max"] for row in rows))
f.add("rho0_error_percent", percent(abs(rows[0]["rho0"] - 1)))

# The step dt = auto takes: at 64², over the book's run of the paper's r (its median), and at
# 256², the paper's dam break as it starts (data/05-dam-full-start.csv, its first row).
f.add("dt_64", statistics.median(row["dt"] for row in rows[1:]))
full = f.table(f"{f.data}/05-dam-full-start.csv")[0]
f.add("dt_256", full["dt"])
f.add("steps_per_second_256", round(1 / full["dt"]))
# The benchmark's paper configuration: the splat's GPU time against the other passes' together.
paper = next(r for r in f.table(f"{f.bench}/05.csv") if r["config"] == "dam-break-65k")
f.add("bench_splat_ms", paper["splat_ms"])
f.add("bench_other_passes_ms", sum(paper[p] for p in ("forces_ms", "walls_ms", "blend_ms", "move_ms")))


def compressibility_figures(f):
    """What compressibility buys (the page's last section, bench/05-compressibility.csv): the k
    sweep's fitted real-time k and what it costs, the time T of Martin & Moyce's point the runs go
    to, then the front's distance from theirs for the softest, the default and the stiffest k, in
    percent."""
    from prose import plot_module  # here, so that this section stays in its own function

    rows, sweep, default = plot_module("compressibility").add_figures(f, "05")
    f.add("compress_mm_T", default["martin_moyce_t"])
    for name, row in (("softest", sweep[0]), ("default", default), ("stiffest", sweep[-1])):
        f.add(f"compress_{name}_front_percent", percent(row["front_error"]))


compressibility_figures(f)
f.write()
