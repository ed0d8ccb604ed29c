"""The figures page 10's prose cites ({fig:10:NAME}), from the quick bench (bench/10.csv, the
gallery's small variants): how many scenes, the dearest and the cheapest step, and, in the candle,
the share of the step its fire effect costs."""
import sys

from prose import figures

f = figures()
rows = f.table(f"{f.bench}/10.csv")
totals = {r["config"]: r for r in rows if r["part"] == "total"}
f.add("scenes", float(len(totals)))
dearest = max(totals.values(), key=lambda r: r["ms"])
cheapest = min(totals.values(), key=lambda r: r["ms"])
f.add("dearest", dearest["config"])
f.add("cheapest", cheapest["config"])
f.add("dearest_over_cheapest", round(dearest["ms"] / cheapest["ms"], 1))
fire = [r for r in rows if r["config"] == "candle" and r["part"] == "fire"]
if not fire:
    sys.exit("bench/10.csv: the candle has no fire row")
f.add("candle_fire_percent", round(100 * fire[0]["ms"] / totals["candle"]["ms"]))
f.write()
