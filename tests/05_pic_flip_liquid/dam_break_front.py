#!/usr/bin/env python3
"""The dam break's surge front, measured from outside the program, against Martin & Moyce (1952).

    dam_break_front.py --a A --tolerance F DUMP_DIR [DUMP_DIR ...]

Each DUMP_DIR is what `ch05_pic_flip_liquid --headless --scene dam_break_small.toml --until t
--dump DUMP_DIR` wrote: particles_x.npy ([N, 2] float32, positions in domain units, one row per
particle) and fields.json, whose "t" is the time the run reached and whose "params" give the
gravity. A is the column's width in domain units (the scene's, 0.25: the one number this check
takes from the scene rather than from the dump). F is the relative tolerance on Z.

Nothing here comes from the course's code. The .npy reader follows the format's description
(magic, version, header length, a Python dict literal, raw little-endian data). The front is the
99th percentile (nearest rank) of x over the particles below a/4, and
    T = t sqrt(2 g / a),   Z = x_front / a
is compared with the experiment's Z at T, interpolated linearly between the points of their
figure 3 (the table below, from validation.md). Only the standard library.

Exit code 0 when every dump's Z is within F Z_exp of the experiment, 1 when one is not (each
printed), 2 when a dump cannot be read or its T is outside the table.
"""
import argparse
import ast
import json
import math
import struct
import sys
from array import array
from pathlib import Path

# Martin & Moyce (1952), figure 3, n^2 = 2: (T, Z).
MARTIN_MOYCE = [(0.832, 1.217), (1.219, 1.474), (1.997, 2.292), (2.547, 2.995), (3.345, 4.134),
                (4.034, 4.944), (4.418, 5.881), (5.091, 6.980), (5.685, 7.945), (6.306, 8.966),
                (6.822, 9.986), (7.439, 10.963), (8.031, 11.977), (8.633, 13.005), (9.237, 13.970)]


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


def experiment_at(T):
    """Martin & Moyce's Z at T, linear between their points (and along the end segments for a T
    at most 0.05 beyond the table: a run stops within a step of the time it was asked for);
    None farther out."""
    pairs = list(zip(MARTIN_MOYCE, MARTIN_MOYCE[1:]))
    for k, ((t0, z0), (t1, z1)) in enumerate(pairs):
        lo = t0 - (0.05 if k == 0 else 0)
        hi = t1 + (0.05 if k == len(pairs) - 1 else 0)
        if lo <= T <= hi:
            return z0 + (z1 - z0) * (T - t0) / (t1 - t0)
    return None


def front(shape, xs, band):
    """99th percentile (nearest rank) of x over the particles with y < band; 0 when none."""
    if len(shape) != 2 or shape[1] != 2:
        raise BadDump(f"particles_x.npy has shape {shape}, expected [N, 2]")
    low = sorted(xs[2 * p] for p in range(shape[0]) if xs[2 * p + 1] < band)
    if not low:
        return 0.0
    return low[max(math.ceil(0.99 * len(low)), 1) - 1]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--a", type=float, required=True, help="the column's width, domain units")
    parser.add_argument("--tolerance", type=float, required=True, help="relative tolerance on Z")
    parser.add_argument("dumps", nargs="+")
    args = parser.parse_args()
    failed = False
    try:
        for d in args.dumps:
            try:
                meta = json.loads((Path(d) / "fields.json").read_text())
            except (OSError, ValueError) as e:
                raise BadDump(f"{d}/fields.json: {e}")
            t = float(meta["t"])
            g = float(meta["params"]["gravity"])
            shape, xs = load_npy(Path(d) / "particles_x.npy")
            T = t * math.sqrt(2 * g / args.a)
            z_exp = experiment_at(T)
            if z_exp is None:
                raise BadDump(f"{d}: T = {T:.3f} is outside Martin & Moyce's table")
            z = front(shape, xs, args.a / 4) / args.a
            ok = abs(z - z_exp) <= args.tolerance * z_exp
            failed |= not ok
            print(f"{d}: t = {t:.4f} s, T = {T:.3f}: Z = {z:.3f}, Martin & Moyce {z_exp:.3f} "
                  f"({100 * (z / z_exp - 1):+.1f} %, allowed {100 * args.tolerance:.0f} %){'' if ok else '  FAIL'}")
    except BadDump as e:
        print(f"dam_break_front.py: {e}", file=sys.stderr)
        return 2
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
