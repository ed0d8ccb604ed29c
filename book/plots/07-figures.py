"""Chapter 07's figures cited in its prose ({fig:07:NAME}): the circle's normal error by
differences and analytic at three resolutions (read through book/plots/07-normals.py, as the
plot reads it), and what the push-out did in the paddle's and the terrain's runs (their stats:
particles_pushed, particles_inside)."""
import csv
import subprocess

from prose import figures

f = figures()
sizes = ("32", "64", "128")
for gradient in ("fd", "analytic"):
    dumps = [f"{f.data}/07-normals-{gradient}-{n}" for n in sizes]
    text = subprocess.run(["python3", "book/plots/07-normals.py", "book/plots/07-circle.toml", *dumps],
                          check=True, capture_output=True, text=True).stdout
    for row in csv.DictReader(text.splitlines()):
        f.add(f"normal_{gradient}_mean_{row['n']}", float(row["mean_deg"]))
        f.add(f"normal_{gradient}_max_{row['n']}", float(row["max_deg"]))

for run in ("paddle", "terrain"):
    rows = f.table(f"{f.data}/07-{run}.csv")[1:]  # step 0 is the seeding: nothing has moved
    pushed = [row["particles_pushed"] for row in rows]
    f.add(f"{run}_steps", len(rows))
    f.add(f"{run}_until", rows[-1]["t"])
    f.add(f"{run}_particles", rows[-1]["particles"])
    f.add(f"{run}_steps_pushing", sum(1 for p in pushed if p > 0))
    f.add(f"{run}_pushed_mean", sum(pushed) / len(pushed))
    f.add(f"{run}_pushed_most", max(pushed))
    f.add(f"{run}_inside_most", max(row["particles_inside"] for row in rows))
    f.add(f"{run}_obstacle_speed", max(row["obstacle_speed"] for row in rows))


def compressibility_figures(f):
    """What compressibility buys (the page's last section, bench/07-compressibility.csv): the k
    sweep on the liquid over the terrain, its fitted real-time k and what it costs, and the
    largest share of the particles any run left inside the terrain."""
    from prose import percent, plot_module  # here, so that this section stays in its own function

    rows, sweep, default = plot_module("compressibility").add_figures(f, "07")
    f.add("compress_inside_most_percent", percent(max(r["inside_share"] for r in sweep)))


compressibility_figures(f)
f.write()
