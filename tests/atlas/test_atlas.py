#!/usr/bin/env python3
"""The atlas' tests (ctest label atlas; tests/atlas/CMakeLists.txt says what each is).

    test_atlas.py quick --bin BUILD/bin [--needs PROGRAM...] [--book-raw DIR]
                                                  the quick atlas, run (or gathered again) and read back
    test_atlas.py units                           the Pareto front and the cost alone

The tool is tools/atlas of $SF_ROOT when that is set (tools/mutants points it at its mutated
copy), else of this source tree. What a check expects is written here, not taken from the tool:
the cases and methods, the brute-force front, the cost recomputed from the benchmarks' rows.

--book-raw DIR: the benchmarks' own rows of the quick atlas the book build ran (its
data/atlas-raw/, for reference/atlas.md). When they are there, newer than every program --needs
names and than the shaders and scenes those read, and the sources are this tree (no SF_ROOT
pointing elsewhere, as tools/mutants does), the tool gathers them again (--from) instead of
running the benchmarks a second time; every check below is the same either way.
"""

import argparse
import csv
import importlib.machinery
import importlib.util
import math
import os
import random
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = Path(os.environ.get("SF_ROOT") or HERE.parent.parent)
TOOL = ROOT / "tools" / "atlas"
FIXTURE_09 = HERE / "bench09-fixture.csv"

COLUMNS = ["chapter", "case", "method", "setting", "cost_s_per_sim_s", "error", "machine"]
# Every case and method the atlas must have, by chapter (chapter 09's from the fixture).
EXPECTED = {
    ("01", "zalesak"): {"semi-lagrangian", "maccormack", "maccormack-unlimited", "bfecc"},
    ("02", "taylor-green"): {"semi-lagrangian", "maccormack"},
    ("03", "taylor-green"): {"one-pass", "one-pass-cubic", "split"},
    ("05", "dam-break"): {"resolution", "radius", "particles_per_cell", "k"},
    ("06", "ritter"): {"particles", "particles-4-a-cell", "eulerian"},
    ("09", "dam-break"): {"wcsph", "fluidcs11", "flip-65k (bench 09)"},
}
# Left out of the quick atlas, and said so in its '#' lines.
SKIPPED_IN_QUICK = [("07", "cylinder")]
# Where theory says the error falls as the grid is refined: a consistent scheme on a smooth or
# fixed problem converges (Zalesak's disk; the vortex, whose numerical viscosity goes as a power of
# dx; Ritter's solution, each solver of the shallow-water equations). The dam break is not among
# them: its front's distance from the experiment is set by the weak compressibility (k) and the
# splat as much as by the grid, and a finer grid at the same k need not come closer.
MONOTONE = [("01", "zalesak"), ("02", "taylor-green"), ("03", "taylor-green"), ("06", "ritter")]

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def load_tool():
    loader = importlib.machinery.SourceFileLoader("atlas_tool", str(TOOL))
    spec = importlib.util.spec_from_loader("atlas_tool", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def read(path):
    comments, lines = [], []
    for line in open(path, newline=""):
        (comments if line.startswith("#") else lines).append(line)
    reader = csv.reader(lines)
    header = next(reader)
    return [c[1:].strip() for c in comments], header, [dict(zip(header, r)) for r in reader]


def dominates(a, b):
    return a[0] <= b[0] and a[1] <= b[1] and (a[0] < b[0] or a[1] < b[1])


def brute_front(points):
    """The indices of the points no other point dominates (every pair compared)."""
    return {i for i, p in enumerate(points) if not any(dominates(q, p) for j, q in enumerate(points) if j != i)}


def plot_of(chapter, case):
    return ("05" if chapter == "09" else chapter) + "-" + case


# ------------------------------------------------------------------------------------- quick

def newest_input(programs):
    """The latest time stamp of what the quick atlas' rows depend on: the benchmarks, and the
    shaders and scenes they read at run time."""
    paths = [Path(p) for p in programs]
    for folder in ("shaders", "chapters"):
        paths += [f for f in (ROOT / folder).rglob("*") if f.is_file() and (folder == "shaders" or "scenes" in f.parts)]
    return max(p.stat().st_mtime for p in paths)


def reusable_book_rows(args):
    """The book build's folder of benchmark rows when they can stand for a run of this build, else
    None (and why, printed)."""
    if not args.book_raw:
        return None
    raw = args.book_raw
    found = sorted(raw.glob("*-atlas.csv")) if raw.is_dir() else []
    if not found:
        print(f"atlas.quick: no book rows in {raw}: running the quick atlas")
        return None
    if os.environ.get("SF_ROOT") and Path(os.environ["SF_ROOT"]).resolve() != HERE.parent.parent:
        print(f"atlas.quick: SF_ROOT={os.environ['SF_ROOT']} is not the tree the book was built from: running the quick atlas")
        return None
    if not args.needs:
        print("atlas.quick: --book-raw without --needs (the benchmarks to compare with): running the quick atlas")
        return None
    if min(f.stat().st_mtime for f in found) <= newest_input(args.needs):
        print(f"atlas.quick: the book's rows in {raw} are older than a benchmark, shader or scene: running the quick atlas")
        return None
    print(f"atlas.quick: gathering the book build's rows in {raw} again (tools/atlas --from)")
    return raw


def quick(args):
    with tempfile.TemporaryDirectory(prefix="atlas-test-") as tmp:
        out = Path(tmp) / "atlas"
        book_rows = reusable_book_rows(args)
        reuse = ["--from", str(book_rows)] if book_rows else []
        run = subprocess.run([sys.executable, str(TOOL), "--quick", "--bin", str(args.bin), "--out", str(out),
                              "--wcsph", str(FIXTURE_09)] + reuse, capture_output=True, text=True)
        print(run.stdout[-4000:])
        if not check(run.returncode == 0, f"tools/atlas --quick exited {run.returncode}:\n{run.stderr[-3000:]}"):
            return
        comments, header, rows = read(out / "atlas.csv")
        check(header == COLUMNS, f"atlas.csv's header is {header}, expected {COLUMNS}")

        # Every case and method, and the quick atlas' skips said with their reason.
        for (chapter, case), methods in EXPECTED.items():
            there = {r["method"] for r in rows if (r["chapter"], r["case"]) == (chapter, case)}
            check(methods <= there, f"chapter {chapter} {case}: methods {sorted(methods - there)} missing (has {sorted(there)})")
        for chapter, case in SKIPPED_IN_QUICK:
            said = [c for c in comments if c.startswith(f"skipped chapter {chapter} {case}: ") and len(c) > 30]
            check(said, f"the quick atlas does not say why chapter {chapter}'s {case} is left out (its '#' lines: {comments})")
            check(not any((r["chapter"], r["case"]) == (chapter, case) for r in rows), f"chapter {chapter} {case}: rows in the quick atlas")

        # Each row's cost and error finite and positive, its machine named.
        for r in rows:
            where = f"{r['chapter']} {r['case']} {r['method']} {r['setting']}"
            for column in ("cost_s_per_sim_s", "error"):
                v = float(r[column])
                check(math.isfinite(v) and v > 0, f"{where}: {column} = {r[column]}, expected finite and > 0")
            check(" on " in r["machine"] and len(r["machine"]) > 10, f"{where}: machine '{r['machine']}' names no renderer and CPU")

        # The cost: the benchmark's wall seconds over its simulated seconds, row by row.
        raw = {}
        for f in sorted((book_rows or out / "atlas-raw").glob("*-atlas.csv")):
            bench_comments, _, bench_rows = read(f)
            renderer = next((c[len("renderer "):] for c in bench_comments if c.startswith("renderer ")), None)
            check(renderer, f"{f.name} names no renderer")
            for b in bench_rows:
                raw[(f.name[:2], b["case"], b["method"], b["setting"])] = (float(b["wall_s"]) / float(b["simulated_s"]), renderer)
                check(int(b["steps"]) > 0 and float(b["simulated_s"]) > 0, f"{f.name} {b['method']} {b['setting']}: no steps timed")
        for r in rows:
            if r["chapter"] == "09":
                continue
            key = (r["chapter"], r["case"], r["method"], r["setting"])
            if not check(key in raw, f"{key}: no benchmark row"):
                continue
            cost, renderer = raw[key]
            check(math.isclose(float(r["cost_s_per_sim_s"]), cost, rel_tol=2e-5),
                  f"{key}: cost {r['cost_s_per_sim_s']} s per simulated s, the benchmark's wall_s / simulated_s is {cost:.6g}")
            check(r["machine"].startswith(renderer), f"{key}: machine '{r['machine']}' does not start with the renderer '{renderer}'")
        # Chapter 09's rows as its bench wrote them: the cost as given, the error its front's size.
        _, _, fixture = read(FIXTURE_09)
        for f in fixture:
            mine = [r for r in rows if r["chapter"] == "09" and r["setting"] == f"particles={f['particles']}" and
                    float(r["cost_s_per_sim_s"]) == float(f["cost_s_per_sim_s"])]
            wanted = f["config"] in ("flip-65k", "wcsph-65k", "fluidcs11-65k")
            check(len(mine) == (1 if wanted else 0), f"bench 09's {f['config']}: {len(mine)} atlas rows")
            if wanted and mine:
                check(math.isclose(float(mine[0]["error"]), abs(float(f["front_error"])), rel_tol=1e-6),
                      f"bench 09's {f['config']}: error {mine[0]['error']}, its front_error {f['front_error']}")

        # The error falls as the resolution rises, method by method, where theory says so.
        for chapter, case in MONOTONE:
            for method in EXPECTED[(chapter, case)]:
                series = sorted((int(r["setting"].split("=")[1]), float(r["error"])) for r in rows
                                if (r["chapter"], r["case"], r["method"]) == (chapter, case, method))
                check(len(series) >= 3, f"chapter {chapter} {case} {method}: {len(series)} resolutions, expected 3 or more")
                for (n0, e0), (n1, e1) in zip(series, series[1:]):
                    check(e1 < e0, f"chapter {chapter} {case} {method}: error {e1:.4g} at {n1}^2, not below {e0:.4g} at {n0}^2")

        # The Pareto table: each plot's front, as a brute force finds it over the atlas' rows.
        _, pheader, prows = read(out / "atlas-pareto.csv")
        check(pheader == COLUMNS, f"atlas-pareto.csv's header is {pheader}")
        listed = set()
        for p in prows:
            for method in p["method"].split(" / "):  # a run two polylines share is listed once
                listed.add((p["chapter"], p["case"], method, p["setting"]))
        for plot in sorted({plot_of(r["chapter"], r["case"]) for r in rows}):
            members = [r for r in rows if plot_of(r["chapter"], r["case"]) == plot]
            points = [(float(r["cost_s_per_sim_s"]), float(r["error"])) for r in members]
            front = {(members[i]["chapter"], members[i]["case"], members[i]["method"], members[i]["setting"]) for i in brute_front(points)}
            mine = {k for k in listed if plot_of(k[0], k[1]) == plot}
            check(front == mine, f"plot {plot}: Pareto table {sorted(mine)}, brute force {sorted(front)}")

        # One plot per case, each naming the machine that ran it.
        for plot in sorted({plot_of(c, k) for (c, k) in EXPECTED}):
            svg = out / f"atlas-{plot}.svg"
            if check(svg.is_file() and "<svg" in svg.read_text(), f"no plot {svg.name}"):
                text = svg.read_text()
                machines = {r["machine"] for r in rows if plot_of(r["chapter"], r["case"]) == plot}
                for m in machines:  # its renderer and its CPU, each by the start of its name
                    renderer, _, cpu = m.partition(" on ")
                    check(renderer[:8] in text and cpu[:6] in text, f"{svg.name} does not name the machine '{m}'")
        print(f"atlas.quick: {len(rows)} rows, {len(prows)} Pareto-optimal, checked")


# ------------------------------------------------------------------------------------- units

def units(_args):
    tool = load_tool()
    rng = random.Random(25)
    # The front against the brute force: random clouds, and clouds with ties in cost, in error
    # and whole points repeated (one run on two polylines).
    for trial in range(300):
        n = rng.randint(1, 14)
        grid = trial % 3 == 0  # few distinct values: many ties
        rows = []
        for k in range(n):
            cost = rng.choice([1, 2, 3, 4]) if grid else 10 ** rng.uniform(-2, 2)
            error = rng.choice([0.1, 0.2, 0.3]) if grid else 10 ** rng.uniform(-3, 0)
            rows.append({"cost": cost, "error": error, "id": k})
        if trial % 5 == 0 and rows:
            rows.append(dict(rows[0], id=n))
        points = [(r["cost"], r["error"]) for r in rows]
        expected = brute_front(points)
        got = [r["id"] for r in tool.pareto(rows)]
        check(sorted(got) == sorted(expected), f"trial {trial}: pareto() gave {sorted(got)}, the brute force {sorted(expected)} of {points}")
        check(len(got) == len(set(got)), f"trial {trial}: pareto() lists a row twice: {got}")

    # The cost of a benchmark's row: wall seconds over simulated seconds, not over steps.
    with tempfile.TemporaryDirectory(prefix="atlas-units-") as tmp:
        path = Path(tmp) / "06-atlas.csv"
        path.write_text("# renderer made-up renderer\n"
                        "case,method,setting,knob,value,steps,simulated_s,wall_s,error,measure\n"
                        "ritter,eulerian,resolution=64,resolution,64,400,0.125,2.5,0.04,L1\n"
                        "ritter,eulerian,resolution=32,resolution,32,200,0.5,0.25,0.05,L1\n")
        rows, _ = tool.rows_of_chapter("06", path, "")
        costs = sorted((r["value"], r["cost"]) for r in rows)
        check(costs == [(32, 0.5), (64, 20.0)], f"costs per simulated second {costs}, expected 0.25/0.5 = 0.5 and 2.5/0.125 = 20")
        check(all(r["machine"].startswith("made-up renderer on ") for r in rows), f"machines {[r['machine'] for r in rows]}")
    print("atlas.units: checked")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("what", choices=["quick", "units"])
    parser.add_argument("--bin", type=Path)
    parser.add_argument("--needs", nargs="*", default=[], help="the programs the run needs (for tools/mutants; checked to exist)")
    parser.add_argument("--book-raw", type=Path, help="the book build's data/atlas-raw/, gathered again when it is current")
    args = parser.parse_args()
    for program in args.needs:
        check(Path(program).is_file(), f"{program} is not built")
    if args.what == "quick":
        if not args.bin:
            parser.error("quick needs --bin")
        quick(args)
    else:
        units(args)
    for f in failures:
        print("FAILED: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
