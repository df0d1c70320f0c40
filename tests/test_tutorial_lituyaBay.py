"""tutorials/landslide/lituyaBay, -test variant (2 cm cells, parcels of 2 cm
standing for 125 grains of 4 mm, 1.6 s): Gilbert Inlet's cross-section at
1:675 against the flume of Fritz, Hager & Minor (2001).

Slow (bin/test -m slow): the -test takes 6 minutes on two ranks (18 on a
slower machine) and its 1:1 twin (-test -field) as long, more than the
suite's budget leaves, and the run-up criterion fails (README)."""

import numpy as np
import pytest

from demvof import data
from demvof import dem

pytestmark = pytest.mark.slow

SCALE = 675.0
RUNUP_FLUME = 526.0 / SCALE         # Fritz et al. (2001), 0.779 m
END = 1.6


@pytest.fixture(scope="module")
def lituya(tutorial):
    return tutorial("landslide/lituyaBay")


def test_liquid_budget(lituya):
    """The section is closed but for the atmosphere: the liquid volume
    sum(eps alpha V) plus the time integral of what left through the
    atmosphere (splash) is constant to 1e-8 relative, to the end."""
    t, v = data.liquid_volume(lituya)
    assert t[-1] == pytest.approx(END, abs=0.01)
    t, tq, drift = data.liquid_budget(
        lituya, outflow="liquidOutflowAtmosphere")
    assert np.allclose(tq, t)
    assert np.max(np.abs(drift)) < 1e-8


def test_parcels_stay(lituya):
    """Every parcel is there at every written time: none leaves the mesh
    or LIGGGHTS' box."""
    series = dem.particle_series(lituya)
    n = series[0][1]["id"].size
    assert n > 1000
    for t, p in series:
        assert p["id"].size == n, t


def test_run_up_against_the_flume(lituya):
    """The issue's criterion: the largest run-up on the headland within
    15 % of the flume's 0.779 m (526 m at 1:675)."""
    t, R, x, largest = data.run_up(lituya)
    assert t[-1] == pytest.approx(END, abs=0.01)
    assert R.max() == pytest.approx(RUNUP_FLUME, rel=0.15)


#- ./Allrun -test -field: the same section at 1:1 (lengths x 675, times
#  and speeds x sqrt(675), Young's modulus x 675)
FIELD = 675.0


@pytest.fixture(scope="module")
def lituyaField(tutorial):
    return tutorial("landslide/lituyaBay", "-field")


def test_field_liquid_budget(lituyaField):
    """At 1:1 too the liquid volume plus what left through the atmosphere
    is constant to 1e-8 relative, to the end (41.6 s)."""
    t, tq, drift = data.liquid_budget(
        lituyaField, outflow="liquidOutflowAtmosphere")
    assert t[-1] == pytest.approx(26 * END, abs=0.3)
    assert np.max(np.abs(drift)) < 1e-8


def test_field_run_is_the_laboratorys_froude_scaled(lituya, lituyaField):
    """The field run and the laboratory's are Froude-similar but for the
    viscosities (water's, air's, the drag's viscous part), small at the
    laboratory's scale already (U h / nu about 8e5; the Ergun drag's
    viscous part about 1 % of its inertial part at 1 m/s of slip for the
    4 mm grains): the crests at the flume's two gauges, brought to the
    laboratory by Froude scaling, within 5 % of the laboratory run's and
    at times within 5 %, and the largest run-up within 5 %.  A length or a
    time that the code took in absolute units would break it (the
    tolerance was set before the field run was first made)."""
    t, eta = data.elevation(lituya)
    tf, etaf = data.elevation(lituyaField)
    tf, etaf = tf / np.sqrt(FIELD), etaf / FIELD
    for i in (0, 1):
        k, kf = np.argmax(eta[:, i]), np.argmax(etaf[:, i])
        assert etaf[kf, i] == pytest.approx(eta[k, i], rel=0.05), i
        assert tf[kf] == pytest.approx(t[k], rel=0.05), i
    R = data.run_up(lituya)[1]
    Rf = data.run_up(lituyaField)[1] / FIELD
    assert Rf.max() == pytest.approx(R.max(), rel=0.05)
