"""Chapter 04's figures cited in its prose ({fig:04:NAME}): from the quick benchmark's rows
(bench/04.csv), the paper's configuration (65,536 particles at radius 3 on 256²) by each method,
how each method's cost grows from radius 1 to 5 at 16,384 particles, and the clump against the
uniform layout."""
from prose import figures, listed

f = figures()
rows = f.table(f"{f.bench}/04.csv")


def ms(method, particles, radius, layout="uniform"):
    for r in rows:
        if (r["method"], r["layout"], r["particles"], r["radius"]) == (method, layout, particles, radius):
            return r["splat_ms"]
    return None


methods = ("rasterizer", "atomics-float", "atomics-fixed", "gather")
paper = {m: ms(m, 65536, 3) for m in methods}
fastest = min((t, m) for m, t in paper.items() if t is not None)
f.add("paper_fastest_method", fastest[1])
f.add("paper_fastest_ms", fastest[0])
f.add("paper_over_budget", fastest[0] / 15)
slowest_splat = max(t for m, t in paper.items() if m != "gather" and t is not None)
f.add("paper_splat_spread", slowest_splat / fastest[0])
f.add("gather_ms", paper["gather"])
f.add("gather_over_fastest", paper["gather"] / fastest[0])
for m in ("rasterizer", "atomics-float", "atomics-fixed"):
    f.add(f"{m}_growth_1_to_5", ms(m, 16384, 5) / ms(m, 16384, 1))
f.add("fragments_growth_1_to_5", (2 * 5 + 1) ** 2 / (2 * 1 + 1) ** 2)
f.add("cells_growth_1_to_5", 5 ** 2 / 1 ** 2)
faster = [m for m in methods if ms(m, 65536, 3, "clump") < paper[m]]
f.add("clump_faster", listed(faster) if faster else "none of the methods")
f.write()
