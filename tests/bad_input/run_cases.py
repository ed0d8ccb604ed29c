#!/usr/bin/env python3
"""The bad-input table: every case of cases.toml run as a learner would type it, and checked
for the exit code and the message it must give (bad input: exit 2 and a message that names the
problem, never a crash or a silent default).

    run_cases.py BIN_DIR [--csv FILE] [--only ID]

BIN_DIR holds the chapter programs (build/bin). Each case runs in a fresh scratch folder, in
which the case's files are made first: text as given, or a PNG the runner writes itself
(png = "gray8" a valid 8-bit grey image, "gray16" a 16-bit one, "palette" an indexed one,
"zero" a 0 x 0 image, "truncated" a valid one cut short, "text" a text file named .png).
{dir} in an argument stands for the scratch folder, {root} for the course folder. --csv writes
the table with what each case printed (the book's first page shows it). Exit 0 when every
case behaved, 1 otherwise, naming each case that did not.
"""
import argparse
import csv
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import tomllib
import zlib
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent


def png_bytes(width, height, bit_depth, color_type, rows, palette=None):
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    raw = b"".join(b"\x00" + row for row in rows)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, 0))
    if palette is not None:
        out += chunk(b"PLTE", palette)
    return out + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


def disc_rows(n, sample):
    """n x n rows of a dark disc on white, each pixel as sample(dark) bytes."""
    rows = []
    for y in range(n):
        row = b""
        for x in range(n):
            dark = (x - n / 2 + 0.5) ** 2 + (y - n / 2 + 0.5) ** 2 < (n / 4) ** 2
            row += sample(dark)
        rows.append(row)
    return rows


def make_png(kind):
    n = 32
    if kind == "gray8":
        return png_bytes(n, n, 8, 0, disc_rows(n, lambda d: b"\x00" if d else b"\xff"))
    if kind == "gray16":
        return png_bytes(n, n, 16, 0, disc_rows(n, lambda d: b"\x00\x00" if d else b"\xff\xff"))
    if kind == "palette":
        return png_bytes(n, n, 8, 3, disc_rows(n, lambda d: b"\x01" if d else b"\x00"), palette=b"\xff\xff\xff\x00\x00\x00")
    if kind == "zero":
        return png_bytes(0, 0, 8, 0, [])
    if kind == "truncated":
        whole = png_bytes(n, n, 8, 0, disc_rows(n, lambda d: b"\x00" if d else b"\xff"))
        return whole[: len(whole) // 2]
    if kind == "text":
        return b"this is not a picture\n"
    raise SystemExit(f"run_cases.py: unknown png kind '{kind}'")


def program(bin_dir, chapter):
    found = sorted(Path(bin_dir).resolve().glob(f"ch{chapter}_*"))
    if not found:
        raise SystemExit(f"run_cases.py: no program for chapter {chapter} in {bin_dir}")
    return str(found[0])


def run_case(case, bin_dir):
    scratch = Path(tempfile.mkdtemp(prefix="sf-bad-input-"))
    try:
        for name, spec in case.get("files", {}).items():
            path = scratch / name
            path.parent.mkdir(parents=True, exist_ok=True)
            if isinstance(spec, dict) and "png" in spec:
                path.write_bytes(make_png(spec["png"]))
            elif isinstance(spec, dict) and "dir" in spec:
                path.mkdir(exist_ok=True)
            else:
                path.write_text(spec)
        args = [a.replace("{dir}", str(scratch)).replace("{root}", str(ROOT)) for a in case["args"]]
        command = [program(bin_dir, case["chapter"])] + args
        try:
            done = subprocess.run(command, cwd=scratch, capture_output=True, text=True, timeout=case.get("timeout", 60))
            output, code = done.stdout + done.stderr, done.returncode
        except subprocess.TimeoutExpired:
            output, code = "(timed out)", None
        return code, output.replace(str(scratch), "{dir}").replace(str(ROOT), "{root}")
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def first_error_line(output):
    for line in output.splitlines():
        if "error" in line.lower():
            return line.strip()
    lines = [l.strip() for l in output.splitlines() if l.strip()]
    return lines[-1] if lines else ""


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("bin_dir")
    parser.add_argument("--csv")
    parser.add_argument("--only", action="append")
    parser.add_argument("--cases", default=str(HERE / "cases.toml"))
    args = parser.parse_args()
    with open(args.cases, "rb") as f:
        cases = tomllib.load(f)["case"]
    seen = set()
    for c in cases:
        if c["id"] in seen:
            raise SystemExit(f"run_cases.py: case id '{c['id']}' is used twice")
        seen.add(c["id"])
    if args.only:
        cases = [c for c in cases if c["id"] in args.only]
    rows, faults = [], []
    for case in cases:
        code, output = run_case(case, args.bin_dir)
        want_code, want_text = case.get("exit", 2), case["expect"]
        ok = code == want_code and want_text in output
        if not ok:
            faults.append(f"{case['id']}: expected exit {want_code} and '{want_text}', got exit {code}:\n    "
                          + output.strip().replace("\n", "\n    "))
        rows.append({"case": case["id"], "chapter": case["chapter"], "input": case["what"], "exit": code,
                     "message": first_error_line(output), "ok": "yes" if ok else "NO"})
        print(f"{'ok  ' if ok else 'FAIL'} {case['id']}: exit {code}")
    if args.csv:
        Path(args.csv).parent.mkdir(parents=True, exist_ok=True)
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=["case", "chapter", "input", "exit", "message", "ok"], lineterminator="\n")
            w.writeheader()
            w.writerows(rows)
    for fault in faults:
        print("FAIL " + fault, file=sys.stderr)
    print(f"{len(rows) - len(faults)} passed, {len(faults)} failed")
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main())
