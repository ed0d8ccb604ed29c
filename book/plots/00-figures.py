"""Chapter 00's figures cited in its prose ({fig:00:NAME}): the mass the default run loses when
its field is stored in fp16, and what fp16 costs and saves against fp32 (the largest drift of each
400-step run, data/00-fp<bits>.csv, and the diffusion pass's time at 128², bench/00.csv, as
book/plots/00-precision-cost.gp reads them); and how fp16 rounds, in the pass and at the upload,
from the dumps of the same run."""
import json
import math
import sys

from prose import figures, npy, percent

f = figures()
drift = {}
for bits in ("16", "32"):
    rows = f.table(f"{f.data}/00-fp{bits}.csv")
    by_step = {int(row["step"]): row for row in rows}
    if bits == "16":
        for step in (100, 400):
            f.add(f"fp16_lost_percent_{step}", percent(-by_step[step]["mass_drift"]))
    drift[bits] = max(abs(row["mass_drift"]) for row in rows)
f.add("fp32_drift_largest", drift["32"])
f.add("drift_orders_apart", math.floor(math.log10(drift["16"] / drift["32"])))
bench = {row["precision"]: row for row in f.table(f"{f.bench}/00.csv") if row["size"] == 128}
f.add("fp16_over_fp32_time", bench["fp16"]["diffuse_ms"] / bench["fp32"]["diffuse_ms"])

# How the fp16 texture rounds, from the dumps of the default run (data/00-fp16-start, -step1 and
# data/00-fp32-start). The pass: one step computed here exactly (in double) from the fp16 field it
# read, the five-point update with alpha = D dt / dx^2 and the walls' clamped neighbours, against
# what the GPU stored; a cell whose exact result is not a half float counts below or above, and
# the largest miss is measured in half-float steps at the exact value. The upload: the fp16 start
# against the fp32 one (the picture itself, which fp32 holds exactly enough), counted the same way.
# The page says each miss is less than a step in the pass and at most half a step at the upload:
# a run that breaks either stops the build.
def half_float_step(x):
    """The gap between two neighbouring half floats at |x| (11 significant bits; subnormals below 2^-14)."""
    return 2.0 ** (math.frexp(abs(x))[1] - 11) if abs(x) >= 2.0 ** -14 else 2.0 ** -24


def rounding(stored, exact):
    below = above = 0
    worst = 0.0
    for s, e in zip(stored, exact):
        if abs(s - e) <= 1e-6 * abs(e):  # representable: stored as computed (to fp32's rounding)
            continue
        below, above = below + (s < e), above + (s > e)
        worst = max(worst, abs(s - e) / half_float_step(e))
    return below, above, worst


start, (n, width) = npy(f"{f.data}/00-fp16-start/value.npy")
after, _ = npy(f"{f.data}/00-fp16-step1/value.npy")
with open(f"{f.data}/00-fp16-step1/fields.json") as dumped:
    inputs = json.load(dumped)["params"]
alpha = float(inputs["diffusivity"]) * float(inputs["dt"]) * int(inputs["resolution"]) ** 2
if alpha > 0.25:
    sys.exit(f"alpha = {alpha}: the default step is split into substeps, which this check does not model")
cell = lambda i, j: start[min(max(j, 0), n - 1) * width + min(max(i, 0), width - 1)]
exact = [cell(i, j) + alpha * (cell(i + 1, j) + cell(i - 1, j) + cell(i, j + 1) + cell(i, j - 1) - 4 * cell(i, j))
         for j in range(n) for i in range(width)]
below, above, worst = rounding(after, exact)
f.add("fp16_pass_below", below)
f.add("fp16_pass_above", above)
if worst >= 1:
    sys.exit(f"an fp16 write missed the exact value by {worst} half-float steps: the page says less than one")
below, above, worst = rounding(start, npy(f"{f.data}/00-fp32-start/value.npy")[0])
f.add("fp16_upload_below", below)
f.add("fp16_upload_above", above)
if worst > 0.5:
    sys.exit(f"the fp16 upload missed the picture by {worst} half-float steps: the page says half a step at most")
f.write()
