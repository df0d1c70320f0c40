#!/usr/bin/env python3
"""Geometry of a granular landslide on a 45 degree slope, for LIGGGHTS.

The slope rises to the left, x + z = crest, and meets the still water
level at the shoreline x = shore (crest = depth + shore).  The pile is a
right isosceles wedge of grains against a vertical gate, on the slope,
under a horizontal top level; the grains start on a lattice inside it and
settle (in a first coupled run) into it.

Writes, into the DEM directory given:
  slope.stl     the slope, a little wider than the tank (or than
                --slopeWidth), and with --floor the basin's floor out to
                that x (so that LIGGGHTS measures the grains' contacts with
                it as with the slope)
  gate.stl      the vertical gate that holds the pile until t = 0
  pile.liggghts create_atoms commands for the grains
  geometry.txt  the numbers, for the READMEs and plots

Usage:
  landslideGeometry.py --dir DEM --depth 0.30 --shore 0.127 --width 0.101
                       --grains 202 --diameter 0.012 --top -0.072
  (--top: the pile's top level relative to still water, negative below;
   or --foot: its lowest level, the gate's foot on the slope, relative to
   still water (a subaerial pile for foot >= 0);
   --width: the pile's width between its side walls at y = 0 and width)
"""

import argparse
import math
from pathlib import Path

PACKING = 0.6           # solid fraction of a settled pile


def stl(path, name, quads):
    """ASCII STL of quadrilaterals, each as two triangles."""
    lines = ["solid " + name]
    for a, b, c, d in quads:
        for tri in ((a, b, c), (a, c, d)):
            u = [tri[1][i] - tri[0][i] for i in range(3)]
            v = [tri[2][i] - tri[0][i] for i in range(3)]
            n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                 u[0] * v[1] - u[1] * v[0])
            lines.append(" facet normal %g %g %g" % n)
            lines.append("  outer loop")
            lines += ["   vertex %.9g %.9g %.9g" % p for p in tri]
            lines.append("  endloop")
            lines.append(" endfacet")
    lines.append("endsolid " + name)
    Path(path).write_text("\n".join(lines) + "\n")


def slab_spacing(width, d):
    """The lattice of a slab of particles of diameter d in a slice of the
    given width: (gap, row, ny, dy), gap the spacing along the slope
    (1.02 d), row that of the staggered rows normal to it, ny the
    particles across the slice (touching) and dy their spacing."""
    gap = 1.02 * d
    ny = max(1, int(width / d + 1e-9))
    return gap, gap * math.sqrt(3) / 2, ny, width / ny


def slab_lattice(width, d, depth, nrow, nalong, offset=0.0, scale=1.0,
                 spacing=None):
    """Centres of a slab of particles on a slope rising to the left at 45
    degrees, x + z = depth (the still water level meets it at x = 0): nrow
    staggered rows off the slope, nalong particles along it behind the
    slab's front face, which is normal to the slope and `offset` up it
    from the shoreline, slab_spacing's ny across the slice; the centres at
    `scale` times these lengths.  `spacing`: (gap, row) along the slope
    and between the rows instead of slab_spacing's (no closer)."""
    gap, row, ny, dy = slab_spacing(width, d)
    if spacing is not None:
        assert spacing[0] >= gap * (1 - 1e-9) and \
            spacing[1] >= row * (1 - 1e-9), "a spacing closer than touching"
        gap, row = spacing
    t = (1 / math.sqrt(2), -1 / math.sqrt(2))       # down the slope (x, z)
    n = (1 / math.sqrt(2), 1 / math.sqrt(2))        # out of it
    points = []
    for r in range(nrow):
        eta = 0.505 * d + r * row
        shift = 0.5 * gap * (r % 2)
        for i in range(nalong):
            xi = -(offset + 0.5 * gap + i * gap + shift)  # behind the front
            for j in range(ny):
                points.append((scale * (xi * t[0] + eta * n[0]),
                               scale * (j + 0.5) * dy,
                               scale * (depth + xi * t[1] + eta * n[1])))
    return points


def write(out, depth, shore, width, grains, diameter, top=None,
          slopeWidth=None, floor=None, foot=None):
    out = Path(out)
    crest = depth + shore           # slope height at x = 0
    toe = crest                     # where the slope meets z = 0

    # The wedge holds the grains at PACKING: legs of length L
    area = grains * math.pi / 6 * diameter**3 / (PACKING * width)
    L = math.sqrt(2 * area)
    zTop = depth + (top if foot is None else foot + L)  # the pile's top
    gate = (crest - zTop) + L       # the slope meets the top at crest - zTop

    m = 0.01
    span = width if slopeWidth is None else slopeWidth
    quads = [((0, -m, crest), (toe, -m, 0), (toe, span + m, 0),
              (0, span + m, crest))]
    if floor is not None:
        quads.append(((toe, -m, 0), (floor, -m, 0), (floor, span + m, 0),
                      (toe, span + m, 0)))
    stl(out / "slope.stl", "slope", quads)
    zGate = crest - gate - 0.02
    stl(out / "gate.stl", "gate",
        [((gate, -m, zGate), (gate, width + m, zGate),
          (gate, width + m, zTop + 0.1), (gate, -m, zTop + 0.1))])

    # Lattice of spacing s against the gate and at least r above the slope,
    # lowest first; looser than the pile, it reaches above the top level
    s = 1.04 * diameter
    r = diameter / 2
    ny = int((width - diameter) / s) + 1
    y0 = 0.5 * (width - (ny - 1) * s)
    xs = [gate - r - 0.001 - i * s for i in range(int(L / s) + 2)]
    z0 = crest - xs[0] + r * math.sqrt(2)
    candidates = []
    for k in range(100):
        z = z0 + k * s
        for x in xs:
            if (x + z - crest) / math.sqrt(2) >= r and x > r:
                candidates += [(z, x, y0 + j * s) for j in range(ny)]
    candidates.sort()
    if len(candidates) < grains:
        raise SystemExit("landslideGeometry.py: no room for %d grains"
                         % grains)
    pile = candidates[:grains]

    lines = ["# %d grains of %g m on a lattice behind the gate "
             "(landslideGeometry.py)" % (grains, diameter)]
    lines += ["create_atoms 1 single %.6f %.6f %.6f units box"
              % (x, y, z) for z, x, y in pile]
    (out / "pile.liggghts").write_text("\n".join(lines) + "\n")

    (out / "geometry.txt").write_text(
        "depth %.6g\nshoreline %.6g\ncrest %.6g\ntoe %.6g\n"
        "gate %.6g\npileTop %.6g\nwedgeLeg %.6g\ngrains %d\n"
        "diameter %.6g\n"
        % (depth, shore, crest, toe, gate, zTop, L, grains, diameter))

    print("landslideGeometry.py: depth %.3f m, slope toe x = %.3f m, gate"
          " x = %.4f m, pile top %.3f m, %d grains"
          % (depth, toe, gate, zTop, grains))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--dir", default="DEM")
    p.add_argument("--depth", type=float, required=True)
    p.add_argument("--shore", type=float, required=True)
    p.add_argument("--width", type=float, required=True)
    p.add_argument("--grains", type=int, required=True)
    p.add_argument("--diameter", type=float, required=True)
    level = p.add_mutually_exclusive_group(required=True)
    level.add_argument("--top", type=float)
    level.add_argument("--foot", type=float)
    p.add_argument("--slopeWidth", type=float)
    p.add_argument("--floor", type=float)
    a = p.parse_args()
    write(a.dir, a.depth, a.shore, a.width, a.grains, a.diameter, a.top,
          a.slopeWidth, a.floor, a.foot)


if __name__ == "__main__":
    main()
