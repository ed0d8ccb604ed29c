"""Reading the course's dumps from outside the programs, with the standard library alone: what
the independent checks of the chapters share (tests/04_splatting/independent_splat.py,
tests/05_pic_flip_liquid/dam_break_front.py, tests/06_shallow_water/ritter_dry_bed.py,
tests/07_obstacles/no_particle_inside.py). load_npy follows the format's own description
(magic, version, header length, a Python dict literal, raw little-endian data), not the course's
writer; load_meta reads a dump's fields.json; run_and_dump runs a program into a dump and reads it.
"""
import ast
import json
import math
import struct
import subprocess
import sys
from array import array
from pathlib import Path


class BadDump(Exception):
    pass


def load_npy(path):
    """(shape, values): a float32 .npy file of version 1, 2 or 3, C order."""
    try:
        raw = Path(path).read_bytes()
    except OSError as e:
        raise BadDump(f"{path}: {e.strerror}")
    if raw[:6] != b"\x93NUMPY":
        raise BadDump(f"{path}: not a .npy file (no magic)")
    major = raw[6]
    if major == 1:
        (header_len,), start = struct.unpack("<H", raw[8:10]), 10
    elif major in (2, 3):
        (header_len,), start = struct.unpack("<I", raw[8:12]), 12
    else:
        raise BadDump(f"{path}: .npy version {major} unknown")
    header = ast.literal_eval(raw[start:start + header_len].decode("latin1"))
    if header.get("descr") != "<f4" or header.get("fortran_order"):
        raise BadDump(f"{path}: expected little-endian float32 in C order, found {header}")
    shape = tuple(header["shape"])
    values = array("f")
    values.frombytes(raw[start + header_len:])
    if sys.byteorder != "little":
        values.byteswap()
    if len(values) != math.prod(shape):
        raise BadDump(f"{path}: {len(values)} values for shape {shape}")
    return shape, values


def load_meta(dump):
    """A dump folder's fields.json (its "t", "step", "dx", "params", ...) as a dict."""
    try:
        return json.loads((Path(dump) / "fields.json").read_text())
    except (OSError, ValueError) as e:
        raise BadDump(f"{Path(dump) / 'fields.json'}: {e}")


def run_and_dump(command, dump):
    """Runs a chapter's program, `command` (a list: the program, then its options) with --dump
    `dump` added, and returns the dump's fields.json. BadDump when the program fails (with its
    stderr), cannot be started, or leaves no readable fields.json."""
    command = [str(c) for c in command] + ["--dump", str(dump)]
    try:
        run = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    except OSError as e:
        raise BadDump(f"{command[0]}: {e.strerror}")
    if run.returncode != 0:
        raise BadDump(f"{' '.join(command)} exited {run.returncode}:\n{run.stderr}")
    return load_meta(dump)
