#!/usr/bin/env python3
"""Checks the built gallery page (book/gallery.md): a picture of every chapter, each large and not blank.

    gallery_check.py BOOK_DIR [--chapters FIRST-LAST]   (default 00-10)

For each chapter NN from FIRST to LAST, BOOK_DIR/gallery.html must show the picture
figures/gallery-NN.png (an <img> of the page), and that PNG must be at least 512 pixels wide, as
read from its IHDR header, and not blank: its luminance must vary by 2 of 255 or more (standard
deviation) and it must have 4 colours or more, the test of tests/support/picture_checks.h's
looksBlank. Exit 0 when all hold, 1 with one line per fault, 2 on bad usage.
"""
import math
import re
import struct
import sys
import zlib
from pathlib import Path

from png_rows import decode

MIN_WIDTH = 512


def width_of(png):
    """The width the PNG's header (its IHDR chunk, first after the signature) gives."""
    if png[:8] != b"\x89PNG\r\n\x1a\n" or png[12:16] != b"IHDR":
        raise ValueError("not a PNG with its IHDR first")
    return struct.unpack(">I", png[16:20])[0]


def looks_blank(rows):
    values = [0.2126 * r + 0.7152 * g + 0.0722 * b for row in rows for (r, g, b) in row]
    mean = sum(values) / len(values)
    spread = math.sqrt(sum((v - mean) ** 2 for v in values) / len(values))
    colours = {p for row in rows for p in row}
    return spread < 2.0 or len(colours) < 4, spread, len(colours)


def main(args):
    if len(args) not in (1, 3) or (len(args) == 3 and args[1] != "--chapters"):
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    book = Path(args[0])
    first, last = (args[2].split("-") if len(args) == 3 else ("00", "10"))
    page = book / "gallery.html"
    if not page.is_file():
        print(f"gallery_check: no {page} (did the book build?)")
        return 1
    html = page.read_text()
    shown = set(re.findall(r'<img[^>]*\ssrc="(figures/gallery-[0-9]{2}\.png)"', html))
    faults = []
    for nn in range(int(first), int(last) + 1):
        src = f"figures/gallery-{nn:02d}.png"
        if src not in shown:
            faults.append(f"chapter {nn:02d}: gallery.html shows no {src}")
            continue
        path = book / src
        if not path.is_file():
            faults.append(f"chapter {nn:02d}: {src} is on the page but not in {book}")
            continue
        png = path.read_bytes()
        try:
            width = width_of(png)
            if width < MIN_WIDTH:
                faults.append(f"chapter {nn:02d}: {src} is {width} pixels wide, below {MIN_WIDTH}")
            blank, spread, colours = looks_blank(decode(png)[2])
            if blank:
                faults.append(f"chapter {nn:02d}: {src} looks blank (luminance spread {spread:.2f} of 255, {colours} colours)")
        except (ValueError, zlib.error, struct.error) as e:
            faults.append(f"chapter {nn:02d}: {src}: {e}")
    for f in faults:
        print(f)
    print(f"gallery_check: {int(last) - int(first) + 1} chapters, {len(faults)} faults")
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
