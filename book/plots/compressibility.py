"""What compressibility buys, read from a chapter's OUT/bench/NN-compressibility.csv (written by
bench::sweepStiffness, common/app/bench.h): the figures each chapter page's last section cites,
added by its NN-figures.py through `add_figures`, and the rows of the real-time frontier table
of book/reference/realtime.md (realtime.py).

The sweep runs one scene to a fixed simulated time at five values of the knob that sets its
sound speed (k; chapter 06: gravity g). Over those rows the realtime factor, the density error
and the Mach number each follow a power of k closely (the acoustic dt goes as 1/c = k^-1/2, the
density error as Mach^2): a least-squares line through their logarithms gives, for any k, what
the sweep would have measured there. The real-time k is where the factor's line crosses 1; where
it lies outside the k swept the figures are that line's extrapolation, which the page says.
"""
import math


def sweep_rows(f, nn):
    rows = f.table(f"{f.bench}/{nn}-compressibility.csv")
    return rows, [r for r in rows if r["config"] == "sweep"]


def power_fit(rows, column):
    """(slope, intercept) of log(column) against log(k) by least squares over `rows`."""
    xs = [math.log(r["k"]) for r in rows]
    ys = [math.log(r[column]) for r in rows]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    return slope, my - slope * mx


def at_k(fit, k):
    slope, intercept = fit
    return math.exp(intercept + slope * math.log(k))


def realtime_k(sweep):
    """The k at which the sweep's fitted realtime factor is 1."""
    slope, intercept = power_fit(sweep, "realtime_factor")
    return math.exp(-intercept / slope)


def largest_realtime(rows, config):
    """The largest frontier grid of `config` that ran in real time at 60 fps, and its particles;
    (0, 0) when none did."""
    kept = [r for r in rows if r["config"] == config and r["realtime_60fps"] == 1]
    return (kept[-1]["size"], kept[-1]["particles"]) if kept else (0, 0)


def add_figures(f, nn):
    """The figures of page NN's section, all named compress_*: the sweep's range and grid, the
    default k's row (the k of the frontier-default rows), the fitted real-time k and what the
    fits give there. Returns the CSV's rows, the sweep's and the default's."""
    rows, sweep = sweep_rows(f, nn)
    default_k = next(r["k"] for r in rows if r["config"] == "frontier-default")
    default = next(r for r in sweep if math.isclose(r["k"], default_k, rel_tol=1e-5))
    f.add("compress_k_min", sweep[0]["k"])
    f.add("compress_k_max", sweep[-1]["k"])
    f.add("compress_grid", sweep[0]["size"])
    f.add("compress_default_factor", default["realtime_factor"])
    f.add("compress_default_steps_per_s", default["steps_per_s"])
    f.add("compress_default_mach", default["mach"])
    f.add("compress_factor_slope", power_fit(sweep, "realtime_factor")[0])
    f.add("compress_mach_slope", power_fit(sweep, "mach")[0])
    k = realtime_k(sweep)
    f.add("compress_realtime_k", k)
    f.add("compress_realtime_k_over_default", k / default_k)
    f.add("compress_realtime_mach", at_k(power_fit(sweep, "mach"), k))
    if isinstance(default["density_error"], float):
        f.add("compress_density_slope", power_fit(sweep, "density_error")[0])
        f.add("compress_default_density_percent", 100 * default["density_error"])
        f.add("compress_softest_density_percent", 100 * sweep[0]["density_error"])
        f.add("compress_stiffest_density_percent", 100 * sweep[-1]["density_error"])
        f.add("compress_realtime_density_percent", 100 * at_k(power_fit(sweep, "density_error"), k))
    return rows, sweep, default


def add_vortex_figures(f, nn):
    """A gas on the Taylor-Green vortex (chapters 02 and 03): add_figures, then the accuracy
    figures of the softest, the default and the stiffest k: the viscosity the vortex's decay
    implies, over nu, and the divergence at the end."""
    rows, sweep, default = add_figures(f, nn)
    for name, row in (("softest", sweep[0]), ("default", default), ("stiffest", sweep[-1])):
        f.add(f"compress_{name}_nu_ratio", row["nu_implied"] / row["nu"])
        f.add(f"compress_{name}_divergence", row["divergence_l2"])
