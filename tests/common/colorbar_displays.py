#!/usr/bin/env python3
"""Every chapter's every display with --colorbar: it draws its bar, or it is refused before the
first step. The displays are the choices of the `display` or `show` parameter that each program's
--list-params prints, so a display added later is tried too; the runs below say which setup each
program is tried in (a small grid or scene) and which displays colour by no value.

    colorbar_displays.py BIN_DIR [--only PROGRAM]

A display that colours by a value must exit 0 and write a PNG taller than its picture, whose
added rows hold the bar: a row of many colours, and dark label pixels under it. One that does not
(a lit surface, a mesh) must exit 2 at once, before its first step (it is run with a step count
it could never finish in the time allowed), naming itself, and write no PNG.
"""
import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent.parent
sys.path.insert(0, str(ROOT / "book" / "tests"))
from png_rows import decode  # noqa: E402  the one PNG reader of the course's checks
SCALE = 4

# (program, the setup it is tried in, the resolution its pictures have in cells, the displays that
# colour by no value). ch03's fire and ch07's fluids need their effects or scenes.
RUNS = [
    ("ch00_hello_grid", ["--set", "resolution=32"], 32, set()),
    ("ch01_advection", ["--set", "resolution=32"], 32, set()),
    ("ch02_density_pressure", ["--set", "resolution=32"], 32, set()),
    ("ch03_one_pass_smoke", ["--set", "resolution=32", "--set", "smoke_resolution=32", "--set", "fire=true"], 32, {"look"}),
    ("ch04_splatting", ["--set", "resolution=32"], 32, set()),
    ("ch05_pic_flip_liquid", ["--scene", "chapters/05_pic_flip_liquid/scenes/dam_break_small.toml", "--set", "resolution=32"], 32,
     {"look", "surface"}),
    ("ch06_shallow_water", ["--scene", "chapters/06_shallow_water/scenes/waves_small.toml", "--set", "resolution=32"], 32,
     {"look", "mesh"}),
    ("ch07_obstacles", ["--set", "resolution=32", "--set", "smoke_resolution=32", "--set", "fire=true"], 32, {"look"}),
    ("ch07_obstacles", ["--scene", "chapters/07_obstacles/scenes/liquid_over_terrain_small.toml", "--set", "resolution=32"], 32,
     {"look", "surface"}),
]


def displays(program, setup):
    """The display parameter's name and choices, from --list-params."""
    out = subprocess.run([program, "--list-params", *setup], capture_output=True, text=True, cwd=ROOT, timeout=120).stdout
    for line in out.splitlines():
        for name in ("display", "show"):
            if line.startswith(name + " (choice)"):
                return name, line.split(" range ")[1].split()[0].split("|")
    return None, [None]


def check_bar(png, picture_height):
    width, height, rows = decode(png.read_bytes())
    if height <= picture_height:
        return f"{width} x {height}: no rows added under the {picture_height}-row picture"
    strip = rows[picture_height:]
    colours = max(len(set(row)) for row in strip)
    if colours < 8:
        return f"no row under the picture has the bar's colours (at most {colours} colours in a row)"
    # Two lines of text under the bar: its numbers, then the field's name and unit.
    inked = [any(max(pixel) < 60 for pixel in row) for row in strip]
    lines = sum(1 for y, ink in enumerate(inked) if ink and (y == 0 or not inked[y - 1]))
    if lines < 3:  # the bar's ticks, the numbers, the name
        return f"{lines} bands of dark pixels under the picture: expected the ticks, the numbers and the field's name"
    return ""


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("bin")
    parser.add_argument("--only")
    args = parser.parse_args()
    failures, tried = [], 0
    with tempfile.TemporaryDirectory() as scratch:
        for name, setup, cells, refused in RUNS:
            if args.only and name != args.only:
                continue
            program = str(Path(args.bin) / name)
            parameter, choices = displays(program, setup)
            for choice in choices:
                tried += 1
                png = Path(scratch) / f"{name}-{tried}.png"
                chosen = ["--set", f"{parameter}={choice}"] if parameter else []
                what = f"{name} {' '.join(setup + chosen)}"
                steps = "100000000" if choice in refused else "1"
                command = [program, "--headless", *setup, *chosen, "--steps", steps, "--scale", str(SCALE), "--colorbar", "--png", str(png)]
                limit = 30 if choice in refused else 120
                try:
                    r = subprocess.run(command, capture_output=True, text=True, cwd=ROOT, timeout=limit)
                except subprocess.TimeoutExpired:
                    failures.append(f"{what}: still running after {limit} s (a refusal must come before the first step)")
                    continue
                output = r.stdout + r.stderr
                if choice in refused:
                    if r.returncode != 2 or "--colorbar:" not in output or f"{parameter} = {choice}" not in output or png.exists():
                        failures.append(f"{what}: expected exit 2 naming '{parameter} = {choice}' and no PNG; got exit {r.returncode}: {output.strip()}")
                    else:
                        print(f"ok  {what}: refused ({output.strip().splitlines()[-1]})")
                    continue
                if r.returncode != 0 or not png.exists():
                    failures.append(f"{what}: expected exit 0 and a PNG with its bar; got exit {r.returncode}: {output.strip()}")
                    continue
                problem = check_bar(png, cells * SCALE)
                if problem:
                    failures.append(f"{what}: {problem}")
                else:
                    print(f"ok  {what}: bar drawn")
    for f in failures:
        print("FAIL " + f)
    print(f"{tried - len(failures)} of {tried} displays behaved")
    return 1 if failures or tried == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
