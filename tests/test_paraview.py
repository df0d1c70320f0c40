"""ParaView as users open it (issue 28): the short Watts slide's case.foam
and VTK/particles/particles.vtk.series read by Debian's ParaView 5.11
(pvpython, off-screen on a virtual X server), the fields and the particle
arrays users colour by at two times, and the tutorial's paraview.py picture.
A broken particle series must be seen as broken."""

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from demvof import foam, pvtools

CHECK = Path(__file__).parent / "paraview_check.py"
TIMES = (0.5, 1.4)


@pytest.fixture(scope="module")
def watts(tutorial):
    return tutorial("landslide/watts1997")


def check(case):
    """What ParaView reads of the case at TIMES, asserted as a user needs
    it; returns it."""
    seen = pvtools.last_json(pvtools.pvpython(case, CHECK, case.path, *TIMES))
    listed = [round(0.1 * k, 10) for k in range(1, 15)]
    assert [round(t, 10) for t in seen["fluidTimes"]] == listed
    assert [round(t, 10) for t in seen["grainTimes"]] == listed
    ncells = len(case.cell_centres())
    for t in TIMES:
        f = seen["fluid"][str(t)]
        assert f["cells"] == ncells
        for name in ("alpha.water", "U", "p_rgh", "solidFraction",
                     "voidFraction"):
            assert name in f["arrays"], (t, name)
        g = seen["grains"][str(t)]
        assert g["n"] == 202, t
        for name, comps in (("velocity", 3), ("diameter", 1), ("radius", 1),
                            ("fluidForce", 3)):
            assert g["arrays"].get(name) == comps, (t, name)
    # the grains slid down the slope between the two times
    z = [seen["grains"][str(t)]["meanZ"] for t in TIMES]
    assert z[1] < z[0] - 0.02
    return seen


def test_paraview_reads_fields_and_grains(watts):
    check(watts)


def test_paraview_script_picture(watts):
    """The tutorial's paraview.py renders the surface, the slope and the
    grains coloured by speed: the picture is not blank (drawn pixels and
    many colours: shading and the colour map), and what it shows spans
    over three quarters of its width or height (the camera fitted to the
    focus box: 0.83; 0.68 with its bounding sphere fitted instead)."""
    png = watts.path / "paraview.png"
    if png.exists():
        png.unlink()
    log = pvtools.pvpython(watts, watts.path / "paraview.py", "0.5")
    shown = pvtools.last_json(log, "paraview: ")
    assert shown["grains"] and shown["solidFraction"]
    assert shown["time"] == pytest.approx(0.5)
    drawn, colours = pvtools.picture_stats(png)
    assert drawn > 0.02 and colours > 100, (drawn, colours)
    assert max(pvtools.picture_extent(png)) > 0.75


def test_broken_particle_series_is_seen(watts, workdir):
    """A particle series naming a file that is not there (a write cut
    short): ParaView does not show the grains of that time, and the check
    fails."""
    dst = Path(workdir) / "paraview_broken"
    if dst.exists():
        shutil.rmtree(dst)
    shutil.copytree(watts.path, dst, symlinks=True,
                    ignore=shutil.ignore_patterns("processor*", "runs",
                                                  "settle", "*.png"))
    (dst / "VTK" / "particles" / "particles_1.4.vtk").unlink()
    case = foam.Case(dst)
    with pytest.raises((AssertionError, subprocess.CalledProcessError,
                        KeyError, ValueError, TypeError)):
        check(case)
