#!/usr/bin/env python3
"""Chapter 07's liquid, run and checked from outside the program: no particle inside an obstacle.

    no_particle_inside.py --program BIN --scene SCENE.toml [--until T | --steps N]
                          [--set NAME=VALUE]... [--expect-inside] [--work DIR]

It runs

    BIN --headless --scene SCENE.toml --until T [--set ...] --dump DIR/dump

reads the particles' positions the program dumped (particles_x.npy, [N, 2] float32, domain
units) and the time the run reached (fields.json's "t"), reads the scene's [[obstacle]] tables
itself (tomllib, the standard library's TOML reader) and decides for every particle whether its
centre is inside the obstacles at that time, phi < 0, with its OWN distance of each shape,
written here from the shapes' definitions (obstacles_cpu.h's comment, DESIGN of chapter 07):

    circle   |p - c| - r
    box      the exact box distance in the box's frame (rotated by -angle about its centre)
    capsule  the distance to the segment (-length/2, 0)..(length/2, 0) in its frame, less r
    terrain  the polyline through (k / (m - 1), h_k), the solid below it: minus the distance
             to the polyline below it, plus above
    metaballs  f = sum r_i^2 / |p - c_i|^2, inside where f >= threshold; (T - f) / |grad f|

combined in the scene's order (union: min; subtract: max(phi, -phi_shape)), each shape at its
position at t: path "none" where the scene put it; "linear" back and forth to (x, y) + travel, a
triangle wave of the period (there at period / 2); "circular" round (x, y) at path_radius,
starting at angle 0, counter-clockwise, a turn a period. A headless run has no mouse, so a
draggable shape is where its path puts it. A mask (a PNG) is not decoded here: a scene with one
is refused.

It prints the particle count, how many are inside, the deepest one (in cells) and the closest
any particle comes to an obstacle's surface, and exits 0 when none is inside, 1 when one is. With
--expect-inside it checks that the check bites: exit 0 when at least one particle IS inside (run
it with --set obstacles=false, the effect off: the liquid then flows through the shapes), 1 when
none is. Exit 2 when the program fails, the dump is not what it should be, the scene has no
[[obstacle]] or one this script cannot evaluate.

Nothing here comes from the course's code but the program being checked: the .npy reader is
tests/support/npy_reader.py (written from the format's description), the distances are above.
"""
import argparse
import math
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "support"))
from npy_reader import BadDump, load_npy, run_and_dump  # noqa: E402  (the shared reader, tests/support/)

try:
    import tomllib
except ImportError:  # Python < 3.11
    tomllib = None


class BadScene(Exception):
    pass


# ---- each shape's signed distance, in its own frame ----------------------------------------------

def circle(px, py, r):
    return math.hypot(px, py) - r


def box(px, py, hx, hy):
    qx, qy = abs(px) - hx, abs(py) - hy
    outside = math.hypot(max(qx, 0.0), max(qy, 0.0))
    return outside + min(max(qx, qy), 0.0)


def capsule(px, py, length, r):
    half = length / 2
    sx = min(max(px, -half), half)  # the nearest point of the segment along its axis
    return math.hypot(px - sx, py) - r


def point_segment(px, py, ax, ay, bx, by):
    ex, ey = bx - ax, by - ay
    s = ((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey)
    s = min(max(s, 0.0), 1.0)
    return math.hypot(px - (ax + s * ex), py - (ay + s * ey))


def terrain(px, py, heights):
    m = len(heights)
    xs = [k / (m - 1) for k in range(m)]
    distance = min(point_segment(px, py, xs[k], heights[k], xs[k + 1], heights[k + 1]) for k in range(m - 1))
    # Below the polyline (the solid) where y is under its height at x (x clamped to [0, 1]).
    x = min(max(px, 0.0), 1.0)
    k = min(int(x * (m - 1)), m - 2)
    s = x * (m - 1) - k
    ground = heights[k] + s * (heights[k + 1] - heights[k])
    return -distance if py < ground else distance


def metaballs(px, py, balls, threshold):
    """(T - f) / |grad f|: its sign is exact (inside where f >= T), its size a first-order
    estimate of the distance near the surface."""
    f, gx, gy = 0.0, 0.0, 0.0
    for bx, by, r in balls:
        ex, ey = px - bx, py - by
        d2 = ex * ex + ey * ey
        if d2 == 0:
            return -math.inf  # at a ball's centre: f is infinite
        f += r * r / d2
        gx -= 2 * r * r * ex / (d2 * d2)
        gy -= 2 * r * r * ey / (d2 * d2)
    g = math.hypot(gx, gy)
    return (threshold - f) / g if g > 0 else (threshold - f)


# ---- the scene's shapes at time t ----------------------------------------------------------------

def position(shape, t):
    """Where the shape's reference point is at time t (its path; no drag headless)."""
    x, y = shape.get("x", 0.5), shape.get("y", 0.5)
    path, period = shape.get("path", "none"), shape.get("period", 1.0)
    if path == "linear":
        tx, ty = shape.get("travel", [0.0, 0.0])
        s = (t / period) % 1.0
        w = 2 * s if s < 0.5 else 2 - 2 * s  # 0 -> 1 at half the period -> 0
        return x + w * tx, y + w * ty
    if path == "circular":
        r = shape.get("path_radius", 0.0)
        a = 2 * math.pi * t / period
        return x + r * math.cos(a), y + r * math.sin(a)
    if path != "none":
        raise BadScene(f"unknown path {path!r}")
    return x, y


def shape_phi(shape, px, py, t):
    kind = shape.get("kind")
    if kind == "terrain":  # it has no position of its own: a path moves it by its offset
        ox, oy = position(shape, t)
        return terrain(px - (ox - shape.get("x", 0.5)), py - (oy - shape.get("y", 0.5)), shape["heights"])
    if kind == "mask":
        raise BadScene("a mask obstacle (a PNG) is not evaluated by this check")
    cx, cy = position(shape, t)
    a = math.radians(shape.get("angle", 0.0))
    # Into the shape's frame: translate, then rotate by -angle.
    qx = math.cos(a) * (px - cx) + math.sin(a) * (py - cy)
    qy = -math.sin(a) * (px - cx) + math.cos(a) * (py - cy)
    if kind == "circle":
        return circle(qx, qy, shape.get("radius", 0.05))
    if kind == "box":
        return box(qx, qy, shape.get("half_width", 0.05), shape.get("half_height", 0.05))
    if kind == "capsule":
        return capsule(qx, qy, shape.get("length", 0.1), shape.get("radius", 0.05))
    if kind == "metaballs":
        return metaballs(px - cx, py - cy, shape.get("balls", []), shape.get("threshold", 1.0))
    raise BadScene(f"unknown obstacle kind {kind!r}")


def obstacles_phi(shapes, px, py, t):
    phi = math.inf
    for s in shapes:
        d = shape_phi(s, px, py, t)
        phi = max(phi, -d) if s.get("operation", "union") == "subtract" else min(phi, d)
    return phi


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--program", required=True, help="build/bin/ch07_obstacles")
    parser.add_argument("--scene", required=True, help="a liquid scene with [[obstacle]]s")
    parser.add_argument("--until", type=float, help="the time to run to, s")
    parser.add_argument("--steps", type=int, help="or the steps to run")
    parser.add_argument("--set", action="append", default=[], help="NAME=VALUE, passed on as --set")
    parser.add_argument("--expect-inside", action="store_true",
                        help="succeed only when some particle IS inside (proves the check bites)")
    parser.add_argument("--work", help="where the dump goes (default: a temporary folder)")
    args = parser.parse_args()

    if tomllib is None:
        print("no_particle_inside.py: needs Python 3.11 or later (tomllib) to read the scene", file=sys.stderr)
        return 2
    try:
        scene = tomllib.loads(Path(args.scene).read_text())
    except (OSError, tomllib.TOMLDecodeError) as e:
        print(f"no_particle_inside.py: {args.scene}: {e}", file=sys.stderr)
        return 2
    shapes = scene.get("obstacle", [])
    if not shapes:
        print(f"no_particle_inside.py: {args.scene} has no [[obstacle]]", file=sys.stderr)
        return 2

    work = Path(args.work) if args.work else Path(tempfile.mkdtemp(prefix="no_particle_inside_"))
    work.mkdir(parents=True, exist_ok=True)
    dump = work / "dump"
    command = [args.program, "--headless", "--scene", args.scene]
    command += ["--until", repr(args.until)] if args.until is not None else ["--steps", str(args.steps or 100)]
    for s in args.set:
        command += ["--set", s]
    try:
        meta = run_and_dump(command, dump)
        t, dx = float(meta["t"]), float(meta["dx"])
        shape, xy = load_npy(dump / "particles_x.npy")
        if len(shape) != 2 or shape[1] != 2 or shape[0] == 0:
            raise BadDump(f"particles_x.npy has shape {shape}, expected [N, 2] with N > 0")
        phis = [obstacles_phi(shapes, xy[2 * p], xy[2 * p + 1], t) for p in range(shape[0])]
    except (BadDump, BadScene, KeyError, TypeError, ValueError) as e:
        print(f"no_particle_inside.py: {e}", file=sys.stderr)
        return 2

    inside = [p for p, phi in enumerate(phis) if phi < 0]
    closest = min(phis)
    print(f"{Path(args.scene).name} at t = {t:.4f} s (step {meta.get('step')}), {' '.join('--set ' + s for s in args.set) or 'as the scene says'}: "
          f"{shape[0]} particles, {len(inside)} inside an obstacle; closest to a surface {closest / dx:+.3f} cells")
    for p in inside[:5]:
        print(f"  inside: particle {p} at ({xy[2 * p]:.5f}, {xy[2 * p + 1]:.5f}), phi = {phis[p] / dx:.3f} cells")
    if args.expect_inside:
        print("  expected some inside (the check bites)" + ("" if inside else ": NONE FOUND, FAIL"))
        return 0 if inside else 1
    return 0 if not inside else 1


if __name__ == "__main__":
    sys.exit(main())
