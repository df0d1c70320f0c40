#!/usr/bin/env python3
"""Geometry of the Watts (1997) granular landslide for LIGGGHTS.

Writes, next to this script:
  slope.stl     the 45 degree slope, rising to the left, meeting the still
                water level at the shoreline x = 0.127 m
  gate.stl      the vertical gate that holds the pile until t = 0
  pile.liggghts create_atoms commands for the 202 grains, on a lattice in
                the wedge between the slope, the gate and a top level (they
                settle into the pile, in water, before the slide)
  geometry.txt  the numbers, for the README and the plots

Usage: makeGeometry.py [depth]     (still water depth, default 0.30 m)
"""

import math
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent

WIDTH = 0.101           # tank width [m]
SHORE = 0.127           # shoreline [m]
D = 0.012               # grain diameter [m]
N = 202                 # grains
PACKING = 0.6           # solid fraction of the settled pile
TOP_DEPTH = 0.072       # settled pile top below still water [m]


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


def main():
    h = float(sys.argv[1]) if len(sys.argv) > 1 else 0.30
    crest = h + SHORE               # slope height at x = 0
    toe = crest                     # the slope meets z = 0 at x = crest
    top = h - TOP_DEPTH             # pile top

    # Wedge between the slope (x + z = crest), the top level and the gate:
    # a right isosceles triangle of legs L holds the grains at PACKING
    area = N * math.pi / 6 * D**3 / (PACKING * WIDTH)
    L = math.sqrt(2 * area)
    xTopOfSlope = crest - top       # where the slope meets the top level
    gate = xTopOfSlope + L

    # The slope, a little wider than the tank; the gate
    m = 0.01
    stl(HERE / "slope.stl", "slope",
        [((0, -m, crest), (toe, -m, 0), (toe, WIDTH + m, 0),
          (0, WIDTH + m, crest))])
    stl(HERE / "gate.stl", "gate",
        [((gate, -m, crest - gate - 0.02), (gate, WIDTH + m,
                                              crest - gate - 0.02),
          (gate, WIDTH + m, top + 0.1), (gate, -m, top + 0.1))])

    # Grains on a lattice of spacing s against the gate and above the
    # slope (at least r from it), lowest first; the lattice is looser than
    # the pile, so it reaches above the top level and settles down to it
    s = 1.04 * D
    r = D / 2
    ny = int((WIDTH - D) / s) + 1
    y0 = 0.5 * (WIDTH - (ny - 1) * s)
    xs = [gate - r - 0.001 - i * s for i in range(int(L / s) + 2)]
    z0 = crest - xs[0] + r * math.sqrt(2)
    candidates = []
    for k in range(100):
        z = z0 + k * s
        for x in xs:
            if (x + z - crest) / math.sqrt(2) >= r and x > r:
                candidates += [(z, x, y0 + j * s) for j in range(ny)]
    candidates.sort()
    grains = candidates[:N]
    if len(grains) < N:
        raise SystemExit("makeGeometry.py: no room for %d grains" % N)

    lines = ["# %d grains of %g m on a lattice behind the gate "
             "(makeGeometry.py)" % (N, D)]
    lines += ["create_atoms 1 single %.6f %.6f %.6f units box"
              % (x, y, z) for z, x, y in grains]
    (HERE / "pile.liggghts").write_text("\n".join(lines) + "\n")

    (HERE / "geometry.txt").write_text(
        "depth %.6g\nshoreline %.6g\ncrest %.6g\ntoe %.6g\n"
        "gate %.6g\npileTop %.6g\nwedgeLeg %.6g\ngrains %d\n"
        % (h, SHORE, crest, toe, gate, top, L, N))

    print("makeGeometry.py: depth %.3f m, slope toe x = %.3f m, gate x ="
          " %.4f m, %d grains" % (h, toe, gate, N))


if __name__ == "__main__":
    main()
