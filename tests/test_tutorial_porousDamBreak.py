"""tutorials/frozenBed/porousDamBreak, short variant (0.5 s)."""

import numpy as np
import pytest

from demvof import pvtools
from demvof import plot as demvofplot


@pytest.fixture(scope="module")
def case(tutorial):
    return tutorial("frozenBed/porousDamBreak")


def test_liquid_volume_conserved(case):
    """Closed tank: sum(eps alpha V) constant to 1e-10 relative (round-off
    is about 1e-14) in the tutorial's liquidVolume function object."""
    t, v = demvofplot.liquid_volume(case.path)
    assert t[-1] == pytest.approx(0.5)
    assert np.max(np.abs(v / v[0] - 1)) < 1e-10


def test_dam_porosity(case):
    """Cells wholly inside the dam have eps = 1 - 0.6 exactly."""
    eps = case.field("voidFraction", "0.5")
    c = case.cell_centres()
    inside = (c[:, 0] > 0.5) & (c[:, 0] < 0.6) & (c[:, 2] < 0.12)
    assert inside.sum() == 10 * 12
    assert np.allclose(eps[inside], 0.4, atol=1e-14)
    assert np.allclose(eps[~inside], 1.0, atol=1e-14)


def test_reservoir_drains_towards_the_dam(case):
    """The gauges see the collapse: the reservoir level starts at the
    column height 0.2 m (exact: the gauge integrates alpha along the
    column) and falls, the front passes x = 0.4 m, nothing has crossed the
    dam to x = 0.8 m yet."""
    t, eta = demvofplot.elevation(case.path)
    assert eta[0, 0] == pytest.approx(0.2, abs=1e-6)
    assert eta[-1, 0] < 0.12
    assert eta[:, 1].max() > 0.02
    assert eta[:, 2].max() < 1e-3


def test_figures_written(case):
    for name in ("elevation.png", "liquidVolume.png", "snapshots.png"):
        assert (case.path / name).stat().st_size > 10000


def test_paraview_picture(case):
    """The tutorial's paraview.py (ParaView's pvpython, off-screen) draws
    the case at its last time in a picture that is not blank
    (doc/paraview.png is one), the tank filling the picture's height (the
    camera fitted to the focus box: 0.95; 0.47 with its bounding sphere
    fitted instead)."""
    log = pvtools.pvpython(case, case.path / "paraview.py")
    shown = pvtools.last_json(log, "paraview: ")
    assert shown["particleFraction"]
    drawn, colours = pvtools.picture_stats(case.path / "paraview.png")
    assert drawn > 0.02 and colours > 100, (drawn, colours)
    assert max(pvtools.picture_extent(case.path / "paraview.png")) > 0.9
