"""Fluidisation of a bed of free LIGGGHTS grains (periodic across, so no
wall supports the bed): the inflow is raised slowly through the minimum
fluidisation velocity.

- The bed lifts at the Wen-Yu (1966) minimum fluidisation velocity, within
  15 % (the issue's bound): where the packed-bed pressure drop reaches its
  fluidised plateau.  The grains settle in water first; frictionless,
  they pack to a porosity of about 0.38, that of the beds behind Wen and
  Yu's correlation (at 0.40 Ergun itself would put U_mf 12 % higher).
- Once fluidised, the bed's pressure drop equals its buoyant weight per
  unit area within 3 %.

It runs on two ranks side by side across the periodic direction x.
"""

import numpy as np
import pytest

from demvof import dem
from demvof import foam

D = 1e-3
RHO_P = 2500
L = (0.01, 0.01, 0.05)
DISTRIBUTOR = 0.005         # the DEM floor; the fluid passes through it
U_MF = dem.wen_yu_umf(D, RHO_P)
T_SETTLE, T_RAMP, T_END = 0.4, 2.0, 2.4
U_MAX = 3.5 * U_MF


@pytest.fixture(scope="module")
def fluidBed(workdir):
    particles = (
        "lattice sc 0.0011 origin 0.5 0.5 0.5\n"
        "region fill block 0 0.01 0 0.01 0.006 0.026 units box\n"
        "create_atoms 1 region fill\n"
        "set atom * diameter %g density %g" % (D, RHO_P))
    inlet = ("uniformFixedValue; value uniform (0 0 0); uniformValue table "
             "((0 (0 0 0)) (%g (0 0 0)) (%g (0 0 %g)) (%g (0 0 %g)))"
             % (T_SETTLE, T_RAMP, U_MAX, T_END + 1, U_MAX))
    case = dem.dem_box(
        workdir, "fluidBed", L, (4, 4, 20), particles, template="fluidBed",
        INLET=inlet, ENDTIME=T_END, MAXDELTAT=1e-3, WRITEINTERVAL=0.1,
        YOUNG=5e6, DEMDT=1e-5, SKIN=2e-4, FRICTION=0.0,
        PROBEX=0.005, PROBEY=0.005, PROBEZ0=0.5 * DISTRIBUTOR, PROBEZ1=0.045,
        VOIDFRACTION="kernel")
    # The DEM floor is the distributor, above the inlet
    text = (case.path / "DEM" / "in.liggghts").read_text()
    text = text.replace("primitive type 1 zplane 0.0",
                        "primitive type 1 zplane %g" % DISTRIBUTOR)
    # Two ranks side by side, across the periodic direction x (the bed
    # fills the lower half: split along z, one rank would hold it all)
    text = text.replace("create_box", "processors 2 1 1\ncreate_box")
    (case.path / "DEM" / "in.liggghts").write_text(text)
    case.run("blockMesh")
    case.decompose_dict(2, "x")
    case.run("decomposePar")
    case.run("demVofFoam", np=2)
    return case


def series(case, bin=0.025):
    """Inflow velocity and bed pressure drop, averaged over bins of 25 ms
    (the incompressible pressure answers every collision of the grains)."""
    data = foam.read_dat(case.path / "postProcessing" / "bedPressure" / "0"
                         / "p_rgh")
    t, dp = data[:, 0], data[:, 1] - data[:, 2]
    edges = np.arange(0, t[-1] + bin, bin)
    idx = np.digitize(t, edges)
    tb = np.array([t[idx == i].mean() for i in np.unique(idx)])
    dpb = np.array([dp[idx == i].mean() for i in np.unique(idx)])
    U = np.interp(tb, [0, T_SETTLE, T_RAMP, T_END], [0, 0, U_MAX, U_MAX])
    return tb, U, dpb


def buoyant_weight(case):
    """Buoyant weight of the grains per unit cross-section [Pa]."""
    n = len(dem.particle_series(case)[-1][1]["id"])
    return n * np.pi / 6 * D**3 * (RHO_P - dem.RHO) * dem.G / (L[0] * L[1])


def test_minimum_fluidisation_velocity(fluidBed):
    """U_mf as in an experiment: where the packed-bed branch of the pressure
    drop meets the fluidised plateau P.  Both are fitted together, as
    dp = min(k U, P) over the whole ramp (least squares in k, P the mean
    once fluidised), which the pressure noise of the moving grains does not
    upset; U_mf = P/k within 15 % of Wen-Yu."""
    t, U, dp = series(fluidBed)
    P = np.mean(dp[t > T_RAMP])
    ramp = (t > T_SETTLE + 0.05) & (t < T_RAMP)
    ks = np.linspace(0.2, 5, 2000) * P / U_MF
    cost = [np.sum((dp[ramp] - np.minimum(k * U[ramp], P))**2) for k in ks]
    Umf = P / ks[int(np.argmin(cost))]
    assert Umf == pytest.approx(U_MF, rel=0.15)


def test_fluidised_pressure_drop_is_buoyant_weight(fluidBed):
    t, U, dp = series(fluidBed)
    W = buoyant_weight(fluidBed)
    fluidised = t > T_RAMP
    assert np.mean(dp[fluidised]) == pytest.approx(W, rel=0.03)


def test_bed_expands_once_fluidised(fluidBed):
    """Above U_mf the bed is lifted: its mean height grows past the packed
    one (at the end of the settling)."""
    snaps = dem.particle_series(fluidBed)
    z_settled = [p["points"][:, 2].mean() for tt, p in snaps
                 if abs(tt - T_SETTLE) < 0.051][0]
    z_end = snaps[-1][1]["points"][:, 2].mean()
    assert z_end > z_settled * 1.05
