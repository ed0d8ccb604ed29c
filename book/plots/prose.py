"""Helpers of the derive scripts (book/plots/NN-figures.py): the figures a page's prose cites
as {fig:NN:NAME}, computed from the CSVs the book's figure commands and benchmarks wrote, so
that no measured number is typed into a page.

A derive script is run by book/build.sh as
    python3 book/plots/NN-figures.py --data OUT/data --bench OUT/bench --measured OUT/measured --out FILE
and calls `figures()` for those folders, reads with `table()`, and ends with `write()`.
"""
import argparse
import importlib.util
import csv
import math
import struct
import sys


class Figures:
    def __init__(self, data, bench, measured, out):
        self.data, self.bench, self.measured, self.out = data, bench, measured, out
        self.rows = {}

    def table(self, path):
        """The rows of a CSV (the program's comment lines `# ...` skipped), numbers as floats."""
        with open(path, newline="") as f:
            lines = [line for line in f if not line.startswith("#")]
        rows = list(csv.DictReader(lines))
        if not rows:
            sys.exit(f"{path}: no rows")
        for row in rows:
            for k, v in row.items():
                try:
                    row[k] = float(v)
                except (TypeError, ValueError):
                    pass
        return rows

    def params(self, path):
        """The parameters a run's stats CSV names in its comment lines (`# param name=value`), as
        strings (a number as float(...) of it): the inputs of the run the figures are taken from."""
        with open(path) as f:
            return dict(line[len("# param "):].rstrip("\n").split("=", 1) for line in f if line.startswith("# param "))

    def add(self, name, value):
        """One figure; a non-finite one stops the build (the prose would print nan)."""
        if name in self.rows:
            sys.exit(f"figure {name} given twice")
        if isinstance(value, float) and not math.isfinite(value):
            sys.exit(f"figure {name} is {value}")
        if isinstance(value, float) and value.is_integer():
            value = int(value)  # a count reads 1365, not 1.36e+03
        self.rows[name] = value

    def write(self):
        with open(self.out, "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(["figure", "value"])
            for name, value in self.rows.items():
                w.writerow([name, value])


def figures():
    parser = argparse.ArgumentParser()
    for name in ("data", "bench", "measured", "out"):
        parser.add_argument("--" + name, required=True)
    a = parser.parse_args()
    return Figures(a.data, a.bench, a.measured, a.out)


def at(rows, x_column, x, y):
    """y at x_column = x, linear between the two rows around it (y a column name or a function
    of a row); outside the rows' range it stops the build."""
    value = y if callable(y) else (lambda row: row[y])
    for before, after in zip(rows, rows[1:]):
        x0, x1 = before[x_column], after[x_column]
        if x0 <= x <= x1:
            w = 0.0 if x1 == x0 else (x - x0) / (x1 - x0)
            return (1 - w) * value(before) + w * value(after)
    sys.exit(f"{x_column} = {x} is outside the rows ({rows[0][x_column]} to {rows[-1][x_column]})")


def npy(path):
    """A field a run dumped (`--dump DIR`: DIR/NAME.npy, float32, C order) as a flat list of floats
    and its shape."""
    with open(path, "rb") as f:
        if f.read(6) != b"\x93NUMPY":
            sys.exit(f"{path}: not a .npy file")
        major = f.read(2)[0]
        size = struct.unpack("<H" if major == 1 else "<I", f.read(2 if major == 1 else 4))[0]
        header = f.read(size).decode("latin1")
        data = f.read()
    if "'<f4'" not in header or "'fortran_order': False" not in header:
        sys.exit(f"{path}: not float32 in C order ({header.strip()})")
    shape = tuple(int(n) for n in header.split("'shape': (")[1].split(")")[0].split(",") if n.strip())
    return list(struct.unpack(f"<{len(data) // 4}f", data)), shape


def plot_module(name):
    """Another script of book/plots (06-profile.py, say: its name is no Python identifier) as a module."""
    spec = importlib.util.spec_from_file_location(name.replace("-", "_"), f"book/plots/{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def listed(words):
    """An English list: "a", "a and b", "a, b and c"."""
    words = list(words)
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]


def percent(fraction):
    return 100.0 * fraction
