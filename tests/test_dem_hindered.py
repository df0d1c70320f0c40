"""A uniform suspension of LIGGGHTS grains (solid fraction 0.1, periodic
across) settles at the Richardson-Zaki hindered velocity u_t eps^n.

The grains (0.5 mm glass, Re_t = 37) are inserted without overlap in the
whole column and released; their mean velocity is taken in the middle of
the column, once the initial acceleration is over (about 0.1 s) and before
the clear-water front from the top or the sediment from the bottom reach
the middle; the run ends with that window (0.25 s).  The closed column
makes the net volume flux zero, the frame in which Richardson and Zaki
measured.  It runs on two ranks, the column split along z by OpenFOAM and
by LIGGGHTS alike (the grains fill it).
"""

import numpy as np
import pytest

from demvof import dem

D = 5e-4
RHO_P = 2500
L = (0.01, 0.01, 0.06)
PHI = 0.1


def rz_exponent(Re):
    """Richardson & Zaki (1954), d/D -> 0 (a periodic column)."""
    if Re < 0.2:
        return 4.65
    if Re < 1:
        return 4.4 * Re**-0.03
    if Re < 500:
        return 4.45 * Re**-0.1
    return 2.39


def run_suspension(workdir, f=1, L=L, cell=L[0] / 5, name=None, demScale=1):
    """The suspension of real grains (f = 1) or of parcels of f^3 grains
    (diameter f D, the same solid fraction) in a column L on cubic cells;
    the DEM step and skin demScale times the grains' (the contact time
    grows with the parcel)."""
    r = 0.5 * f * D
    N = tuple(int(round(length / cell)) for length in L)
    particles = (
        "region fill block 0 %g 0 %g %g %g units box\n"
        "fix pts all particletemplate/sphere 15485863 atom_type 1 "
        "density constant %g radius constant %g\n"
        "fix pdd all particledistribution/discrete 32452843 1 pts 1.0\n"
        "fix ins all insert/pack seed 49979687 distributiontemplate pdd "
        "insert_every once overlapcheck yes volumefraction_region %g "
        "region fill ntry_mc 10000"
        % (L[0], L[1], r, L[2] - r, RHO_P, r, PHI))
    case = dem.dem_box(
        workdir, name or "hindered_f%d" % f, L, N, particles,
        template="fluidBed",
        INLET="fixedValue; value uniform (0 0 0)", ENDTIME=0.25,
        MAXDELTAT=5e-4, WRITEINTERVAL=0.025, YOUNG=5e6,
        DEMDT=5e-6 * demScale, SKIN=1e-4 * demScale,
        FRICTION=0.3, VOIDFRACTION="kernel",
        INTEGRATOR="fix integr all nve/sphere",
        PROBEX=L[0] / 2, PROBEY=L[1] / 2, PROBEZ0=0.001,
        PROBEZ1=L[2] - 0.001)
    # Insert the grains with a first DEM step, before the coupling starts
    text = (case.path / "DEM" / "in.liggghts").read_text()
    (case.path / "DEM" / "in.liggghts").write_text(
        text.replace("\nrun 0\n", "\nrun 1\nunfix ins\nrun 0\n"))
    if f != 1:
        dem.set_coarse_graining(case, f)
    case.run("blockMesh")
    case.decompose_dict(2, "z")
    case.run("decomposePar")
    case.run("demVofFoam", np=2)
    return case


FACTORS = (1, 2, 3)


@pytest.fixture(scope="module")
def suspensions(workdir):
    """The real grains and the parcels of factors 2 and 3."""
    return {f: run_suspension(workdir, f) for f in FACTORS}


def hindered(case, f, L=L):
    """Mean settling velocity of the grains in the middle third of the
    column over 0.1-0.25 s, the mean solid fraction there, and the
    Richardson-Zaki velocity u_t eps^n of the real grains at it."""
    vs, phis = [], []
    for t, p in dem.particle_series(case):
        if not 0.1 <= t <= 0.25:
            continue
        z = p["points"][:, 2]
        middle = (z > L[2] / 3) & (z < 2 * L[2] / 3)
        vs.append(p["velocity"][middle, 2].mean())
        phis.append(middle.sum() * np.pi / 6 * (f * D)**3
                    / (L[0] * L[1] * L[2] / 3))
    assert len(vs) >= 5
    eps = 1 - np.mean(phis)
    ut = dem.terminal_velocity(D, RHO_P)
    Re = dem.RHO * ut * D / dem.MU
    return -np.mean(vs), 1 - eps, ut * eps**rz_exponent(Re)


@pytest.mark.parametrize("f", FACTORS)
def test_solid_fraction_uniform(suspensions, f):
    """The inserted suspension is the intended one: 0.1 +- 0.01."""
    t, p = dem.particle_series(suspensions[f])[0]
    n = len(p["id"])
    phi = n * np.pi / 6 * (f * D)**3 / (L[0] * L[1] * L[2])
    assert phi == pytest.approx(PHI, abs=0.01)


@pytest.mark.parametrize("f", FACTORS)
def test_hindered_settling_velocity(suspensions, f):
    """Mean velocity of the grains (or parcels) in the middle third of the
    column, 0.1-0.25 s, within 10 % of u_t eps^n (eps the mean void
    fraction there, u_t and n of the real grains)."""
    v, phi, expected = hindered(suspensions[f], f)
    assert v == pytest.approx(expected, rel=0.10)


@pytest.mark.parametrize("f", FACTORS[1:])
def test_parcels_settle_as_grains(suspensions, f):
    """Parcels of 8 and 27 grains settle as the grains do: their velocity
    over the Richardson-Zaki velocity at their own solid fraction within
    3 % of the real grains' (with the factor ignored in the drag the
    parcels' would be 1.9 and 2.9 times as large)."""
    v1, phi1, rz1 = hindered(suspensions[1], 1)
    v, phi, rz = hindered(suspensions[f], f)
    assert v / rz == pytest.approx(v1 / rz1, rel=0.03)


@pytest.mark.parametrize("f", FACTORS)
def test_suspension_drag_balance(suspensions, f):
    """Every coupling, the drag on the grains and its reaction on the fluid
    cancel to round-off (1e-12 relative)."""
    assert np.max(dem.coupling_balance(suspensions[f])) < 1e-12


# Parcels of tens of grains across (issue 42): 90 parcels of f = 10 on
# 2.5 mm cells, of f = 30 on 7.5 mm cells (and 2535 of f = 10 there:
# slow), in columns 10 x 10 x 40 cells.  Before a parcel's volume was
# spread over its own radius (docs/METHOD.md, Parcels) they settled 1.048,
# 1.099 and 0.965 of Richardson-Zaki (the grains' 0.991): 5.8 %, 10.9 %
# and 2.6 % off; measured since, 1.008, 1.006 and 0.973.
@pytest.fixture(scope="module", params=[
    pytest.param((10, 0.0025), id="f10"),
    pytest.param((30, 0.0075), id="f30"),
    pytest.param((10, 0.0075), id="f10wide", marks=pytest.mark.slow)])
def largeParcels(request, workdir):
    f, cell = request.param
    Lw = (10 * cell, 10 * cell, 40 * cell)
    return f, Lw, run_suspension(workdir, f, Lw, cell,
                                 "hindered_f%d_c%g" % (f, cell), f)


def test_large_parcels_settle_as_grains(suspensions, largeParcels):
    """Parcels of 1000 and 27 000 grains settle as the grains do: their
    velocity over Richardson-Zaki's at their own solid fraction within 3 %
    of the real grains' (the issue's criterion)."""
    f, Lw, case = largeParcels
    v1, phi1, rz1 = hindered(suspensions[1], 1)
    v, phi, rz = hindered(case, f, Lw)
    assert phi == pytest.approx(PHI, rel=0.1)
    assert v / rz == pytest.approx(v1 / rz1, rel=0.03)
