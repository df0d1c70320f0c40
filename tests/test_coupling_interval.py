"""Couplings every N > 1 CFD steps (couplingProperties DEM.couplingInterval).

Between couplings the grains stay where they are; the change of the void
fraction they made over an interval reaches the fluid at a constant rate
over the time it took (not in one step, as an N-fold d(eps)/dt).  The cases
are the short Watts slide (soft grains, E = 5e7 Pa, CFD steps of up to
5 ms) for 0.6 s, from the settled pile of the tutorial.
"""

from pathlib import Path

import numpy as np
import pytest

from demvof import plot as demvofplot
from demvof import dem

FIELDS = ("U", "p_rgh", "alpha.water", "phi", "voidFraction",
          "particleFraction")
INTERVALS = (1, 2, 4)

PRESSURE_MONITOR = (
    '{ type fieldMinMax; libs ("libfieldFunctionObjects.so"); fields (p);'
    ' mode magnitude; log false; writeControl timeStep; writeInterval 1; }')


def slide(base, workdir, name, interval, endTime, writeInterval):
    case = dem.slide(base, Path(workdir) / ("interval_" + name), endTime,
                     writeInterval)
    case.foam_dict("constant/couplingProperties", "DEM.couplingInterval",
                   interval)
    case.foam_dict("system/controlDict", "functions.pressure",
                   PRESSURE_MONITOR)
    return case


@pytest.fixture(scope="module")
def runs(slideBase, workdir):
    out = {}
    for n in INTERVALS:
        case = slide(slideBase, workdir, "N%d" % n, n, 0.6, 0.6)
        case.run("demVofFoam")
        out[n] = case
    return out


def pressure_range(case):
    """(time, min p, max p) over the domain, per step (fieldMinMax)."""
    rows = []
    path = case.path / "postProcessing" / "pressure" / "0" / "fieldMinMax.dat"
    for line in path.read_text().splitlines():
        if line.startswith("#"):
            continue
        f = line.replace("(", " ").replace(")", " ").split()
        rows.append((float(f[0]), float(f[2]), float(f[6])))
    return np.array(rows)


def test_near_gauge_converges_with_the_interval(runs):
    """The near gauge (x = 24.2 cm, above the pile) with couplings every 2
    and 4 steps differs from every step by less with 2 than with 4, and by
    under 10 % of its largest depression (3.4 mm).  Measured: 0.08 mm and
    0.17 mm."""
    tt = np.linspace(0.05, 0.6, 400)
    near = {}
    for n, case in runs.items():
        t, eta = demvofplot.elevation(case.path)
        assert t[-1] == pytest.approx(0.6, abs=1e-6)
        near[n] = np.interp(tt, t, eta[:, 0])
    depth = -near[1].min()
    assert depth > 2e-3
    d2 = np.abs(near[2] - near[1]).max()
    d4 = np.abs(near[4] - near[1]).max()
    assert d2 < d4 < 0.1 * depth


@pytest.mark.parametrize("n", INTERVALS)
def test_no_pressure_pulse(runs, n):
    """No pulse from the grains' displacement: in at least 95 % of the
    steps the pressure stays in [-0.1, 1.25] x the still-water maximum
    rho g h (2.9 kPa).  Measured: 1-2 % of the steps outside (a grain
    front near the floor, every step as well); with the whole interval's
    d(eps)/dt put into one step 40-75 % were (maxima 4-5 x rho g h)."""
    p = pressure_range(runs[n])
    h = p[0, 2]
    assert h == pytest.approx(1000 * 9.81 * 0.30, rel=0.02)
    outside = (p[:, 1] < -0.1 * h) | (p[:, 2] > 1.25 * h)
    assert outside.mean() <= 0.05, \
        "%d of %d steps outside, extremes %.0f, %.0f Pa" % (
            outside.sum(), len(p), p[:, 1].min(), p[:, 2].max())


def test_liquid_conserved(runs):
    """The spread change of eps keeps the liquid budget: volume plus
    outflow constant to 1e-6 relative with couplings every 4 steps."""
    t, tq, drift = demvofplot.liquid_budget(runs[4].path)
    assert np.max(np.abs(drift)) < 1e-6


@pytest.fixture(scope="module")
def continuous3(slideBase, workdir):
    """Couplings every 3 steps, written every 0.1 s (write times fall
    inside intervals: a write couples at once)."""
    case = slide(slideBase, workdir, "N3", 3, 0.3, 0.1)
    case.run("demVofFoam")
    return case


def test_restart_mid_interval_identical(continuous3, workdir):
    """Stopped at 0.1 s and restarted, with couplings every 3 steps: the
    fields at 0.2 and 0.3 s and the grains at the end are the same bits
    (the fluid's solid fraction, still on its way to the grains', is read
    back with the time it was to get there)."""
    first = continuous3.times()[1]
    case = dem.clone(continuous3, Path(workdir) / "interval_N3_restarted",
                     first)
    case.run("demVofFoam")
    assert "fluid's particle solid fraction of time" in case.log("demVofFoam")
    later = [t for t in continuous3.times() if float(t) > float(first)]
    assert len(later) == 2
    for t in later:
        for f in FIELDS:
            a = (continuous3.path / t / f).read_bytes()
            b = (case.path / t / f).read_bytes()
            assert a == b, "%s/%s differs after the restart" % (t, f)
    (ta, a), (tb, b) = (dem.particle_series(c)[-1]
                        for c in (continuous3, case))
    assert ta == tb
    assert np.array_equal(a["points"], b["points"])
    assert np.array_equal(a["velocity"], b["velocity"])
