"""The atlas page's data (book/reference/atlas.md), once the book's benchmarks have run.

The page's figure line ran the quick atlas (build/bin/atlas --quick --csv data/atlas.csv), whose
benchmarks' own rows are in data/atlas-raw/. Here they are gathered again (tools/atlas --from),
now with chapter 09's bench CSV from bench/ when the book built one, so that its WCSPH rows join
the dam break's plot; that rewrites data/atlas.csv, data/atlas-pareto.csv and data/atlas-KEY.gp
(drawn by the page's plot lines, book/plots/atlas.gp). Then the figures the prose cites as
{csv:data/atlas-figures.csv:figure=NAME:value}, each from the rows of one case.
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(__file__))
from prose import figures  # noqa: E402

f = figures()
here = os.path.dirname(os.path.abspath(__file__))
tool = os.path.join(here, "..", "..", "tools", "atlas")
atlas_csv = os.path.join(f.data, "atlas.csv")
done = subprocess.run([sys.executable, tool, "--quick", "--from", os.path.join(f.data, "atlas-raw"), "--csv", atlas_csv,
                       "--wcsph", os.path.join(f.bench, "09.csv"), "--no-plots"], capture_output=True, text=True)
if done.returncode != 0:
    sys.exit(f"tools/atlas --from failed:\n{done.stdout}{done.stderr}")
rows = f.table(atlas_csv)


def knob(row, name):
    """The value a run's setting ("resolution=64 radius=3 ...") gives the knob `name`."""
    for word in str(row["setting"]).split():
        key, _, value = word.partition("=")
        if key == name:
            return float(value) if "." in value else int(value)
    sys.exit(f"atlas: the setting '{row['setting']}' has no {name}")


def series(chapter, case, method, name="resolution"):
    """The method's runs by the knob `name`, smallest first: [(value, row)]."""
    out = [(knob(r, name), r) for r in rows
           if float(r["chapter"]) == float(chapter) and r["case"] == case and r["method"] == method]
    if not out:
        sys.exit(f"atlas: no rows for chapter {chapter} {case} {method}")
    return sorted(out, key=lambda p: p[0])


# Zalesak's disk: the cheapest scheme at its finest grid against the most accurate at its coarsest.
sl, bfecc = series("01", "zalesak", "semi-lagrangian"), series("01", "zalesak", "bfecc")
f.add("zalesak_fine", sl[-1][0])
f.add("zalesak_coarse", bfecc[0][0])
f.add("zalesak_sl_fine_error", sl[-1][1]["error"])
f.add("zalesak_bfecc_coarse_error", bfecc[0][1]["error"])
f.add("zalesak_sl_fine_cost_over_bfecc_coarse", sl[-1][1]["cost_s_per_sim_s"] / bfecc[0][1]["cost_s_per_sim_s"])
f.add("zalesak_bfecc_fine_error", bfecc[-1][1]["error"])

# Chapter 02's vortex: MacCormack's velocity against the semi-Lagrangian at each end.
sl2, mc2 = series("02", "taylor-green", "semi-lagrangian"), series("02", "taylor-green", "maccormack")
f.add("tg02_fine", sl2[-1][0])
f.add("tg02_sl_fine_error", sl2[-1][1]["error"])
f.add("tg02_mc_fine_error", mc2[-1][1]["error"])
f.add("tg02_sl_over_mc_fine", sl2[-1][1]["error"] / mc2[-1][1]["error"])
f.add("tg02_mc_cost_over_sl_fine", mc2[-1][1]["cost_s_per_sim_s"] / sl2[-1][1]["cost_s_per_sim_s"])

# Chapter 03's vortex: the cubic fetch against the bilinear, and the split passes.
bil, cub, split = (series("03", "taylor-green", m) for m in ("one-pass", "one-pass-cubic", "split"))
f.add("tg03_fine", bil[-1][0])
f.add("tg03_coarse", cub[0][0])
f.add("tg03_bilinear_fine_error", bil[-1][1]["error"])
f.add("tg03_cubic_coarse_error", cub[0][1]["error"])
f.add("tg03_bilinear_over_cubic_fine", bil[-1][1]["error"] / cub[-1][1]["error"])
f.add("tg03_cubic_cost_over_bilinear_fine", cub[-1][1]["cost_s_per_sim_s"] / bil[-1][1]["cost_s_per_sim_s"])
f.add("tg03_one_pass_cost_over_split_fine", bil[-1][1]["cost_s_per_sim_s"] / split[-1][1]["cost_s_per_sim_s"])

# The dam break: the grid against the experiment, and the stiffness.
res = series("05", "dam-break", "resolution")
best = min(res, key=lambda p: p[1]["error"])
f.add("dam_best_resolution", best[0])
f.add("dam_best_resolution_error", best[1]["error"])
f.add("dam_finest", res[-1][0])
f.add("dam_finest_error", res[-1][1]["error"])
f.add("dam_finest_cost_over_best", res[-1][1]["cost_s_per_sim_s"] / best[1]["cost_s_per_sim_s"])
ks = series("05", "dam-break", "k", "k")
f.add("dam_k_soft", ks[0][0])
f.add("dam_k_soft_error", ks[0][1]["error"])
f.add("dam_k_stiff", ks[-1][0])
f.add("dam_k_stiff_error", ks[-1][1]["error"])
f.add("dam_k_stiff_cost_over_soft", ks[-1][1]["cost_s_per_sim_s"] / ks[0][1]["cost_s_per_sim_s"])
f.add("dam_flip_rows", len([r for r in rows if r["case"] == "dam-break" and float(r["chapter"]) == 5]))
f.add("dam_wcsph_rows", len([r for r in rows if float(r["chapter"]) == 9]))

# Ritter: the grid's height against the particles' at the finest grid, and at the coarsest.
eu, pa, pa4 = (series("06", "ritter", m) for m in ("eulerian", "particles", "particles-4-a-cell"))
f.add("ritter_fine", eu[-1][0])
f.add("ritter_coarse", eu[0][0])
f.add("ritter_eulerian_fine_error", eu[-1][1]["error"])
f.add("ritter_particles_fine_error", pa[-1][1]["error"])
f.add("ritter_particles4_fine_error", pa4[-1][1]["error"])
f.add("ritter_eulerian_coarse_error", eu[0][1]["error"])
f.add("ritter_particles_coarse_error", pa[0][1]["error"])
f.add("ritter_particles4_cost_over_eulerian_fine", pa4[-1][1]["cost_s_per_sim_s"] / eu[-1][1]["cost_s_per_sim_s"])
f.add("ritter_eulerian_gain", eu[0][1]["error"] / eu[-1][1]["error"])
f.add("ritter_particles4_gain", pa4[0][1]["error"] / pa4[-1][1]["error"])

f.add("atlas_rows", len(rows))
f.add("atlas_pareto_rows", len(f.table(os.path.join(f.data, "atlas-pareto.csv"))))
f.write()
