#!/usr/bin/env python3
"""Chapter 06's dry-bed dam break, run and measured from outside the program, against Ritter (1892).

    ritter_dry_bed.py --program BIN --h0 H0 --x0 X0 --gravity G --t T --tolerance E
                      [--front-tolerance F] [--resolution N] [--particles-across M]
                      [--solver particles|eulerian] [--work DIR]

The check chooses its own dam: still water of depth H0 for x < X0 over a flat, dry floor, gravity
G, and writes that scene itself (DIR/ritter.toml). It runs

    BIN --headless --scene DIR/ritter.toml --until T --dump DIR/dump

reads the height the solver's forces saw (height.npy, [y, x] float32) and the time the run
reached (fields.json's "t": the step that passes T is the last), averages the rows of the middle
half of the box (the dam is the same along y; the rows next to the side walls are left out), and
compares that profile with Ritter's solution, computed here from its formula
(book/reference/validation.md), with c0 = sqrt(G H0) and xi = (x - X0) / t:

    h = H0                                   xi <= -c0
    h = (4 / (9 G)) (c0 - xi / 2)^2          -c0 < xi <= 2 c0
    h = 0                                    xi > 2 c0

It prints
  - the L1 error sum |h - h_Ritter| dx over the box, relative to H0 (a profile shifted by d
    along x has an error of d H0: this number is the shift, in domain units, that the error
    amounts to), failing when it exceeds E;
  - the wet front (the largest cell centre whose averaged height exceeds 1 % of H0, refined
    linearly between that cell and the next) against Ritter's, the x where his h falls to that
    1 % (xi = 2 c0 - 3 sqrt(G 0.01 H0)), failing when it lags by more than F (domain units, when
    given) or runs ahead of it by more than a cell (no water outruns the exact solution); and the
    ideal front X0 + 2 t c0 for reference.

Nothing here comes from the course's code but the program being checked: the .npy reader is
tests/support/npy_reader.py (written from the format's description), the exact solution is the
formula above. Only the standard library.

Exit code 0 when the errors are within the tolerances, 1 when one is not, 2 when the parameters
do not make a Ritter dam break inside the box at T (the rarefaction must not have reached the
left wall, nor the front the right one), or the program or its dump fails.
"""
import argparse
import math
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "support"))
from npy_reader import BadDump, load_npy, run_and_dump  # noqa: E402  (the shared reader, tests/support/)

WET = 0.01  # the front: where the height falls to this share of h0


def ritter(x, t, h0, x0, g):
    """Ritter's depth at x, time t > 0: the dam at x0, still water h0 behind it, dry beyond."""
    c0 = math.sqrt(g * h0)
    xi = (x - x0) / t
    if xi <= -c0:
        return h0
    if xi > 2 * c0:
        return 0.0
    return 4.0 / (9.0 * g) * (c0 - xi / 2) ** 2


def scene_text(args):
    """The check's own scene: one box of water of depth h0 from the left wall to x0, the whole
    height of the box, no [ground] (a flat floor at 0) and no [water] level (dry elsewhere)."""
    return (
        "# Written by tests/06_shallow_water/ritter_dry_bed.py: Ritter's dry-bed dam break\n"
        "[params]\n"
        f"resolution = {args.resolution}\n"
        f"particles_across = {args.particles_across}\n"
        f"gravity = {args.gravity!r}\n"
        f'solver = "{args.solver}"\n'
        "\n[[shape]]\n"
        'kind = "box"\n'
        f"x = {args.x0 / 2!r}\n"
        "y = 0.5\n"
        f"width = {args.x0!r}\n"
        "height = 1.0\n"
        f"value = {args.h0!r}\n"
    )


def middle_profile(shape, values):
    """The mean over the middle half of the rows of a [ny, nx] field: a list of nx values."""
    if len(shape) != 2:
        raise BadDump(f"height.npy has shape {shape}, expected [y, x]")
    ny, nx = shape
    rows = range(ny // 4, ny - ny // 4)
    return [sum(values[j * nx + i] for j in rows) / len(rows) for i in range(nx)]


def wet_front(profile, dx, wet):
    """The largest x where the profile exceeds `wet`, linear between the last wet cell centre and
    the next (dry) one; 0 when no cell is wet."""
    last = max((i for i, h in enumerate(profile) if h > wet), default=None)
    if last is None:
        return 0.0
    x = (last + 0.5) * dx
    if last + 1 < len(profile):
        h_wet, h_dry = profile[last], profile[last + 1]
        x += dx * (h_wet - wet) / (h_wet - h_dry)
    return x


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--program", required=True, help="build/bin/ch06_shallow_water")
    parser.add_argument("--h0", type=float, required=True, help="the depth behind the dam, domain units")
    parser.add_argument("--x0", type=float, required=True, help="where the dam stands, domain units")
    parser.add_argument("--gravity", type=float, required=True, help="g, domain/s^2")
    parser.add_argument("--t", type=float, required=True, help="the time to compare at, s")
    parser.add_argument("--tolerance", type=float, required=True, help="the largest L1 error / h0 allowed")
    parser.add_argument("--front-tolerance", type=float, help="the largest lag of the front behind Ritter's allowed, domain units")
    parser.add_argument("--resolution", type=int, default=64)
    parser.add_argument("--particles-across", type=int, default=51)
    parser.add_argument("--solver", default="particles", choices=["particles", "eulerian"])
    parser.add_argument("--work", help="where the scene and the dump go (default: a temporary folder)")
    args = parser.parse_args()

    c0 = math.sqrt(args.gravity * args.h0) if args.gravity > 0 and args.h0 > 0 else 0.0
    if not (c0 > 0 and 0 < args.x0 < 1 and args.t > 0):
        print("ritter_dry_bed.py: need h0 > 0, gravity > 0, 0 < x0 < 1 and t > 0", file=sys.stderr)
        return 2
    if args.x0 - args.t * c0 <= 0 or args.x0 + 2 * args.t * c0 >= 1:
        print(f"ritter_dry_bed.py: at t = {args.t} the dam break has reached a wall (rarefaction at "
              f"{args.x0 - args.t * c0:.3f}, front at {args.x0 + 2 * args.t * c0:.3f}): Ritter's solution "
              "no longer holds there", file=sys.stderr)
        return 2

    work = Path(args.work) if args.work else Path(tempfile.mkdtemp(prefix="ritter_dry_bed_"))
    work.mkdir(parents=True, exist_ok=True)
    scene, dump = work / "ritter.toml", work / "dump"
    scene.write_text(scene_text(args))
    try:
        meta = run_and_dump([args.program, "--headless", "--scene", scene, "--until", repr(args.t)], dump)
        t = float(meta["t"])
        shape, values = load_npy(dump / "height.npy")
        profile = middle_profile(shape, values)
    except BadDump as e:
        print(f"ritter_dry_bed.py: {e}", file=sys.stderr)
        return 2

    nx = len(profile)
    dx = 1.0 / nx
    exact = [ritter((i + 0.5) * dx, t, args.h0, args.x0, args.gravity) for i in range(nx)]
    l1 = sum(abs(h - e) for h, e in zip(profile, exact)) * dx / args.h0
    front = wet_front(profile, dx, WET * args.h0)
    front_exact = args.x0 + t * (2 * c0 - 3 * math.sqrt(args.gravity * WET * args.h0))
    ideal = args.x0 + 2 * t * c0

    ok_l1 = l1 <= args.tolerance
    ok_front = front - front_exact <= dx and (args.front_tolerance is None or front_exact - front <= args.front_tolerance)
    print(f"Ritter dry bed, {args.solver} at {nx}^2: h0 = {args.h0:g}, x0 = {args.x0:g}, g = {args.gravity:g}, "
          f"t = {t:.4f} s (asked {args.t:g}), c0 = {c0:.4f}")
    print(f"  L1 error / h0 = {l1:.5f} (allowed {args.tolerance:g}; {l1 / dx:.2f} cells of shift){'' if ok_l1 else '  FAIL'}")
    allowed = f", allowed {args.front_tolerance:g} behind, a cell ahead" if args.front_tolerance is not None else ", allowed a cell ahead"
    print(f"  front (h = {WET:g} h0) at x = {front:.4f}, Ritter's {front_exact:.4f} ({front - front_exact:+.4f}{allowed})"
          f"{'' if ok_front else '  FAIL'}; x0 + 2 t c0 = {ideal:.4f}")
    return 0 if ok_l1 and ok_front else 1


if __name__ == "__main__":
    sys.exit(main())
