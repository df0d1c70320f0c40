"""Added mass for grains lighter than the fluid.

A lone 2 mm grain rises through still water (a closed box, cells 10
diameters wide, Schiller-Naumann drag) with added mass C_am = 0.5 on.  With
the added mass explicit (the grain's acceleration of the last interval) the
update grows without bound once C_am rho_f > rho_p and oscillates undamped
at equality; on the grain's inertia it is stable at any density ratio.  At
the terminal velocity the added mass vanishes, so the speed is that of the
drag balance (rho_f - rho_p) g V = drag.
"""

import numpy as np
import pytest

from demvof import dem

CASES = {
    # density ratio rho_p / rho_f: 0.5 (m_a = m_p), 0.3 (m_a = 1.7 m_p)
    "half": 500.0,
    "light": 300.0,
}
D = 2e-3
L = (0.1, 0.1, 0.5)
END = 0.8


@pytest.fixture(scope="module", params=sorted(CASES))
def rising(request, workdir):
    rho_p = CASES[request.param]
    particles = (
        "create_atoms 1 single %.6g %.6g %.6g units box\n"
        "set atom * diameter %g density %g"
        % (0.505 * L[0], 0.51 * L[1], 0.05, D, rho_p))
    case = dem.dem_box(workdir, "rising_" + request.param, L, (5, 5, 25),
                       particles, ENDTIME=END, MAXDELTAT=1e-3,
                       WRITEINTERVAL=END / 16, DRAG="SchillerNaumann")
    props = case.path / "constant" / "couplingProperties"
    props.write_text(props.read_text()
                     + "\nforces { addedMass { Cam 0.5; } }\n")
    case.run("blockMesh")
    case.run("demVofFoam")
    return rho_p, case


def speeds(case, after):
    series = dem.particle_series(case)
    return np.array([p["velocity"][0, 2] for t, p in series if t > after])


def test_rises_at_terminal_velocity(rising):
    """Mean rising speed over the last half of the run within 5 % of the
    Schiller-Naumann terminal velocity (Re about 450)."""
    rho_p, case = rising
    late = speeds(case, 0.5 * END)
    assert len(late) >= 6
    # the balance depends on |rho_p - rho_f| only
    ut = dem.terminal_velocity(D, 2 * dem.RHO - rho_p)
    assert np.mean(late) == pytest.approx(ut, rel=0.05)


def test_speed_steady(rising):
    """No oscillation: the speeds written over the last half of the run
    agree to 1 % (the explicit form oscillates or diverges here)."""
    _, case = rising
    late = speeds(case, 0.5 * END)
    assert np.ptp(late) < 0.01 * np.mean(late)
