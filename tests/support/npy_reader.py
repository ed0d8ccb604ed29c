"""Reading the course's dumps from outside the programs, with the standard library alone: the
.npy reader the independent checks of the chapters share (tests/04_splatting/independent_splat.py,
tests/05_pic_flip_liquid/dam_break_front.py). It follows the format's own description (magic,
version, header length, a Python dict literal, raw little-endian data), not the course's writer.
"""
import ast
import math
import struct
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
