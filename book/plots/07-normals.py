#!/usr/bin/env python3
"""Chapter 07's normal, by finite differences and analytic, against a circle's exact normal:
book/plots/07-normals.gp reads it (plot '< python3 book/plots/07-normals.py SCENE DUMP...'),
and it prints CSV on stdout. Only the standard library.

    07-normals.py SCENE DUMP [DUMP ...]      n,mean_deg,max_deg,band_cells: one line a dump

SCENE is the scene the dumps were run from: its first [[obstacle]] must be a circle (x, y,
radius), standing still or at the start of its path (t = 0 in each dump, a --steps 0 run). DUMP
is a --dump folder: obstacle_sdf.npy and obstacle_grad_x.npy, obstacle_grad_y.npy, float32,
[y, x], cell centres at ((i + 0.5) dx, (j + 0.5) dx), dx = 1 / n. Over the band cells (0 <= phi
< dx, phi the circle's exact distance at the centre: the cells the boundary pass corrects), the
angle in degrees between the dumped gradient and the circle's exact normal (p - c) / |p - c|,
written out again here from the circle's definition (the program's own shapes are not used).
"""
import importlib.util
import math
import os
import sys
import tomllib

here = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("profile06", os.path.join(here, "06-profile.py"))
profile06 = importlib.util.module_from_spec(spec)
spec.loader.exec_module(profile06)  # chapter 06's .npy reader: read_npy(path) -> (shape, values)


def circle_of(scene):
    with open(scene, "rb") as f:
        shapes = tomllib.load(f).get("obstacle", [])
    if not shapes or shapes[0].get("kind") != "circle":
        sys.exit(f"07-normals.py: {scene}: the first [[obstacle]] must be a circle")
    c = shapes[0]
    x, y = c.get("x", 0.5), c.get("y", 0.5)
    if c.get("path") == "circular":  # its path starts at angle 0
        x += c["path_radius"]
    return x, y, c["radius"]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    cx, cy, r = circle_of(sys.argv[1])
    print("n,mean_deg,max_deg,band_cells")
    for dump in sys.argv[2:]:
        (ny, nx), _ = profile06.read_npy(os.path.join(dump, "obstacle_sdf.npy"))
        _, gx = profile06.read_npy(os.path.join(dump, "obstacle_grad_x.npy"))
        _, gy = profile06.read_npy(os.path.join(dump, "obstacle_grad_y.npy"))
        dx = 1.0 / nx
        angles = []
        for j in range(ny):
            for i in range(nx):
                px, py = (i + 0.5) * dx - cx, (j + 0.5) * dx - cy
                d = math.hypot(px, py)
                if not 0 <= d - r < dx:
                    continue
                g = (gx[j * nx + i], gy[j * nx + i])
                # atan2 of the cross and dot products: accurate for small angles, where acos is not
                angles.append(math.degrees(math.atan2(abs(g[0] * py - g[1] * px), g[0] * px + g[1] * py)))
        if not angles:
            sys.exit(f"07-normals.py: {dump}: no band cell round the circle ({cx}, {cy}, {r})")
        print(f"{nx},{sum(angles) / len(angles):.6g},{max(angles):.6g},{len(angles)}")


if __name__ == "__main__":
    main()
