#!/usr/bin/env pvpython
"""the 3D basin in ParaView: the free surface (alpha.water = 0.5), the static
solid or the bed, and the grains as spheres of their diameter coloured by
speed, at the last written time (or the time given), to paraview.png.

    xvfb-run -a pvpython paraview.py [time] [picture.png]

(pvpython alone with a display), or in ParaView's Python shell from the
case directory: exec(open("paraview.py").read()).  Needs the project's
tutorials/common (found through $DEMVOF_PROJECT_DIR, as etc/bashrc sets).
"""

import os
import sys

# This script's name is the package's: its directory must not shadow it
here = os.path.abspath(os.path.dirname(sys.argv[0]) if sys.argv[0] else ".")
sys.path = [p for p in sys.path if os.path.abspath(p or ".") != here]
sys.path.insert(0, os.path.join(os.environ.get(
    "DEMVOF_PROJECT_DIR", os.path.join(os.getcwd(), "..", "..", "..")),
    "tutorials", "common"))

import paraviewScene  # noqa: E402

paraviewScene.main(
    sys.argv, direction=(0.6, 0.8, -0.5), top=0.45)
