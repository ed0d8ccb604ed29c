"""Chapter 02's figures cited in its prose ({fig:02:NAME}): the pulse's crest speed (a straight
line fitted to bench/02-pulse.csv), the Taylor-Green vortex's decay rates and the scheme's own
viscosity (exponentials fitted to the kinetic energy of the runs data/02-tg-*.csv), and the
benchmark's Jacobi, CG, Tait and conservative rows (bench/02.csv)."""
import math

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


def compressibility_figures(f):
    """What compressibility buys (the page's last section, bench/02-compressibility.csv): the
    k sweep's fitted real-time k and what it costs, and the vortex's accuracy figures."""
    from prose import plot_module  # here, so that this section stays in its own function

    plot_module("compressibility").add_vortex_figures(f, "02")


compressibility_figures(f)
f.write()
