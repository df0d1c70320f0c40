"""The grains' momentum budget (postProcessing/DEM/<time>/momentum.dat):
over every DEM run the change of the grains' momentum, taken from
LIGGGHTS' velocities before and after, equals the impulse of the fluid
force demVofFoam handed over plus that of gravity, less what walls did.

Eight 2 mm grains settle side by side (6 mm apart, no contacts) through a
closed column of water, serial and on 2 ranks split across their path
(the grains change rank on the way): nothing touches a wall, so the
budget must close to round-off.  It checks that LIGGGHTS applied exactly
the force given, to the grains it was computed for, for exactly the time
of the run, whichever rank holds them.
"""

import numpy as np
import pytest

from demvof import dem
from demvof import foam

L = (0.02, 0.02, 0.06)
GRAINS = ("lattice sc 0.006\n"
          "region box block 0.006 0.0145 0.006 0.0145 0.036 0.0445"
          " units box\n"
          "create_atoms 1 region box\n"
          "set atom * diameter 0.002 density 2500")


def budget(case):
    return foam.read_dat(case.path / "postProcessing" / "DEM" / "0"
                         / "momentum.dat")


@pytest.fixture(scope="module", params=[1, 2])
def settling(request, workdir):
    n = request.param
    case = dem.dem_box(workdir, "budget_np%d" % n, L, (4, 4, 12), GRAINS,
                       ENDTIME=0.1, DELTAT=5e-4, MAXDELTAT=1e-3,
                       WRITEINTERVAL=0.1, DRAG="SchillerNaumann",
                       VOIDFRACTION="divided")
    case.run("blockMesh")
    if n > 1:
        case.decompose_dict(n, split="z")
        case.run("decomposePar")
    case.run("demVofFoam", np=n)
    return n, case


def test_grains_settle_and_cross_ranks(settling):
    """The case does what it is for: all 8 grains fall by more than a
    cell (5 mm), past the ranks' boundary at z = 3 cm on 2 ranks."""
    n, case = settling
    t, last = dem.particle_series(case)[-1]
    assert t == pytest.approx(0.1)
    z1 = last["points"][:, 2]
    assert z1.size == 8
    # from z = 3.6 and 4.2 cm
    assert np.all(z1 < 0.036 - 0.005) and np.all(z1 < 0.03)


def test_budget_closes(settling):
    """Every DEM run: |dP - I_fluid - I_gravity| below 1e-9 of the
    impulses (round-off: 1e-13 measured), with the grains the same before
    and after."""
    _, case = settling
    b = budget(case)
    assert len(b) > 100
    assert np.all(b[:, 1] == 8) and np.all(b[:, 2] == 8)
    If, Ig, rest = b[:, 9:12], b[:, 12:15], b[:, 15:18]
    scale = np.linalg.norm(If, axis=1) + np.linalg.norm(Ig, axis=1)
    assert np.all(np.linalg.norm(If, axis=1) > 0.1 * scale)
    assert np.max(np.linalg.norm(rest, axis=1) / scale) < 1e-9
