#!/usr/bin/env python3
"""The dam break's surge front, measured from outside the program, against Martin & Moyce (1952).

    dam_break_front.py --a A --tolerance F --table VALIDATION_MD DUMP_DIR [DUMP_DIR ...]

Each DUMP_DIR is what `ch05_pic_flip_liquid --headless --scene dam_break_small.toml --until t
--dump DUMP_DIR` wrote: particles_x.npy ([N, 2] float32, positions in domain units, one row per
particle) and fields.json, whose "t" is the time the run reached and whose "params" give the
gravity. A is the column's width in domain units (the scene's, 0.25: the one number this check
takes from the scene rather than from the dump). F is the relative tolerance on Z.

Nothing here comes from the course's code. The .npy reader (tests/support/npy_reader.py) follows
the format's description, not the course's writer. The front is the
99th percentile (nearest rank) of x over the particles below a/4, and
    T = t sqrt(2 g / a),   Z = x_front / a
is compared with the experiment's Z at T, interpolated linearly between the points of their
figure 3 (the table of book/reference/validation.md, --table). Only the standard library.

Exit code 0 when every dump's Z is within F Z_exp of the experiment, 1 when one is not (each
printed), 2 when a dump cannot be read or its T is outside the table.
"""
import argparse
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "support"))
from npy_reader import BadDump, load_meta, load_npy  # noqa: E402  (the shared reader, tests/support/)


def read_martin_moyce(path):
    """Martin & Moyce's (T, Z) pairs from the table under the heading that names them in the
    course's validation notes (book/reference/validation.md), where the data is written once."""
    pairs, inside = [], False
    try:
        lines = Path(path).read_text().splitlines()
    except OSError as e:
        raise BadDump(f"{path}: {e.strerror}")
    for line in lines:
        if line.startswith("#"):
            inside = "Martin & Moyce" in line
        elif inside and line.startswith("|"):
            cells = [c.strip() for c in line.strip("|").split("|")]
            try:
                pairs.append((float(cells[0]), float(cells[1])))
            except (ValueError, IndexError):
                pass  # the header and its rule
    if len(pairs) < 2:
        raise BadDump(f"{path}: no Martin & Moyce table found")
    return pairs


def experiment_at(table, T):
    """Martin & Moyce's Z at T, linear between their points (and along the end segments for a T
    at most 0.05 beyond the table: a run stops within a step of the time it was asked for);
    None farther out."""
    pairs = list(zip(table, table[1:]))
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
    parser.add_argument("--table", required=True, help="the validation notes holding Martin & Moyce's table")
    parser.add_argument("dumps", nargs="+")
    args = parser.parse_args()
    failed = False
    try:
        table = read_martin_moyce(args.table)
        for d in args.dumps:
            meta = load_meta(d)
            t = float(meta["t"])
            g = float(meta["params"]["gravity"])
            shape, xs = load_npy(Path(d) / "particles_x.npy")
            T = t * math.sqrt(2 * g / args.a)
            z_exp = experiment_at(table, T)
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
