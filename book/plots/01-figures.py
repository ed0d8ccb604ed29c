"""Chapter 01's figures cited in its prose ({fig:01:NAME}): the semi-Lagrangian blur against the
step (one Zalesak revolution at three CFL numbers, and at twice the resolution, with the disk's
fraction of a cell a step and the blur it predicts), the deformation test's L1 error per scheme,
how far the corrected schemes undershoot without their limiter, the fp16 run's losses, and the
benchmark's accuracy and cost per scheme (bench/01.csv: fp32, bilinear sampling, 128² and 256²)."""
import math

from prose import figures, listed, percent

f = figures()
last = lambda name: f.table(f"{f.data}/{name}.csv")[-1]

# Larger steps blur less; a finer grid only slowly.
for name, run in (("cfl4", "01-zalesak-cfl4"), ("cfl1", "01-zalesak-fp32"), ("cfl0.5", "01-zalesak-cfl0.5"), ("256", "01-zalesak-256")):
    row = last(run)
    f.add(f"zalesak_{name}_steps", row["step"])
    f.add(f"zalesak_{name}_l1", row["l1_error"])

# How far the disk's centre moves a step at 128² (cfl 1): its radius about the centre of the turn
# (the scene's disk sits at (0.5, 0.75), 0.25 from it) times the turn's rate 2 pi / T, times the run's dt / dx; and the blur sigma = sqrt(N a (1 - a))
# of one revolution of N steps, in cells (the page's smearing formula).
run = f"{f.data}/01-zalesak-fp32.csv"
inputs = f.params(run)
zalesak = f.table(run)
centre_a = 0.25 * 2 * math.pi / float(inputs["period"]) * zalesak[1]["dt"] * float(inputs["resolution"])
f.add("zalesak_centre_a", centre_a)
f.add("zalesak_sigma_cells", math.sqrt(zalesak[-1]["step"] * centre_a * (1 - centre_a)))
# Its phase errors per step in the 1D model, MacCormack's over BFECC's: (1 + a) / (1 - 2a).
f.add("phase_error_ratio", (1 + centre_a) / (1 - 2 * centre_a))
# The disk's area: the dye's mass at the start (phi = 1 inside, sum phi dx^2).
f.add("zalesak_area", zalesak[0]["mass"])

for scheme in ("semi-lagrangian", "maccormack", "bfecc"):
    f.add(f"deformation_{scheme}_l1", last(f"01-deformation-{scheme}")["l1_error"])
    f.add(f"deformation_{scheme}_drift_percent", percent(last(f"01-deformation-{scheme}")["mass_drift"]))
f.add("deformation_steps", last("01-deformation-semi-lagrangian")["step"])
f.add("deformation_semi-lagrangian_peak", last("01-deformation-semi-lagrangian")["max"])

# The limiter's test without its limiter (data/01-unlimited-*: 100 steps at cfl 1, 2 and 4): how far
# below the initial [0, 1] the corrected schemes fall, the least and the most of the six runs.
unlimited = [last(f"01-unlimited-{scheme}-cfl{cfl}")["min"] for scheme in ("maccormack", "bfecc") for cfl in (1, 2, 4)]
f.add("unlimited_min_shallowest", max(unlimited))
f.add("unlimited_min_deepest", min(unlimited))

# fp16 against fp32, the same semi-Lagrangian revolution.
fp32, fp16 = f.table(f"{f.data}/01-zalesak-fp32.csv"), f.table(f"{f.data}/01-zalesak-fp16.csv")
f.add("fp32_l1", fp32[-1]["l1_error"])
f.add("fp32_mass_drift_percent", percent(fp32[-1]["mass_drift"]))
f.add("fp16_l1", fp16[-1]["l1_error"])
f.add("fp16_mass_lost_percent", percent(-fp16[-1]["mass_drift"]))
f.add("fp32_peak_end", fp32[-1]["max"])
f.add("fp16_peak_end", fp16[-1]["max"])


# The benchmark: one row per scheme (and limiter) at fp32 with bilinear sampling.
bench = f.table(f"{f.bench}/01.csv")


def row(scheme, size=128, limiter=None, sampling="bilinear", precision="fp32"):
    limiter = limiter or ("-" if scheme == "semi-lagrangian" else "on")
    for r in bench:
        if (r["scheme"], r["limiter"], r["precision"], r["sampling"], r["size"]) == (scheme, limiter, precision, sampling, size):
            return r
    raise SystemExit(f"bench/01.csv has no row {scheme} {limiter} {precision} {sampling} {size}")


names = {"semi-lagrangian": "semi-Lagrangian", "maccormack": "MacCormack", "bfecc": "BFECC"}
base = row("semi-lagrangian")
for scheme in names:
    r = row(scheme)
    key = scheme.replace("-", "_")
    f.add(f"bench_{key}_l1", r["l1_error"])
    f.add(f"bench_{key}_area_percent", percent(r["area_ratio"]))
    f.add(f"bench_{key}_peak_lost_percent", percent(r["peak_lost"]))
    f.add(f"bench_{key}_ms", r["step_ms"])
    f.add(f"bench_{key}_ms_256", row(scheme, 256)["step_ms"])
    f.add(f"bench_{key}_cost", r["step_ms"] / base["step_ms"])
corrected = [row(s) for s in ("maccormack", "bfecc")] + [row("maccormack", limiter="off")]
f.add("bench_corrected_cost_least", min(r["step_ms"] for r in corrected) / base["step_ms"])
f.add("bench_corrected_cost_most", max(r["step_ms"] for r in corrected) / base["step_ms"])
# The points that no other point beats on both error and time (the Pareto front).
points = [(names[s] + ("" if lim in ("-", "on") else " unlimited"), row(s, limiter=lim))
          for s, lim in (("semi-lagrangian", "-"), ("maccormack", "on"), ("maccormack", "off"), ("bfecc", "on"))]
front = [n for n, r in points if not any(o["l1_error"] <= r["l1_error"] and o["step_ms"] <= r["step_ms"] and o is not r
                                         for _, o in points)]
f.add("bench_front", listed(front))
f.add("bench_front_count", len(front))
# pass_ms: "velocity 0.0064 + forward 0.37 + ... + compensate 0.075 + advect compensated 0.48"
passes = {name.strip(): float(ms) for name, ms in (p.rsplit(" ", 1) for p in row("bfecc")["pass_ms"].split(" + "))}
f.add("bfecc_compensate_share", passes["compensate"] / passes["advect compensated"])
off = row("maccormack", limiter="off")
f.add("bench_unlimited_l1", off["l1_error"])
f.add("bench_unlimited_overshoot_percent", percent(-off["peak_lost"]))
f.add("bench_unlimited_peak_lost", off["peak_lost"])
f.add("bench_unlimited_peak", 1 - off["peak_lost"])
f.add("bench_limiter_cost", row("maccormack")["step_ms"] / off["step_ms"])
hardware = row("semi-lagrangian", sampling="hardware")
f.add("bench_hardware_ms", hardware["step_ms"])
f.add("bench_hardware_saves_percent", percent(1 - hardware["step_ms"] / base["step_ms"]))
# Accuracy by scheme or by resolution: MacCormack at 128² against semi-Lagrangian at 256², a
# revolution's GPU time (its steps times the benchmark's time a step).
f.add("revolution_maccormack_128_s", row("maccormack")["zalesak_steps"] * row("maccormack")["step_ms"] / 1000)
f.add("revolution_semi_lagrangian_256_s", last("01-zalesak-256")["step"] * row("semi-lagrangian", 256)["step_ms"] / 1000)

# Why MacCormack lags, in the 1D model of the page: a box of ones moved by a constant velocity
# of `a` cells a step, through the chapter's two corrected schemes with their limiters (written
# here again from the page's equations, periodic, linear interpolation), and the lag of its two
# edges (their 0.5 crossings) behind the exact shift. The speed and the number of steps are the
# disk's in one revolution at 128^2 (centre_a and the run's steps, above).
def model_lag(scheme, a, steps, cells=512, left=100, width=64):
    def semi_lagrangian(q, a):
        out = []
        for i in range(cells):
            b = math.floor(i - a)
            f = i - a - b
            out.append((1 - f) * q[b % cells] + f * q[(b + 1) % cells])
        return out

    def limited(value, q, i):
        b = math.floor(i - a)
        lo, hi = sorted((q[b % cells], q[(b + 1) % cells]))
        return min(max(value, lo), hi)

    def step(q):
        forward = semi_lagrangian(q, a)
        back = semi_lagrangian(forward, -a)
        if scheme == "maccormack":
            return [limited(forward[i] + 0.5 * (q[i] - back[i]), q, i) for i in range(cells)]
        compensated = semi_lagrangian([q[i] + 0.5 * (q[i] - back[i]) for i in range(cells)], a)
        return [limited(compensated[i], q, i) for i in range(cells)]

    def edges(q):
        rising = [i + (0.5 - q[i]) / (q[i + 1] - q[i]) for i in range(cells - 1) if q[i] < 0.5 <= q[i + 1]]
        falling = [i + (q[i] - 0.5) / (q[i] - q[i + 1]) for i in range(cells - 1) if q[i] >= 0.5 > q[i + 1]]
        return rising[0], falling[-1]

    q = [1.0 if left <= i < left + width else 0.0 for i in range(cells)]
    start = edges(q)
    for _ in range(steps):
        q = step(q)
    end = edges(q)
    return sum(s + a * steps - e for s, e in zip(start, end)) / 2, a, steps


for scheme in ("maccormack", "bfecc"):
    lag, speed, steps = model_lag(scheme, centre_a, int(zalesak[-1]["step"]))
    f.add(f"model_lag_{scheme}", lag)
f.add("model_speed", speed)
f.add("model_steps", steps)

# The status line of Zalesak's scene at 256^2: the fastest speed and the steps of one period.
import re
status = open(f"{f.data}/01-zalesak-status.txt").readline()
period = re.search(r"= (\d+) steps of dt .*max \|u\| ([0-9.]+)", status)
f.add("zalesak_period_steps", int(period.group(1)))
f.add("zalesak_max_speed", float(period.group(2)))
f.write()
