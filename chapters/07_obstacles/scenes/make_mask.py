#!/usr/bin/env python3
"""Writes mask.png, the picture mask.toml turns into obstacles: the letters "SF" in black (solid)
on white (fluid), 64 x 64 pixels, 8-bit greyscale. Python's standard library only (zlib).

    python3 chapters/07_obstacles/scenes/make_mask.py     # rewrites mask.png beside this script
"""
import pathlib
import struct
import zlib

SIZE = 64
SCALE = 4  # pixels per font cell
# A 5 x 7 font, top row first: '#' is solid.
LETTERS = {
    "S": [" ####", "#    ", "#    ", " ### ", "    #", "    #", "#### "],
    "F": ["#####", "#    ", "#    ", "#### ", "#    ", "#    ", "#    "],
}


def picture():
    rows = [[255] * SIZE for _ in range(SIZE)]
    top = 20  # rows from the top: the letters sit above the middle, clear of the emitter
    for k, letter in enumerate("SF"):
        left = 8 + k * 28
        for j, line in enumerate(LETTERS[letter]):
            for i, cell in enumerate(line):
                if cell != "#":
                    continue
                for y in range(top + j * SCALE, top + (j + 1) * SCALE):
                    for x in range(left + i * SCALE, left + (i + 1) * SCALE):
                        rows[y][x] = 0
    return rows


def png(rows):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    raw = b"".join(b"\x00" + bytes(r) for r in rows)  # filter type 0 on every row
    header = struct.pack(">IIBBBBB", len(rows[0]), len(rows), 8, 0, 0, 0, 0)  # 8-bit greyscale
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


if __name__ == "__main__":
    out = pathlib.Path(__file__).with_name("mask.png")
    out.write_bytes(png(picture()))
    print(f"wrote {out}")
