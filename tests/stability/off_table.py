#!/usr/bin/env python3
"""The atlas held against settings it does not list: each case of cases.toml run again with its
`set` values drawn anew (seeded), to check the claim that the cases' safeguards, not their
particular values, keep the runs finite.

    off_table.py --bin BIN_DIR [--variants N] [--seed S] [--jobs J] [CHAPTER ...]

For each case (of the chapters named, or all) and each of N variants: the case's scene and
steps, its `set` numbers drawn again (its choices, such as its solver or scheme, are what the case
is, and stay) and one or two of the chapter's hard-case parameters added
(the stiffness, gamma, gravity, viscosity, lift, PIC share, splat radius, precision, ... that the
chapter has), each drawn from its declared range (`--list-params`), never a value the table uses.
A number is drawn log-uniformly between a tenth and ten times the table's value (or the
parameter's default), clipped to its range; a choice or a switch uniformly. Sizes (resolution,
particles) stay the case's, and the safeguards stay as the chapter runs them: dt = auto where the
chapter has it, the substeps, the clamps, the limiter (no naive setting is drawn). A set the program refuses as bad input (exit 2) is
drawn again. A variant fails when the run goes non-finite (exit 3), crashes or exits otherwise;
bounds are the table's reasoning for its own values, so a variant's figures are reported beside
them, not held to them. Exit 0 when no variant blew up, 1 otherwise, with the command that
repeats each blow-up.
"""
import argparse
import math
import random
import re
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import run_case as atlas

SIZES = {"resolution", "smoke_resolution", "particles", "particles_per_cell", "particles_across", "max_particles"}
# The knobs the atlas turns, chapter by chapter where the program has them.
HARD = ["k", "gamma", "gravity", "nu", "buoyancy_beta", "buoyancy_alpha", "vorticity_epsilon", "r", "radius", "precision",
        "cfl", "diffusivity", "safety", "rho0", "continuity", "integrator", "kernel", "pressure", "scheme",
        "burn_rate", "heat_per_fuel", "cooling", "mass", "drag_speed_max"]
# What the safeguard is: these stay as the chapter runs them.
FIXED = {"timestep", "substeps", "stiffness", "pressure_clamp", "density_clamp", "limiter"}
PARAM = re.compile(r"^(\S+) \((\w+)\) = (\S*)  default (\S*)  range (\[[^]]*\]|\S+)")  # "[lo, hi]" or "a|b"


def declared(program, case, scratch):
    """The program's parameters for the case's scene: name -> (kind, default, range text)."""
    args = [str(program), "--list-params"]
    if "scene" in case:
        args += ["--scene", str(atlas.ROOT / "chapters" / case["scene"])]
    elif "scene_text" in case:
        (scratch / "scene.toml").write_text(case["scene_text"])
        args += ["--scene", str(scratch / "scene.toml")]
    out = subprocess.run(args, capture_output=True, text=True).stdout
    found = {}
    for line in out.splitlines():
        m = PARAM.match(line)
        if m:
            name, kind, value, _default, rng = m.groups()
            found[name] = (kind, value, rng)
    return found


def draw(kind, around, rng_text, avoid, rand):
    """A value of the parameter other than `avoid`, around `around`, within its range."""
    if kind in ("choice", "bool"):
        options = [o for o in rng_text.split("|") if o != str(avoid).lower()]
        return rand.choice(options) if options else None
    m = re.match(r"\[([-+0-9.e]+), ([-+0-9.e]+)\]", rng_text)
    if not m:
        return None
    lo, hi = float(m.group(1)), float(m.group(2))
    try:
        centre = abs(float(around))
    except ValueError:
        centre = 0.0
    if centre == 0:
        centre = max(abs(lo), abs(hi), 1e-3) / 10 if hi > 0 else 1.0
    for _ in range(20):
        value = min(hi, max(lo, centre * 10 ** rand.uniform(-1, 1)))
        if kind == "int":
            value = int(round(value))
        if str(value) != str(avoid):
            return str(value) if kind == "int" else f"{value:.6g}"
    return None


def variant(case, params, rand):
    """The case with its set values drawn again and one or two hard-case parameters added."""
    values = {}
    for name, v in case.get("set", {}).items():
        # sizes, safeguards and the case's choices (its solver, scheme, precision: what the case is) stay
        if name in SIZES or name in FIXED or name not in params or params[name][0] in ("choice", "bool"):
            values[name] = v
            continue
        kind, _, rng_text = params[name]
        new = draw(kind, v, rng_text, v, rand)
        values[name] = new if new is not None else v
    more = [n for n in HARD if n in params and n not in values]
    for name in rand.sample(more, min(len(more), rand.choice((1, 2)))):
        kind, current, rng_text = params[name]
        new = draw(kind, current, rng_text, current, rand)
        if new is not None:
            values[name] = new
    changed = dict(case)
    changed["set"] = values
    return changed


def one(case, program, variants, seed):
    scratch = Path(tempfile.mkdtemp(prefix=f"off-table-{case['id']}-"))
    lines, blown = [], []
    try:
        params = declared(program, case, scratch)
        rand = random.Random(f"{seed}:{case['id']}")
        for k in range(variants):
            for attempt in range(20):
                v = variant(case, params, rand)
                args = atlas.command_of(v, program, scratch)
                status, output = atlas.run(args)
                if status != 2:
                    break
            setting = " ".join(f"{n}={val}" for n, val in v["set"].items())
            if status == 2:
                lines.append(f"  {case['id']} #{k}: refused 20 times in a row: {output.strip().splitlines()[-1][:160]}")
                continue
            m = atlas.NONFINITE.search(output)
            fig = atlas.figures_of(v, scratch)
            nans = sum(1 for r in fig["rows"] if r.get("nan_count", 0) != 0)
            if status != 0 or m or nans:
                why = f"non-finite at step {m.group(1)}" if m else f"exit {status}" + (f", nan_count at {nans} steps" if nans else "")
                blown.append(f"{case['id']} #{k}: {why}\n    repeat: {atlas.shown(args[:args.index('--stats')])}")
                lines.append(f"  BLEW UP {case['id']} #{k} ({setting}): {why}")
                continue
            broken, _ = atlas.check_bounds(case, fig)
            note = f"; beyond the table's bounds (which are for its own values): {'; '.join(broken)}" if broken else ""
            lines.append(f"  ok {case['id']} #{k} ({setting}): finite for {fig['steps']} steps{note}")
            shutil.rmtree(scratch / "dump", ignore_errors=True)
            (scratch / "stats.csv").unlink(missing_ok=True)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    return lines, blown


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("chapters", nargs="*")
    parser.add_argument("--bin", required=True, help="the folder of the chapter programs (build/bin)")
    parser.add_argument("--cases", default=str(atlas.HERE / "cases.toml"))
    parser.add_argument("--variants", type=int, default=1)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--jobs", type=int, default=2)
    a = parser.parse_args()
    table = atlas.load_table(a.cases)
    cases = [c for c in table["case"] if not a.chapters or c["chapter"] in a.chapters]
    jobs = [(c, Path(a.bin) / atlas.PROGRAMS[c["chapter"]]) for c in cases]
    with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        results = list(pool.map(lambda job: one(job[0], job[1], a.variants, a.seed), jobs))
    blown = []
    for lines, b in results:
        print("\n".join(lines))
        blown += b
    runs = sum(1 for lines, _ in results for line in lines if "refused" not in line)
    for b in blown:
        print("BLEW UP " + b, file=sys.stderr)
    print(f"off-table: {runs} runs of {len(cases)} cases with settings drawn anew (seed {a.seed}), {len(blown)} blew up")
    return 1 if blown else 0


if __name__ == "__main__":
    sys.exit(main())
