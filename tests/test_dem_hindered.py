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


@pytest.fixture(scope="module")
def suspension(workdir):
    r = 0.5 * D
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
        workdir, "hindered", L, (5, 5, 30), particles, template="fluidBed",
        INLET="fixedValue; value uniform (0 0 0)", ENDTIME=0.25,
        MAXDELTAT=5e-4, WRITEINTERVAL=0.025, YOUNG=5e6, DEMDT=5e-6,
        SKIN=1e-4, FRICTION=0.3, VOIDFRACTION="kernel",
        INTEGRATOR="fix integr all nve/sphere",
        PROBEX=0.005, PROBEY=0.005, PROBEZ0=0.001, PROBEZ1=0.059)
    # Insert the grains with a first DEM step, before the coupling starts
    text = (case.path / "DEM" / "in.liggghts").read_text()
    (case.path / "DEM" / "in.liggghts").write_text(
        text.replace("\nrun 0\n", "\nrun 1\nunfix ins\nrun 0\n"))
    case.run("blockMesh")
    case.decompose_dict(2, "z")
    case.run("decomposePar")
    case.run("demVofFoam", np=2)
    return case


def test_solid_fraction_uniform(suspension):
    """The inserted suspension is the intended one: 0.1 +- 0.01."""
    t, p = dem.particle_series(suspension)[0]
    n = len(p["id"])
    phi = n * np.pi / 6 * D**3 / (L[0] * L[1] * L[2])
    assert phi == pytest.approx(PHI, abs=0.01)


def test_hindered_settling_velocity(suspension):
    """Mean velocity of the grains in the middle third of the column,
    0.1-0.25 s, within 10 % of u_t eps^n (eps the mean void fraction
    there)."""
    vs, phis = [], []
    for t, p in dem.particle_series(suspension):
        if not 0.1 <= t <= 0.25:
            continue
        z = p["points"][:, 2]
        middle = (z > L[2] / 3) & (z < 2 * L[2] / 3)
        vs.append(p["velocity"][middle, 2].mean())
        phis.append(middle.sum() * np.pi / 6 * D**3
                    / (L[0] * L[1] * L[2] / 3))
    assert len(vs) >= 5
    eps = 1 - np.mean(phis)
    ut = dem.terminal_velocity(D, RHO_P)
    Re = dem.RHO * ut * D / dem.MU
    expected = ut * eps**rz_exponent(Re)
    assert -np.mean(vs) == pytest.approx(expected, rel=0.10)


def test_suspension_drag_balance(suspension):
    """Every coupling, the drag on the grains and its reaction on the fluid
    cancel to round-off (1e-12 relative)."""
    assert np.max(dem.coupling_balance(suspension)) < 1e-12
