"""Chapter 04's figures cited in its prose ({fig:04:NAME}): from the quick benchmark's rows
(bench/04.csv), the paper's configuration (65,536 particles at radius 3 on 256²) by each method
against the plain CPU loop timed beside them, the gather's two stages, how each method's cost
grows from radius 1 to 5 at 16,384 particles, and the clump against the uniform layout. Wall
times throughout: the CPU loop has no other."""
import math

from prose import figures, listed, percent

f = figures()
rows = f.table(f"{f.bench}/04.csv")


def wall(method, particles, radius, layout="uniform"):
    for r in rows:
        if (r["method"], r["layout"], r["particles"], r["radius"]) == (method, layout, particles, radius):
            return r["splat_wall_ms"]
    return None


methods = ("rasterizer", "atomics-float", "atomics-fixed", "gather")
paper = {m: wall(m, 65536, 3) for m in methods}
loop = wall("cpu-loop", 65536, 3)
fastest = min((t, m) for m, t in paper.items() if t is not None)
f.add("cpu_loop_ms", loop)
f.add("paper_fastest_method", fastest[1])
f.add("paper_fastest_ms", fastest[0])
f.add("fastest_vs_loop", fastest[0] / loop)
f.add("rasterizer_vs_loop", paper["rasterizer"] / loop)
f.add("atomics_vs_loop", paper["atomics-float"] / loop)
f.add("paper_budget_share", percent(fastest[0] / 15))
f.add("float_over_fixed", paper["atomics-float"] / paper["atomics-fixed"])
sort, summed = wall("gather:sort", 65536, 3), wall("gather:sum", 65536, 3)
f.add("gather_sort_share", percent(sort / (sort + summed)))
for m in ("rasterizer", "atomics-float", "gather"):
    f.add(f"{m}_growth_1_to_5", wall(m, 16384, 5) / wall(m, 16384, 1))
f.add("fragments_growth_1_to_5", (2 * 5 + 1) ** 2 / (2 * 1 + 1) ** 2)
bins = lambda l: (2 * math.ceil(l + 0.5) - 1) ** 2
f.add("bins_growth_1_to_5", bins(5) / bins(1))
faster = [m for m in methods if wall(m, 65536, 3, "clump") < paper[m]]
f.add("clump_faster", listed(faster) if faster else "none of the methods")
f.write()
