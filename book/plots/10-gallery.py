"""Page 10's gallery table: one row per gallery scene from the quick bench (bench/10.csv, the small
variants), dearest first by the GPU ms of a whole step, with its thumbnail (figures/10-NAME.png,
made by the page's figure lines), the split of that step by effect (the solver's own passes as
"core") and the texture memory the solver allocated."""
import csv
import sys

from prose import figures

f = figures()
rows = f.table(f"{f.bench}/10.csv")
scenes = {}
for row in rows:
    s = scenes.setdefault(row["config"], {"parts": [], "solver": row["solver"], "cells": row["cells"]})
    if row["part"] == "total":
        s["ms"], s["bytes"] = row["ms"], row["texture_bytes"]
    else:
        s["parts"].append(row)
if not scenes:
    sys.exit("bench/10.csv: no scenes")


def split(parts):
    """'core 0.41 ms, 2.0 MiB; smoke 0.12 ms, 0.5 MiB; ...': each part's ms a step and its fields."""
    return "; ".join(f"{p['part']} {p['ms']:.3g} ms, {p['texture_bytes'] / 2**20:.2g} MiB" for p in parts)


with open(f.out, "w", newline="") as out:
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["thumbnail", "scene", "solver", "cells", "step_ms", "texture_MiB", "by_effect"])
    for name, s in sorted(scenes.items(), key=lambda kv: -kv[1]["ms"]):
        if "ms" not in s:
            sys.exit(f"bench/10.csv: scene {name} has no total row")
        w.writerow([f"figures/10-{name}.png", name, s["solver"], s["cells"], f"{s['ms']:.4g}", f"{s['bytes'] / 2**20:.3g}",
                    split(s["parts"])])
