#!/usr/bin/env python3
"""The check from outside the program: splat a --dump'ed particle set here, from the paper's
formulas, and compare with the density (and velocity) the program wrote in the same dump.

    independent_splat.py DUMP_DIR

DUMP_DIR is what `ch04_splatting --headless ... --dump DUMP_DIR` wrote: particles_x.npy and
particles_u.npy ([N, 2] float32), density.npy and velocity.npy ([y, x] and [y, x, 2]) and
fields.json, whose "params" give the splat radius, the particle mass and the kernel, and whose
"dx" gives the cell size.

Nothing here comes from the course's code: the .npy reader follows the format's description
(magic, version, header length, a Python dict literal, the raw little-endian data), and the splat
is the direct sum of [GV12, eq. 7-8], written from the formulas, in double precision:

    rho_i = m sum_j W(|x_i - x_j|, l),    W(r, l) = (e^(1 - r/l) - 1) / (e - 1) for r < l, else 0
    u_i   = sum_j u_j W / sum_j W          where sum_j W is above the guard, 0 elsewhere

with x_i the cell centres ((i + 1/2) dx, (j + 1/2) dx) and r, l in cells. Only the standard
library (NumPy is not a dependency of the course). Exit code 0 when the program's fields match,
1 when they do not (printing the worst cell), 2 when the dump cannot be read.
"""
import ast
import json
import math
import struct
import sys
from array import array
from pathlib import Path


class BadDump(Exception):
    pass


def load_npy(path):
    """(shape, values): a float32 .npy file of version 1, 2 or 3, C order."""
    try:
        raw = Path(path).read_bytes()
    except OSError as e:
        raise BadDump(f"{path}: {e.strerror}")
    if raw[:6] != b"\x93NUMPY":
        raise BadDump(f"{path}: not a .npy file (no magic)")
    major = raw[6]
    if major == 1:
        (header_len,), start = struct.unpack("<H", raw[8:10]), 10
    elif major in (2, 3):
        (header_len,), start = struct.unpack("<I", raw[8:12]), 12
    else:
        raise BadDump(f"{path}: .npy version {major} unknown")
    header = ast.literal_eval(raw[start:start + header_len].decode("latin1"))
    if header.get("descr") != "<f4" or header.get("fortran_order"):
        raise BadDump(f"{path}: expected little-endian float32 in C order, found {header}")
    shape = tuple(header["shape"])
    values = array("f")
    values.frombytes(raw[start + header_len:])
    if sys.byteorder != "little":
        values.byteswap()
    if len(values) != math.prod(shape):
        raise BadDump(f"{path}: {len(values)} values for shape {shape}")
    return shape, values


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
    momentum = [[0.0] * (width * height), [0.0] * (width * height)]
    reach = int(math.ceil(l)) + 1
    for p in range(n_particles):
        px, py = xs[2 * p] / dx, xs[2 * p + 1] / dx  # in cells
        if not (math.isfinite(px) and math.isfinite(py)):
            continue
        ci, cj = int(math.floor(px)), int(math.floor(py))
        for j in range(max(0, cj - reach), min(height, cj + reach + 1)):
            for i in range(max(0, ci - reach), min(width, ci + reach + 1)):
                w = kernel(kernel_name, math.hypot(i + 0.5 - px, j + 0.5 - py), l)
                if w > 0:
                    k = j * width + i
                    weight[k] += w
                    momentum[0][k] += w * us[2 * p]
                    momentum[1][k] += w * us[2 * p + 1]
    density = [mass * w for w in weight]
    return weight, density, momentum


def param(params, names, what):
    for name in names:
        if name in params:
            return params[name]
    raise BadDump(f"fields.json has no parameter for {what} (looked for {', '.join(names)})")


def main(argv):
    if len(argv) != 2:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    dump = Path(argv[1])
    try:
        try:
            meta = json.loads((dump / "fields.json").read_text())
        except (OSError, ValueError) as e:
            raise BadDump(f"{dump / 'fields.json'}: {e}")
        params = meta["params"]
        dx = float(meta["dx"])
        l = float(param(params, ["radius"], "the splat radius"))
        mass = float(param(params, ["mass", "particle_mass"], "the particle mass"))
        kernel_name = param(params, ["kernel"], "the kernel")
        guard = float(param(params, ["weight_guard", "guard"], "the weight guard"))
        xshape, xs = load_npy(dump / "particles_x.npy")
        ushape, us = load_npy(dump / "particles_u.npy")
        dshape, rho = load_npy(dump / "density.npy")
        vshape, vel = load_npy(dump / "velocity.npy")
        if len(xshape) != 2 or xshape[1] != 2 or ushape != xshape:
            raise BadDump(f"particles_x.npy {xshape} and particles_u.npy {ushape} should both be [N, 2]")
        if len(dshape) != 2 or vshape != dshape + (2,):
            raise BadDump(f"density.npy {dshape} should be [y, x] and velocity.npy {vshape} [y, x, 2]")
    except BadDump as e:
        print(f"independent_splat: {e}", file=sys.stderr)
        return 2

    height, width = dshape
    n = xshape[0]
    weight, density, momentum = splat(xs, us, n, width, height, dx, l, mass, kernel_name)

    # Tolerances. Density: the program sums in fp32 (a rasterizer's blending or float atomics,
    # in any order) up to ~pi l^2 ppc terms of size <= m; each addition rounds by half an ulp
    # of the running sum, so the error stays below terms * 2^-24 * sum, under 1e-5 of the
    # largest density for a few hundred terms; fixed-point atomics add their quantum, stated in
    # the program, far smaller. 1e-4 of the largest density leaves room for both; a wrong
    # kernel, radius, mass or cell-centre offset moves cells by 1e-2 or more of it.
    rho_max = max(density)
    worst, at = 0.0, None
    for k in range(width * height):
        e = abs(rho[k] - density[k])
        if not math.isfinite(rho[k]) or e > worst:
            worst, at = (math.inf if not math.isfinite(rho[k]) else e), k
    density_ok = worst <= 1e-4 * rho_max
    # Velocity: where the weight is well above the guard, the quotient of two sums each good to
    # ~1e-5 relative is good to ~2e-5 of the largest particle speed; cells near the guard are
    # left out (there the program may fall on either side of it), and below it the velocity
    # must be exactly zero.
    speed = max((abs(v) for v in us), default=0.0) or 1.0
    vworst, vat = 0.0, None
    zero_bad = 0
    for k in range(width * height):
        for c in range(2):
            got = vel[2 * k + c]
            if weight[k] > 10 * guard:
                want = momentum[c][k] / weight[k]
                e = abs(got - want) if math.isfinite(got) else math.inf
                if e > vworst:
                    vworst, vat = e, (k, c)
            elif weight[k] < 0.1 * guard and got != 0.0:
                zero_bad += 1
    velocity_ok = vworst <= 1e-4 * speed and zero_bad == 0

    def cell(k):
        return f"cell (i {k % width}, j {k // width})"

    print(f"independent_splat: {n} particles, {width} x {height} cells, radius {l} cells, kernel {kernel_name}, mass {mass}")
    print(f"  density: largest {rho_max:.6g}, worst difference {worst:.3g}" + (f" at {cell(at)}" if at is not None else "")
          + f" (allowed {1e-4 * rho_max:.3g})")
    print(f"  velocity: worst difference {vworst:.3g}" + (f" at {cell(vat[0])}, component {vat[1]}" if vat else "")
          + f" (allowed {1e-4 * speed:.3g}); {zero_bad} values not zero where the weight is below the guard")
    if density_ok and velocity_ok:
        print("  the program's fields match the independent splat")
        return 0
    if at is not None and not density_ok:
        print(f"  MISMATCH density at {cell(at)}: program {rho[at]:.7g}, independent {density[at]:.7g}")
    if vat is not None and not velocity_ok:
        k, c = vat
        print(f"  MISMATCH velocity at {cell(k)}: program {vel[2 * k + c]:.7g}, independent {momentum[c][k] / weight[k]:.7g}")
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
