#!/usr/bin/env python3
"""The stability atlas: the hard cases of cases.toml, each run headless through its chapter's
program and held to the bounds the table states for it.

    run_case.py --bin BIN_DIR CASE_ID...        run those cases, print what each reached
    run_case.py --program PROGRAM CASE_ID       the same, with the case's program named (ctest)
    run_case.py --bin BIN_DIR --all [--csv FILE] [--jobs N]
                                                every case; --csv writes the atlas's table
    run_case.py --bin BIN_DIR --picture NN --png FILE
                                                the chapter's pictured blow-up, its last frame
    run_case.py --list                          "ID PROGRAM" per case (CMake's test list)

A case runs its program with its scene (a file under chapters/, or `scene_text` written to a
scratch folder), its `set` values and its steps, with --stats and --dump, and must stay finite at
every step (exit 0, no "went non-finite", a nan_count of 0 in every row); then each of its `bounds` is checked against the figure the run reached:
  max_speed      the largest max|u| of any step
  density        [lo, hi] the range of the chapter's density over the run: density_min and
                 density_max where the stats have them, the field's min and max in chapters 00
                 and 01, the water height h_max in chapter 06 (lo is then 0), the splatted
                 density of the final state (its --dump) in the particle chapters
  mass_drift     the largest |mass_drift| of any step
  outside        particles outside the box [0, 1]^2 ([0, 1]^3 in chapter 08, whose dumps are
                 [N, 3]): in the final --dump, and particles minus particles_in_domain at any
                 step where the stats have both
  inside         particles inside an obstacle at any step (chapter 07's particles_inside,
                 chapter 08's particles_inside_obstacles) and, in chapter 08, in the final --dump
                 by this checker's own count: a particle below the terrain's height h(x, z) or
                 within the stone's radius of its centre at the dump's time, both computed here
                 from the scene's [terrain] and [stone] (not from the solver's signed distances)
  obstacle_cells_per_step
                 the most cells a moving obstacle went in one step (obstacle_speed dt / dx; in
                 chapter 08 the stone's speed on its circular path, 2 pi path_radius / period,
                 from the scene)
  columns        {COLUMN = [lo, hi]}: any other stats column, its min and max over the run
A case's `naive` is the setting the chapter's safeguard stands against: the same run with its
`set` values on top, which must go non-finite (expect = "nonfinite", by step `by_step` at the
latest; the program exits 3 naming the step) or break the case's bound on one figure
(expect = "exceeds", figure = NAME, a bound or a column of `columns`; the first step it did is
reported); where the chapter's
other safeguards hold the naive setting within that bound anyway, the table says so with
expect = "holds" (checked too, so the atlas notices the day it stops holding). Exit 0 when
every case kept its bounds and every naive setting behaved as stated, 1 otherwise.
"""
import argparse
import ast
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import tomllib
from array import array
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
PROGRAMS = {
    "00": "ch00_hello_grid", "01": "ch01_advection", "02": "ch02_density_pressure", "03": "ch03_one_pass_smoke",
    "04": "ch04_splatting", "05": "ch05_pic_flip_liquid", "06": "ch06_shallow_water", "07": "ch07_obstacles",
    "08": "ch08_going_3d", "09": "ch09_measuring",
}
BOUND_KEYS = ("max_speed", "density", "mass_drift", "outside", "inside", "obstacle_cells_per_step", "columns")
NONFINITE = re.compile(r"step (\d+): the run went non-finite")


class TableError(Exception):
    pass


def load_table(path):
    with open(path, "rb") as f:
        table = tomllib.load(f)
    cases = table.get("case", [])
    seen = set()
    for c in cases:
        where = f"{path}: case {c.get('id', '?')}"
        for key in ("id", "chapter", "title", "steps", "bounds"):
            if key not in c:
                raise TableError(f"{where}: no '{key}'")
        if c["id"] in seen:
            raise TableError(f"{where}: the id is used twice")
        seen.add(c["id"])
        if c["chapter"] not in PROGRAMS:
            raise TableError(f"{where}: chapter must be one of {', '.join(PROGRAMS)}")
        if "scene" in c and "scene_text" in c:
            raise TableError(f"{where}: a scene file or a scene_text, not both")
        for key in c["bounds"]:
            if key not in BOUND_KEYS:
                raise TableError(f"{where}: unknown bound '{key}' (bounds are {', '.join(BOUND_KEYS)})")
        naive = c.get("naive")
        if naive is not None:
            if naive.get("expect") not in ("nonfinite", "exceeds", "holds"):
                raise TableError(f"{where}: naive.expect must be 'nonfinite', 'exceeds' or 'holds'")
            if naive["expect"] != "nonfinite" and naive.get("figure") not in c["bounds"] and \
                    naive.get("figure") not in c["bounds"].get("columns", {}):
                raise TableError(f"{where}: naive.figure must name one of the case's bounds (or a column of its columns)")
            if naive["expect"] == "nonfinite" and "by_step" not in naive:
                raise TableError(f"{where}: a naive setting that goes non-finite states by_step")
    return table


# ---- reading what a run wrote --------------------------------------------------------------------

def read_stats(path):
    """The stats CSV as a list of dicts of floats (comment lines skipped)."""
    if not path.exists():
        return []
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    rows = []
    for row in csv.DictReader(lines):
        rows.append({k: float(v) if v not in ("", None) else math.nan for k, v in row.items()})
    return rows


def read_npy(path):
    """A float32 .npy file: (shape, flat values)."""
    with open(path, "rb") as f:
        if f.read(6) != b"\x93NUMPY":
            raise ValueError(f"{path} is not a .npy file")
        major = f.read(2)[0]
        size = int.from_bytes(f.read(2 if major == 1 else 4), "little")
        header = ast.literal_eval(f.read(size).decode("latin1"))
        if header["descr"] != "<f4" or header["fortran_order"]:
            raise ValueError(f"{path}: expected little-endian float32 in C order, got {header}")
        values = array("f")
        values.frombytes(f.read())
    return tuple(header["shape"]), values


def column(rows, name):
    return [r[name] for r in rows if name in r]


def first_step_beyond(rows, name, lo, hi):
    for r in rows:
        v = r.get(name, math.nan)
        if not (lo <= v <= hi):
            return int(r["step"])
    return None


# ---- one run -------------------------------------------------------------------------------------

def command_of(case, program, scratch, extra_set=None, png=None):
    args = [str(program), "--headless", "--steps", str(case["steps"])]
    if "scene" in case:
        args += ["--scene", str(ROOT / "chapters" / case["scene"])]
    elif "scene_text" in case:
        scene = scratch / "scene.toml"
        scene.write_text(case["scene_text"])
        args += ["--scene", str(scene)]
    values = dict(case.get("set", {}))
    values.update(extra_set or {})
    for k, v in values.items():
        args += ["--set", f"{k}={str(v).lower() if isinstance(v, bool) else v}"]
    args += ["--stats", str(scratch / "stats.csv"), "--dump", str(scratch / "dump")]
    if png:
        args += ["--png", str(png), "--scale", "4"]
    return args


def shown(args):
    out = []
    for a in args:
        a = str(a)
        if a.startswith(str(ROOT) + "/"):
            a = a[len(str(ROOT)) + 1:]
        out.append(a)
    out[0] = Path(out[0]).name
    return " ".join(out)


def run(args, timeout=300):
    r = subprocess.run(args, capture_output=True, text=True, timeout=timeout)
    return r.returncode, r.stdout + r.stderr


def scene_table(case):
    """The case's scene as a TOML table (empty without one)."""
    if "scene" in case:
        with open(ROOT / "chapters" / case["scene"], "rb") as f:
            return tomllib.load(f)
    if "scene_text" in case:
        return tomllib.loads(case["scene_text"])
    return {}


# Chapter 08's obstacles, read from the scene here with the defaults its reader documents
# (chapters/08_going_3d/obstacles_3d_cpu.h): the terrain's height map and the stone's centre on its
# path, so that the checker's count of particles inside them does not rest on the solver's own
# signed distances. A particle counts as inside when it is past the surface by more than SLACK
# domain units: the solver puts a particle it pushes out a twentieth of a cell outside, and float
# rounding of a shape's distance is far below that.
SLACK = 1e-5


def obstacles_3d(scene, values):
    """(terrain, stone): the terrain's base and bumps, the stone's centre, radius and path; None
    for a shape the scene does not have, or both when the obstacles effect is off (it is unless
    the scene's effects name it; a case's set may switch it)."""
    running = "obstacles" in scene.get("effects", [])
    running = str(values.get("obstacles", running)).lower() == "true"
    if not running:
        return None, None
    terrain = stone = None
    if "terrain" in scene:
        t = scene["terrain"]
        bumps = [(b.get("x", 0.5), b.get("z", 0.5), b.get("height", 0.1), b.get("width", 0.15)) for b in t.get("bump", [])]
        terrain = (t.get("base", 0.05), bumps)
    if "stone" in scene:
        st = scene["stone"]
        stone = {"x": st.get("x", 0.5), "y": st.get("y", 0.5), "z": st.get("z", 0.5), "radius": st.get("radius", 0.1),
                 "circular": st.get("path", "none") == "circular", "path_radius": st.get("path_radius", 0.2),
                 "period": st.get("period", 4.0)}
    return terrain, stone


def terrain_height(terrain, x, z):
    base, bumps = terrain
    return base + sum(h * math.exp(-((x - bx) ** 2 + (z - bz) ** 2) / (w * w)) for bx, bz, h, w in bumps)


def stone_centre(stone, t):
    x, y, z = stone["x"], stone["y"], stone["z"]
    if stone["circular"]:
        a = 2 * math.pi * t / stone["period"]
        x, z = x + stone["path_radius"] * math.cos(a), z + stone["path_radius"] * math.sin(a)
    return x, y, z


def stone_speed(stone):
    return 2 * math.pi * stone["path_radius"] / stone["period"] if stone and stone["circular"] else 0.0


def inside_3d(positions, count, terrain, stone, t):
    """How many of the dump's particles lie under the terrain or in the stone at time t."""
    centre = stone_centre(stone, t) if stone else None
    inside = 0
    for p in range(count):
        x, y, z = positions[3 * p], positions[3 * p + 1], positions[3 * p + 2]
        under = terrain is not None and y < terrain_height(terrain, x, z) - SLACK
        within = centre is not None and math.dist((x, y, z), centre) < stone["radius"] - SLACK
        inside += under or within
    return inside


def figures_of(case, scratch):
    """What a run reached, from its stats and its dump."""
    rows = read_stats(scratch / "stats.csv")
    fig = {"steps": int(rows[-1]["step"]) if rows else 0}
    speeds = [v for v in column(rows, "max_speed")]
    fig["max_speed"] = max(speeds) if speeds else math.nan
    drifts = column(rows, "mass_drift")
    fig["mass_drift"] = max(abs(v) for v in drifts) if drifts else math.nan
    dump = scratch / "dump"
    if rows and "density_min" in rows[0]:
        fig["density"] = (min(column(rows, "density_min")), max(column(rows, "density_max")))
    elif rows and "min" in rows[0] and "max" in rows[0]:
        fig["density"] = (min(column(rows, "min")), max(column(rows, "max")))
    elif rows and "h_max" in rows[0]:
        fig["density"] = (0.0, max(column(rows, "h_max")))
    elif (dump / "density.npy").exists():
        _, d = read_npy(dump / "density.npy")
        fig["density"] = (min(d), max(d)) if len(d) else (math.nan, math.nan)
    three_d = case["chapter"] == "08"
    terrain, stone = obstacles_3d(scene_table(case), case.get("set", {})) if three_d else (None, None)
    fields = json.loads((dump / "fields.json").read_text()) if (dump / "fields.json").exists() else {}
    outside = 0
    if rows and "particles" in rows[0] and "particles_in_domain" in rows[0]:
        outside = int(max(r["particles"] - r["particles_in_domain"] for r in rows))
    inside_dump = None
    if (dump / "particles_x.npy").exists():
        shape, x = read_npy(dump / "particles_x.npy")
        dims = shape[1] if len(shape) == 2 else 2
        count = sum(1 for p in range(shape[0]) if not all(0 <= x[dims * p + a] <= 1 for a in range(dims)))
        outside = max(outside, count)
        fig["particles"] = shape[0]
        if three_d and dims == 3 and (terrain or stone):
            inside_dump = inside_3d(x, shape[0], terrain, stone, fields.get("t", 0.0))
    fig["outside"] = outside
    inside = column(rows, "particles_inside") or column(rows, "particles_inside_obstacles")
    counts = ([max(inside)] if inside else []) + ([inside_dump] if inside_dump is not None else [])
    fig["inside"] = int(max(counts)) if counts else math.nan
    if rows and "obstacle_speed" in rows[0] and "dx" in fields:
        fig["obstacle_cells_per_step"] = max(r["obstacle_speed"] * r["dt"] for r in rows) / fields["dx"]
    elif rows and stone and "dx" in fields:
        fig["obstacle_cells_per_step"] = stone_speed(stone) * max(r["dt"] for r in rows) / fields["dx"]
    fig["rows"] = rows
    return fig


def fmt(v):
    if isinstance(v, tuple):
        return "[" + ", ".join(fmt(x) for x in v) + "]"
    if isinstance(v, float):
        return "nan" if math.isnan(v) else f"{v:.4g}"
    return str(v)


def check_bounds(case, fig):
    """The broken bounds (messages) and the lines of figures reached, one per bound."""
    broken, lines = [], []
    for key, bound in case["bounds"].items():
        if key == "columns":
            for name, (lo, hi) in bound.items():
                vals = column(fig["rows"], name)
                if not vals:
                    broken.append(f"the stats have no column '{name}'")
                    continue
                got = (min(vals), max(vals))
                fig[name] = got
                ok = lo <= got[0] and got[1] <= hi
                lines.append(f"  {name}: {fmt(got)} within [{lo}, {hi}]" + ("" if ok else "  BROKEN"))
                if not ok:
                    broken.append(f"{name} reached {fmt(got)}, beyond [{lo}, {hi}]")
            continue
        got = fig.get(key, math.nan)
        if key == "density":
            lo, hi = bound
            ok = isinstance(got, tuple) and lo <= got[0] and got[1] <= hi
            text = f"[{lo}, {hi}]"
        else:
            ok = isinstance(got, (int, float)) and not math.isnan(got) and got <= bound
            text = f"<= {bound}"
        lines.append(f"  {key}: {fmt(got)} (bound {text})" + ("" if ok else "  BROKEN"))
        if not ok:
            broken.append(f"{key} reached {fmt(got)}, bound {text}")
    return broken, lines


def run_case(case, program, keep_png=None):
    """Runs a case and its naive setting; returns (ok, report lines, csv row)."""
    scratch = Path(tempfile.mkdtemp(prefix=f"atlas-{case['id']}-"))
    report, problems = [], []
    row = {"case": case["id"], "chapter": case["chapter"], "title": case["title"], "why": case.get("why", "")}
    try:
        args = command_of(case, program, scratch)
        status, output = run(args)
        report.append(f"{case['id']}: {case['title']}")
        report.append(f"  command: {shown(args)}")
        blown = NONFINITE.search(output)
        if status != 0 or blown:
            problems.append(f"the run failed (exit {status})" + (f": it went non-finite at step {blown.group(1)}" if blown else ""))
            report.append("\n".join("  | " + line for line in output.strip().splitlines()[-15:]))
        fig = figures_of(case, scratch)
        nans = [r["nan_count"] for r in fig["rows"] if "nan_count" in r and not (r["nan_count"] == 0)]
        if nans and not problems:
            problems.append(f"the stats count non-finite values at {len(nans)} steps (nan_count)")
        if fig["steps"] != case["steps"] and not problems:
            problems.append(f"it ran {fig['steps']} steps, not {case['steps']}")
        broken, lines = check_bounds(case, fig)
        problems += broken
        report += lines
        row.update(setting=setting_of(case), steps=fig["steps"], bounds=bounds_text(case), reached=reached_text(case, fig))
        naive = case.get("naive")
        row["naive"], row["naive_result"] = "", ""
        if naive:
            shutil.rmtree(scratch / "dump", ignore_errors=True)
            (scratch / "stats.csv").unlink(missing_ok=True)
            # The picture only when one is asked for (--picture): a 3D chapter's picture is a ray
            # cast, dear on a machine without a GPU; picture_set sizes it (those values only then).
            extra = dict(naive["set"], **(naive.get("picture_set", {}) if keep_png else {}))
            nargs = command_of(case, program, scratch, extra, png=keep_png)
            nstatus, noutput = run(nargs)
            report.append(f"  naive: {shown(nargs)}")
            row["naive"] = " ".join(f"{k}={v}" for k, v in naive["set"].items())
            if naive["expect"] == "nonfinite":
                m = NONFINITE.search(noutput)
                if nstatus != 3 or not m:
                    problems.append(f"the naive setting did not go non-finite (exit {nstatus}, expected 3)")
                    report.append("\n".join("  | " + line for line in noutput.strip().splitlines()[-8:]))
                    row["naive_result"] = "stayed finite"
                else:
                    step = int(m.group(1))
                    report.append(f"  naive: non-finite at step {step} (expected by step {naive['by_step']})")
                    row["naive_result"] = f"non-finite at step {step}"
                    if step > naive["by_step"]:
                        problems.append(f"the naive setting went non-finite at step {step}, later than {naive['by_step']}")
            else:
                figure = naive["figure"]
                rows = read_stats(scratch / "stats.csv")
                nfig = figures_of(case, scratch)
                if figure in case["bounds"]:
                    bound = case["bounds"][figure]
                    broke = bool(check_bounds({"bounds": {figure: bound}}, nfig)[0])
                    inside = next((n for n in ("particles_inside", "particles_inside_obstacles") if rows and n in rows[0]), None)
                    name = {"max_speed": "max_speed", "inside": inside}.get(figure)
                    step = first_step_beyond(rows, name, -math.inf, bound) if name else None
                else:  # a column of the case's columns
                    lo, hi = case["bounds"]["columns"][figure]
                    broke = bool(check_bounds({"bounds": {"columns": {figure: (lo, hi)}}}, nfig)[0])
                    step = first_step_beyond(rows, figure, lo, hi)
                m = NONFINITE.search(noutput)
                if m:
                    row["naive_result"] = f"non-finite at step {m.group(1)}"
                    broke = True
                elif step is not None:
                    row["naive_result"] = f"{figure} beyond its bound from step {step} (reached {fmt(nfig.get(figure, math.nan))})"
                else:
                    row["naive_result"] = f"{figure} reached {fmt(nfig.get(figure, math.nan))}" + ("" if broke else ", within its bound")
                report.append(f"  naive: {row['naive_result']}")
                if naive["expect"] == "exceeds" and not broke:
                    problems.append(f"the naive setting kept {figure} within its bound")
                if naive["expect"] == "holds" and broke:
                    problems.append(f"the naive setting, stated to hold, broke the bound on {figure}")
        row["ok"] = "yes" if not problems else "no"
        for p in problems:
            report.append(f"  FAIL: {p}")
        report.append("  ok" if not problems else "  FAILED")
        return not problems, report, row
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def setting_of(case):
    scene = case.get("scene", "inline scene" if "scene_text" in case else "default scene")
    scene = scene.split("/scenes/")[-1] if "/scenes/" in scene else scene
    values = " ".join(f"{k}={str(v).lower() if isinstance(v, bool) else v}" for k, v in case.get("set", {}).items())
    return f"{scene} {values}".strip()


def bounds_text(case):
    parts = []
    for key, bound in case["bounds"].items():
        if key == "columns":
            parts += [f"{n} in [{lo}, {hi}]" for n, (lo, hi) in bound.items()]
        elif key == "density":
            parts.append(f"density in [{bound[0]}, {bound[1]}]")
        else:
            parts.append(f"{key} <= {bound}")
    return "finite; " + "; ".join(parts)


def reached_text(case, fig):
    parts = []
    for key, bound in case["bounds"].items():
        if key == "columns":
            parts += [f"{n} {fmt(fig.get(n, math.nan))}" for n in bound]
        else:
            parts.append(f"{key} {fmt(fig.get(key, math.nan))}")
    return "; ".join(parts)


# ---- the command line ----------------------------------------------------------------------------

def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("ids", nargs="*")
    parser.add_argument("--bin", help="the folder of the chapter programs (build/bin)")
    parser.add_argument("--program", help="the case's program itself (one case)")
    parser.add_argument("--cases", default=str(HERE / "cases.toml"))
    parser.add_argument("--all", action="store_true")
    parser.add_argument("--list", action="store_true")
    parser.add_argument("--csv")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--picture", metavar="NN")
    parser.add_argument("--png")
    a = parser.parse_args()
    try:
        table = load_table(a.cases)
    except (TableError, tomllib.TOMLDecodeError) as e:
        print(f"stability: {e}", file=sys.stderr)
        return 2
    cases = {c["id"]: c for c in table["case"]}
    if a.list:
        for c in table["case"]:
            print(c["id"], PROGRAMS[c["chapter"]])
        return 0

    def program_for(case):
        if a.program:
            if Path(a.program).name != PROGRAMS[case["chapter"]]:
                raise TableError(f"case {case['id']} runs {PROGRAMS[case['chapter']]}, not {a.program}")
            return Path(a.program)
        if not a.bin:
            raise TableError("name the programs' folder (--bin build/bin) or the program (--program)")
        return Path(a.bin) / PROGRAMS[case["chapter"]]

    try:
        if a.picture:
            pictured = [c for c in table["case"] if c["chapter"] == a.picture and c.get("naive", {}).get("picture")]
            if len(pictured) != 1 or not a.png:
                raise TableError(f"--picture {a.picture} needs --png and one case of chapter {a.picture} with naive.picture = true")
            ok, report, _ = run_case(pictured[0], program_for(pictured[0]), keep_png=Path(a.png).resolve())
            print("\n".join(report))
            return 0 if ok and Path(a.png).exists() else 1
        chosen = table["case"] if a.all else []
        for i in a.ids:
            if i not in cases:
                raise TableError(f"no case '{i}' in {a.cases}")
            chosen.append(cases[i])
        if not chosen:
            parser.error("name a case (or --all, --list, --picture)")
        jobs = [(c, program_for(c)) for c in chosen]
    except TableError as e:
        print(f"stability: {e}", file=sys.stderr)
        return 2
    with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        results = list(pool.map(lambda job: run_case(*job), jobs))
    for _, report, _ in results:
        print("\n".join(report))
    failed = [row["case"] for ok, _, row in results if not ok]
    if a.csv:
        fields = ["case", "chapter", "title", "setting", "steps", "bounds", "why", "reached", "naive", "naive_result", "ok"]
        tmp = Path(a.csv + ".tmp")
        tmp.parent.mkdir(parents=True, exist_ok=True)
        with open(tmp, "w", newline="") as f:
            f.write(f"# {len(results)} cases of tests/stability/cases.toml, {len(results) - len(failed)} within their bounds\n")
            w = csv.DictWriter(f, fieldnames=fields, lineterminator="\n")
            w.writeheader()
            for _, _, row in results:
                w.writerow(row)
        os.replace(tmp, a.csv)
        unexpressed = table.get("not_expressible", [])
        if unexpressed:
            other = Path(a.csv).with_name(Path(a.csv).stem + "-not-expressible.csv")
            with open(other, "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=["case", "chapters", "why"], lineterminator="\n")
                w.writeheader()
                for u in unexpressed:
                    w.writerow({"case": u["case"], "chapters": u["chapters"], "why": u["why"]})
    if failed:
        print(f"stability: {len(failed)} of {len(results)} cases failed: {', '.join(failed)}", file=sys.stderr)
        return 1
    print(f"stability: {len(results)} cases within their bounds")
    return 0


if __name__ == "__main__":
    sys.exit(main())
