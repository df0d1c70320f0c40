#!/usr/bin/env python3
"""Geometry of the Lituya Bay cross-section at 1:675, for LIGGGHTS.

Gilbert Inlet's section (Fritz, Hager & Minor 2001) in laboratory metres:
x horizontal towards the headland, z up from the inlet's floor.  The slide
slope rises to the left at 45 degrees and meets the still water (h =
0.181 m, 122 m) at the shoreline x = 0; the floor z = 0 runs to the
headland's toe; the headland rises at 45 degrees to the right, its
shoreline at x = 1.988 m (the inlet 1342 m wide).

The slide is a slab on the slope, above the water, its front at the
shoreline, moving down the slope at the impact velocity (110 m/s, 4.23
m/s): s thick (92 m, s/h = 0.75) and as long as makes its mass per unit
width the flume's (98.5e3 t/m, M = m'/(rho_w h^2) = 6.6) at its bulk
density (the flume's granulate 2640 kg/m3, porosity 0.39); its particles
on a lattice: square across the slice, staggered rows in the section.

Writes, into the DEM directory given:
  walls.stl        the slide slope, the floor and the headland, wider
                   than the slice
  slide.liggghts   create_atoms commands for the particles
  geometry.txt     the numbers, for the README and plots

--width and --diameter are in laboratory metres; with --scale S
(./Allrun -field: 675) the files' lengths are S times the laboratory's,
the section at 1:1 when S = 675 (DEM/in.create scales the impact
velocity).

Usage:
  slide.py --dir DEM --width 0.06 --diameter 0.02 [--scale 1]
           [--reference 0.02]
"""

import argparse
import math
import os
import sys
from pathlib import Path

sys.path.insert(0, os.path.join(os.environ["DEMVOF_PROJECT_DIR"],
                                "tutorials", "common"))
from landslideGeometry import slab_lattice, slab_spacing, stl  # noqa: E402

SCALE = 675.0
H = 122.0 / SCALE               # still water depth [m]
INLET = 1342.0 / SCALE          # shoreline to shoreline [m]
THICKNESS = 92.0 / SCALE        # slide thickness at impact [m]
MASS = 98.5e6 / SCALE**2        # slide mass per unit width [kg/m]
VELOCITY = 110.0 / math.sqrt(SCALE)   # impact velocity [m/s]
RHO_GRAIN = 2640.0              # granulate density [kg/m3]
POROSITY = 0.39                 # of the flume's slide
X_LEFT, X_RIGHT, Z_TOP = -1.0, 3.1, 1.3     # the mesh's extent


def slide_particles(width, d, scale=1.0, reference=None):
    """Centres of the slide's particles: a slab THICKNESS thick on the
    slope (x + z = H), its front face through the shoreline normal to the
    slope, as long as gives MASS at the bulk density of the lattice
    (width and d in laboratory metres); the centres at `scale` times the
    laboratory's lengths.  With a `reference` diameter: the slab of
    those particles' extent and mass (its rows' thickness, its length),
    filled with particles of d on a lattice spread to fill it (the same
    slide in particles of another size)."""
    gap, row, ny, dy = slab_spacing(width, d)
    if reference is None or reference == d:
        nrow = max(1, int((THICKNESS - d) / row + 1e-9) + 1)
        # Mass per unit width and length of slope: nrow rows of particles
        # every `gap` along the slope, ny across
        perLength = (nrow * ny * RHO_GRAIN * math.pi / 6 * d**3
                     / (gap * width))
        nxi = int(round(MASS / (perLength * gap)))
        points = slab_lattice(width, d, H, nrow, nxi, scale=scale)
    else:
        info = slide_particles(width, reference)[1]
        # The reference's extent: from the slope to its top row's top,
        # from the front to its staggered rows' back
        gap0, row0 = slab_spacing(width, reference)[:2]
        thick = 1.01 * reference + (info["rows"] - 1) * row0
        length = (info["along"] + (0.5 if info["rows"] > 1 else 0)) * gap0
        nrow = max(1, int((thick - 1.01 * d) / row + 1e-9) + 1)
        n = info["mass"] * width / (RHO_GRAIN * math.pi / 6 * d**3)
        nxi = int(round(n / (nrow * ny)))
        stagger = 0.5 if nrow > 1 else 0
        spacing = (length / (nxi + stagger),
                   (thick - 1.01 * d) / (nrow - 1) if nrow > 1 else row)
        gap = spacing[0]
        if gap < 1.02 * d * (1 - 1e-9):
            sys.exit("slide.py: %d x %d particles of %g m across the slice "
                     "and normal to the slope cannot hold the mass of the "
                     "slab of %g m particles in its length: choose a "
                     "diameter that divides the width %g m"
                     % (ny, nrow, d, reference, width))
        points = slab_lattice(width, d, H, nrow, nxi, scale=scale,
                              spacing=spacing)
    mass = len(points) * RHO_GRAIN * math.pi / 6 * d**3 / width
    return points, dict(rows=nrow, across=ny, along=nxi, length=nxi * gap,
                        mass=mass)


def write(out, width, d, scale=1.0, reference=None):
    """The files, at `scale` times the laboratory's lengths (width and d
    in laboratory metres; `reference`: slide_particles'); geometry.txt in
    laboratory units, with the scale."""
    out = Path(out)
    y0, y1 = -0.5 * width, 1.5 * width
    toe_left = H                        # the slide slope meets the floor
    toe_right = INLET - H               # the headland's toe
    quads = [
        # the slide slope, from the top of the mesh to the floor
        ((X_LEFT, y0, H - X_LEFT), (toe_left, y0, 0), (toe_left, y1, 0),
         (X_LEFT, y1, H - X_LEFT)),
        # the floor
        ((toe_left, y0, 0), (toe_right, y0, 0), (toe_right, y1, 0),
         (toe_left, y1, 0)),
        # the headland, to the top of the mesh
        ((toe_right, y0, 0), (X_RIGHT, y0, X_RIGHT - toe_right),
         (X_RIGHT, y1, X_RIGHT - toe_right), (toe_right, y1, 0)),
    ]
    quads = [tuple(tuple(scale * c for c in p) for p in q) for q in quads]
    stl(out / "walls.stl", "walls", quads)

    points, info = slide_particles(width, d, scale, reference)
    lines = ["# slide.py: %d particles of %g m" % (len(points), scale * d)]
    lines += ["create_atoms 1 single %.9g %.9g %.9g units box" % p
              for p in points]
    (out / "slide.liggghts").write_text("\n".join(lines) + "\n")

    text = [
        "scale 1:%g (Froude: lengths / %g, times and speeds / %.4g)"
        % (SCALE, SCALE, math.sqrt(SCALE)),
        "files written at %g x the laboratory's lengths%s (below: "
        "laboratory units)" % (scale, " (1:1)" if scale == SCALE else ""),
        "still water depth h [m] %.6g" % H,
        "shoreline to shoreline [m] %.6g" % INLET,
        "slope and headland angles [deg] 45 45",
        "slide thickness s [m] %.6g (s/h %.3g)" % (THICKNESS, THICKNESS / H),
        "slide length on the slope [m] %.6g" % info["length"],
        "slide mass per unit width [kg/m] %.6g (flume %.6g, M %.3g)"
        % (info["mass"], MASS, info["mass"] / (1000 * H**2)),
        "slide solid fraction %.4g (flume %.3g)"
        % (info["mass"] / (RHO_GRAIN * THICKNESS * info["length"]),
           1 - POROSITY),
        "impact velocity [m/s] %.6g (Froude number %.3g)"
        % (VELOCITY, VELOCITY / math.sqrt(9.81 * H)),
        "particles %d of %g m (%d rows, %d along, %d across)"
        % (len(points), d, info["rows"], info["along"], info["across"]),
        "slice width [m] %.6g" % width,
    ]
    (out / "geometry.txt").write_text("\n".join(text) + "\n")
    print("\n".join(text))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--dir", default="DEM")
    p.add_argument("--width", type=float, required=True)
    p.add_argument("--diameter", type=float, required=True)
    p.add_argument("--scale", type=float, default=1.0)
    p.add_argument("--reference", type=float, default=None,
                   help="the slab of particles of this diameter [m], "
                   "filled with those of --diameter")
    a = p.parse_args()
    write(a.dir, a.width, a.diameter, a.scale, a.reference)


if __name__ == "__main__":
    main()
