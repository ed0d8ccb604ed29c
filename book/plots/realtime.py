"""The real-time frontier of book/reference/realtime.md: one table from the benchmarks'
OUT/bench/NN-compressibility.csv (bench::sweepStiffness, common/app/bench.h), two rows a chapter,
at its default k and at its realtime k (the stiffest swept k whose run kept up with the wall
clock below Mach 1; the softest swept where none did): the largest grid of the frontier rows that
ran in real time at 60 fps, its particles, the density error and Mach number of the sweep's run
at that k, and whether the sweep's run at that k itself kept up. Written as OUT/data/realtime.csv
for the page's csv-table, and run by the page's derive line as every derive script is:
    python3 book/plots/realtime.py --data OUT/data --bench OUT/bench --measured OUT/measured --out FILE
"""
import csv
import math

from prose import figures, plot_module

CHAPTERS = (("02", "the balanced Taylor-Green vortex", "the same"),
            ("03", "the one pass's Taylor-Green vortex", "the smoke plume"),
            ("05", "the dam break", "the same"),
            ("06", "Ritter's dry dam break (g for k)", "the waves"),
            ("07", "the liquid over the terrain", "the same"))

f = figures()
sweeps = plot_module("compressibility")
table = []
for nn, scene, grown in CHAPTERS:
    rows, sweep = sweeps.sweep_rows(f, nn)
    for kind in ("default", "realtime"):
        config = f"frontier-{kind}"
        k = next(r["k"] for r in rows if r["config"] == config)
        run = next(r for r in sweep if math.isclose(r["k"], k, rel_tol=1e-5))
        size, particles = sweeps.largest_realtime(rows, config)
        table.append({
            "chapter": nn,
            "sweep": f"{scene}, {int(run['size'])}²",
            "frontier": grown,
            "k_is": kind,
            "k": k,
            "sweep_realtime_factor": run["realtime_factor"],
            "largest_realtime_grid": f"{int(size)}²" if size else "none tried",
            "particles": int(particles) if particles else "-",
            "density_error": run["density_error"],
            "mach": run["mach"],
        })
with open(f.out, "w", newline="") as out:
    w = csv.DictWriter(out, fieldnames=list(table[0]), lineterminator="\n")
    w.writeheader()
    w.writerows(table)
