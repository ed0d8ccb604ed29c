"""Chapter 04's figures cited in its prose ({fig:04:NAME}): from the quick benchmark's rows
(bench/04.csv), the paper's configuration (65,536 particles at radius 3 on 256²) by each method
against the plain CPU loop timed beside them, the gather's two stages, how each method's cost
grows from radius 1 to 5 at 16,384 particles, and the clump against the uniform layout (wall
times throughout: the CPU loop has no other); then, from the kernel's formula alone, its sums at
the cell centres, the noise of a splat of 48 x 48 periodic cells seeded as the chapter seeds
(against independent positions and their formula), the rasterizer's wasted fragments and fixed
point's overflow; and the chapter's count of mutants."""
import math
import random
import tomllib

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
normalise = [r["normalise_ms"] for r in rows if isinstance(r["normalise_ms"], float)]
f.add("normalise_ms_least", min(normalise))
f.add("normalise_ms_most", max(normalise))

# ---- the kernel's sums, from its formula (no run) ----------------------------------------------
# The paper's kernel, r and l in cells, and its integrals over the plane, int W dA and int W^2 dA
# (2 pi l^2 int_0^1 w(s)^k s ds, by Simpson's rule).
E = math.e
kernel = lambda r, l: max(math.exp(1 - r / l) - 1, 0.0) / (E - 1)


def integral(power, l=1.0, parts=2000):
    h = 1 / parts
    g = lambda s: kernel(s * l, l) ** power * s
    total = g(0) + g(1) + sum((4 if k % 2 else 2) * g(k * h) for k in range(1, parts))
    return 2 * math.pi * l * l * total * h / 3


w1, w2 = integral(1), integral(2)  # per l^2
f.add("kernel_integral_per_l2", w1)
# Sampled at the cell centres, one particle's total weight against the integral, over a 10 x 10
# set of positions in its cell (the centres of a 10 x 10 subdivision): the least and the most.
for l in (1, 3):
    deviations = []
    for a in range(10):
        for b in range(10):
            px, py = (a + 0.5) / 10, (b + 0.5) / 10
            reach = int(l) + 2
            total = sum(kernel(math.hypot(i + 0.5 - px, j + 0.5 - py), l)
                        for i in range(-reach, reach + 1) for j in range(-reach, reach + 1))
            deviations.append(total / (w1 * l * l) - 1)
    f.add(f"sampled_sum_least_r{l}_percent", percent(min(deviations)))
    f.add(f"sampled_sum_most_r{l}_percent", percent(max(deviations)))
    f.add(f"sampled_sum_worst_r{l}_percent", percent(max(abs(d) for d in deviations)))

# The noise of the splatted density, sigma / mean over the cells: for independent uniform
# positions the formula 1 / sqrt(N_eff), N_eff = n (int W)^2 / int W^2 = (w1^2 / w2) n l^2; and a
# seeded splat of 48 x 48 periodic cells (distances wrapped), m = 1, with the particles placed
# either independently over the whole domain or as the chapter seeds them, n at random in each
# cell. A model of the chapter's seeding, computed here (the same rule, Python's generator).
f.add("neff_per_n_l2", w1 * w1 / w2)
cells = 48


def noise(n, l, per_cell, seed=1):
    rng = random.Random(seed)
    if per_cell:
        particles = [(i + rng.random(), j + rng.random()) for i in range(cells) for j in range(cells) for _ in range(n)]
    else:
        particles = [(rng.random() * cells, rng.random() * cells) for _ in range(n * cells * cells)]
    density = [0.0] * (cells * cells)
    reach = math.ceil(l + 0.5)
    for x, y in particles:
        ci, cj = int(x), int(y)
        for i in range(ci - reach, ci + reach + 1):
            dx = i + 0.5 - x
            for j in range(cj - reach, cj + reach + 1):
                r = math.hypot(dx, j + 0.5 - y)
                if r < l:
                    density[(i % cells) * cells + j % cells] += kernel(r, l)
    mean = sum(density) / len(density)
    return math.sqrt(sum((d - mean) ** 2 for d in density) / len(density)) / mean


gains = []
for n in (1, 4):
    for l in (1, 3):
        independent, seeded = noise(n, l, False), noise(n, l, True)
        f.add(f"noise_independent_n{n}_r{l}_percent", percent(independent))
        f.add(f"noise_formula_n{n}_r{l}_percent", percent(1 / math.sqrt(w1 * w1 / w2 * n * l * l)))
        f.add(f"noise_per_cell_n{n}_r{l}_percent", percent(seeded))
        gains.append(independent / seeded)
f.add("per_cell_gain_least", min(gains))
f.add("per_cell_gain_most", max(gains))

# The rasterizer's quad of (2l + 1)^2 fragments against the pi l^2 cells of the disc inside it:
# the share it shades for nothing, at l = 3.
f.add("fragments_outside_percent_r3", percent(1 - math.pi * 9 / 7 ** 2))
# Fixed point overflows where a cell's weight reaches 2^15: a uniform fill of n particles a cell
# splats n (int W) l^2 there, so at l = 6 the paper's kernel (the heavier of the two) reaches it at
# this many particles a cell.
f.add("fixed_overflow_particles_r6", round(2 ** 15 / (w1 * 36)))

# The chapter's mutants, counted in its catalogue.
with open("tests/04_splatting/mutants.toml", "rb") as catalogue:
    f.add("mutants", len(tomllib.load(catalogue)["mutant"]))
f.write()
