"""Long runs (slow): the full Watts case, full-stiffness grains, 4 s on two
MPI ranks, runs to its end without memory growth and conserves liquid.

About 6 minutes on two cores; ``bin/test -m slow`` runs it."""

import os

import numpy as np
import pytest

from demvof import plot as demvofplot
from demvof import foam

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def wattsFull(workdir):
    src = (os.environ["DEMVOF_PROJECT_DIR"]
           + "/tutorials/landslide/watts1997")
    case = foam.Case.copy(src, workdir / "wattsFull")
    case.run("./Allrun", "-prepare", log="Allrun")
    case.run("decomposePar", "-force")
    case.run("demVofFoam", np=2)
    return case


def memory(case):
    """(time, resident MB, peak resident MB) of each write, from the memory
    function object."""
    return demvofplot.read_series(case.path, "memory", "memoryUsage.dat")


def test_runs_to_the_end(wattsFull):
    """The last step ends at the end time, 4 s, within the 0.3 ms by which
    the adjustable steps' times are offset from round numbers."""
    text = wattsFull.log("demVofFoam")
    times, _ = demvofplot.liquid_volume(wattsFull.path)
    assert times[-1] == pytest.approx(4, abs=1e-3)
    assert "\nEnd" in text


def test_memory_does_not_grow(wattsFull):
    """Peak resident memory (the largest of the ranks) at the end is within
    2 % of the peak at the first write: start-up allocations aside,
    nothing grows with steps, writes or DEM restarts."""
    m = memory(wattsFull)
    assert len(m) > 30 and m[-1, 0] > 3.9
    first_write = m[0]
    assert m[-1, 2] <= 1.02 * first_write[2]
    assert np.max(m[:, 1]) <= 1.02 * first_write[1]


def test_liquid_budget(wattsFull):
    """Liquid volume plus what left offshore is constant to 1e-6 over the
    4 s, in parallel."""
    t, tq, drift = demvofplot.liquid_budget(wattsFull.path)
    assert np.allclose(tq, t)
    assert t[-1] == pytest.approx(4, abs=0.01)
    assert np.max(np.abs(drift)) < 1e-6
