#!/usr/bin/env python3
"""run_case.py's own count of chapter 08's particles inside its obstacles, checked on points
placed by hand: it must see a particle under the terrain's bumps, in the stone at its place on
its circular path at the dump's time, and nothing just outside either; and a scene whose
obstacles effect is off has none to count. Exit 0 when every check holds."""
import math
import sys
from array import array

import run_case as atlas

scene = {"effects": ["obstacles"],
         "terrain": {"base": 0.05, "bump": [{"x": 0.6, "z": 0.5, "height": 0.15, "width": 0.2}]},
         "stone": {"x": 0.5, "y": 0.6, "z": 0.5, "radius": 0.1, "path": "circular", "path_radius": 0.25, "period": 2.0}}
terrain, stone = atlas.obstacles_3d(scene, {})
t = 0.5  # a quarter turn: the stone's centre at (0.5, 0.6, 0.75)
checks = [
    ((0.6, 0.19, 0.5), True, "under the bump's top (0.2)"),
    ((0.6, 0.21, 0.5), False, "just above the bump's top"),
    ((0.1, 0.04, 0.1), True, "under the base, far from the bump"),
    ((0.1, 0.06, 0.1), False, "above the base"),
    ((0.5, 0.6, 0.75), True, "at the stone's centre a quarter turn on"),
    ((0.5, 0.6, 0.86), False, "just beyond the stone's radius"),
    ((0.75, 0.6, 0.5), False, "where the stone was at t = 0"),
]
failed = 0
for point, inside, what in checks:
    got = atlas.inside_3d(array("f", point), 1, terrain, stone, t) == 1
    if got != inside:
        failed += 1
        print(f"FAIL {point} ({what}): counted {'inside' if got else 'outside'}")
assert math.isclose(atlas.stone_speed(stone), 2 * math.pi * 0.25 / 2.0)
off = dict(scene, effects=["wall_density"])
if atlas.obstacles_3d(off, {}) != (None, None) or atlas.obstacles_3d(off, {"obstacles": True}) == (None, None):
    failed += 1
    print("FAIL the obstacles effect's switch is not followed")
print(f"{len(checks) + 1 - failed} of {len(checks) + 1} checks hold")
sys.exit(1 if failed else 0)
