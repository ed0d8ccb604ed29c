"""Chapter 07's figures cited in its prose ({fig:07:NAME}): the circle's normal error by
differences and analytic at three resolutions (read through book/plots/07-normals.py, as the
plot reads it), and what the push-out did in the paddle's and the terrain's runs (their stats:
particles_pushed, particles_inside), and the street's Strouhal number read again from the probe
record the full benchmark left (book/measured/07-street.csv), with the cylinder's diameter and
speed from its scene; and the default scene's step, its steps a turn and the bilinear fetch's
viscosity there (data/07-street-start.csv)."""
import csv
import math
import subprocess
import tomllib

from prose import figures, percent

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


# The street: the probe's zero crossings after the start-up, about its mean there (linear between
# samples, as the benchmark's wake::afterStart and zeroCrossings), f = (n - 1) / (2 (t_n - t_1)), St = f d / U, with d and U from
# the scene (U = 2 pi R / period on its circle).
record = [row for row in f.table(f"{f.measured}/07-street.csv") if row["measured"] == 1]
mean = sum(row["transverse_velocity"] for row in record) / len(record)  # as wake::afterStart, about the mean
crossings = []
for a, b in zip(record, record[1:]):
    va, vb = a["transverse_velocity"] - mean, b["transverse_velocity"] - mean
    if (va < 0 <= vb) or (va >= 0 > vb):
        crossings.append(a["t"] + (b["t"] - a["t"]) * va / (va - vb))
with open("chapters/07_obstacles/scenes/smoke_past_cylinder.toml", "rb") as scene:
    cylinder = tomllib.load(scene)["obstacle"][0]
diameter = 2 * cylinder["radius"]
speed = 2 * math.pi * cylinder["path_radius"] / cylinder["period"]
shedding = (len(crossings) - 1) / (2 * (crossings[-1] - crossings[0]))
strouhal = shedding * diameter / speed
f.add("street_crossings", len(crossings))
f.add("street_periods", (len(crossings) - 1) / 2)
f.add("street_shedding_hz", shedding)
f.add("street_strouhal", strouhal)
f.add("street_vs_williamson", percent(abs(strouhal / 0.164 - 1)))  # Williamson's fit at Re = 100

# The default scene's numbers (its first stats row, data/07-street-start.csv, and the parameters
# it names): the Mach number U / c, the step dt = auto takes and the steps of one turn, the
# bilinear fetch's viscosity U dx / 2 against nu, and the Reynolds number with it counted in.
start_run = f"{f.data}/07-street-start.csv"
start, inputs = f.table(start_run)[0], f.params(start_run)
nu, dx = float(inputs["nu"]), 1 / float(inputs["resolution"])
f.add("street_safety", float(inputs["safety"]))
f.add("street_mach", speed / start["sound_speed"])
f.add("street_dt", start["dt"])
f.add("street_turn_steps", round(cylinder["period"] / start["dt"]))
fetch_nu = speed * dx / 2
f.add("street_fetch_nu", fetch_nu)
f.add("street_fetch_over_nu", fetch_nu / nu)
f.add("street_reynolds_with_fetch", speed * diameter / (nu + fetch_nu))
f.write()
