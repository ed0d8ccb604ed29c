"""Chapter 02's figures cited in its prose ({fig:02:NAME}): the pulse's crest speed (a straight
line fitted to bench/02-pulse.csv), the Taylor-Green vortex's decay rates and the scheme's own
viscosity (exponentials fitted to the kinetic energy of the runs data/02-tg-*.csv), and the
benchmark's Jacobi, CG, Tait and conservative rows (bench/02.csv); where the sound step's edge
lies (the pulse run at 1.4, 1.43 and 1.5 dx/c, and the growth the analysis gives at 1.5), the
margin dt = auto keeps, and the shock tube of the hard cases (its exact middle state)."""
import math
import re

from prose import figures, percent

f = figures()


def slope(xs, ys):
    """The least-squares slope of ys against xs."""
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


# The crest of the 1 % pulse: its speed as a share of c.
pulse = f.table(f"{f.bench}/02-pulse.csv")
speed = slope([r["t"] for r in pulse], [r["front_radius"] for r in pulse]) / pulse[0]["sound_speed"]
f.add("pulse_speed_off_percent", percent(abs(speed - 1)))

# Taylor-Green: the velocity's amplitude decays at half the kinetic energy's rate.
viscous = 2 * math.pi ** 2
nus = (0.004, 0.012)


def rate(run):
    rows = f.table(f"{f.data}/02-tg-{run}.csv")
    return -slope([r["t"] for r in rows], [math.log(r["kinetic_energy"]) for r in rows]) / 2


for scheme in ("semi-lagrangian", "maccormack"):
    key = scheme.replace("-", "_")
    rates = [rate(f"{scheme}-{nu}") for nu in nus]
    for nu, r in zip(nus, rates):
        f.add(f"tg_{key}_rate_{nu}", r)
    f.add(f"tg_{key}_nu_num", rates[0] / viscous - nus[0])
    f.add(f"tg_{key}_excess_percent", percent((rates[1] - rates[0]) / (viscous * (nus[1] - nus[0])) - 1))
for nu in nus:
    f.add(f"tg_viscous_{nu}", viscous * nu)
rates32 = [rate(f"32-{nu}") for nu in nus]
f.add("tg_excess_32_percent", percent((rates32[1] - rates32[0]) / (viscous * (nus[1] - nus[0])) - 1))

# The benchmark's rows.
bench = {(r["config"], r["size"]): r for r in f.table(f"{f.bench}/02.csv")}
for size in (128, 256):
    explicit, jacobi, cg = bench[("explicit", size)], bench[("jacobi-160", size)], bench[("cg", size)]
    f.add(f"divergence_explicit_{size}", explicit["divergence_l2"])
    f.add(f"divergence_jacobi160_{size}", jacobi["divergence_l2"])
    f.add(f"divergence_jacobi160_share_{size}", jacobi["divergence_l2"] / explicit["divergence_l2"])
    f.add(f"step_ms_explicit_{size}", explicit["step_ms"])
    f.add(f"step_ms_jacobi160_{size}", jacobi["step_ms"])
    f.add(f"cg_iterations_{size}", cg["cg_iterations"])
    f.add(f"cg_cpu_s_{size}", cg["cpu_ms"] / 1000)
    per_iteration = (jacobi["step_ms"] - explicit["step_ms"]) / 160
    f.add(f"cg_in_jacobi_iterations_{size}", round(cg["cpu_ms"] / per_iteration))
linear, tait = bench[("linear", 64)], bench[("tait-7", 64)]
f.add("tait_steps_shorter", linear["dt"] / tait["dt"])
f.add("tait_density_max", tait["density_max"])
f.add("linear_density_max", linear["density_max"])
f.add("conservative_drift", abs(bench[("conservative", 64)]["mass_drift"]))
f.add("advective_drift", abs(bench[("advective", 64)]["mass_drift"]))
f.add("long_rows_steps", linear["steps"])

# Where the edge really is: the pulse without viscosity at 1.4, 1.43 and 1.5 dx/c (data/02-edge-*).
# Just inside sqrt 2 it must ring on, finite, for all its steps; past it, the step of the first
# non-finite value (nan_count counts NaN and inf).
def first_nonfinite_step(rows):
    steps = [row["step"] for row in rows if row["nan_count"] > 0]
    return steps[0] if steps else None


stable = f.table(f"{f.data}/02-edge-1.4.csv")
if first_nonfinite_step(stable) is not None:
    raise SystemExit("02-edge-1.4.csv: the pulse at 1.4 dx/c went non-finite, which the page says it does not")
f.add("edge_stable_steps", stable[-1]["step"])
f.add("edge_stable_max_speed", max(row["max_speed"] for row in stable))
for name, run in (("edge_unstable", "02-edge-1.43"), ("unstable", "02-edge-1.5")):
    step = first_nonfinite_step(f.table(f"{f.data}/{run}.csv"))
    if step is None:
        raise SystemExit(f"{run}.csv: the pulse past sqrt 2 stayed finite, which the page says it does not")
    f.add(f"{name}_nan_step", step)
# The factor by which the mode of period four grows each step at c dt/dx = 1.5: the larger root in
# size of mu^2 - (2 - C^2 dt^2 sigma^2) mu + 1 = 0 with sigma^2 = 2/dx^2.
b = 2 - 1.5 ** 2 * 2
f.add("unstable_growth", max(abs((b + sign * math.sqrt(b * b - 4)) / 2) for sign in (1, -1)))

# dt = auto's acoustic Courant number, from the pulse's status line ("c dt/dx = 0.5"), and the
# margin it keeps below the edge of sqrt 2.
status = open(f"{f.data}/02-pulse-status.txt").readline()
courant = float(re.search(r"\(c dt/dx = ([0-9.]+)", status).group(1))
f.add("auto_margin", math.sqrt(2) / courant)

# The 10:1 density step of the hard cases (the linear law: an isothermal gas, c = sqrt(k / rho0)):
# the middle state of its exact solution, where the rarefaction from the dense side,
# u = c ln(10 / rho), meets the shock into the thin side, u = c (rho - 1) / sqrt(rho) (densities in
# rho0, speeds in c), found by bisection; and the first step's kick at the cell beside the step,
# dt (10 - 1) k / (2 dx rho0) = (c dt/dx) 9 / 2 in units of c.
lo, hi = 1.0, 10.0
for _ in range(200):
    mid = (lo + hi) / 2
    if math.log(10 / mid) > (mid - 1) / math.sqrt(mid):
        lo = mid
    else:
        hi = mid
f.add("shock_middle_density", mid)
f.add("shock_middle_speed", math.log(10 / mid))
f.add("shock_first_kick", courant * 9 / 2)


def compressibility_figures(f):
    """What compressibility buys (the page's last section, bench/02-compressibility.csv): the
    k sweep's fitted real-time k and what it costs, and the vortex's accuracy figures."""
    from prose import plot_module  # here, so that this section stays in its own function

    plot_module("compressibility").add_vortex_figures(f, "02")


compressibility_figures(f)
f.write()
