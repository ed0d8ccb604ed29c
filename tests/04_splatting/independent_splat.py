#!/usr/bin/env python3
"""The check from outside the program: splat a --dump'ed particle set here, from the paper's
formulas, and compare with the density (and velocity) the program wrote in the same dump.

    independent_splat.py DUMP_DIR --guard G

DUMP_DIR is what `ch04_splatting --headless ... --dump DUMP_DIR` wrote: particles_x.npy and
particles_u.npy ([N, 2] float32, positions in domain units), density.npy, weight.npy, u.npy and
v.npy ([y, x], row 0 at the bottom) and fields.json, whose "params" give the splat radius (in
cells), the particle mass and the kernel, and whose "dx" gives the cell size. G is the weight
below which the chapter gives a cell no velocity (splatting::kWeightGuard, 1e-3): the one number
this check takes from the chapter's documentation rather than from the dump.

Nothing here comes from the course's code: the .npy reader follows the format's description
(magic, version, header length, a Python dict literal, the raw little-endian data), and the splat
is the direct sum of [GV12, eq. 7-8], written from the formulas, in double precision:

    rho_i = m sum_j W(|x_i - x_j|, l),    W(r, l) = (e^(1 - r/l) - 1) / (e - 1) for r < l, else 0
    u_i   = sum_j u_j W / sum_j W          where sum_j W is above the guard, 0 elsewhere

with x_i the cell centres ((i + 1/2) dx, (j + 1/2) dx) and r, l in cells. Only the standard
library (NumPy is not a dependency of the course). Exit code 0 when the program's fields match,
1 when they do not (printing the worst cell), 2 when the dump cannot be read.
"""
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "support"))
from npy_reader import BadDump, load_meta, load_npy  # noqa: E402  (the shared reader, tests/support/)


def kernel(name, r, l):
    """The kernels of chapter 04 as their sources define them, from the formulas."""
    if r >= l:
        return 0.0
    if name == "exponential":  # [GV12, eq. 8]
        return (math.exp(1 - r / l) - 1) / (math.e - 1)
    if name == "cubic":  # the cubic B-spline of Monaghan & Lattanzio 1985, q = 2r/l, W(0) = 1
        q = 2 * r / l
        return 1 - 1.5 * q * q + 0.75 * q ** 3 if q < 1 else 0.25 * (2 - q) ** 3
    raise BadDump(f"kernel '{name}' is not one this check knows")


def splat(xs, us, n_particles, width, height, dx, l, mass, kernel_name):
    """The direct sum over each particle's support: weight, mass and weighted velocity per cell."""
    weight = [0.0] * (width * height)
    reach = [0] * (width * height)  # how many particles add to each cell
    momentum = [[0.0] * (width * height), [0.0] * (width * height)]
    span = int(math.ceil(l)) + 1
    for p in range(n_particles):
        px, py = xs[2 * p] / dx, xs[2 * p + 1] / dx  # in cells
        if not (math.isfinite(px) and math.isfinite(py)):
            continue
        ci, cj = int(math.floor(px)), int(math.floor(py))
        for j in range(max(0, cj - span), min(height, cj + span + 1)):
            for i in range(max(0, ci - span), min(width, ci + span + 1)):
                w = kernel(kernel_name, math.hypot(i + 0.5 - px, j + 0.5 - py), l)
                if w > 0:
                    k = j * width + i
                    weight[k] += w
                    reach[k] += 1
                    momentum[0][k] += w * us[2 * p]
                    momentum[1][k] += w * us[2 * p + 1]
    density = [mass * w for w in weight]
    return weight, density, momentum, reach


def param(params, name, what):
    if name not in params:
        raise BadDump(f"fields.json has no parameter '{name}' ({what})")
    return params[name]


def main(argv):
    if len(argv) != 4 or argv[2] != "--guard":
        print("usage: " + __doc__.split("\n\n")[1].strip(), file=sys.stderr)
        return 2
    dump = Path(argv[1])
    try:
        guard = float(argv[3])
        meta = load_meta(dump)
        params = meta["params"]
        dx = float(meta["dx"])
        l = float(param(params, "radius", "the splat radius"))
        mass = float(param(params, "mass", "the particle mass"))
        kernel_name = param(params, "kernel", "the kernel")
        xshape, xs = load_npy(dump / "particles_x.npy")
        ushape, us = load_npy(dump / "particles_u.npy")
        grids = {name: load_npy(dump / f"{name}.npy") for name in ("density", "weight", "u", "v")}
        if len(xshape) != 2 or xshape[1] != 2 or ushape != xshape:
            raise BadDump(f"particles_x.npy {xshape} and particles_u.npy {ushape} should both be [N, 2]")
        dshape = grids["density"][0]
        if len(dshape) != 2 or any(shape != dshape for shape, _ in grids.values()):
            raise BadDump(f"density, weight, u and v should be [y, x] grids of one shape: {[g[0] for g in grids.values()]}")
        if xshape[0] == 0:
            raise BadDump("no particles in the dump: nothing to check")
        rho, wgt = grids["density"][1], grids["weight"][1]
        vel = [grids["u"][1], grids["v"][1]]
    except ValueError as e:
        print(f"independent_splat: {e}", file=sys.stderr)
        return 2
    except BadDump as e:
        print(f"independent_splat: {e}", file=sys.stderr)
        return 2

    height, width = dshape
    n = xshape[0]
    weight, density, momentum, reach = splat(xs, us, n, width, height, dx, l, mass, kernel_name)
    # Fixed-point atomics round each contribution to a multiple of 1/65536 (the chapter's
    # documented scale): half a unit per particle reaching the cell is added to the allowances.
    # ("auto" is taken as float atomics, which llvmpipe has; name atomics=fixed to check fixed point.)
    fixed = params.get("method") == "atomics" and params.get("atomics") == "fixed"
    half_unit = 0.5 / 65536 if fixed else 0.0

    # Tolerances. Density: the program sums in fp32 (a rasterizer's blending or float atomics,
    # in any order) about pi l^2 ppc terms of at most m; each addition rounds by half an ulp of
    # the running sum, a relative 2^-24 ~ 6e-8 each, and its W is good to a few 1e-7 (the
    # distance in fp32 from positions of up to n cells): 1e-5 of the largest density covers
    # both for the few tens of terms a cell gets. Fixed point adds K half units at a cell K
    # particles reach. A wrong kernel, radius, mass or cell-centre offset moves cells by 1e-2 or
    # more of the largest density (measured: a 1e-3 cell shift already moves some by 2e-4).
    rho_max = max(density)
    worst, at = 0.0, None  # the worst excess over the cell's allowance, and where
    for k in range(width * height):
        allowed = 1e-5 * rho_max + reach[k] * half_unit * max(1.0, mass)
        # The weight, scaled by m to share the density's allowance.
        for got, want in ((rho[k], density[k]), (mass * wgt[k], mass * weight[k])):
            e = abs(got - want) - allowed if math.isfinite(got) else math.inf
            if at is None or e > worst:
                worst, at = e, k
    density_ok = worst <= 0
    # Velocity: where the weight is well above the guard, the quotient of two float sums, each
    # good to ~1e-6 relative, is good to ~2e-6 of the largest particle speed (1e-5 allowed);
    # fixed point adds K (1 + |u|) / (2 S w) at a cell of weight w. Cells within a factor 10 of
    # the guard are left out (the program may fall on either side of it there); below a tenth
    # of it the velocity must be exactly zero.
    speed = max((abs(v) for v in us), default=0.0) or 1.0
    vworst, vat = 0.0, None
    zero_bad = 0
    for k in range(width * height):
        for c in range(2):
            got = vel[c][k]
            if weight[k] > 10 * guard:
                want = momentum[c][k] / weight[k]
                allowed = 1e-5 * speed + reach[k] * half_unit * (1 + abs(want)) / weight[k]
                e = abs(got - want) - allowed if math.isfinite(got) else math.inf
                if vat is None or e > vworst:
                    vworst, vat = e, (k, c)
            elif weight[k] < 0.1 * guard and got != 0.0:
                zero_bad += 1
    velocity_ok = vworst <= 0 and zero_bad == 0

    def cell(k):
        return f"cell (i {k % width}, j {k // width})"

    print(f"independent_splat: {n} particles, {width} x {height} cells, radius {l} cells, kernel {kernel_name}, mass {mass}")
    print(f"  density and weight: largest density {rho_max:.6g}; the worst cell, {cell(at)}, is {-worst:.3g} inside its allowance"
          if density_ok else f"  density and weight: largest density {rho_max:.6g}; {cell(at)} is {worst:.3g} beyond its allowance")
    if vat is not None:
        print(f"  velocity: the worst cell, {cell(vat[0])} (component {vat[1]}), is {abs(vworst):.3g} "
              + ("inside" if vworst <= 0 else "beyond") + " its allowance")
    print(f"  {zero_bad} velocity values not zero where the weight is below a tenth of the guard")
    if density_ok and velocity_ok:
        print("  the program's fields match the independent splat")
        return 0
    if at is not None and not density_ok:
        print(f"  MISMATCH at {cell(at)}: program density {rho[at]:.7g} and weight {wgt[at]:.7g}, "
              f"independent {density[at]:.7g} and {weight[at]:.7g}")
    if vat is not None and not velocity_ok:
        k, c = vat
        print(f"  MISMATCH velocity at {cell(k)}: program {vel[c][k]:.7g}, independent {momentum[c][k] / weight[k]:.7g}")
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
