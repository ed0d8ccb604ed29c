#!/usr/bin/env python3
"""The gallery's table (book/gallery.toml) as what the book build needs of it.

    gallery.py figures TABLE   the figure command of each row, as book/build.sh reads a page's
                               ```{.figures} lines: "LINE (gallery.toml)<TAB>figures/gallery-NN.png: PROGRAM ARGS"
    gallery.py page TABLE      the gallery's entries as Markdown, for book/filters/book.lua's
                               ```{.gallery} block: a heading, the picture, what it shows, the paper's figure

A row's command is its program, --headless, --scene, its --set lines in order, --until or --steps,
its args and --png; the time the picture is at is said from the same field. A table that lacks a
field, names a chapter twice or gives both --until and --steps stops with exit 2, naming the row.
"""
import sys
import tomllib
from pathlib import Path

FIELDS = ("chapter", "program", "scene", "sets", "args", "shows", "paper")


class BadTable(Exception):
    pass


def rows_of(path):
    text = Path(path).read_text()
    rows = tomllib.loads(text).get("row", [])
    # Each row's line in the table, for messages: the n-th "[[row]]".
    starts = [n + 1 for n, line in enumerate(text.splitlines()) if line.strip() == "[[row]]"]
    seen = set()
    for n, row in enumerate(rows):
        row["line"] = starts[n] if n < len(starts) else 0
        where = f"{Path(path).name}, line {row['line']}"
        missing = [f for f in FIELDS if f not in row]
        if missing:
            raise BadTable(f"{where}: the row has no {', '.join(missing)}")
        if ("until" in row) == ("steps" in row):
            raise BadTable(f"{where}: a row gives `until` (seconds) or `steps`, one of the two")
        if row["chapter"] in seen:
            raise BadTable(f"{where}: chapter {row['chapter']} has a row already")
        seen.add(row["chapter"])
    if not rows:
        raise BadTable(f"{path}: no [[row]]")
    return rows


def number(value):
    return f"{value:g}" if isinstance(value, float) else str(value)


def picture(row):
    return f"figures/gallery-{row['chapter']}.png"


def command(row):
    words = [row["program"], "--headless"]
    if row["scene"]:
        words += ["--scene", row["scene"]]
    for s in row["sets"]:
        words += ["--set", s]
    words += ["--until", number(row["until"])] if "until" in row else ["--steps", number(row["steps"])]
    if row["args"]:
        words += row["args"].split()
    return " ".join(words + ["--png", "{out}"])


def when(row):
    if "until" in row:
        return f"at t = {number(row['until'])} s"
    return f"after {number(row['steps'])} steps"


def title_of_chapter(pages, nn):
    """The chapter page's title (its YAML header's) in the folder of pages, for the entry's heading."""
    for page in sorted(pages.glob(f"{nn}-*.md")):
        for line in page.read_text().splitlines():
            if line.startswith("title:"):
                return line.split(":", 1)[1].strip().strip('"'), page.name
    return f"Chapter {nn}", None


def page(rows, pages):
    out = []
    for row in rows:
        nn = row["chapter"]
        title, source = title_of_chapter(pages, nn)
        heading = f"[{title}]({source})" if source else title
        scene = f"`{row['scene']}`" if row["scene"] else "the program's default scene"
        out.append(f"## {heading} {{#gallery-{nn}}}\n")
        out.append(f"![The picture: {row['shows']}; {scene}, {when(row)}.]({picture(row)})\n")
        if row["paper"]:
            out.append(f"**The paper**: {row['paper']}.\n")
        else:
            out.append("**The paper**: none of its figures; they show whole fluids, and this chapter's piece is inside each of them.\n")
    return "\n".join(out)


def main(argv):
    if len(argv) != 3 or argv[1] not in ("figures", "page"):
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    try:
        rows = rows_of(argv[2])
    except (BadTable, tomllib.TOMLDecodeError, OSError) as e:
        print(f"gallery: {e}", file=sys.stderr)
        return 2
    if argv[1] == "figures":
        for row in rows:
            print(f"{row['line']} (gallery.toml)\t{picture(row)}: {command(row)}")
    else:
        print(page(rows, Path(argv[2]).resolve().parent))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
