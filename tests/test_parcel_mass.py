"""A dense mass of parcels is mapped as dense whatever the factor (issue 42).

The same 240 DEM particles of 2 cm, at rest on a simple-cubic lattice
(solid fraction 0.524) in a block 0.4 m long and 8 cm (four particles)
thick, in a slice 6 cm (three cells of 2 cm) wide, are mapped as real
grains (f = 1) and as parcels of grains of 2 cm / f for f = 3, 10 and 30.
What the fluid sees of the solid depends on where the particles' volume
is, which is the same at every f: the particle fraction's largest value
and the share of the solid mapped outside the block's cells must be those
of f = 1.  Before a parcel's spread was parted from its sample of the
fluid (issue 42) they were not: parcels seen as loose were spread over f
times their loose radius, and a mass thinner than that radius looked
loose (measured 2026-12-25: largest fraction 0.584, 0.526, 0.073, 0.022;
solid outside the block 1.3 %, 34 %, 88 %, 96 %).  A spread that scales
with f again fails the parcels' cases.
"""

import pytest

from demvof import dem

D = 0.02
L = (1.6, 0.06, 0.6)
CELL = 0.02
BLOCK = dict(x=(0.6, 1.0), z=(0.2, 0.28))


def block_case(workdir, f):
    """The block mapped at the first step; (largest particle fraction,
    share of the solid outside the block's cells)."""
    particles = (
        "lattice sc %g origin 0.5 0.5 0.5\n"
        "region blk block %g %g 0 %g %g %g units box\n"
        "create_atoms 1 region blk\n"
        "set atom * diameter %g density 2500"
        % (D, BLOCK["x"][0], BLOCK["x"][1], L[1], BLOCK["z"][0],
           BLOCK["z"][1], 0.999 * D))
    N = tuple(int(round(length / CELL)) for length in L)
    case = dem.dem_box(
        workdir, "parcelMass_f%d" % f, L, N, particles, ENDTIME=1e-4,
        DELTAT=1e-4, MAXDELTAT=1e-4, WRITEINTERVAL=1e-4,
        VOIDFRACTION="kernel", DEMDT=1e-5, SKIN=0.002, INTEGRATOR="",
        PREFX=0.1, PREFZ=0.59)
    if f != 1:
        dem.set_coarse_graining(case, f)
    case.run("blockMesh")
    case.run("demVofFoam")
    s = case.field("particleFraction", case.latest_time())
    C = case.cell_centres()
    V = case.cell_volumes()
    inside = (
        (C[:, 0] > BLOCK["x"][0]) & (C[:, 0] < BLOCK["x"][1])
      & (C[:, 2] > BLOCK["z"][0]) & (C[:, 2] < BLOCK["z"][1]))
    return s.max(), (s*V)[~inside].sum()/(s*V).sum()


@pytest.fixture(scope="module")
def grains(workdir):
    return block_case(workdir, 1)


def test_grains_block_is_dense(grains):
    """Real grains of 2 cm on 2 cm cells: the lattice's fraction (0.524)
    within 15 % at its largest, under 3 % of the solid outside the block's
    cells (the kernel of a packed grain reaches a cell beyond it)."""
    largest, outside = grains
    assert largest == pytest.approx(0.524, rel=0.15)
    assert outside < 0.03


@pytest.mark.parametrize("f", [3, 10, 30])
def test_parcel_block_is_mapped_as_grains(workdir, grains, f):
    """The same block as parcels: the largest fraction within 5 % of the
    grains', the solid outside the block within 1 % of the solid of the
    grains' (absolute)."""
    largest, outside = block_case(workdir, f)
    assert largest == pytest.approx(grains[0], rel=0.05)
    assert outside == pytest.approx(grains[1], abs=0.01)
