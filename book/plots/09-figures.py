"""Chapter 09's figures cited in its prose ({fig:09:NAME}): from the quick benchmark's rows
(bench/09.csv) the cost of each liquid per simulated second beside FLIP's (the ratio FLIP /
WCSPH, cost_s_per_sim_s of the SPH over FLIP's), which is nearer Martin & Moyce, and the share of
a 65k step each SPH pass takes; from the book's own runs of the small dam break to T = 2.547
(data/09-<solver>.csv, the stats of each step) their steps, their largest density error and
Mach number, and the sound speed each configuration chose, and the frames of the strip at three
times (copied to figures/09-strip-*.png); from the full benchmark's checked-in run
(book/measured/09-bench-full.csv) FLIP / WCSPH at 65k and the machine and date it records."""
import os
import shutil

from prose import figures, percent

f = figures()
rows = {r["config"]: r for r in f.table(f"{f.bench}/09.csv")}

for size in ("4k", "65k"):
    flip = rows[f"flip-{size}"]["cost_s_per_sim_s"]
    for config in ("wcsph", "fluidcs11"):
        f.add(f"ratio_{config}_{size}", rows[f"{config}-{size}"]["cost_s_per_sim_s"] / flip)
        f.add(f"step_ratio_{config}_{size}", rows[f"{config}-{size}"]["step_ms"] / rows[f"flip-{size}"]["step_ms"])
        f.add(f"dt_ratio_{config}_{size}", rows[f"flip-{size}"]["dt"] / rows[f"{config}-{size}"]["dt"])

fronts = {c: rows[f"{c}-4k"]["front_error"] for c in ("flip", "wcsph", "fluidcs11")}
nearest = min(fronts, key=fronts.get)
f.add("front_nearest_4k", nearest)

passes = ("count", "scan", "scatter", "density", "forces", "integrate")
wcsph65 = rows["wcsph-65k"]
total = sum(wcsph65[f"{p}_ms"] for p in passes)
for p in passes:
    f.add(f"share_{p}_65k", percent(wcsph65[f"{p}_ms"] / total))
f.add("sort_share_65k", percent(sum(wcsph65[f"{p}_ms"] for p in ("count", "scan", "scatter")) / total))
f.add("forces_growth_16k_to_65k", wcsph65["forces_ms"] / rows["wcsph-16k"]["forces_ms"])

# The full benchmark's run at the paper's size, checked in (book/measured/09-bench-full.csv, its
# README row): FLIP / WCSPH per simulated second at 65k, and the machine and date it records.
full_path = f"{f.measured}/09-bench-full.csv"
full = {r["config"]: r for r in f.table(full_path)}
for config in ("wcsph", "fluidcs11"):
    f.add(f"full_ratio_{config}_65k", full[f"{config}-65k"]["cost_s_per_sim_s"] / full["flip-65k"]["cost_s_per_sim_s"])
with open(full_path) as lines:
    notes = dict(line[len("# note "):].rstrip("\n").split(" ", 1) for line in lines if line.startswith("# note ") and
                 line.split(" ")[2] in ("machine", "date"))
    lines.seek(0)
    renderer = [line[len("# renderer "):].strip() for line in lines if line.startswith("# renderer ")]
for key in ("machine", "date"):
    if key not in notes:
        raise SystemExit(f"{full_path}: no '# note {key}' line (bench09 writes one)")
    f.add(f"full_{key}", notes[key])
f.add("full_renderer", renderer[0] if renderer else "unknown")

# The strip of the three liquids at three simulated times: for each run and each time, the frame
# (data/09-<solver>.csv.frames/frame_<step>.png, every few steps) whose step's t is nearest,
# copied to figures/09-strip-<solver>-<k>.png, its t a figure of the caption.
STRIP_TIMES = (0.1, 0.2, 0.2875)
figures_dir = os.path.join(os.path.dirname(f.data), "figures")
os.makedirs(figures_dir, exist_ok=True)
for solver in ("wcsph", "fluidcs11", "flip"):
    stats = f.table(f"{f.data}/09-{solver}.csv")
    frames_dir = f"{f.data}/09-{solver}.csv.frames"
    drawn = {int(name[len("frame_"):-len(".png")]) for name in os.listdir(frames_dir) if name.startswith("frame_")}
    times = {int(r["step"]): r["t"] for r in stats if int(r["step"]) in drawn}
    if not times:
        raise SystemExit(f"{frames_dir}: no frame at a step of the stats")
    for k, target in enumerate(STRIP_TIMES, start=1):
        step = min(times, key=lambda s: abs(times[s] - target))
        shutil.copyfile(f"{frames_dir}/frame_{step:06d}.png", f"{figures_dir}/09-strip-{solver}-{k}.png")
        f.add(f"strip_t_{solver}_{k}", round(times[step], 4))

for solver in ("wcsph", "fluidcs11", "flip"):
    stats = f.table(f"{f.data}/09-{solver}.csv")
    f.add(f"steps_{solver}", len(stats))
    f.add(f"density_error_percent_{solver}", percent(max(r["density_error"] for r in stats)))
    f.add(f"mach_{solver}", max(r["mach"] for r in stats))
    if solver != "flip":
        f.add(f"c0_{solver}", stats[0]["sound_speed"])

# The DirectX sample's constants (FluidCS11.cpp): what its 3D poly6 constant integrates to over
# the plane (315 / (256 h), per metre), its mass against rho0 dp^2, and its gravity against ours.
h, spacing, mass, rest, gravity = 0.012, 0.0045, 0.0002, 1000.0, 0.5
f.add("poly6_2d_integral", 315 / (256 * h))
f.add("sample_mass_percent", percent(mass / (rest * spacing ** 2)))
f.add("sample_gravity_percent", percent(gravity / 9.81))

f.write()
