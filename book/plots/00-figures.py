"""Chapter 00's figures cited in its prose ({fig:00:NAME}): the mass the default run loses when
its field is stored in fp16, and what fp16 costs and saves against fp32 (the largest drift of each
400-step run, data/00-fp<bits>.csv, and the diffusion pass's time at 128², bench/00.csv, as
book/plots/00-precision-cost.gp reads them)."""
import math

from prose import figures, percent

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
f.write()
