#!/usr/bin/env python3
"""Figures of the porousDamBreak tutorial: gauges, liquid volume, snapshots."""

from pathlib import Path

from demvof import plot as demvofplot

here = Path(__file__).resolve().parent

demvofplot.plot_elevation(
    here,
    ["x = 0.1 m (reservoir)", "x = 0.4 m (upstream of the dam)",
     "x = 0.8 m (downstream of the dam)"],
    here / "elevation.png",
    title="Surface height above the tank bottom")
demvofplot.plot_liquid_volume(here, here / "liquidVolume.png")

t, _ = demvofplot.elevation(here)
end = t[-1]
demvofplot.snapshots(here, [end * f for f in (0.2, 0.5, 1.0)],
                     here / "snapshots.png", ncols=3, window=(700, 480))
print("wrote elevation.png, liquidVolume.png, snapshots.png")
