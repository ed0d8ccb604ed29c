#!/usr/bin/env python3
"""Writes the book's explanatory diagrams as SVG files into book/diagrams/ (or the folder given).

    python3 book/diagrams/make_diagrams.py [OUT_DIR]

The SVGs are checked in; the book build copies them and the pages show them. Run this again after
changing a drawing here, and commit both (the test book.diagrams_are_current compares the two).
Only the standard library: each drawing is a list of SVG elements written as text.

Conventions, the same as the course's: cell (i, j) is column i (x, to the right) and row j (y, up;
row 0 at the bottom); the drawings put y up, so the SVG's y-down coordinates are flipped in Y().
"""
import math
import os
import random
import sys

INK = "#1d1d1f"
GRID = "#9aa0a6"
CELL = "#eef1ea"
BLUE = "#1f5f9e"
AMBER = "#c69b3a"
RED = "#b3261e"
FONT = 'font-family="DejaVu Sans, Helvetica, Arial, sans-serif"'


class Drawing:
    """An SVG canvas in drawing units (y up); `unit` pixels per unit, `margin` pixels around."""

    def __init__(self, x0, y0, x1, y1, unit=60, margin=30, title=""):
        self.x0, self.y1, self.unit, self.margin = x0, y1, unit, margin
        self.width = (x1 - x0) * unit + 2 * margin
        self.height = (y1 - y0) * unit + 2 * margin
        self.items = []
        self.title = title

    def X(self, x):
        return round(self.margin + (x - self.x0) * self.unit, 2)

    def Y(self, y):
        return round(self.margin + (self.y1 - y) * self.unit, 2)

    def rect(self, x, y, w, h, fill="none", stroke=GRID, width=1, extra=""):
        self.items.append(f'<rect x="{self.X(x)}" y="{self.Y(y + h)}" width="{w * self.unit:.2f}" '
                          f'height="{h * self.unit:.2f}" fill="{fill}" stroke="{stroke}" stroke-width="{width}" {extra}/>')

    def line(self, xa, ya, xb, yb, stroke=GRID, width=1, arrow=False, dash=""):
        marker = ' marker-end="url(#arrow)"' if arrow else ""
        dashes = f' stroke-dasharray="{dash}"' if dash else ""
        self.items.append(f'<line x1="{self.X(xa)}" y1="{self.Y(ya)}" x2="{self.X(xb)}" y2="{self.Y(yb)}" '
                          f'stroke="{stroke}" stroke-width="{width}"{dashes}{marker}/>')

    def dot(self, x, y, r=4, fill=INK):
        self.items.append(f'<circle cx="{self.X(x)}" cy="{self.Y(y)}" r="{r}" fill="{fill}"/>')

    def text(self, x, y, s, size=13, anchor="middle", fill=INK, style=""):
        s = s.replace("&", "&amp;").replace("<", "&lt;")
        font = "" if "font-family" in style else FONT  # a style may name its own font (monospace)
        self.items.append(f'<text x="{self.X(x)}" y="{self.Y(y)}" font-size="{size}" text-anchor="{anchor}" '
                          f'fill="{fill}" {font} {style}>{s}</text>')

    def svg(self):
        head = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{self.width:.0f}" height="{self.height:.0f}" '
                f'viewBox="0 0 {self.width:.0f} {self.height:.0f}">\n'
                f'<title>{self.title}</title>\n'
                '<defs><marker id="arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" '
                'orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="context-stroke"/></marker></defs>\n'
                f'<rect width="100%" height="100%" fill="#fdfdfb"/>\n')
        return head + "\n".join(self.items) + "\n</svg>\n"


def grid(d, nx, ny, fill=CELL):
    for i in range(nx):
        for j in range(ny):
            d.rect(i, j, 1, 1, fill=fill)


def stencil(weights):
    """The five-point stencil: cell (i, j) and its four neighbours; with `weights`, the weight of
    each (that version is exercise 00.1's answer, so the page shows it inside the solution)."""
    d = Drawing(0, -0.4, 5, 5, title="The five-point stencil")
    grid(d, 5, 5)
    cells = {(2, 2): ("1 − 4α", "(i, j)"), (3, 2): ("α", "(i+1, j)"), (1, 2): ("α", "(i−1, j)"),
             (2, 3): ("α", "(i, j+1)"), (2, 1): ("α", "(i, j−1)")}
    for (i, j), (weight, name) in cells.items():
        centre = (i, j) == (2, 2)
        d.rect(i, j, 1, 1, fill="#f6e7c1" if centre else "#d6e4f2", stroke=INK, width=1.5)
        if weights:
            d.text(i + 0.5, j + 0.55, weight, size=15, style='font-weight="bold"')
            d.text(i + 0.5, j + 0.22, name, size=11)
        else:
            d.text(i + 0.5, j + 0.45, name, size=13)
    caption = ("new u(i, j) = the sum of weight × old u over the five cells" if weights
               else "the new u(i, j) is made from the old u of these five cells")
    d.text(2.5, -0.3, caption, size=13)
    return d


def cell_centres():
    """Cells, their centres in domain units, and the texel coordinates the GPU uses."""
    nx, ny = 4, 3
    d = Drawing(-1.2, -1.1, nx + 3.6, ny + 0.5, unit=70, title="Cell centres and texel coordinates")
    grid(d, nx, ny)
    for i in range(nx):
        for j in range(ny):
            d.dot(i + 0.5, j + 0.5, r=3, fill=GRID)
    d.rect(1, 1, 1, 1, fill="#f6e7c1", stroke=INK, width=1.5)
    d.dot(1.5, 1.5, r=5, fill=RED)
    for i in range(nx + 1):  # domain axis: multiples of dx
        d.text(i, -0.35, "0" if i == 0 else f"{i}Δx", size=12)
    for j in range(ny + 1):
        d.text(-0.15, j - 0.05, "0" if j == 0 else f"{j}Δx", size=12, anchor="end")
    for i in range(nx):  # cell indices = texelFetch coordinates
        d.text(i + 0.5, -0.8, f"i = {i}", size=12, fill=BLUE)
    for j in range(ny):
        d.text(-0.75, j + 0.45, f"j = {j}", size=12, fill=BLUE, anchor="end")
    d.line(0, 0, nx + 0.35, 0, stroke=INK, width=1.2, arrow=True)
    d.line(0, 0, 0, ny + 0.35, stroke=INK, width=1.2, arrow=True)
    d.text(nx + 0.45, -0.1, "x", size=13, anchor="start")
    d.text(0.1, ny + 0.3, "y", size=13, anchor="start")
    x = nx + 0.3
    d.line(1.62, 1.55, x - 0.05, 2.55, stroke=RED, width=1)
    d.text(x, 2.6, "cell (1, 1):", size=13, anchor="start", style='font-weight="bold"')
    d.text(x, 2.2, "centre ((1+½)Δx, (1+½)Δx)", size=12, anchor="start")
    d.text(x, 1.8, "texelFetch(f, ivec2(1, 1), 0)", size=12, anchor="start", fill=BLUE)
    d.text(x, 1.4, "gl_FragCoord.xy = (1.5, 1.5)", size=12, anchor="start", fill=BLUE)
    d.text(x, 1.0, "texture(f, (1.5, 1.5) / (4, 3))", size=12, anchor="start", fill=BLUE)
    d.text(x, 0.45, "row 0 is the bottom;", size=12, anchor="start")
    d.text(x, 0.1, "texel i covers [iΔx, (i+1)Δx)", size=12, anchor="start")
    return d


def backtrace():
    """The semi-Lagrangian backtrace: from a cell centre back along the flow to a departure point."""
    d = Drawing(0, 0, 7, 5, unit=64, margin=20, title="The semi-Lagrangian backtrace")
    grid(d, 7, 5)
    # A rotation about (1, 0.5), in cells: the fluid now at x came along the arc from x_d.
    cx, cy, turn = 1.0, 0.5, 0.35
    def vel(x, y):
        return (-(y - cy) * turn, (x - cx) * turn)
    for i in range(7):
        for j in range(5):
            x, y = i + 0.5, j + 0.5
            u, v = vel(x, y)
            s = 0.22 / max(1e-6, math.hypot(u, v))
            d.line(x - u * s, y - v * s, x + u * s, y + v * s, stroke="#b9c3cf", width=1.2, arrow=True)
    p = (4.5, 3.5)
    # The exact path: the arc back through angle theta.
    r = math.hypot(p[0] - cx, p[1] - cy)
    a0 = math.atan2(p[1] - cy, p[0] - cx)
    theta = turn  # one step of h = 1
    arc = [(cx + r * math.cos(a0 - theta * k / 20), cy + r * math.sin(a0 - theta * k / 20)) for k in range(21)]
    path = " ".join(f"{d.X(x)},{d.Y(y)}" for x, y in arc)
    d.items.append(f'<polyline points="{path}" fill="none" stroke="{AMBER}" stroke-width="2" stroke-dasharray="5 3"/>')
    # Midpoint rule: half a step back, read u there, take the whole step with it.
    u, v = vel(*p)
    mid = (p[0] - 0.5 * u, p[1] - 0.5 * v)
    um, vm = vel(*mid)
    xd = (p[0] - um, p[1] - vm)
    d.line(p[0], p[1], mid[0], mid[1], stroke=BLUE, width=1.5, dash="3 3")
    d.dot(*mid, r=3.5, fill=BLUE)
    d.line(p[0], p[1], xd[0] + 0.06, xd[1] + 0.1, stroke=RED, width=2.2, arrow=True)
    # The four centres around the departure point.
    i0, j0 = math.floor(xd[0] - 0.5), math.floor(xd[1] - 0.5)
    d.rect(i0 + 0.5, j0 + 0.5, 1, 1, fill="none", stroke=RED, width=1.2, extra='stroke-dasharray="4 3"')
    for di in (0, 1):
        for dj in (0, 1):
            d.dot(i0 + 0.5 + di, j0 + 0.5 + dj, r=4.5, fill=AMBER)
    d.dot(*p, r=5, fill=INK)
    d.dot(*xd, r=5, fill=RED)
    d.text(p[0] + 0.12, p[1] + 0.18, "x (a cell centre)", size=12, anchor="start")
    d.text(mid[0] + 0.12, mid[1] - 0.05, "midpoint x − (h/2) u(x)", size=11, anchor="start", fill=BLUE)
    d.text(xd[0] + 0.15, xd[1] - 0.3, "departure point x_d", size=12, anchor="start", fill=RED)
    return d


def bilinear():
    """Bilinear weights: each corner's weight is the area of the rectangle opposite it."""
    d = Drawing(-2.6, -0.9, 6.2, 4.1, unit=80, margin=10, title="Bilinear weights")
    s = 3.6  # the square between four centres, side one cell
    fx, fy = 0.35, 0.6
    px, py = fx * s, fy * s
    colours = {"a": "#d6e4f2", "b": "#f6e7c1", "d": "#dcefd8", "e": "#f3d9e0"}
    # Area opposite each corner: the corner c (bottom left) weighs (1 - fx)(1 - fy), the area top right.
    d.rect(px, py, s - px, s - py, fill=colours["a"], stroke="none")
    d.rect(0, py, px, s - py, fill=colours["b"], stroke="none")
    d.rect(px, 0, s - px, py, fill=colours["d"], stroke="none")
    d.rect(0, 0, px, py, fill=colours["e"], stroke="none")
    d.rect(0, 0, s, s, stroke=INK, width=1.5)
    d.line(px, 0, px, s, stroke=INK, dash="4 3")
    d.line(0, py, s, py, stroke=INK, dash="4 3")
    d.text((px + s) / 2, (py + s) / 2, "(1−f.x)(1−f.y)", size=13)
    d.text(px / 2, (py + s) / 2 + 0.1, "f.x", size=13)
    d.text(px / 2, (py + s) / 2 - 0.2, "(1−f.y)", size=13)
    d.text((px + s) / 2, py / 2, "(1−f.x) f.y", size=13)
    d.text(px / 2, py / 2, "f.x f.y", size=12)
    corners = [(0, 0, "φ(c)", "weight (1−f.x)(1−f.y)", colours["a"]), (s, 0, "φ(c+(1,0))", "weight f.x (1−f.y)", colours["b"]),
               (0, s, "φ(c+(0,1))", "weight (1−f.x) f.y", colours["d"]), (s, s, "φ(c+(1,1))", "weight f.x f.y", colours["e"])]
    for x, y, name, weight, colour in corners:
        d.dot(x, y, r=6, fill=INK)
        d.items.append(f'<circle cx="{d.X(x)}" cy="{d.Y(y)}" r="3.5" fill="{colour}"/>')
        side, anchor = (-0.18, "end") if x == 0 else (0.18, "start")
        d.text(x + side, y + 0.05, name, size=13, anchor=anchor, style='font-weight="bold"')
        d.text(x + side, y - 0.25, weight, size=12, anchor=anchor)
    d.dot(px, py, r=5, fill=RED)
    d.text(px + 0.1, py + 0.12, "p", size=14, anchor="start", fill=RED, style='font-weight="bold"')
    d.text(px / 2, -0.75, "f.x", size=12, fill=BLUE)
    d.line(0, -0.6, px, -0.6, stroke=BLUE, arrow=True)
    d.text(-0.5, py / 2, "f.y", size=12, fill=BLUE)
    d.line(-0.3, 0, -0.3, py, stroke=BLUE, arrow=True)
    return d


def ping_pong():
    """Two textures per field: a pass reads one and writes the other, then they swap."""
    d = Drawing(0, -0.2, 9.6, 4.2, unit=60, title="Ping-pong textures")

    def texture(x, y, name, role, colour):
        d.rect(x, y, 1.8, 1.2, fill=colour, stroke=INK, width=1.5, extra='rx="6"')
        d.text(x + 0.9, y + 0.7, name, size=15, style='font-weight="bold"')
        d.text(x + 0.9, y + 0.3, role, size=11)

    def step(y, label, read, write):
        d.text(0.1, y + 0.55, label, size=13, anchor="start", style='font-weight="bold"')
        texture(1.9, y, read, "read (sampler)", "#d6e4f2")
        d.rect(4.6, y + 0.2, 1.6, 0.8, fill="#f6e7c1", stroke=INK, extra='rx="14"')
        d.text(5.4, y + 0.5, "pass", size=13)
        texture(7.2, y, write, "written (target)", "#f3d9e0")
        d.line(3.7, y + 0.6, 4.55, y + 0.6, stroke=INK, width=1.5, arrow=True)
        d.line(6.2, y + 0.6, 7.15, y + 0.6, stroke=INK, width=1.5, arrow=True)

    step(2.6, "step n", "A", "B")
    step(0.4, "step n+1", "B", "A")
    d.line(8.1, 2.55, 3.0, 1.65, stroke=BLUE, width=1.2, arrow=True, dash="5 3")
    d.text(6.0, 2.25, "swap: what was written is read next", size=12, fill=BLUE, anchor="start")
    return d


def kernel_w(r, l):
    """The paper's kernel [GV12, eq. 8], zero at and beyond r = l."""
    return (math.exp(1 - r / l) - 1) / (math.e - 1) if r < l else 0.0


def splat_support():
    """One particle's support disc over the cell centres it reaches, with W at each, and the
    square the chapter's geometry shader draws around it, of half side l + 1/2 (every cell of the
    square runs the fragment shader)."""
    n, l = 9, 3.0
    px, py = 4.3, 4.6
    d = Drawing(0, -1.3, n + 4.4, n, unit=52, margin=16, title="One particle's support over the cell centres")
    grid(d, n, n, fill="#fdfdfb")
    # The geometry shader's quad: half side l + 1/2 about the particle (splat.geom).
    half = l + 0.5
    d.rect(px - half, py - half, 2 * half, 2 * half, fill="#f6e7c1", stroke=AMBER, width=1.5, extra='fill-opacity="0.45"')
    d.items.append(f'<circle cx="{d.X(px)}" cy="{d.Y(py)}" r="{l * d.unit:.2f}" fill="#d6e4f2" fill-opacity="0.6" '
                   f'stroke="{BLUE}" stroke-width="1.8"/>')
    for i in range(n):
        for j in range(n):
            x, y = i + 0.5, j + 0.5
            w = kernel_w(math.hypot(x - px, y - py), l)
            if w > 0:
                d.dot(x, y, r=2.5 + 4 * w, fill=RED)
                d.text(x, y + 0.2, f"{w:.2f}", size=10)
            else:
                d.dot(x, y, r=2, fill=GRID)
    touched = sum(kernel_w(math.hypot(i + 0.5 - px, j + 0.5 - py), l) > 0 for i in range(n) for j in range(n))
    d.dot(px, py, r=5.5, fill=INK)
    d.line(px, py, px + l * math.cos(0.5), py + l * math.sin(0.5), stroke=BLUE, width=1.5, arrow=True)
    d.text(px + (l + 0.3) * math.cos(0.5), py + (l + 0.3) * math.sin(0.5), "l", size=16, fill=BLUE,
           style='font-style="italic" font-weight="bold"')
    x = n + 0.3
    d.text(x, 8.3, "particle x_j at (4.3, 4.6)", size=12, anchor="start", style='font-weight="bold"')
    d.text(x, 7.9, "support radius l = 3 cells", size=12, anchor="start", fill=BLUE)
    d.text(x, 7.3, "at each cell centre x_i:", size=12, anchor="start")
    d.text(x, 6.9, "W(‖x_i − x_j‖, l) =", size=12, anchor="start", fill=RED)
    d.text(x, 6.5, "(e^(1 − r/l) − 1) / (e − 1)", size=12, anchor="start", fill=RED)
    d.text(x, 6.1, "(grey: r ≥ l, W = 0)", size=12, anchor="start")
    shaded = sum(abs(i + 0.5 - px) < half and abs(j + 0.5 - py) < half for i in range(n) for j in range(n))
    d.text(x, 5.3, "the rasterizer's quad", size=12, anchor="start", fill=AMBER, style='font-weight="bold"')
    d.text(x, 4.9, "half side l + ½: every cell", size=12, anchor="start")
    d.text(x, 4.5, f"in it runs the fragment", size=12, anchor="start")
    d.text(x, 4.1, f"shader ({shaded} here); those", size=12, anchor="start")
    d.text(x, 3.7, "outside the disc add 0", size=12, anchor="start")
    d.text(n / 2, -0.5, f"{touched} cell centres here, about π l² ≈ 28: a splat's cost grows with l²", size=12)
    d.text(n / 2, -1.0, "(the values are rounded to two digits)", size=11, fill=GRID)
    return d


def scatter_gather():
    """Scatter (each particle adds to the cells around it) against gather (each cell sums the
    particles around it, found through the bins of a counting sort, one bin a cell)."""
    n, l = 9, 1.8  # cells a panel, the support radius in cells
    d = Drawing(0, -1.9, 2 * n + 1.4, n + 0.5, unit=36, margin=14, title="Scatter against gather")
    rng = random.Random(4)
    particles = [(round(rng.uniform(0.2, n - 0.2), 2), round(rng.uniform(0.2, n - 0.2), 2)) for _ in range(30)]

    def panel(x0, title, lines):
        for i in range(n):
            for j in range(n):
                d.rect(x0 + i, j, 1, 1, fill="#fdfdfb")
        d.text(x0 + n / 2, -0.55, title, size=14, style='font-weight="bold"')
        for k, line in enumerate(lines):
            d.text(x0 + n / 2, -1.05 - 0.42 * k, line, size=11)

    def disc(x, y, fill):
        d.items.append(f'<circle cx="{d.X(x)}" cy="{d.Y(y)}" r="{l * d.unit:.2f}" fill="{fill}" fill-opacity="0.6" '
                       f'stroke="{BLUE}" stroke-width="1.5"/>')

    def arrow(xa, ya, xb, yb):  # from a to b, stopping short of b's dot
        r = math.hypot(xb - xa, yb - ya)
        d.line(xa, ya, xb - (xb - xa) * 0.14 / r, yb - (yb - ya) * 0.14 / r, stroke=RED, width=1.3, arrow=True)

    # Scatter: one particle writes into every cell centre of its disc.
    panel(0, "scatter (splat): particle → cells", ["each particle adds its W to the cells it covers;",
                                                   "two particles may add to one cell at the same time"])
    sx, sy = 4.3, 4.6
    disc(sx, sy, "#d6e4f2")
    for i in range(n):
        for j in range(n):
            x, y = i + 0.5, j + 0.5
            inside = math.hypot(x - sx, y - sy) < l
            if inside:
                arrow(sx, sy, x, y)
            d.dot(x, y, r=3 if inside else 2, fill=RED if inside else GRID)
    for p in particles:
        d.dot(*p, r=3.5, fill="#8a8f96")
    d.dot(sx, sy, r=5, fill=INK)

    # Gather: one cell centre reads every particle within l. The particles are binned by the cell
    # they are in (a counting sort), and the cell tests every particle of the square of bins that
    # can hold one within l of its centre: |c - b| < l + 1/2 along each axis (gather_sum.comp).
    x0 = n + 1.4
    panel(x0, "gather: cell ← particles", ["each cell sums the particles within l, looked for in the",
                                          "bins (cells) around its own, after a counting sort"])
    cx, cy = 4.5, 4.5
    reach = math.ceil(l + 0.5) - 1
    b0 = math.floor(cx) - reach
    side = 2 * reach + 1
    d.rect(x0 + b0, b0, side, side, fill="#f6e7c1", stroke=AMBER, width=1.8, extra='fill-opacity="0.5"')
    disc(x0 + cx, cy, "#dcefd8")
    for i in range(n):
        for j in range(n):
            d.dot(x0 + i + 0.5, j + 0.5, r=2, fill=GRID)
    for px, py in particles:
        tested = b0 <= px < b0 + side and b0 <= py < b0 + side
        if math.hypot(px - cx, py - cy) < l:
            arrow(x0 + px, py, x0 + cx, cy)
            d.dot(x0 + px, py, r=4, fill=INK)
        elif tested:
            d.items.append(f'<circle cx="{d.X(x0 + px)}" cy="{d.Y(py)}" r="3.5" fill="#fdfdfb" stroke="{INK}" stroke-width="1.3"/>')
        else:
            d.dot(x0 + px, py, r=3.5, fill="#c9ccd1")
    d.dot(x0 + cx, cy, r=5, fill=RED)
    d.text(x0 + n / 2, n + 0.25, f"shaded: the {side} × {side} bins searched; open dots: tested, too far", size=11, fill=INK)
    return d


def checkerboard():
    """The odd-even mode on a collocated grid: the central difference reads two cells of the same
    colour, so it sees no slope at all."""
    d = Drawing(-0.2, -3.5, 10.8, 5.4, unit=52, margin=16, title="The checkerboard the central gradient cannot see")
    nx, ny = 7, 5
    plus, minus = "#f3d9e0", "#d6e4f2"
    for i in range(nx):
        for j in range(ny):
            even = (i + j) % 2 == 0
            d.rect(i, j, 1, 1, fill=plus if even else minus)
            d.text(i + 0.5, j + 0.4, "+1" if even else "−1", size=12, fill=GRID)
    ci, cj = 3, 3
    d.rect(ci, cj, 1, 1, fill=plus, stroke=INK, width=2)
    d.text(ci + 0.5, cj + 0.4, "+1", size=14, style='font-weight="bold"')
    for i, j in ((ci - 1, cj), (ci + 1, cj), (ci, cj - 1), (ci, cj + 1)):
        d.rect(i, j, 1, 1, fill=minus, stroke=RED, width=2)
        d.text(i + 0.5, j + 0.4, "−1", size=14, fill=RED, style='font-weight="bold"')
    x = nx + 0.25
    d.text(x, 4.4, "p = (−1)^(i+j)", size=13, anchor="start", style='font-weight="bold"')
    d.text(x, 3.9, "the central difference", size=12, anchor="start")
    d.text(x, 3.5, "at the black cell reads", size=12, anchor="start")
    d.text(x, 3.1, "only the red ones:", size=12, anchor="start")
    d.text(x, 2.5, "(p(i+1) − p(i−1)) / 2Δx", size=12, anchor="start", fill=RED)
    d.text(x, 2.1, "= (−1 − (−1)) / 2Δx = 0", size=12, anchor="start", fill=RED)
    d.text(x, 1.4, "and so at every cell:", size=12, anchor="start")
    d.text(x, 1.0, "∇p = 0, no force", size=12, anchor="start", style='font-weight="bold"')
    # Below: one row of the same field as a profile, and the "slope" the stencil takes.
    base, amp = -1.7, 0.9
    d.line(-0.1, base, nx + 0.1, base, stroke=GRID)
    pts = [(i + 0.5, base + amp * (1 if (i + cj) % 2 == 0 else -1)) for i in range(nx)]
    path = " ".join(f"{d.X(x)},{d.Y(y)}" for x, y in pts)
    d.items.append(f'<polyline points="{path}" fill="none" stroke="{INK}" stroke-width="1.2"/>')
    for k, (x_, y_) in enumerate(pts):
        d.line(x_, base, x_, y_, stroke=GRID, dash="2 3")
        d.dot(x_, y_, r=4.5, fill=RED if k in (ci - 1, ci + 1) else (INK if k == ci else GRID))
    d.line(pts[ci - 1][0], pts[ci - 1][1], pts[ci + 1][0], pts[ci + 1][1], stroke=RED, width=2.2, dash="6 3")
    d.text(5.3, base - amp - 0.6, "the row j of the black cell: the zigzag is as steep as a grid can make it,", size=12)
    d.text(5.3, base - amp - 1.0, "yet the red chord from i−1 to i+1 is flat", size=12)
    d.text(x, base + 0.15, "a 5-point Laplacian", size=12, anchor="start", fill=BLUE)
    d.text(x, base - 0.25, "sees it: −8/Δx² × p", size=12, anchor="start", fill=BLUE)
    return d


def pulse_ring():
    """A density bump rings out: the front moves at the sound speed c, so it lies c·Δt further out
    at a later time."""
    d = Drawing(0, -0.9, 11.4, 5.2, unit=56, margin=14, title="The pulse's ring travels at the sound speed")
    cx, cy, r1, r2 = 2.5, 2.5, 1.1, 2.05
    d.rect(0, 0, 5, 5, fill=CELL, stroke=INK, width=1.2)
    for r, colour, dash, label in ((r1, BLUE, "5 3", "front at t₁"), (r2, RED, "", "front at t₂")):
        extra = f' stroke-dasharray="{dash}"' if dash else ""
        d.items.append(f'<circle cx="{d.X(cx)}" cy="{d.Y(cy)}" r="{r * d.unit:.2f}" fill="none" stroke="{colour}" '
                       f'stroke-width="2.4"{extra}/>')
    d.items.append(f'<circle cx="{d.X(cx)}" cy="{d.Y(cy)}" r="{0.35 * d.unit:.2f}" fill="{AMBER}" fill-opacity="0.55"/>')
    d.text(cx, cy - 0.1, "bump", size=11)
    angle = math.radians(35)
    d.line(cx + r1 * math.cos(angle), cy + r1 * math.sin(angle), cx + r2 * math.cos(angle), cy + r2 * math.sin(angle),
           stroke=INK, width=1.6, arrow=True)
    d.text(cx + 1.75 * math.cos(angle) - 0.15, cy + 1.75 * math.sin(angle) + 0.2, "c·(t₂ − t₁)", size=12, anchor="end")
    d.text(cx, r1 + cy + 0.12 - 2 * r1, "t₁", size=12, fill=BLUE)
    d.text(cx, cy - r2 + 0.12, "t₂", size=12, fill=RED)
    d.text(2.5, -0.5, "closed box, ρ = ρ0 + bump at t = 0, u = 0", size=12)
    # Right: the radial profile of ρ − ρ0 at the two times.
    ox, oy, w, h = 5.8, 1.2, 5.3, 2.9
    d.line(ox, oy, ox + w, oy, stroke=INK, width=1.2, arrow=True)
    d.line(ox, oy - 0.6, ox, oy + h, stroke=INK, width=1.2, arrow=True)
    d.text(ox + w, oy - 0.35, "r", size=13, anchor="end")
    d.text(ox + 0.12, oy + h - 0.15, "ρ − ρ0", size=12, anchor="start")
    scale = w / 3.0

    def profile(rf, amp):  # a front of width 0.28 at rf, with the 2D wake behind it
        pts = []
        for k in range(161):
            r = 3.0 * k / 160
            y = amp * math.exp(-((r - rf) / 0.28) ** 2) - 0.35 * amp * math.exp(-((r - rf + 0.45) / 0.35) ** 2)
            pts.append((ox + r * scale, oy + y))
        return " ".join(f"{d.X(x)},{d.Y(y)}" for x, y in pts)

    for rf, amp, colour, dash in ((r1, 1.9, BLUE, ' stroke-dasharray="5 3"'), (r2, 1.4, RED, "")):
        d.items.append(f'<polyline points="{profile(rf, amp)}" fill="none" stroke="{colour}" stroke-width="2"{dash}/>')
        d.line(ox + rf * scale, oy, ox + rf * scale, oy + amp, stroke=colour, dash="2 3")
        d.text(ox + rf * scale, oy - 0.35, "r₁" if rf == r1 else "r₂", size=12, fill=colour)
    d.line(ox + r1 * scale, oy + 2.35, ox + r2 * scale, oy + 2.35, stroke=INK, width=1.4, arrow=True)
    d.text((ox + (r1 + r2) / 2 * scale), oy + 2.5, "r₂ − r₁ = c (t₂ − t₁)", size=12)
    d.text(ox + w / 2, -0.5, "the peak of the front, measured at two times", size=12)
    return d


def smoke_grid():
    """Chapter 03's two grids: one velocity cell under 2 x 2 smoke cells. A smoke cell's centre is
    traced back through the velocity, read bilinearly between the coarse centres."""
    d = Drawing(-0.3, -0.9, 11.0, 4.4, unit=70, margin=14, title="A velocity cell over 2 x 2 smoke cells")
    n = 3  # velocity cells across the drawing; the smoke grid has 2n
    for i in range(2 * n):
        for j in range(2 * n):
            d.rect(i / 2, j / 2, 0.5, 0.5, fill="#f6f0e0", stroke="#d8cfb8", width=0.8)
    for i in range(n):
        for j in range(n):
            d.rect(i, j, 1, 1, fill="none", stroke=INK, width=1.6)
            d.dot(i + 0.5, j + 0.5, r=4.5, fill=BLUE)
    for i in range(2 * n):
        for j in range(2 * n):
            d.dot(i / 2 + 0.25, j / 2 + 0.25, r=2.2, fill=AMBER)
    # The middle velocity cell: its four smoke cells, one of them traced back.
    d.rect(1, 1, 1, 1, fill="none", stroke=RED, width=2.4)
    sx, sy = 1.75, 1.75
    ux, uy = 0.55, 0.85
    xd, yd = sx - ux, sy - uy
    d.dot(sx, sy, r=5, fill=INK)
    d.line(sx, sy, xd + 0.05, yd + 0.08, stroke=RED, width=2, arrow=True)
    d.dot(xd, yd, r=5, fill=RED)
    # The velocity at the smoke centre comes from the four coarse centres around it.
    for cx, cy in ((1.5, 1.5), (2.5, 1.5), (1.5, 2.5), (2.5, 2.5)):
        d.line(sx, sy, cx, cy, stroke=BLUE, width=1, dash="3 3")
    d.text(0, -0.4, "3 × 3 velocity cells (Δx), 6 × 6 smoke cells (Δx/2)", size=12, anchor="start")
    x = 3.4
    d.dot(x + 0.1, 3.55, r=4.5, fill=BLUE)
    d.text(x + 0.3, 3.5, "velocity and gas density ρ: one centre per cell", size=12, anchor="start")
    d.dot(x + 0.1, 3.1, r=2.5, fill=AMBER)
    d.text(x + 0.3, 3.05, "smoke, temperature, fuel: four centres per velocity cell", size=12, anchor="start")
    d.dot(x + 0.1, 2.55, r=5, fill=INK)
    d.text(x + 0.3, 2.5, "a smoke centre: its velocity is read bilinearly", size=12, anchor="start")
    d.text(x + 0.3, 2.15, "from the four velocity centres around it (dashed)", size=12, anchor="start")
    d.dot(x + 0.1, 1.65, r=5, fill=RED)
    d.text(x + 0.3, 1.6, "its departure point x − Δt u, where the smoke grid", size=12, anchor="start")
    d.text(x + 0.3, 1.25, "is read bilinearly in turn, between smoke centres", size=12, anchor="start")
    d.text(x + 0.3, 0.7, "the smoke's edges are twice as sharp, its memory four times", size=12, anchor="start")
    d.text(x + 0.3, 0.35, "the velocity's, and the flow solver never sees it", size=12, anchor="start")
    return d


def one_pass_stencil():
    """What one fragment of the one-pass shader reads: its own texel and its four neighbours for
    the centred differences, and the four texels around its departure point for the transport."""
    d = Drawing(-0.2, -0.6, 12.2, 5.3, unit=60, margin=14, title="What one fragment of the one-pass step reads")
    grid(d, 6, 5)
    ci, cj = 3, 2
    for i, j in ((ci + 1, cj), (ci - 1, cj), (ci, cj + 1), (ci, cj - 1)):
        d.rect(i, j, 1, 1, fill="#d6e4f2", stroke=BLUE, width=1.6)
    d.rect(ci, cj, 1, 1, fill="#f6e7c1", stroke=INK, width=2.2)
    d.text(ci + 0.5, cj + 0.42, "(u,v,ρ)", size=11)
    for name, (i, j) in (("E", (ci + 1, cj)), ("W", (ci - 1, cj)), ("N", (ci, cj + 1)), ("S", (ci, cj - 1))):
        d.text(i + 0.5, j + 0.42, name, size=13, fill=BLUE, style='font-weight="bold"')
    px, py = ci + 0.5, cj + 0.5
    xd, yd = 1.3, 3.7
    d.line(px, py, xd + 0.08, yd - 0.08, stroke=RED, width=2, arrow=True)
    i0, j0 = math.floor(xd - 0.5), math.floor(yd - 0.5)
    d.rect(i0 + 0.5, j0 + 0.5, 1, 1, fill="none", stroke=RED, width=1.2, extra='stroke-dasharray="4 3"')
    for di in (0, 1):
        for dj in (0, 1):
            d.dot(i0 + 0.5 + di, j0 + 0.5 + dj, r=4.5, fill=AMBER)
    d.dot(xd, yd, r=5, fill=RED)
    d.text(xd, yd + 0.55, "x − Δt u", size=12, fill=RED)
    x = 6.5
    lines = [("one fragment, one texel written:", INK, True),
             ("1. reads its texel and E, W, N, S", BLUE, False),
             ("   ∇ρ and ∇·u by centred differences", BLUE, False),
             ("2. reads the 4 texels around x − Δt u:", RED, False),
             ("   the carried velocity and density", RED, False),
             ("3. continuity: the compression −Δt ρ ∇·u", INK, False),
             ("4. viscosity from the same neighbours,", INK, False),
             ("   the push of the pressure, from ∇ρ,", INK, False),
             ("   the walls: no normal velocity", INK, False),
             ("it needs nothing another fragment writes", INK, True),
             ("in this step: no second pass", INK, True)]
    for k, (s, colour, bold) in enumerate(lines):
        d.text(x, 4.6 - 0.45 * k, s, size=12, anchor="start", fill=colour, style='font-weight="bold"' if bold else "")
    return d


def confinement(with_force):
    """Vorticity confinement [FSJ01]: a blob of vorticity, N pointing up the slope of |ω| towards
    its centre; with `with_force`, the force across N that spins the blob up (exercise 03.2's answer,
    so the page shows that version inside the solution)."""
    d = Drawing(-3.2, -3.4, 3.2 + (5.4 if not with_force else 5.4), 3.2, unit=62, margin=14,
                title="Vorticity confinement" + (": the force" if with_force else ": the vector N"))
    # |ω| as rings of a Gaussian blob turning counter-clockwise (ω > 0).
    for r, shade in ((2.6, "#f5eef6"), (2.0, "#ecdcef"), (1.4, "#dfc3e4"), (0.8, "#cfa6d6"), (0.35, "#b985c3")):
        d.items.append(f'<circle cx="{d.X(0)}" cy="{d.Y(0)}" r="{r * d.unit:.2f}" fill="{shade}" stroke="none"/>')
    d.text(0, -0.12, "ω > 0", size=12, style='font-weight="bold"')
    # The turning sense, an arc with an arrow.
    arc = [(0.55 * math.cos(a), 0.55 * math.sin(a)) for a in [math.radians(20 + 6 * k) for k in range(46)]]
    path = " ".join(f"{d.X(x)},{d.Y(y)}" for x, y in arc)
    d.items.append(f'<polyline points="{path}" fill="none" stroke="{INK}" stroke-width="1.4" marker-end="url(#arrow)"/>')
    for k in range(8):
        a = 2 * math.pi * k / 8 + 0.3
        r0 = 1.9
        x0, y0 = r0 * math.cos(a), r0 * math.sin(a)
        nx, ny = -math.cos(a), -math.sin(a)  # N: up the slope of |ω|, to the centre
        d.dot(x0, y0, r=3, fill=INK)
        d.line(x0, y0, x0 + 0.7 * nx, y0 + 0.7 * ny, stroke=BLUE, width=2, arrow=True)
        if with_force:
            fx, fy = ny, -nx  # N × ω ẑ with ω > 0: (N_y, −N_x) ω
            d.line(x0, y0, x0 + 0.8 * fx, y0 + 0.8 * fy, stroke=RED, width=2.2, arrow=True)
    x = 3.2
    d.text(x, 2.6, "the curl ω = ∂v/∂x − ∂u/∂y", size=12, anchor="start")
    d.text(x, 2.2, "(shaded: |ω|, largest at the centre)", size=12, anchor="start")
    d.line(x, 1.6, x + 0.6, 1.6, stroke=BLUE, width=2, arrow=True)
    d.text(x + 0.75, 1.55, "N = ∇|ω| / |∇|ω||, a unit vector", size=12, anchor="start", fill=BLUE)
    d.text(x + 0.75, 1.2, "pointing to the vortex's centre", size=12, anchor="start", fill=BLUE)
    if with_force:
        d.line(x, 0.5, x + 0.6, 0.5, stroke=RED, width=2.2, arrow=True)
        d.text(x + 0.75, 0.45, "f = ε Δx (N × ω): across N,", size=12, anchor="start", fill=RED)
        d.text(x + 0.75, 0.1, "turning the way the vortex turns", size=12, anchor="start", fill=RED)
        d.text(x, -0.7, "the force spins the gas around the blob", size=12, anchor="start")
        d.text(x, -1.05, "and so concentrates its vorticity;", size=12, anchor="start")
        d.text(x, -1.4, "along N it would only squeeze it", size=12, anchor="start")
    else:
        d.text(x, 0.4, "The force is built from N and ω:", size=12, anchor="start")
        d.text(x, 0.05, "which way it points is exercise 03.2", size=12, anchor="start")
    return d


DIAGRAMS = {"stencil.svg": lambda: stencil(False), "stencil-weights.svg": lambda: stencil(True),
            "cell-centres.svg": cell_centres, "backtrace.svg": backtrace,
            "bilinear.svg": bilinear, "ping-pong.svg": ping_pong,
            "checkerboard.svg": checkerboard, "pulse-ring.svg": pulse_ring,
            "splat-support.svg": splat_support, "scatter-gather.svg": scatter_gather,
            "smoke-grid.svg": smoke_grid, "one-pass-stencil.svg": one_pass_stencil,
            "confinement-n.svg": lambda: confinement(False), "confinement-force.svg": lambda: confinement(True)}


# ---- chapter 05 ---------------------------------------------------------------------------------

def arrow(d, x, y, u, v, colour, width=2.0, dash=""):
    d.line(x, y, x + u, y + v, stroke=colour, width=width, arrow=True, dash=dash)


def pic_flip_transfer():
    """One step of the liquid for one particle: its velocity splatted to the grid (u^n), the grid's
    forces (u^{n+1}), and the two ways back: PIC takes u^{n+1}(x_p), FLIP adds the change."""
    n = 4  # cells a panel
    gap = 1.3
    d = Drawing(0, -2.3, 3 * n + 2 * gap + 0.8, n + 0.9, unit=46, margin=14, title="PIC and FLIP: particle, grid, change, particle")
    px, py = 1.7, 2.25
    up = (0.9, 0.55)                      # the particle's own velocity
    rng = random.Random(5)
    others = [(rng.uniform(0.3, n - 0.3), rng.uniform(0.3, n - 0.3)) for _ in range(9)]
    # the grid's velocity before the forces: a smooth average, not the particle's own
    def before(i, j):
        return (0.55 + 0.06 * (j - 1.5), 0.35 - 0.05 * (i - 1.5))
    def after(i, j):
        u, v = before(i, j)
        return (u - 0.08 * (i - 1.5), v - 0.75)   # gravity (and a little pressure) in one step
    titles = ["1. splat: particles → grid uⁿ", "2. forces: uⁿ⁺¹ = uⁿ + dt a", "3. back to the particle"]
    for k in range(3):
        x0 = k * (n + gap)
        for i in range(n):
            for j in range(n):
                if k < 2:
                    d.rect(x0 + i, j, 1, 1, fill="#fdfdfb")
        d.text(x0 + n / 2, n + 0.45, titles[k], size=13, style='font-weight="bold"')
    # 1: the particles with their velocities, the grid's averaged velocity at the centres
    for (x, y) in others:
        d.dot(x, y, r=3, fill=GRID)
    d.dot(px, py, r=5.5, fill=INK)
    arrow(d, px, py, up[0], up[1], INK, width=2.4)
    d.text(px + up[0] + 0.1, py + up[1] + 0.1, "uₚ", size=13, anchor="start")
    for i in range(n):
        for j in range(n):
            u, v = before(i, j)
            arrow(d, i + 0.5, j + 0.5, 0.5 * u, 0.5 * v, BLUE, width=1.4)
    # 2: the grid after the forces, the old velocity dashed
    x0 = n + gap
    for i in range(n):
        for j in range(n):
            u, v = before(i, j)
            arrow(d, x0 + i + 0.5, j + 0.5, 0.5 * u, 0.5 * v, BLUE, width=1.0, dash="3 2")
            u, v = after(i, j)
            arrow(d, x0 + i + 0.5, j + 0.5, 0.5 * u, 0.5 * v, RED, width=1.6)
    d.text(x0 + n / 2, -0.45, "dashed uⁿ, solid uⁿ⁺¹: gravity, pressure", size=12)
    # 3: at the particle: its own velocity, u^{n+1}(x_p) (PIC), u_p plus the grid's gain (FLIP), the blend
    x0 = 2 * (n + gap)
    cx, cy = x0 + 0.5, 1.9
    upp = (0.3, 0.9)         # drawn steeper than panel 1's, so that the arrows stand apart
    old = (0.55, 0.35)
    new = (0.53, -0.40)
    flip = (upp[0] + new[0] - old[0], upp[1] + new[1] - old[1])
    r = 0.4  # drawn larger than the liquid's 0.05, so that the blend stands apart from FLIP
    blend = (r * new[0] + (1 - r) * flip[0], r * new[1] + (1 - r) * flip[1])
    s = 3.0
    d.dot(cx, cy, r=5.5, fill=INK)
    arrow(d, cx, cy, 2 * upp[0], 2 * upp[1], INK, width=1.4, dash="4 3")
    d.text(cx + 2 * upp[0] + 0.1, cy + 2 * upp[1], "uₚ (carried)", size=11, anchor="start")
    d.line(cx + 2 * upp[0], cy + 2 * upp[1], cx + s * flip[0], cy + s * flip[1], stroke=AMBER, width=1.2, dash="2 2")
    d.text(cx + 0.5 * (2 * upp[0] + s * flip[0]) + 0.12, cy + 0.5 * (2 * upp[1] + s * flip[1]), "+ gain", size=11, anchor="start", fill="#8a6a1c")
    for vec, colour, label, fill in ((new, RED, "PIC: uⁿ⁺¹(xₚ)", RED), (flip, AMBER, "FLIP: uₚ + gain", "#8a6a1c"),
                                      (blend, BLUE, "the blend", BLUE)):
        arrow(d, cx, cy, s * vec[0], s * vec[1], colour, width=2.4 if colour == BLUE else 2.0)
        d.text(cx + s * vec[0] + 0.12, cy + s * vec[1] - 0.12, label, size=11, anchor="start", fill=fill)
    d.text(x0 + n / 2, -0.45, "the grid's gain uⁿ⁺¹(xₚ) − uⁿ(xₚ), sampled at xₚ", size=12)
    d.text((3 * n + 2 * gap) / 2, -1.2, "the blend: a share r of PIC, 1 − r of FLIP     (r drawn as 0.4; the liquid's is 0.05)", size=13)
    d.text((3 * n + 2 * gap) / 2, -1.8, "PIC forgets uₚ and keeps only the grid's smoothed velocity; FLIP keeps uₚ and adds what the forces did", size=12)
    return d


def wall_density():
    """The splat's disc around a cell near the floor, cut by it: the share outside (wallFraction)
    is what the walls' density stands in for."""
    d = Drawing(-1.0, -3.6, 13.2, 5.2, unit=44, margin=14, title="The walls' density: the kernel's disc cut by a wall")
    l = 3.0
    # the box's floor at y = 0; cells above, the wall (hatched) below
    for i in range(-1, 8):
        for j in range(0, 5):
            d.rect(i, j, 1, 1, fill="#d6e4f2" if j < 3 else "#fdfdfb")
    d.rect(-1, -3.4, 9, 3.4, fill="#e4e2dc", stroke="none")
    for k in range(-1, 8):
        d.line(k, -3.4, k + 0.9, -0.1, stroke="#b9b5aa", width=1)
    d.line(-1, 0, 8, 0, stroke=INK, width=2.5)
    cx, cy = 3.5, 1.5  # the cell's centre, 1.5 cells above the floor
    # the disc: the part inside the box blue, outside amber
    steps = 90
    top = [(cx + l * math.cos(math.pi * k / steps), cy + l * math.sin(math.pi * k / steps)) for k in range(steps + 1)]
    ang = math.asin(-cy / l)  # where the circle meets y = 0
    arc_in = [(cx + l * math.cos(a), cy + l * math.sin(a)) for a in
              [ang + (math.pi - 2 * ang) * k / steps for k in range(steps + 1)]]
    arc_out = [(cx + l * math.cos(a), cy + l * math.sin(a)) for a in
               [math.pi - ang + (math.pi + 2 * ang) * k / steps for k in range(steps + 1)]]
    pts = " ".join(f"{d.X(x)},{d.Y(y)}" for x, y in arc_in)
    d.items.append(f'<polygon points="{pts}" fill="{BLUE}" fill-opacity="0.18" stroke="{BLUE}" stroke-width="1.8"/>')
    pts = " ".join(f"{d.X(x)},{d.Y(y)}" for x, y in arc_out)
    d.items.append(f'<polygon points="{pts}" fill="{AMBER}" fill-opacity="0.45" stroke="{AMBER}" stroke-width="1.8" stroke-dasharray="5 3"/>')
    d.dot(cx, cy, r=5, fill=INK)
    d.line(cx, cy, cx + l * math.cos(2.3), cy + l * math.sin(2.3), stroke=BLUE, width=1.5, arrow=True)
    d.text(cx + 0.55 * l * math.cos(2.3) - 0.2, cy + 0.55 * l * math.sin(2.3), "l", size=15, fill=BLUE,
           style='font-style="italic" font-weight="bold"')
    d.text(cx, -2.2, "outside the box: no particle can be here", size=12)
    d.text(cx, -2.65, "share of W outside = wallFraction", size=12, fill="#8a6a1c", style='font-weight="bold"')
    d.text(8.3, 4.4, "a liquid at rest fills", size=12, anchor="start")
    d.text(8.3, 4.0, "the blue part only:", size=12, anchor="start")
    d.text(8.3, 3.4, "ρ = ρ0 (1 − wallFraction)", size=12, anchor="start", fill=BLUE)
    d.text(8.3, 2.6, "the walls add what the", size=12, anchor="start")
    d.text(8.3, 2.2, "cut-away part would give:", size=12, anchor="start")
    d.text(8.3, 1.6, "ρ_walls = ρ0 · wallFraction", size=12, anchor="start", fill="#8a6a1c")
    d.text(8.3, 0.8, "so ρ + ρ_walls = ρ0 at", size=12, anchor="start")
    d.text(8.3, 0.4, "the floor as in the bulk:", size=12, anchor="start")
    d.text(8.3, 0.0, "no gradient, no pull", size=12, anchor="start")
    d.text(8.3, -0.4, "into the wall", size=12, anchor="start")
    d.text(3.5, -3.15, "the cell centre 1.5 cells above the floor, l = 3 cells", size=11)
    return d


def rk2_clamp():
    """The midpoint rule near a wall: the half step leaves the box, the midpoint is clamped back
    inside, the velocity is read there, and the whole step from x is clamped too."""
    d = Drawing(0, -1.2, 10.0, 5.6, unit=52, margin=14, title="RK2 with a clamp at the wall")
    wall = 6.0
    for i in range(6):
        for j in range(5):
            d.rect(i, j, 1, 1, fill="#fdfdfb")
    d.rect(wall, 0, 1.6, 5, fill="#e4e2dc", stroke="none")
    for k in range(-4, 5):
        d.line(wall, max(0, k), wall + 1.6, min(5, k + 1.6 + max(0, -k)), stroke="#b9b5aa", width=1)
    d.line(wall, 0, wall, 5, stroke=INK, width=2.5)
    d.text(wall + 0.8, 5.15, "wall", size=12)
    gap = 0.12  # drawn larger than the chapter's 0.01 cells
    x = (3.0, 1.2)
    u0 = (6.4, 1.2)          # velocity at x, times dt (cells)
    mid_free = (x[0] + 0.5 * u0[0], x[1] + 0.5 * u0[1])      # beyond the wall
    mid = (min(mid_free[0], wall - gap), mid_free[1])
    u1 = (3.4, 2.2)          # the velocity read at the clamped midpoint, times dt
    end_free = (x[0] + u1[0], x[1] + u1[1])
    end = (min(end_free[0], wall - gap), end_free[1])
    d.dot(*x, r=5.5, fill=INK)
    d.text(x[0] - 0.15, x[1] - 0.35, "x", size=14, style='font-style="italic"')
    arrow(d, x[0], x[1], 0.5 * u0[0], 0.5 * u0[1], GRID, width=1.6, dash="4 3")
    d.items.append(f'<circle cx="{d.X(mid_free[0])}" cy="{d.Y(mid_free[1])}" r="5" fill="none" stroke="{RED}" stroke-width="2"/>')
    d.text(mid_free[0] + 0.2, mid_free[1] - 0.45, "x + ½dt u(x):", size=11, anchor="start", fill=RED)
    d.text(mid_free[0] + 0.2, mid_free[1] - 0.8, "beyond the wall,", size=11, anchor="start", fill=RED)
    d.text(mid_free[0] + 0.2, mid_free[1] - 1.15, "no velocity there", size=11, anchor="start", fill=RED)
    d.line(mid_free[0], mid_free[1], mid[0], mid[1], stroke=RED, width=1.4, arrow=True)
    d.dot(*mid, r=5, fill=BLUE)
    d.text(4.6, 0.45, "the clamped midpoint x_mid", size=11, fill=BLUE)
    d.line(4.9, 0.65, mid[0] - 0.08, mid[1] - 0.1, stroke=BLUE, width=0.8)
    arrow(d, mid[0], mid[1], 0.35 * u1[0], 0.35 * u1[1], BLUE, width=2)
    d.text(mid[0] + 0.35 * u1[0] + 0.1, mid[1] + 0.35 * u1[1] + 0.1, "u(x_mid)", size=11, anchor="start", fill=BLUE)
    arrow(d, x[0], x[1], u1[0] * 0.97, u1[1] * 0.97, INK, width=1.2, dash="2 2")
    d.items.append(f'<circle cx="{d.X(end_free[0])}" cy="{d.Y(end_free[1])}" r="5" fill="none" stroke="{RED}" stroke-width="2"/>')
    d.line(end_free[0], end_free[1], end[0], end[1], stroke=RED, width=1.4, arrow=True)
    d.dot(*end, r=5.5, fill=INK)
    d.text(end[0] - 0.2, end[1] + 0.3, "x′ = C(x + dt u(x_mid))", size=12, anchor="end")
    d.text(5.0, -0.5, "every stage is clamped: C keeps a position WALL_GAP cells inside the walls (drawn wider)", size=12)
    d.text(5.0, -0.95, "the whole step starts from x, with the velocity read at the clamped midpoint", size=12)
    return d


DIAGRAMS.update({"pic-flip-transfer.svg": pic_flip_transfer, "wall-density.svg": wall_density, "rk2-clamp.svg": rk2_clamp})


def wall_fraction_1d(distance, l, lattice=40):
    """The share of the kernel's weight beyond one straight wall, for a cell centre `distance`
    cells from it (a midpoint rule over the disc, as pic_flip::wallFraction does per cell)."""
    inside = outside = 0.0
    steps = int(2 * l * lattice)
    for a in range(steps):
        for b in range(steps):
            ox, oy = -l + (a + 0.5) / lattice, -l + (b + 0.5) / lattice
            w = kernel_w(math.hypot(ox, oy), l)
            if oy < -distance:
                outside += w
            else:
                inside += w
    return outside / (inside + outside)


def wall_correction():
    """Chapter 06's wall correction: the disc cut by a wall (from above), and the height of a
    lake at rest across the last cells before the wall, as splatted and as corrected."""
    l = 3.0
    d = Drawing(-0.6, -4.4, 19.0, 5.4, unit=40, margin=14, title="The walls' correction of the splatted height")
    # Left: from above, the cells near the south wall and one cell's disc.
    for i in range(0, 8):
        for j in range(0, 5):
            d.rect(i, j, 1, 1, fill="#d6e4f2")
    d.rect(0, -3.4, 8, 3.4, fill="#e4e2dc", stroke="none")
    for k in range(0, 8):
        d.line(k, -3.4, k + 0.9, -0.1, stroke="#b9b5aa", width=1)
    d.line(0, 0, 8, 0, stroke=INK, width=2.5)
    cx, cy = 4.0, 1.5
    steps = 90
    ang = math.asin(-cy / l)
    arc_in = [(cx + l * math.cos(a), cy + l * math.sin(a)) for a in [ang + (math.pi - 2 * ang) * k / steps for k in range(steps + 1)]]
    arc_out = [(cx + l * math.cos(a), cy + l * math.sin(a)) for a in [math.pi - ang + (math.pi + 2 * ang) * k / steps for k in range(steps + 1)]]
    pts = " ".join(f"{d.X(x)},{d.Y(y)}" for x, y in arc_in)
    d.items.append(f'<polygon points="{pts}" fill="{BLUE}" fill-opacity="0.18" stroke="{BLUE}" stroke-width="1.8"/>')
    pts = " ".join(f"{d.X(x)},{d.Y(y)}" for x, y in arc_out)
    d.items.append(f'<polygon points="{pts}" fill="{AMBER}" fill-opacity="0.45" stroke="{AMBER}" stroke-width="1.8" stroke-dasharray="5 3"/>')
    d.dot(cx, cy, r=5, fill=INK)
    d.text(cx, 5.05, "from above: a cell 1.5 cells from the wall, l = 3", size=12)
    d.text(cx, -2.2, "beyond the wall: no particle", size=12)
    f = wall_fraction_1d(1.5, l)
    d.text(cx, -2.65, f"share of W out here: wallFraction = {f:.2f}", size=12, fill="#8a6a1c", style='font-weight="bold"')
    # Right: the height of a lake of depth H at rest, cell by cell towards the wall (x = distance).
    x0, y0, sx, sy = 9.6, -3.0, 1.0, 5.6  # origin of the plot, cells per unit, height H drawn sy units
    cells = 7
    d.line(x0, y0, x0 + cells * sx + 0.3, y0, stroke=INK, width=1.2)
    d.line(x0 + cells * sx, y0, x0 + cells * sx, y0 + 1.15 * sy, stroke=INK, width=2.5)
    d.rect(x0 + cells * sx, y0, 0.5, 1.15 * sy, fill="#e4e2dc", stroke="none")
    d.text(x0 + cells * sx + 0.25, y0 + 1.2 * sy, "wall", size=12)
    raw = []
    for k in range(cells):
        dist = cells - k - 0.5                     # the cell centre's distance from the wall, in cells
        frac = wall_fraction_1d(dist, l) if dist < l else 0.0
        raw.append(1 - frac)
    for k in range(cells):
        left = x0 + k * sx
        d.rect(left + 0.08, y0, 0.84 * sx, raw[k] * sy, fill=BLUE, stroke="none", extra='fill-opacity="0.35"')
        if raw[k] < 0.999:
            d.rect(left + 0.08, y0 + raw[k] * sy, 0.84 * sx, (1 - raw[k]) * sy, fill=AMBER, stroke=AMBER, extra='fill-opacity="0.5"')
            d.text(left + 0.5, y0 + raw[k] * sy - 0.35, f"{raw[k]:.2f}", size=10, fill=BLUE)
    d.line(x0, y0 + sy, x0 + cells * sx, y0 + sy, stroke=INK, width=1.5, dash="6 3")
    d.text(x0 - 0.1, y0 + sy, "H", size=13, anchor="end", style='font-style="italic"')
    d.text(x0 - 0.1, y0, "0", size=11, anchor="end")
    d.text(x0 + cells * sx / 2, y0 - 0.5, "the last cells before the wall (a lake of depth H at rest)", size=11)
    d.text(x0 + cells * sx / 2, y0 + 1.32 * sy, "blue: the splat, H (1 − wallFraction)", size=12, fill=BLUE)
    d.text(x0 + cells * sx / 2, -4.1, "× 1 / (1 − wallFraction) gives the amber share back: H up to the wall", size=12, fill="#8a6a1c")
    return d


def depth_average():
    """A column of shallow water over uneven ground, side view: the surface s = h + b, the
    hydrostatic pressure growing with depth, and the push from the deeper side."""
    d = Drawing(-0.4, -0.9, 14.4, 6.4, unit=44, margin=14, title="Depth averaging: a column of water over the ground")
    def b(x):
        return 0.8 + 0.6 * math.exp(-((x - 9.5) / 1.8) ** 2) + 0.05 * x
    def s(x):
        return 4.2 - 0.16 * x + 0.25 * math.sin(0.9 * x)
    xs = [k * 0.1 for k in range(0, 141)]
    ground = " ".join(f"{d.X(x)},{d.Y(b(x))}" for x in xs)
    d.items.append(f'<polygon points="{d.X(0)},{d.Y(-0.5)} {ground} {d.X(14)},{d.Y(-0.5)}" fill="#e4e2dc" stroke="{INK}" stroke-width="1.8"/>')
    water = " ".join(f"{d.X(x)},{d.Y(s(x))}" for x in xs) + " " + " ".join(f"{d.X(x)},{d.Y(b(x))}" for x in reversed(xs))
    d.items.append(f'<polygon points="{water}" fill="{BLUE}" fill-opacity="0.16" stroke="none"/>')
    d.items.append('<polyline points="' + " ".join(f"{d.X(x)},{d.Y(s(x))}" for x in xs) + f'" fill="none" stroke="{BLUE}" stroke-width="2.2"/>')
    # The column at x = 4.5: its depth h, the ground b, the surface s.
    xc, w = 4.5, 0.8
    d.rect(xc - w / 2, b(xc), w, s(xc) - b(xc), fill="none", stroke=INK, width=1.4, extra='stroke-dasharray="4 3"')
    # pressure arrows on the column's left side, growing linearly with depth below the surface
    for k in range(1, 6):
        z = s(xc) - k * (s(xc) - b(xc)) / 5.6
        p = 0.28 * (s(xc) - z)
        d.line(xc - w / 2 - p, z, xc - w / 2, z, stroke=RED, width=1.6, arrow=True)
    for k in range(1, 6):
        z = s(xc + w) - k * (s(xc + w) - b(xc + w)) / 5.6
        p = 0.28 * (s(xc + w) - z)
        d.line(xc + w / 2 + p, z, xc + w / 2, z, stroke=RED, width=1.0, arrow=True)
    d.text(xc - w / 2 - 1.2, s(xc) - 0.3, "p = ρ g (s − z)", size=12, anchor="end", fill=RED)
    d.line(xc + 1.6, b(xc), xc + 1.6, s(xc), stroke=INK, width=1, arrow=True)
    d.line(xc + 1.6, s(xc), xc + 1.6, b(xc), stroke=INK, width=1, arrow=True)
    d.text(xc + 1.75, (b(xc) + s(xc)) / 2, "h", size=15, anchor="start", style='font-style="italic"')
    d.line(xc - 2.6, -0.5, xc - 2.6, b(xc - 2.6), stroke=GRID, width=1, arrow=True)
    d.text(xc - 2.45, b(xc - 2.6) / 2, "b = h_ground", size=12, anchor="start", fill="#5f6368")
    d.text(12.4, s(12.4) + 0.35, "s = h + b", size=13, fill=BLUE)
    d.text(9.6, b(9.6) + 0.45, "ground", size=12, fill="#5f6368")
    d.line(0.2, -0.5, 0.2, 0.6, stroke=INK, width=1.2, arrow=True)
    d.text(0.35, 0.45, "z", size=13, anchor="start", style='font-style="italic"')
    d.text(7.0, 6.05, "the surface is higher on the left: the left side of the column is pressed harder, at every depth", size=12)
    d.text(7.0, 5.6, "summed over the depth, the net push is −ρ g h ∂s/∂x: per unit mass, −g ∂s/∂x", size=12, fill=RED)
    return d


def mesh_normal_idea():
    """The mesh's normal at a vertex: the two tangents of the displayed surface along x and y,
    and the vector perpendicular to both (exercise 06.2's idea, not its formula)."""
    d = Drawing(-0.6, -1.6, 15.6, 6.6, unit=46, margin=14, title="The mesh normal from two tangents")
    def z(x, y):
        return 1.2 + 0.9 * math.sin(0.9 * x + 0.3) * math.cos(0.7 * y - 0.6) + 0.12 * x
    def P(x, y, h):  # an oblique view: y recedes up and to the right
        return (x + 0.62 * y, 0.42 * y + h)
    def pt(x, y, h):
        X, Y = P(x, y, h)
        return f"{d.X(X)},{d.Y(Y)}"
    nx_, ny_ = 8, 5
    for j in range(ny_ + 1):
        d.items.append('<polyline points="' + " ".join(pt(i * 0.25, j, z(i * 0.25, j)) for i in range(4 * nx_ + 1)) +
                       f'" fill="none" stroke="{BLUE}" stroke-width="1" stroke-opacity="0.55"/>')
    for i in range(nx_ + 1):
        d.items.append('<polyline points="' + " ".join(pt(i, j * 0.25, z(i, j * 0.25)) for j in range(4 * ny_ + 1)) +
                       f'" fill="none" stroke="{BLUE}" stroke-width="1" stroke-opacity="0.55"/>')
    xv, yv = 4, 2
    zv = z(xv, yv)
    e = 1e-4
    a = (z(xv + e, yv) - z(xv - e, yv)) / (2 * e)
    b = (z(xv, yv + e) - z(xv, yv - e)) / (2 * e)
    # the neighbours the slopes are measured from, east and west, north and south
    for (i, j) in ((xv - 1, yv), (xv + 1, yv), (xv, yv - 1), (xv, yv + 1)):
        X, Y = P(i, j, z(i, j))
        d.dot(X, Y, r=3.5, fill=AMBER)
    X0, Y0 = P(xv, yv, zv)
    d.dot(X0, Y0, r=5, fill=INK)
    def vec(v, colour, label, dx_=0.12, dy_=0.1, anchor="start"):
        X1, Y1 = P(xv + v[0], yv + v[1], zv + v[2])
        d.line(X0, Y0, X1, Y1, stroke=colour, width=2.6, arrow=True)
        d.text(X1 + dx_, Y1 + dy_, label, size=13, anchor=anchor, fill=colour, style='font-weight="bold"')
    L = 1.6
    vec((L, 0, L * a), RED, "t_x")
    vec((0, L, L * b), "#8a6a1c", "t_y", dy_=0.15)
    n = (-a, -b, 1.0)
    norm = math.sqrt(sum(c * c for c in n))
    vec(tuple(2.2 * c / norm for c in n), INK, "n")
    d.text(11.6, 5.9, "t_x: one step along x,", size=12, anchor="start", fill=RED)
    d.text(11.6, 5.5, "rising by the slope along x", size=12, anchor="start", fill=RED)
    d.text(11.6, 4.9, "t_y: the same along y", size=12, anchor="start", fill="#8a6a1c")
    d.text(11.6, 4.3, "n: perpendicular to both,", size=12, anchor="start")
    d.text(11.6, 3.9, "their cross product, made", size=12, anchor="start")
    d.text(11.6, 3.5, "of length 1, pointing up", size=12, anchor="start")
    d.text(11.6, 2.7, "amber: the neighbours the", size=12, anchor="start", fill="#8a6a1c")
    d.text(11.6, 2.3, "slopes are measured from", size=12, anchor="start", fill="#8a6a1c")
    d.text(7.0, -1.2, "the mesh: z = height_scale · (h + h_ground) at every cell centre, the light's brightness from n", size=12)
    return d


DIAGRAMS.update({"wall-correction.svg": wall_correction, "depth-average.svg": depth_average, "mesh-normal.svg": mesh_normal_idea})


# ---- chapter 07: obstacles as signed distance functions ------------------------------------

def lattice(phi, box, n):
    """phi at the corners of an n x m lattice over box = (x0, y0, x1, y1), m as the box's shape."""
    x0, y0, x1, y1 = box
    m = max(2, round(n * (y1 - y0) / (x1 - x0)))
    hx, hy = (x1 - x0) / n, (y1 - y0) / m
    return box, hx, hy, [[phi(x0 + i * hx, y0 + j * hy) for i in range(n + 1)] for j in range(m + 1)]


def contour_lines(lat, level):
    """The level set phi = level of a lattice by marching squares, its segments chained into
    polylines (so that a dashed line's dashes run on)."""
    (x0, y0, _, _), hx, hy, vals = lat
    segs = []
    for j in range(len(vals) - 1):
        for i in range(len(vals[0]) - 1):
            corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
            pts = []
            for k in range(4):
                (ia, ja), (ib, jb) = corners[k], corners[(k + 1) % 4]
                va, vb = vals[ja][ia] - level, vals[jb][ib] - level
                if (va < 0) != (vb < 0):
                    t = va / (va - vb)
                    pts.append((round(x0 + (ia + t * (ib - ia)) * hx, 6), round(y0 + (ja + t * (jb - ja)) * hy, 6)))
            segs += [pts[:2], pts[2:]] if len(pts) == 4 else ([pts] if len(pts) == 2 else [])
    ends = {}
    for k, (a, b) in enumerate(segs):
        ends.setdefault(a, []).append(k)
        ends.setdefault(b, []).append(k)
    used, lines = set(), []
    for k in range(len(segs)):
        if k in used:
            continue
        used.add(k)
        line = list(segs[k])
        for forward in (True, False):
            while True:
                tip = line[-1] if forward else line[0]
                nxt = [q for q in ends[tip] if q not in used]
                if not nxt:
                    break
                used.add(nxt[0])
                a, b = segs[nxt[0]]
                other = b if a == tip else a
                line.append(other) if forward else line.insert(0, other)
        lines.append(line)
    return lines


def contour(d, lat, level, colour, width=1.4, dash="", opacity=1.0):
    dashes = f' stroke-dasharray="{dash}"' if dash else ""
    path = "".join("M" + "L".join(f"{d.X(x)},{d.Y(y)}" for x, y in line) for line in contour_lines(lat, level))
    d.items.append(f'<path d="{path}" fill="none" stroke="{colour}" stroke-width="{width}"{dashes} '
                   f'stroke-opacity="{opacity}" stroke-linecap="round" stroke-linejoin="round"/>')


def capsule_phi(x, y, ax, ay, bx, by, r):
    """The signed distance to a capsule: the segment a-b, thickened by r."""
    vx, vy = bx - ax, by - ay
    t = max(0.0, min(1.0, ((x - ax) * vx + (y - ay) * vy) / (vx * vx + vy * vy)))
    return math.hypot(x - ax - t * vx, y - ay - t * vy) - r


def sdf_level_sets():
    """A capsule's distance function: its outline phi = 0, the level sets inside and out, and the
    gradient (the normal) at a few points: perpendicular to the level sets, unit length."""
    d = Drawing(0, -1.0, 13.8, 6.2, unit=46, margin=14, title="A signed distance function: level sets and normal")
    ax, ay, bx, by, r = 2.6, 2.4, 6.4, 3.6, 1.0
    phi = lambda x, y: capsule_phi(x, y, ax, ay, bx, by, r)
    box = (0.0, 0.0, 9.0, 6.0)
    # the solid, shaded: a thick round-capped line is exactly a capsule
    d.items.append(f'<line x1="{d.X(ax)}" y1="{d.Y(ay)}" x2="{d.X(bx)}" y2="{d.Y(by)}" stroke="#e4e2dc" '
                   f'stroke-width="{2 * r * d.unit:.2f}" stroke-linecap="round"/>')
    lat = lattice(phi, box, 90)
    contour(d, lat, -0.5, GRID, width=1.2, dash="4 3")
    for level in (0.5, 1.0, 1.5, 2.0):
        contour(d, lat, level, BLUE, width=1.2)
    contour(d, lat, 0.0, INK, width=2.4)
    d.text(4.5, 3.05, "φ < 0", size=14, style='font-weight="bold"')
    d.text(4.5, 2.55, "inside", size=12)
    labels = {0.5: "φ = 0.5", 1.0: "1", 1.5: "1.5", 2.0: "2"}
    for level, s in labels.items():  # on the line from the segment's middle, straight down-right
        nx, ny = 0.287, -0.958       # the unit normal of the segment, pointing down and right
        mx, my = (ax + bx) / 2 + nx * (r + level), (ay + by) / 2 + ny * (r + level)
        d.text(mx + 0.12, my - 0.05, s, size=11, anchor="start", fill=BLUE)
    d.text(6.2, 3.5, "−0.5", size=11, fill=GRID)
    # the normal at a few points: grad phi, a unit vector, from the nearest point of the segment
    e = 1e-5
    for (x, y) in ((4.2, 5.1), (1.0, 1.4), (7.9, 4.6), (6.9, 1.9), (3.0, 0.6)):
        gx = (phi(x + e, y) - phi(x - e, y)) / (2 * e)
        gy = (phi(x, y + e) - phi(x, y - e)) / (2 * e)
        d.dot(x, y, r=3.5, fill=RED)
        d.line(x, y, x + 0.9 * gx, y + 0.9 * gy, stroke=RED, width=2.2, arrow=True)
    d.text(9.5, 5.6, "φ(x): the distance from x to", size=12, anchor="start")
    d.text(9.5, 5.2, "the outline, negative inside", size=12, anchor="start")
    d.text(9.5, 4.5, "black: φ = 0, the surface", size=12, anchor="start")
    d.text(9.5, 4.1, "blue: φ = 0.5, 1, 1.5, 2", size=12, anchor="start", fill=BLUE)
    d.text(9.5, 3.7, "grey dashed: φ = −0.5", size=12, anchor="start", fill=GRID)
    d.text(9.5, 3.0, "red: n = ∇φ, |∇φ| = 1,", size=12, anchor="start", fill=RED)
    d.text(9.5, 2.6, "across the level sets,", size=12, anchor="start", fill=RED)
    d.text(9.5, 2.2, "away from the obstacle", size=12, anchor="start", fill=RED)
    d.text(9.5, 1.5, "equal steps of φ, equal", size=12, anchor="start")
    d.text(9.5, 1.1, "gaps: an exact distance", size=12, anchor="start")
    d.text(6.9, -0.55, "a capsule: the segment, thickened by r = 1 (every level set is a wider or thinner capsule)", size=12)
    return d


def union_true_distance(circle, rect, samples=240):
    """The exact signed distance to the union of a circle (cx, cy, r) and an axis-aligned box
    (x0, y0, x1, y1), by brute force over points of the union's outline."""
    cx, cy, r = circle
    x0, y0, x1, y1 = rect
    inside_c = lambda x, y: math.hypot(x - cx, y - cy) < r - 1e-9
    inside_b = lambda x, y: x0 + 1e-9 < x < x1 - 1e-9 and y0 + 1e-9 < y < y1 - 1e-9
    outline = []
    for k in range(samples):
        a = 2 * math.pi * k / samples
        p = (cx + r * math.cos(a), cy + r * math.sin(a))
        if not inside_b(*p):
            outline.append(p)
    per_side = samples // 4
    for k in range(per_side):
        t = k / per_side
        for p in ((x0 + t * (x1 - x0), y0), (x1, y0 + t * (y1 - y0)), (x1 - t * (x1 - x0), y1), (x0, y1 - t * (y1 - y0))):
            if not inside_c(*p):
                outline.append(p)
    def phi(x, y):
        dist = min(math.hypot(x - px, y - py) for px, py in outline)
        return -dist if (inside_c(x, y) or inside_b(x, y)) else dist
    return phi


def sdf_algebra():
    """Two shapes, their union min(a, b) and the circle less the box max(a, -b); in the union, the
    level set phi = -0.45 of min(a, b) against the true distance's: exact outside, not inside."""
    w, gap = 4.6, 0.6
    d = Drawing(0, -1.6, 3 * w + 2 * gap, 4.6, unit=50, margin=14, title="The algebra of distance functions: union and subtraction")
    circle = (1.8, 1.9, 1.25)
    rect = (2.2, 0.7, 3.9, 2.5)
    a = lambda x, y: math.hypot(x - circle[0], y - circle[1]) - circle[2]
    def b(x, y):
        qx = abs(x - (rect[0] + rect[2]) / 2) - (rect[2] - rect[0]) / 2
        qy = abs(y - (rect[1] + rect[3]) / 2) - (rect[3] - rect[1]) / 2
        return math.hypot(max(qx, 0), max(qy, 0)) + min(max(qx, qy), 0)
    titles = ["a (circle), b (box)", "union: min(a, b)", "subtraction: max(a, −b)"]
    for k in range(3):
        x0 = k * (w + gap)
        d.rect(x0, 0, w, 3.8, fill="#fdfdfb", stroke=GRID)
        d.text(x0 + w / 2, 4.15, titles[k], size=13, style='font-weight="bold"')
    def circle_el(dx, fill, stroke, dash=""):
        dashes = f' stroke-dasharray="{dash}"' if dash else ""
        d.items.append(f'<circle cx="{d.X(circle[0] + dx)}" cy="{d.Y(circle[1])}" r="{circle[2] * d.unit:.2f}" '
                       f'fill="{fill}" stroke="{stroke}" stroke-width="1.6"{dashes}/>')
    def rect_el(dx, fill, stroke, dash=""):
        extra = f'stroke-dasharray="{dash}"' if dash else ""
        d.rect(rect[0] + dx, rect[1], rect[2] - rect[0], rect[3] - rect[1], fill=fill, stroke=stroke, width=1.6, extra=extra)
    # 1: the two shapes, each its own outline
    circle_el(0, "#d6e4f2", BLUE)
    rect_el(0, "#f6e7c1", AMBER)
    d.items[-1] = d.items[-1].replace('fill="#f6e7c1"', 'fill="#f6e7c1" fill-opacity="0.75"')
    d.text(1.0, 1.8, "a < 0", size=12, fill=BLUE)
    d.text(3.35, 1.05, "b < 0", size=12, fill="#8a6a1c")
    # 2: the union, its outline from min(a, b); inside, min's level set against the true one
    dx = w + gap
    u = lambda x, y: min(a(x - dx, y), b(x - dx, y))
    circle_el(dx, "#e4e2dc", "none")
    rect_el(dx, "#e4e2dc", "none")
    true = union_true_distance(circle, rect, samples=160)
    contour(d, lattice(lambda x, y: true(x - dx, y), (dx + 0.3, 0.4, dx + 4.2, 3.4), 56), -0.45, AMBER, width=3.2, opacity=0.8)
    lat = lattice(u, (dx, 0, dx + w, 3.8), 90)
    contour(d, lat, -0.45, BLUE, width=1.6, dash="5 3")
    contour(d, lat, 0.0, INK, width=2.2)
    contour(d, lat, 0.35, BLUE, width=1.2)
    d.text(dx + w / 2, -0.4, "outside (φ = 0.35, blue): exact", size=11, fill=BLUE)
    d.text(dx + w / 2, -0.8, "inside, φ = −0.45: min(a, b) dashed,", size=11, fill=BLUE)
    d.text(dx + w / 2, -1.2, "the true distance amber: not the same", size=11, fill="#8a6a1c")
    # 3: the circle less the box: draw the circle, then the box over it in the background colour
    dx = 2 * (w + gap)
    circle_el(dx, "#e4e2dc", "none")
    rect_el(dx, "#fdfdfb", "none")
    s = lambda x, y: max(a(x - dx, y), -b(x - dx, y))
    contour(d, lattice(s, (dx, 0, dx + w, 3.8), 90), 0.0, INK, width=2.2)
    rect_el(dx, "none", AMBER, dash="4 3")
    d.text(dx + w / 2, -0.4, "b carves its shape out of a", size=11)
    d.text(dx + w / 2, -0.8, "(dashed: where b was)", size=11, fill="#8a6a1c")
    return d


def boundary_band():
    """The grid around a circular obstacle: the cells inside (phi < 0), the band of fluid cells whose
    centre is within a cell of the surface (0 <= phi < dx), and the normal at the band's centres."""
    nx, ny = 13, 9
    d = Drawing(0, -1.2, nx + 5.2, ny + 0.3, unit=40, margin=14, title="The boundary cells on the grid")
    cx, cy, r = 5.6, 4.3, 2.45
    phi = lambda x, y: math.hypot(x - cx, y - cy) - r
    for i in range(nx):
        for j in range(ny):
            p = phi(i + 0.5, j + 0.5)
            fill = "#c9c6bd" if p < 0 else ("#f6e7c1" if p < 1 else "#fdfdfb")
            d.rect(i, j, 1, 1, fill=fill)
    d.items.append(f'<circle cx="{d.X(cx)}" cy="{d.Y(cy)}" r="{r * d.unit:.2f}" fill="none" stroke="{INK}" stroke-width="2.2"/>')
    for i in range(nx):
        for j in range(ny):
            x, y = i + 0.5, j + 0.5
            p = phi(x, y)
            if p < 0:
                d.dot(x, y, r=2.5, fill="#6d6a62")
            elif p < 1:
                g = ((x - cx) / (p + r), (y - cy) / (p + r))
                d.dot(x, y, r=2.5, fill=INK)
                d.line(x, y, x + 0.55 * g[0], y + 0.55 * g[1], stroke=RED, width=1.7, arrow=True)
            else:
                d.dot(x, y, r=1.8, fill=GRID)
    x = nx + 0.4
    d.rect(x, 7.6, 0.6, 0.6, fill="#c9c6bd")
    d.text(x + 0.8, 7.75, "inside, φ < 0:", size=12, anchor="start")
    d.text(x + 0.8, 7.3, "the obstacle's velocity", size=12, anchor="start")
    d.text(x + 0.8, 6.9, "(smoke: and ρ0)", size=12, anchor="start")
    d.rect(x, 5.6, 0.6, 0.6, fill="#f6e7c1")
    d.text(x + 0.8, 5.75, "the band, 0 ≤ φ < Δx:", size=12, anchor="start")
    d.text(x + 0.8, 5.3, "the normal velocity", size=12, anchor="start")
    d.text(x + 0.8, 4.9, "relative to it removed", size=12, anchor="start")
    d.rect(x, 3.6, 0.6, 0.6, fill="#fdfdfb")
    d.text(x + 0.8, 3.75, "the rest: untouched", size=12, anchor="start")
    d.line(x, 2.5, x + 0.6, 2.5, stroke=RED, width=1.7, arrow=True)
    d.text(x + 0.8, 2.4, "n = ∇φ / |∇φ|", size=12, anchor="start", fill=RED)
    d.text(x + 0.8, 2.0, "at the band's centres", size=12, anchor="start", fill=RED)
    d.text((nx + 5) / 2, -0.6, "each cell is judged by φ at its centre; the outline (black) cuts through cells", size=12)
    return d


def moving_wall():
    """The velocity at a moving wall: the fluid's u, the obstacle's u_o, the relative velocity
    u - u_o split along the normal and the surface; the normal part goes, u keeps the rest."""
    d = Drawing(-0.4, -1.3, 13.0, 5.6, unit=48, margin=14, title="The boundary condition at a moving wall")
    # the obstacle: below the line y = 0.8, moving right and up-ish (u_o)
    d.rect(-0.4, -0.2, 8.4, 1.0, fill="#e4e2dc", stroke="none")
    for k in range(8):
        d.line(-0.4 + k, -0.2, 0.4 + k, 0.78, stroke="#b9b5aa", width=1)
    d.line(-0.4, 0.8, 8.0, 0.8, stroke=INK, width=2.5)
    d.text(0.2, 0.1, "obstacle", size=12, anchor="start")
    p = (2.4, 2.5)                     # the cell centre, in the band
    n = (0.0, 1.0)
    u = (3.0, -2.0)                    # the fluid, heading into the wall
    uo = (1.6, 1.2)                    # the obstacle there: moving right, and up into the fluid
    rel = (u[0] - uo[0], u[1] - uo[1])
    approach = rel[0] * n[0] + rel[1] * n[1]
    new = (u[0] - approach * n[0], u[1] - approach * n[1])
    d.dot(*p, r=5, fill=INK)
    arrow(d, p[0], p[1], 0, 1.2, INK, width=2.0)
    d.text(p[0] - 0.15, p[1] + 1.1, "n", size=14, anchor="end", style='font-weight="bold"')
    arrow(d, p[0], p[1], *u, BLUE, width=2.4)
    d.text(p[0] + u[0] + 0.1, p[1] + u[1] + 0.05, "u", size=14, anchor="start", fill=BLUE, style='font-weight="bold"')
    arrow(d, p[0], p[1], *uo, RED, width=2.0, dash="5 3")
    d.text(p[0] + uo[0] + 0.1, p[1] + uo[1] + 0.05, "u_o", size=13, anchor="start", fill=RED)
    arrow(d, p[0], p[1], *new, AMBER, width=2.8)
    d.text(p[0] + new[0] + 0.1, p[1] + new[1] + 0.15, "u′", size=14, anchor="start", fill="#8a6a1c", style='font-weight="bold"')
    d.line(p[0] + u[0], p[1] + u[1], p[0] + new[0], p[1] + new[1], stroke=GRID, width=1.2, dash="2 2")
    d.text(p[0] + u[0] + 0.15, p[1] + 0.5 * (u[1] + new[1]), "− ((u − u_o)·n) n", size=12, anchor="start", fill=GRID)
    arrow(d, 6.2, -0.1, 0.5 * uo[0], 0.5 * uo[1], RED, width=2.4)
    d.text(6.2 + 0.5 * uo[0] + 0.1, 0.0, "u_o", size=12, anchor="start", fill=RED)
    x = 8.5
    d.text(x, 4.9, "in the obstacle's frame the", size=12, anchor="start")
    d.text(x, 4.5, "fluid moves at u − u_o; it", size=12, anchor="start")
    d.text(x, 4.1, "may slide along the wall,", size=12, anchor="start")
    d.text(x, 3.7, "not cross it:", size=12, anchor="start")
    d.text(x, 3.1, "(u′ − u_o) · n = 0", size=13, anchor="start", style='font-weight="bold"')
    d.text(x, 2.4, "u′ keeps u's part along", size=12, anchor="start", fill="#8a6a1c")
    d.text(x, 2.0, "the wall and takes the", size=12, anchor="start", fill="#8a6a1c")
    d.text(x, 1.6, "wall's normal speed", size=12, anchor="start", fill="#8a6a1c")
    d.text(x, 0.9, "here the wall advances into", size=12, anchor="start", fill=RED)
    d.text(x, 0.5, "the fluid: u′ is pushed", size=12, anchor="start", fill=RED)
    d.text(x, 0.1, "ahead of it, upwards", size=12, anchor="start", fill=RED)
    d.text(6.2, -0.95, "a cell of the band above a wall moving right and up (u_o); its normal n points into the fluid", size=12)
    return d


DIAGRAMS.update({"sdf-level-sets.svg": sdf_level_sets, "sdf-algebra.svg": sdf_algebra,
                 "boundary-band.svg": boundary_band, "moving-wall.svg": moving_wall})


# ---- chapter 08: going 3D --------------------------------------------------------------------

def oblique(x, y, z, depth=0.45, angle=math.radians(35)):
    """A 3D point (x right, y up, z into the page) drawn in cavalier-like oblique projection."""
    return x + depth * z * math.cos(angle), y + depth * z * math.sin(angle)


def polygon(d, points, fill="none", stroke=GRID, width=1.0, opacity=1.0):
    path = " ".join(f"{d.X(x)},{d.Y(y)}" for x, y in points)
    d.items.append(f'<polygon points="{path}" fill="{fill}" stroke="{stroke}" stroke-width="{width}" '
                   f'fill-opacity="{opacity}"/>')


def layered_pass():
    """A full-volume pass: one quad drawn per layer of the 3D texture, instanced; the geometry
    shader sends instance k's triangles to layer k (gl_Layer), where each fragment is one cell."""
    n, layers = 4, 4
    d = Drawing(-0.6, -1.6, 16.2, 7.4, unit=42, margin=14, title="A full-volume pass, one quad per layer")
    colours = ["#dfe9f5", "#cfe0f1", "#bcd3ec", "#a9c6e6"]
    for k in reversed(range(layers)):
        corners = [oblique(0, 0, 2.6 * k), oblique(n, 0, 2.6 * k), oblique(n, n, 2.6 * k), oblique(0, n, 2.6 * k)]
        polygon(d, corners, fill=colours[k], stroke=INK, width=1.2)
        for i in range(1, n):
            a, b = oblique(i, 0, 2.6 * k), oblique(i, n, 2.6 * k)
            d.line(*a, *b, stroke=GRID)
            a, b = oblique(0, i, 2.6 * k), oblique(n, i, 2.6 * k)
            d.line(*a, *b, stroke=GRID)
        lx, ly = oblique(n + 0.15, 0.25, 2.6 * k)
        d.text(lx, ly, f"layer z = {k}", size=12, anchor="start")
    # the cell a fragment computes, on layer 1
    cx, cy = oblique(2.5, 1.5, 2.6)
    d.dot(cx, cy, r=4.5, fill=RED)
    d.text(cx - 0.2, cy - 0.55, "(i, j, 1)", size=12, anchor="end", fill=RED)
    x = 10.4
    d.text(x, 6.8, "one draw call, instanced", size=13, anchor="start", style='font-weight="bold"')
    d.text(x, 6.3, "instance k: a quad over", size=12, anchor="start")
    d.text(x, 5.9, "the whole slice", size=12, anchor="start")
    arrow(d, x + 1.0, 5.6, 0, -0.5, INK, width=1.4)
    d.text(x, 4.7, "geometry shader:", size=12, anchor="start", style='font-weight="bold"')
    d.text(x, 4.3, "gl_Layer = k", size=12, anchor="start", fill=BLUE)
    d.text(x, 3.9, "(and hands k on)", size=12, anchor="start")
    arrow(d, x + 1.0, 3.6, 0, -0.5, INK, width=1.4)
    d.text(x, 2.7, "fragment: one cell", size=12, anchor="start", style='font-weight="bold"')
    d.text(x, 2.3, "(i, j) from gl_FragCoord,", size=12, anchor="start")
    d.text(x, 1.9, "its z from the layer", size=12, anchor="start")
    d.text(7.8, -1.1, "the framebuffer holds the whole 3D texture (layered); each layer is drawn like a 2D pass", size=12)
    return d


def ray_march():
    """A ray through the volume, seen from the side: it enters the box at t_near and leaves at
    t_far (the slab test), and is sampled at evenly spaced points between, nearest first; the
    light reaching each sample comes through the volume towards the light."""
    d = Drawing(-4.6, -1.5, 14.6, 6.6, unit=40, margin=14, title="Ray casting through the volume")
    d.rect(0, 0, 6, 6, fill=CELL, stroke=INK, width=1.6)
    # a blob of smoke inside
    d.items.append(f'<ellipse cx="{d.X(3.3)}" cy="{d.Y(3.0)}" rx="{1.9 * d.unit:.1f}" ry="{1.3 * d.unit:.1f}" '
                   f'fill="#8c8c94" fill-opacity="0.35" stroke="none"/>')
    eye = (-3.8, 1.2)
    direction = (1.0, 0.42)
    norm = math.hypot(*direction)
    direction = (direction[0] / norm, direction[1] / norm)
    # the slab test against x in [0, 6], y in [0, 6]
    tx = sorted(((0 - eye[0]) / direction[0], (6 - eye[0]) / direction[0]))
    ty = sorted(((0 - eye[1]) / direction[1], (6 - eye[1]) / direction[1]))
    near, far = max(tx[0], ty[0]), min(tx[1], ty[1])
    at = lambda t: (eye[0] + t * direction[0], eye[1] + t * direction[1])
    d.line(*eye, *at(near), stroke=INK, width=1.2, dash="4 3")
    d.line(*at(near), *at(far), stroke=INK, width=1.6)
    d.line(*at(far), *at(far + 0.9), stroke=INK, width=1.2, dash="4 3", arrow=True)
    d.dot(*eye, r=5, fill=INK)
    d.text(eye[0], eye[1] - 0.55, "camera", size=12)
    d.dot(*at(near), r=4, fill=BLUE)
    d.text(at(near)[0] - 0.15, at(near)[1] + 0.3, "t_near", size=12, anchor="end", fill=BLUE)
    d.dot(*at(far), r=4, fill=BLUE)
    d.text(at(far)[0] + 0.15, at(far)[1] - 0.45, "t_far", size=12, anchor="start", fill=BLUE)
    steps = 9
    for s in range(steps):
        t = near + (s + 0.5) * (far - near) / steps
        x, y = at(t)
        d.dot(x, y, r=3, fill=RED)
        if s in (2, 4, 6):
            arrow(d, x, y, 1.1, 1.6, AMBER, width=1.3, dash="3 2")
    d.text(at(near + 0.5 * (far - near) / steps)[0] + 0.1, at(near + 0.5 * (far - near) / steps)[1] - 0.45,
           "1st", size=11, anchor="start", fill=RED)
    d.text(3.0, 5.3, "towards the light", size=11, anchor="end", fill="#8a6a1c")
    x = 8.4
    d.text(x, 6.1, "the slab test: where the ray", size=12, anchor="start")
    d.text(x, 5.7, "enters and leaves the box", size=12, anchor="start")
    d.text(x, 4.9, "samples at even spacing,", size=12, anchor="start", fill=RED)
    d.text(x, 4.5, "steps of them across the box;", size=12, anchor="start", fill=RED)
    d.text(x, 4.1, "the nearest is composited first,", size=12, anchor="start", fill=RED)
    d.text(x, 3.7, "and the march can stop once", size=12, anchor="start", fill=RED)
    d.text(x, 3.3, "nothing behind can show", size=12, anchor="start", fill=RED)
    d.text(x, 2.5, "each sample is lit by what", size=12, anchor="start", fill="#8a6a1c")
    d.text(x, 2.1, "light the smoke between it", size=12, anchor="start", fill="#8a6a1c")
    d.text(x, 1.7, "and the light lets through", size=12, anchor="start", fill="#8a6a1c")
    d.text(3.0, -0.9, "the volume seen from the side: one ray of one pixel", size=12)
    return d


def splat_support_3d():
    """The 3D splat: a particle's support is a ball of radius l cells; it meets the layers whose
    centres lie within l of it, and on each the quad drawn need only cover the disc where the
    ball cuts that layer, whose radius shrinks away from the particle's own layer."""
    l, reach = 2.5, 2
    d = Drawing(-3.0, -2.8, 16.6, 8.6, unit=38, margin=14, title="The 3D splat's support")
    for k in range(-reach, reach + 1):
        r = math.sqrt(l * l - k * k)
        ox, oy = -2.2 + 0.9 * (k + reach), 1.45 * (k + reach) - 1.0
        corners = [(ox - 0.6, oy - 0.75), (ox + 6.2, oy - 0.75), (ox + 7.4, oy + 0.85), (ox + 0.6, oy + 0.85)]
        polygon(d, corners, fill="#eef1ea", stroke=GRID, width=1.0, opacity=0.92)
        cx, cy = ox + 3.4, oy + 0.05
        d.items.append(f'<ellipse cx="{d.X(cx)}" cy="{d.Y(cy)}" rx="{0.95 * r * d.unit:.1f}" ry="{0.26 * r * d.unit:.1f}" '
                       f'fill="{BLUE}" fill-opacity="0.22" stroke="{BLUE}" stroke-width="1.3"/>')
        name = "layer k" if k == 0 else f"layer k {'+' if k > 0 else '−'} {abs(k)}"
        d.text(ox + 7.6, oy - 0.05, name, size=12, anchor="start")
        if k == 0:
            d.dot(cx, cy, r=4.5, fill=RED)
            d.text(cx + 0.25, cy + 0.12, "particle", size=11, anchor="start", fill=RED)
    x = 11.4
    d.text(x, 7.6, "a ball of radius l cells", size=12, anchor="start", style='font-weight="bold"')
    d.text(x, 7.2, "meets the layers whose", size=12, anchor="start")
    d.text(x, 6.8, "centres lie within l of it", size=12, anchor="start")
    d.text(x, 6.4, "(2l + 1 of them at most,", size=12, anchor="start")
    d.text(x, 6.0, "for a whole l)", size=12, anchor="start")
    d.text(x, 5.2, "on each, the quad covers", size=12, anchor="start", fill=BLUE)
    d.text(x, 4.8, "the disc the ball cuts;", size=12, anchor="start", fill=BLUE)
    d.text(x, 4.4, "it shrinks away from", size=12, anchor="start", fill=BLUE)
    d.text(x, 4.0, "the particle's layer", size=12, anchor="start", fill=BLUE)
    d.text(x, 3.2, "each fragment weighs its", size=12, anchor="start")
    d.text(x, 2.8, "cell by the 3D distance", size=12, anchor="start")
    d.text(6.8, -2.45, f"one particle's instances, one per layer it meets (here l = {l}: {2 * reach + 1} layers)", size=12)
    return d


def box_pass():
    """A box pass: an emitter's ball touches a few layers and, in each, a few rows and columns;
    the draw's instances start at the box's first layer (u_firstLayer) and stop at its last, and
    a scissor keeps each layer's triangle to the box's cells. The fragments add into the field in
    place by blending; every other cell keeps what it holds."""
    n, layers, gap = 6, 6, 1.5
    first, last, cols, rows = 1, 3, (2, 5), (1, 4)  # the box: layers 1..3, columns 2..4, rows 1..3

    def at(i, j, k):  # cell corner (i, j) of layer k: x to the right, y into the page, layers up
        return 0.9 * i + 0.55 * j, 0.2 * j + gap * k

    d = Drawing(-3.8, -1.4, 18.4, 9.4, unit=38, margin=14, title="A box pass: only the cells an emitter's ball reaches")
    for k in reversed(range(layers)):
        inside = first <= k <= last
        polygon(d, [at(0, 0, k), at(n, 0, k), at(n, n, k), at(0, n, k)], fill="#e3ecf6" if inside else CELL,
                stroke=INK if inside else GRID, width=1.1)
        for i in range(1, n):
            d.line(*at(i, 0, k), *at(i, n, k), stroke=GRID)
            d.line(*at(0, i, k), *at(n, i, k), stroke=GRID)
        if inside:
            polygon(d, [at(cols[0], rows[0], k), at(cols[1], rows[0], k), at(cols[1], rows[1], k), at(cols[0], rows[1], k)],
                    fill=BLUE, stroke=BLUE, width=1.8, opacity=0.45)
        d.text(at(n, n, k)[0] + 0.3, at(n, 0, k)[1] + 0.5, f"layer {k}" + (": drawn" if inside else ""), size=12, anchor="start",
               fill=BLUE if inside else GRID)
    # the ball, centred in the box's middle layer, reaching the layers above and below
    cx, cy = at(3.5, 2.5, 2)
    d.items.append(f'<circle cx="{d.X(cx)}" cy="{d.Y(cy)}" r="{1.55 * d.unit:.1f}" fill="{AMBER}" fill-opacity="0.18" '
                   f'stroke="{AMBER}" stroke-width="1.4" stroke-dasharray="5 3"/>')
    d.dot(cx, cy, r=4, fill=AMBER)
    d.line(cx - 1.55, cy, -0.4, cy, stroke=AMBER, width=1.2)
    d.text(-0.5, cy - 0.1, "the emitter's ball", size=12, anchor="end", fill=AMBER)
    x = 12.0
    d.text(x, 8.8, "one draw call, instanced", size=13, anchor="start", style='font-weight="bold"')
    d.text(x, 8.4, "from the box's first layer", size=12, anchor="start")
    d.text(x, 8.0, "(u_firstLayer) to its last", size=12, anchor="start", fill=BLUE)
    arrow(d, x + 1.0, 7.7, 0, -0.5, INK, width=1.4)
    d.text(x, 6.8, "scissor: on each layer,", size=12, anchor="start", style='font-weight="bold"')
    d.text(x, 6.4, "the box's rows and columns", size=12, anchor="start")
    arrow(d, x + 1.0, 6.1, 0, -0.5, INK, width=1.4)
    d.text(x, 5.2, "fragment: what the ball", size=12, anchor="start", style='font-weight="bold"')
    d.text(x, 4.8, "adds to its cell, blended", size=12, anchor="start")
    d.text(x, 4.4, "onto what the cell holds", size=12, anchor="start")
    d.text(x, 3.6, "every other cell is", size=12, anchor="start", fill=GRID)
    d.text(x, 3.2, "never written", size=12, anchor="start", fill=GRID)
    d.text(7.3, -1.0, "the cost is the box's cells, not the volume's: the same field, changed in place", size=12)
    return d


DIAGRAMS.update({"layered-pass.svg": layered_pass, "box-pass.svg": box_pass, "ray-march.svg": ray_march,
                 "splat-support-3d.svg": splat_support_3d})


# ---- chapter 09 ----------------------------------------------------------------------------------

def neighbour_grid():
    """WCSPH's neighbour grid: cells as wide as the kernel's support 2h, a particle's support
    circle inside the 3 x 3 cells around its own, and the counting sort's arrays for the cells
    of one row: the counts, the exclusive prefix sum (start) and the sorted indices."""
    across, rows = 5, 4
    rng = random.Random(9)
    pts = []
    for j in range(rows):
        for i in range(across):
            for _ in range(rng.randint(1, 3)):
                pts.append((i + 0.15 + 0.7 * rng.random(), j + 0.15 + 0.7 * rng.random()))
    d = Drawing(-0.4, -3.9, 11.6, 4.6, unit=52, margin=14, title="The neighbour grid and its counting sort")
    me = (2.45, 1.55)
    for j in range(rows):
        for i in range(across):
            near = abs(i - int(me[0])) <= 1 and abs(j - int(me[1])) <= 1
            d.rect(i, j, 1, 1, fill=CELL if near else "none", stroke=GRID)
    d.rect(int(me[0]), int(me[1]), 1, 1, fill="none", stroke=INK, width=2)
    d.items.append(f'<circle cx="{d.X(me[0])}" cy="{d.Y(me[1])}" r="{1.0 * d.unit:.1f}" fill="{BLUE}" fill-opacity="0.12" '
                   f'stroke="{BLUE}" stroke-width="1.3"/>')
    for x, y in pts:
        inside = math.hypot(x - me[0], y - me[1]) < 1.0
        d.dot(x, y, r=3.2, fill=BLUE if inside else GRID)
    d.dot(me[0], me[1], r=4.5, fill=RED)
    d.line(me[0], me[1], me[0] + 1.0, me[1], stroke=BLUE, width=1.2)
    d.text(me[0] + 0.5, me[1] + 0.1, "2h", size=12, fill=BLUE)
    d.text(2.5, 4.25, "cells 2h wide: all of a particle's neighbours lie in the 3 x 3 cells around its own", size=12)
    x = 5.6
    d.text(x, 3.6, "each step, three passes:", size=12, anchor="start", style='font-weight="bold"')
    d.text(x, 3.1, "count   each particle adds 1 to its cell", size=12, anchor="start")
    d.text(x, 2.7, "            (an atomic add: its rank there)", size=12, anchor="start")
    d.text(x, 2.2, "scan     start[c] = counts before cell c", size=12, anchor="start")
    d.text(x, 1.7, "scatter sorted[start[cell] + rank] = particle", size=12, anchor="start")
    d.text(x, 0.9, "then density and forces loop over the", size=12, anchor="start", fill=BLUE)
    d.text(x, 0.5, "3 x 3 cells' lists, testing |x_i - x_j| < 2h", size=12, anchor="start", fill=BLUE)
    # The arrays of the bottom row's cells.
    counts = [sum(1 for px, py in pts if int(py) == 0 and int(px) == i) for i in range(across)]
    start = [sum(counts[:i]) for i in range(across)] + [sum(counts)]
    d.text(-0.3, -0.7, "bottom row, cells 0-4:", size=12, anchor="start", style='font-weight="bold"')
    for label, values, y in (("counts", counts, -1.5), ("start", start, -2.3)):
        d.text(-0.3, y + 0.28, label, size=12, anchor="start")
        for k, v in enumerate(values):
            d.rect(1.6 + k * 0.8, y, 0.8, 0.6, fill=CELL if label == "start" else "none", stroke=GRID)
            d.text(2.0 + k * 0.8, y + 0.2, str(v), size=12)
    d.text(-0.3, -2.82, "sorted", size=12, anchor="start")
    for k in range(sum(counts)):
        cell = next(i for i in range(across) if start[i] <= k < start[i + 1])
        d.rect(1.6 + k * 0.5, -3.1, 0.5, 0.6, fill=CELL if cell % 2 == 0 else "none", stroke=GRID)
        d.text(1.85 + k * 0.5, -2.9, f"c{cell}", size=10)
    d.text(8.4, -2.0, "start is the exclusive prefix sum", size=12, anchor="start")
    d.text(8.4, -2.4, "of counts; cell c's particles are", size=12, anchor="start")
    d.text(8.4, -2.8, "sorted[start[c] .. start[c+1] - 1]", size=12, anchor="start")
    return d


DIAGRAMS.update({"neighbour-grid.svg": neighbour_grid})
# ---- chapter 10: how a scene becomes a solver ------------------------------------------------

def solver_assembly():
    """A scene file on the left: its `solver` picks the chapter, its `effects` list the effects;
    each effect, when built, makes its fields (named after it) and adds its passes at the stages
    of the step, which runs top to bottom; the solver's own passes sit between the stages."""
    d = Drawing(0, 0, 13, 8.2, unit=56, title="How a scene becomes a solver: the solver, its effects, their fields and passes")
    # The scene.
    d.rect(0.2, 2.6, 3.2, 4.6, fill=CELL, stroke=INK)
    for k, line in enumerate(['solver = "smoke"', 'effects = ["smoke",', '  "temperature",', '  "buoyancy"]', "[[emitter]] ...", "[params] ..."]):
        d.text(0.4, 6.7 - 0.62 * k, line, size=12, anchor="start", style='font-family="DejaVu Sans Mono, monospace"')
    d.text(1.8, 7.5, "the scene file", size=13)
    # The chapter, picked by solver.
    d.rect(4.3, 6.2, 3.6, 1.0, fill="#e4ecf5", stroke=BLUE)
    d.text(6.1, 6.6, "chapter 07's smoke (03 + obstacles)", size=11, fill=BLUE)
    d.line(3.4, 6.7, 4.3, 6.7, stroke=BLUE, width=1.6, arrow=True)
    # The effects that run, each with its fields.
    effects = [("smoke", "smoke x2 (smoke grid)"), ("temperature", "temperature x2"), ("buoyancy", "no field")]
    for k, (name, fields) in enumerate(effects):
        y = 4.9 - 1.2 * k
        d.rect(4.3, y, 3.6, 0.9, fill="#f6efe0", stroke=AMBER)
        d.text(4.45, y + 0.55, name, size=12, anchor="start", fill=INK, style='font-weight="bold"')
        d.text(4.45, y + 0.2, "fields: " + fields, size=10, anchor="start")
        d.line(3.4, 5.3 - 0.05 * k, 4.3, y + 0.45, stroke=AMBER, width=1.2, arrow=True)
    d.text(6.1, 1.2, "each built effect makes its fields", size=11)
    d.text(6.1, 0.8, "(freed when it is switched off)", size=11)
    # The step, stage by stage.
    d.rect(9.0, 0.6, 3.8, 6.8, fill="none", stroke=INK)
    d.text(10.9, 7.6, "the step, top to bottom", size=13)
    rows = [("Sources", "smoke: emit", AMBER), ("", "temperature: emit + cool", AMBER), ("Forces", "buoyancy", AMBER),
            ("Flow", "one pass", BLUE), ("Transport", "smoke: advect", AMBER), ("", "temperature: advect", AMBER)]
    for k, (stage, name, colour) in enumerate(rows):
        y = 6.7 - 1.0 * k
        if stage:
            d.text(9.1, y + 0.32, stage, size=10, anchor="start", fill=GRID)
        d.rect(10.1, y, 2.5, 0.6, fill="#fdfdfb", stroke=colour, width=1.4)
        d.text(11.35, y + 0.2, name, size=10)
    for k, target in ((0, 6.7), (1, 5.7), (2, 4.7)):
        d.line(7.9, 5.35 - 1.2 * k, 10.1, target + 0.3, stroke=AMBER, width=1.0, arrow=True, dash="4,3")
    d.text(10.9, 0.2, "amber: an effect's pass (its name in --describe); blue: the solver's own", size=10)
    return d


DIAGRAMS.update({"solver-assembly.svg": solver_assembly})


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    os.makedirs(out, exist_ok=True)
    for name, make in DIAGRAMS.items():
        with open(os.path.join(out, name), "w", encoding="utf-8") as f:
            f.write(make().svg())
    print(f"wrote {len(DIAGRAMS)} diagrams into {out}")


if __name__ == "__main__":
    main()
