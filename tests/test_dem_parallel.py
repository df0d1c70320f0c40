"""Parallel coupling and the local fluid.

- The same suspension run serially and on 2 MPI ranks (the processor
  boundary through the middle of the grains) gives the same grains.
- Grains in one corner: LIGGGHTS' decomposition balanced by the grains
  shares them between the ranks (its uniform grid leaves them all to one)
  and gives the serial run's grains.
- A grain in the air and a grain in the water each feel their own fluid's
  buoyancy.
- A dense block of grains of 1.2 cells with the kernel's interiorRatio
  maps on 2 ranks as serially.
"""

import numpy as np
import pytest

from demvof import dem

D = 5e-4
L = (0.01, 0.01, 0.03)


def suspension(workdir, name):
    """Grains on a simple cubic lattice that fits the periodic width (12 a
    side, solid fraction 0.11), the same on any decomposition (LIGGGHTS'
    random insertion is not)."""
    particles = (
        "lattice sc %.10g origin 0.5 0.5 0.5\n"
        "region fill block 0 %g 0 %g 0.001 %g units box\n"
        "create_atoms 1 region fill\n"
        "set atom * diameter %g density 2500"
        % (L[0] / 12, L[0], L[1], L[2] - 0.001, D))
    case = dem.dem_box(
        workdir, name, L, (5, 5, 15), particles, template="fluidBed",
        INLET="fixedValue; value uniform (0 0 0)", ENDTIME=0.04,
        MAXDELTAT=5e-4, WRITEINTERVAL=0.004, YOUNG=5e6, DEMDT=5e-6,
        SKIN=1e-4, FRICTION=0.3, VOIDFRACTION="kernel",
        PROBEX=0.005, PROBEY=0.005, PROBEZ0=0.001, PROBEZ1=0.029)
    case.decompose_dict(2)
    case.run("blockMesh")
    return case


@pytest.fixture(scope="module")
def serialParallel(workdir):
    serial = suspension(workdir, "suspension_serial")
    serial.run("demVofFoam")
    parallel = suspension(workdir, "suspension_parallel")
    parallel.run("decomposePar")
    parallel.run("demVofFoam", np=2)
    parallel.run("reconstructPar")
    return serial, parallel


def test_same_particles(serialParallel):
    """Every grain is counted once on 2 ranks: the same number, the same
    tags, as in the serial run."""
    s, p = (dem.particle_series(c)[-1][1] for c in serialParallel)
    assert len(s["id"]) == len(p["id"]) > 1000
    assert np.array_equal(s["id"], p["id"])


def test_serial_equals_parallel_before_contact(serialParallel):
    """Until the first grains reach the floor (t < 0.016 s, 3200 DEM
    steps), the 2-rank run reproduces the serial one: positions within
    1e-9 m, velocities within 1e-7 m/s (2e-6 of the settling speed).  The
    runs differ only in the order of floating-point sums (the pressure
    solver's parallel reductions, the renormalisation of grains that
    straddle the processor boundary, LIGGGHTS' decomposition)."""
    s, p = serialParallel
    pairs = zip(dem.particle_series(s), dem.particle_series(p))
    checked = 0
    for (t, a), (_, b) in pairs:
        if t < 0.016:
            assert np.max(np.abs(a["points"] - b["points"])) < 1e-9
            assert np.max(np.abs(a["velocity"] - b["velocity"])) < 1e-7
            checked += 1
    assert checked >= 3


def test_serial_equals_parallel_after_contact(serialParallel):
    """At the end, after 0.025 s of grains landing on the floor (contacts
    amplify round-off), grains within 1e-6 m (2e-3 diameters), the mean
    settling velocity within 1e-4 relative."""
    s, p = (dem.particle_series(c)[-1][1] for c in serialParallel)
    assert np.max(np.abs(s["points"] - p["points"])) < 1e-6
    assert np.mean(s["velocity"][:, 2]) == pytest.approx(
        np.mean(p["velocity"][:, 2]), rel=1e-4)


def test_serial_equals_parallel_fluid(serialParallel):
    """The reconstructed fluid of the 2-rank run at the end: void fraction
    within 1e-5, velocity within 1e-5 m/s of the serial run (grains near
    the processor boundary give volume to cells on both sides)."""
    s, p = serialParallel
    t = s.latest_time()
    assert np.max(np.abs(s.field("voidFraction", t)
                         - p.field("voidFraction", t))) < 1e-5
    assert np.max(np.abs(s.field("U", t) - p.field("U", t))) < 1e-5


def dense_block(workdir, name, kernel, ranks):
    """A frozen block of grains of 1.2 cells (3 mm on a 3.1 mm lattice,
    2.5 mm cells) in a closed box, its edges inside the box and the
    processor boundary (x = 1 cm) through it; one step."""
    particles = (
        "lattice sc 0.0031 origin 0.5 0.5 0.5\n"
        "region fill block 0.001 0.019 0.001 0.019 0.001 0.02 units box\n"
        "create_atoms 1 region fill\n"
        "set atom * diameter 0.003 density 2500")
    case = dem.dem_box(workdir, name, (0.02, 0.02, 0.04), (8, 8, 16),
                       particles, VOIDFRACTION="kernel" + kernel,
                       ENDTIME=1e-4, DELTAT=1e-4, MAXDELTAT=1e-4,
                       WRITEINTERVAL=1e-4, INTEGRATOR="", PREFX=0.006)
    case.run("blockMesh")
    if ranks > 1:
        case.decompose_dict(ranks, "x")
        case.run("decomposePar")
        case.run("demVofFoam", np=ranks)
        case.run("reconstructPar")
    else:
        case.run("demVofFoam")
    return case.field("particleFraction", case.latest_time())


def test_interior_spread_serial_equals_parallel(workdir):
    """The kernel's interiorRatio (a packed grain spread wider inside a
    dense mass than at its edge, the edge from the neighbours' solid summed
    over the ranks) maps the block on 2 ranks as serially, within 1e-10;
    and it does act (a cell's fraction differs from the default's by more
    than 0.01)."""
    serial = dense_block(workdir, "denseBlock_serial",
                         "; interiorRatio 1.5", 1)
    parallel = dense_block(workdir, "denseBlock_parallel",
                           "; interiorRatio 1.5", 2)
    default = dense_block(workdir, "denseBlock_default", "", 1)
    assert np.max(np.abs(serial - parallel)) < 1e-10
    assert np.max(np.abs(serial - default)) > 0.01


# --------------------------------------------------------------------------
# Grains in one corner: the balanced decomposition
# --------------------------------------------------------------------------

def corner(workdir, name, ranks, balance):
    """512 grains of 3 mm on a lattice in the corner x, z < 2.6 cm of a
    closed box of water 0.3 m long; on 2 ranks LIGGGHTS' uniform grid cuts
    at x = 0.15 m."""
    case = dem.corner_column(workdir, name, 0.0264, ENDTIME=0.01,
                             WRITEINTERVAL=0.005)
    case.foam_dict("constant/couplingProperties", "DEM/balance",
                   "yes" if balance else "no")
    case.run("blockMesh")
    if ranks == 1:
        case.run("demVofFoam")
    else:
        case.decompose_dict(ranks, "x")
        case.run("decomposePar")
        case.run("demVofFoam", np=ranks)
    return case


@pytest.fixture(scope="module")
def corners(workdir):
    return {name: corner(workdir, "corner_" + name, ranks, balance)
            for name, ranks, balance in (("serial", 1, True),
                                         ("uniform", 2, False),
                                         ("balanced", 2, True))}


def test_balance_shares_the_grains(corners):
    """With LIGGGHTS' uniform grid one rank holds all 512 grains at every
    step (max/mean 2); balanced, from the first DEM run on no rank holds
    more than the threshold 1.1 times the mean (coupling.dat)."""
    col = dem.COUPLING["spread"]
    uniform = dem.coupling(corners["uniform"])[:, col]
    balanced = dem.coupling(corners["balanced"])[:, col]
    assert np.all(uniform == 2)
    assert balanced.size > 5 and np.all(balanced[1:] <= 1.1)


def test_balanced_equals_serial(corners):
    """The balanced 2-rank run gives the serial run's grains: the same
    tags, positions within 1e-6 m (3e-4 diameters, the contacts amplify
    the different order of sums), at every written time."""
    s = dem.particle_series(corners["serial"])
    p = dem.particle_series(corners["balanced"])
    assert [t for t, _ in s] == [t for t, _ in p] and len(s) >= 2
    for (_, a), (_, b) in zip(s, p):
        assert np.array_equal(a["id"], b["id"]) and len(a["id"]) == 512
        assert np.max(np.abs(a["points"] - b["points"])) < 1e-6


# --------------------------------------------------------------------------
# A grain in the air, a grain in the water
# --------------------------------------------------------------------------

@pytest.fixture(scope="module")
def airWater(workdir):
    particles = (
        "create_atoms 1 single 0.0051 0.0052 0.005 units box\n"
        "create_atoms 1 single 0.0049 0.0048 0.025 units box\n"
        "set atom * diameter 0.001 density 2500")
    case = dem.dem_box(workdir, "airWater", (0.01, 0.01, 0.03), (5, 5, 15),
                       particles, ENDTIME=1e-4, DELTAT=1e-4,
                       MAXDELTAT=1e-4, WRITEINTERVAL=1e-4)
    # Water below z = 0.014 m, air above
    (case.path / "system" / "setFieldsDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary;"
        " object setFieldsDict; }\n"
        "defaultFieldValues ( volScalarFieldValue alpha.water 0 );\n"
        "regions ( boxToCell { box (-1 -1 -1) (1 1 0.014);"
        " fieldValues ( volScalarFieldValue alpha.water 1 ); } );\n")
    case.run("blockMesh")
    case.run("setFields")
    case.run("demVofFoam")
    return case


def test_each_grain_feels_its_own_fluid(airWater):
    """After one step from rest the grain in the water feels the water's
    buoyancy rho_w g V (within 1 %: its drag is still tiny), the grain in
    the air a thousand times less: the air's buoyancy rho_a g V and the
    air's drag (below 1e-2 of the water's buoyancy in all)."""
    p = dem.particle_series(airWater)[-1][1]
    Fw = 1000 * 9.81 * np.pi / 6 * 1e-9
    low, high = np.argsort(p["points"][:, 2])
    assert p["fluidForce"][low, 2] == pytest.approx(Fw, rel=0.01)
    assert 1e-3 * Fw < p["fluidForce"][high, 2] < 1e-2 * Fw
