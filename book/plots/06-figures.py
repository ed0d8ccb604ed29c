"""Chapter 06's figures cited in its prose ({fig:06:NAME}): how rough and how still the lake at
rest is, as seeded and after 2 s; where the dry dam break's front stands against Ritter's; and the
dry dam break's error and step cost at three resolutions. From the runs' stats and dumps
(data/06-*), read through book/plots/06-profile.py as the plots read them. Then Stoker's wet-bed
middle state and bore, the paper's waves scene's time step against chapter 05's liquid, and the
benchmark's passes other than the splat."""
import csv
import math
import statistics
import subprocess

from prose import figures, plot_module

f = figures()


def profile(*args):
    """06-profile.py's CSV for a dump, as rows of floats."""
    text = subprocess.run(["python3", "book/plots/06-profile.py", *args], check=True, capture_output=True, text=True).stdout
    return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(text.splitlines())]


# The lake at rest over a bump: roughness and the worst cell, as seeded and after 2 s.
for variant in ("particles", "eulerian"):
    stats = f.table(f"{f.data}/06-lake-{variant}-2.csv")
    for when in ("0", "2"):
        f.add(f"lake_{variant}_roughness_{when}", profile(f"{f.data}/06-lake-{variant}-{when}", "surface", "roughness")[0]["roughness"])
    f.add(f"lake_{variant}_deviation_0", stats[0]["surface_deviation"])
    f.add(f"lake_{variant}_deviation_2", stats[-1]["surface_deviation"])
    f.add(f"lake_{variant}_speed_2", stats[-1]["max_speed"])
spread = profile(f"{f.data}/06-lake-particles-2", "particles", "spread")[0]
f.add("lake_spread_sd_2", spread["sd"])
f.add("lake_spread_empty_percent_2", 100 * spread["empty"])

# The dry dam break's front (the stats column front_x: where the depth first exceeds 1e-3) at
# 0.15 s, and Ritter's by the same measure: the x beyond x0 where his depth falls to 1e-3 (the
# scene's dam: h0 = 0.1, x0 = 0.5; g from the dump, as 06-profile.py reads it).
ritter = plot_module("06-profile")
h0, x0, threshold, t, g = 0.1, 0.5, 1e-3, 0.15, 9.81
xi = 2 * math.sqrt(g * h0) - 2 * math.sqrt(threshold * 9 * g / 4)  # 4/(9g) (c0 - xi/2)^2 = threshold
assert abs(ritter.ritter(xi, h0, g) - threshold) < 1e-9
f.add("ritter_front", x0 + xi * t)
for variant in ("particles", "eulerian"):
    for size, suffix in (("32", "-32"), ("64", ""), ("128", "-128")):
        run = f"06-dry-{variant}{suffix}"
        stats = f.table(f"{f.data}/{run}.csv")
        f.add(f"front_{variant}_{size}", stats[-1]["front_x"])
        rows = profile(f"{f.data}/{run}", "height", "ritter", str(h0), str(x0))
        f.add(f"error_{variant}_{size}", statistics.mean(abs(r["h"] - r["exact"]) for r in rows))
        f.add(f"gpu_ms_{variant}_{size}", statistics.median(row["gpu_ms"] for row in stats[1:]))

# Stoker's wet-bed dam break of the scene dam_break_wet_small.toml (h_l = 0.1, h_r = 0.02, the dam
# at x0 = 0.5): the middle depth (his solution at xi = (x - x0) / t = 0, inside the middle state),
# the bore's speed (where the solution drops from h_m to h_r, by bisection over xi) and where the
# bore stands at 0.15 s.
hl, hr = 0.1, 0.02
hm = ritter.stoker(0.0, hl, hr, g)
assert hr < hm < hl and ritter.stoker(-1e-3, hl, hr, g) == hm, "xi = 0 is not in Stoker's middle state"
lo, hi = 0.0, 2 * math.sqrt(g * hl)
for _ in range(200):
    mid = (lo + hi) / 2
    lo, hi = (mid, hi) if ritter.stoker(mid, hl, hr, g) == hm else (lo, mid)
f.add("stoker_middle_depth", hm)
f.add("stoker_bore_speed", lo)
f.add("stoker_bore_x", x0 + lo * t)

# The time step of the paper's waves scene as it starts (data/06-waves-full-start.csv): its wave
# speed, its dt and the steps of a simulated second, against chapter 05's dam break at the same
# 256² (data/05-dam-full-start.csv, a figure line of page 05).
waves = f.table(f"{f.data}/06-waves-full-start.csv")[0]
liquid = f.table(f"{f.data}/05-dam-full-start.csv")[0]
f.add("waves_wave_speed", waves["wave_speed"])
f.add("waves_dt_ms", 1000 * waves["dt"])
f.add("waves_steps_per_second", round(1 / waves["dt"]))
f.add("waves_steps_vs_05", waves["dt"] / liquid["dt"])
# The benchmark's paper configuration: its passes other than the splat, the longest of them.
bench = next(r for r in f.table(f"{f.bench}/06.csv") if r["config"] == "waves-41k")
f.add("waves_other_pass_most_ms", max(bench[p] for p in ("dt_limits_ms", "normalise_ms", "surface_ms", "forces_ms",
                                                          "walls_ms", "blend_ms", "move_ms")))


def compressibility_figures(f):
    """What compressibility buys, chapter 06's way (the page's last section,
    bench/06-compressibility.csv): gravity swept in the `k` column. The g at which the dam break
    runs in real time, the speed Earth's flow would be played at to look like it (sqrt(g / g0)),
    and Ritter's relative L1 of the default run (the same in every run of the sweep)."""
    from prose import percent, plot_module  # here, so that this section stays in its own function

    rows, sweep, default = plot_module("compressibility").add_figures(f, "06")
    f.add("compress_playback", math.sqrt(f.rows["compress_realtime_k"] / default["k"]))
    f.add("compress_ritter_percent", percent(default["ritter_rel"]))
    f.add("compress_ritter_spread_percent", percent(max(r["ritter_rel"] for r in sweep) / min(r["ritter_rel"] for r in sweep) - 1))


compressibility_figures(f)
f.write()
