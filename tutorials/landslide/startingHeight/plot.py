#!/usr/bin/env python3
"""Figures of the starting-height tutorial.

elevation.png    surface elevation 8.5 cm and 19.5 cm offshore of the
                 shoreline, for the three starts (the paper's figure 6)
circulation.png  peak speed, kinetic energy and vorticity of the water
snapshots_<start>.png  grains and free surface (the paper's figure 5)
summary.txt      peaks of the circulation measures
"""

from pathlib import Path

import numpy as np

from demvof import plot as demvofplot
from demvof.plot import plt

here = Path(__file__).resolve().parent
STARTS = [("below", "b-"), ("at", "g--"), ("above", "r-.")]


def motion(case):
    data = demvofplot.read_series(case, "motion", "liquidMotion.dat")
    return data[:, 0], data[:, 1], data[:, 2], data[:, 3]


def particles_of(case):
    def path(t):
        files = sorted((case / "VTK" / "particles").glob("particles_*.vtk"),
                       key=lambda f: abs(float(f.name[10:-4]) - t))
        return files[0] if files else None
    return path


def main():
    runs = [(name, here / "runs" / name, style) for name, style in STARTS
            if (here / "runs" / name / "postProcessing").is_dir()]

    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(7, 5.4))
    for name, case, style in runs:
        t, eta = demvofplot.elevation(case)
        for i, ax in enumerate(axes):
            ax.plot(t, 100 * eta[:, i], style, lw=1.1, label=name)
    for ax, title in zip(axes, ["8.5 cm offshore of the shoreline",
                                "19.5 cm offshore of the shoreline"]):
        ax.axhline(0, color="0.6", lw=0.6)
        ax.set_ylabel("eta [cm]")
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=8)
    axes[-1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(here / "elevation.png", dpi=120)
    plt.close(fig)

    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(7, 7))
    lines = []
    for name, case, style in runs:
        t, umax, ke, circ = motion(case)
        for ax, v in zip(axes, (umax, ke, circ)):
            ax.plot(t, v, style, lw=1.1, label=name)
        lines.append("%s: peak Umax %.4f m/s, peak kinetic energy %.4e J, "
                     "peak circulation %.4e m^2/s"
                     % (name, umax.max(), ke.max(), circ.max()))
    for ax, label in zip(axes, ["max |U| in water [m/s]",
                                "kinetic energy [J]",
                                "circulation [m^2/s]"]):
        ax.set_ylabel(label, fontsize=8)
        ax.legend(fontsize=8)
    axes[-1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(here / "circulation.png", dpi=120)
    plt.close(fig)

    for name, case, style in runs:
        t, _ = demvofplot.elevation(case)
        demvofplot.snapshots(case, [0.0, 0.2, 0.4, min(0.8, t[-1])],
                             here / ("snapshots_%s.png" % name),
                             particles=particles_of(case), ncols=2,
                             window=(800, 300), zoom=(0.0, 0.6))

    (here / "summary.txt").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
