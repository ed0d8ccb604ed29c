"""Chapter 09's figures cited in its prose ({fig:09:NAME}): from the quick benchmark's rows
(bench/09.csv) the cost of each liquid per simulated second beside FLIP's (the ratio FLIP /
WCSPH, cost_s_per_sim_s of the SPH over FLIP's), which is nearer Martin & Moyce, and the share of
a 65k step each SPH pass takes; from the book's own runs of the small dam break to T = 2.547
(data/09-<solver>.csv, the stats of each step) their steps, their largest density error and
Mach number, and the sound speed each configuration chose."""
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
