"""The fluid core of demVofFoam: porosity-weighted VOF with PISO.

- With no solid it is interFoam: OpenFOAM's own damBreak tutorial.
- Still water over a porous bed stays still.
- A frozen packed bed gives the Ergun pressure drop.
- Liquid volume is conserved to round-off while the porosity moves, for
  every face void fraction choice.
"""

import os

import numpy as np
import pytest

from demvof import foam


def coupling_properties(path, body):
    path.write_text(
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
        "    class dictionary;\n    object couplingProperties;\n}\n\n"
        + body)


# --------------------------------------------------------------------------
# interFoam equivalence on damBreak
# --------------------------------------------------------------------------

@pytest.fixture(scope="module")
def damBreak(workdir):
    """damBreak to 0.2 s with interFoam and demVofFoam, 17 digits."""
    src = (os.environ["FOAM_TUTORIALS"]
           + "/multiphase/interFoam/laminar/damBreak/damBreak")
    cases = {}
    for solver in ("interFoam", "demVofFoam"):
        case = foam.Case.copy(src, workdir / ("damBreak_" + solver))
        case.foam_dict("system/controlDict", "endTime", 0.2)
        case.foam_dict("system/controlDict", "writeInterval", 0.1)
        case.foam_dict("system/controlDict", "writePrecision", 17)
        case.run("blockMesh")
        (case.path / "0" / "alpha.water").write_text(
            (case.path / "0" / "alpha.water.orig").read_text())
        case.run("setFields")
        case.run(solver)
        cases[solver] = case
    return cases


def test_damBreak_runs_unchanged(damBreak):
    """An interFoam case runs as it is: no couplingProperties, no extra
    fields, and the solver reports no solids."""
    case = damBreak["demVofFoam"]
    assert not (case.path / "constant" / "couplingProperties").exists()
    assert "no solids" in case.log("demVofFoam")
    assert not (case.path / "0.2" / "voidFraction").exists()


@pytest.mark.parametrize("field", ["alpha.water", "U", "p_rgh"])
def test_damBreak_matches_interFoam(damBreak, field):
    """At 0.2 s the fields agree with interFoam cell by cell.

    With no solid every porosity factor is exactly 1.0 and demVofFoam
    performs interFoam's operations in interFoam's order, with one
    deliberate exception: its cell reconstruction of face fluxes does not
    write into the field it reads (docs/numerics.md).  On this axis-aligned
    mesh that changes only products with off-diagonal geometric terms of
    order 1e-20, so the two solvers differ by round-off grown over 0.2 s.
    Tolerances (absolute): 1e-9 for alpha and U, 1e-6 Pa for p_rgh
    (water column pressures ~1e3 Pa).
    """
    ref = damBreak["interFoam"].field(field, "0.2")
    new = damBreak["demVofFoam"].field(field, "0.2")
    assert ref.shape == new.shape
    tol = 1e-6 if field == "p_rgh" else 1e-9
    assert np.max(np.abs(ref - new)) <= tol


# --------------------------------------------------------------------------
# Water at rest in a sheared, rotated tank
# --------------------------------------------------------------------------

@pytest.fixture(scope="module")
def tiltedTank(workdir):
    """The closed tank full of water at rest, on a mesh sheared by 22
    degrees and rotated by 30 degrees about y, with thin cells (2 cm by
    7 mm); 0.1 s at a fixed time step of 1 ms.

    On such cells OpenFOAM v1912's fvc::reconstruct returns wrong cell
    vectors with GCC 12 (it writes into the field it reads), and a PISO
    loop built on it diverges within a few steps (docs/numerics.md)."""
    case = foam.Case.copy(foam.CASES / "tank", workdir / "tiltedTank")
    case.prepare_tilted_tank()
    case.foam_dict("0/alpha.water", "internalField", "uniform 1")
    case.close_tank_at_rest()
    case.foam_dict("system/controlDict", "endTime", 0.1)
    case.foam_dict("system/controlDict", "writeInterval", 0.1)
    case.foam_dict("system/controlDict", "adjustTimeStep", "no")
    case.run("demVofFoam")
    return case


def test_tilted_tank_stays_at_rest(tiltedTank):
    """Hydrostatic rest is exact on any mesh: after 100 steps no cell
    moves faster than 1e-6 m/s (round-off is ~1e-12 m/s)."""
    U = tiltedTank.field("U", "0.1")
    assert np.max(np.linalg.norm(U, axis=1)) < 1e-6


# --------------------------------------------------------------------------
# Still water over a porous bed
# --------------------------------------------------------------------------

@pytest.fixture(scope="module")
def stillWater(workdir):
    """Closed tank, water 0.26 m deep over a bed of random static and
    frozen-particle porosity reaching above the free surface; 2 s."""
    case = foam.Case.copy(foam.CASES / "tank", workdir / "stillWater")
    case.run("blockMesh")
    case.run("setFields")
    centres = case.cell_centres()
    z = centres[:, 2]
    rng = np.random.default_rng(1)
    patches = {"walls": "zeroGradient", "top": "zeroGradient",
               "frontAndBack": "empty"}
    so = np.where(z < 0.3, rng.uniform(0.0, 0.4, z.size), 0.0)
    sp = np.where(z < 0.15, rng.uniform(0.0, 0.4, z.size), 0.0)
    foam.write_scalar_field(case.path / "0" / "solidFraction",
                            "solidFraction", so, patches)
    foam.write_scalar_field(case.path / "0" / "particleFraction",
                            "particleFraction", sp, patches)
    coupling_properties(case.path / "constant" / "couplingProperties", """
particles   frozenBed;

frozenBed
{
    diameter    0.005;
}

faceVoidFraction
{
    type        minimum;
}
""")
    case.run("demVofFoam")
    return case


def test_still_water_stays_still(stillWater):
    """Largest velocity after 2 s below 1e-4 m/s (the issue's bound): the
    face void fraction multiplies gravity and the pressure gradient alike, so
    hydrostatic equilibrium is exact over any porosity field."""
    U = stillWater.field("U", "2")
    assert np.max(np.linalg.norm(U, axis=1)) < 1e-4


def test_still_water_porosity_present(stillWater):
    """The bed really is there: eps spans the random range."""
    eps = stillWater.field("voidFraction", "2")
    assert eps.min() < 0.5 and eps.max() == pytest.approx(1.0)


# --------------------------------------------------------------------------
# Ergun pressure drop through a frozen packed bed
# --------------------------------------------------------------------------

RHO, MU = 1000.0, 1e-3

ERGUN_CASES = [
    # porosity, diameter [m], superficial velocity [m/s]
    (0.4, 1e-3, 1e-4),     # viscous, Re_p = 0.1
    (0.5, 1e-3, 1e-4),
    (0.4, 5e-3, 0.05),     # inertial, Re_p = 250
    (0.5, 5e-3, 0.05),
]


def ergun(eps, d, Us):
    return (150 * (1 - eps)**2 * MU * Us / (eps**3 * d**2)
            + 1.75 * (1 - eps) * RHO * Us**2 / (eps**3 * d))


@pytest.fixture(scope="module", params=ERGUN_CASES,
                ids=["eps%.1f-d%g-U%g" % c for c in ERGUN_CASES])
def ergunBed(request, workdir):
    return packed_bed(workdir, *request.param)


def set_inlet(case, Us):
    """The column's inlet velocity: Us upward."""
    U = (case.path / "0" / "U").read_text()
    (case.path / "0" / "U").write_text(
        U.replace("inlet           { type fixedValue; value uniform (0 0 0);",
                  "inlet           { type fixedValue; value uniform "
                  "(0 0 %g);" % Us))


def packed_bed(workdir, eps, d, Us):
    """The column with a frozen bed of porosity eps and grains d from
    z = 0.15 to 0.35 m, water coming in from below at Us (superficial)."""
    case = foam.Case.copy(foam.CASES / "column",
                          workdir / ("ergun_%g_%g_%g" % (eps, d, Us)))
    case.run("blockMesh")
    set_inlet(case, Us)
    coupling_properties(case.path / "constant" / "couplingProperties", """
particles   frozenBed;

frozenBed
{
    diameter    %g;
    regions
    (
        bed
        {
            min             (-1 -1 0.15);
            max             (1 1 0.35);
            solidFraction   %g;
        }
    );
}

drag
{
    type        ErgunWenYu;
}
""" % (d, 1 - eps))
    case.run("demVofFoam")
    return case, eps, d, Us


def test_ergun_pressure_drop(ergunBed):
    """Pressure gradient inside the bed within 3 % of Ergun (the issue's
    bound), for two porosities in the viscous and in the inertial regime."""
    case, eps, d, Us = ergunBed
    z = case.cell_centres()[:, 2]
    p = case.field("p_rgh")
    inside = (z > 0.2) & (z < 0.3)
    slope = np.polyfit(z[inside], p[inside], 1)[0]
    assert -slope == pytest.approx(ergun(eps, d, Us), rel=0.03)


def test_ergun_interstitial_velocity(ergunBed):
    """Continuity through the bed: U = Us/eps inside it, to 1e-6."""
    case, eps, d, Us = ergunBed
    z = case.cell_centres()[:, 2]
    U = case.field("U")[:, 2]
    inside = (z > 0.2) & (z < 0.3)
    assert np.allclose(U[inside], Us / eps, rtol=1e-6)


# --------------------------------------------------------------------------
# Liquid conservation while the porosity moves
# --------------------------------------------------------------------------

@pytest.fixture(scope="module", params=["donor", "average", "minimum"])
def movingBed(request, workdir):
    """Closed tank; a frozen bed of solid fraction 0.5 sweeps through the
    free surface at 0.1 m/s for 1 s."""
    model = request.param
    case = foam.Case.copy(foam.CASES / "tank", workdir / ("movingBed_"
                                                          + model))
    case.run("blockMesh")
    case.run("setFields")
    case.foam_dict("system/controlDict", "endTime", 1)
    coupling_properties(case.path / "constant" / "couplingProperties", """
particles   frozenBed;

frozenBed
{
    diameter    0.005;
    velocity    (0.1 0 0);
    regions
    (
        bed
        {
            min             (0.05 -1 0.1);
            max             (0.2 1 0.33);
            solidFraction   0.5;
        }
    );
}

faceVoidFraction
{
    type        %s;
}
""" % model)
    case.add_liquid_output()
    case.run("demVofFoam")
    return case


def test_liquid_volume_conserved(movingBed):
    """Liquid volume sum(eps alpha V) conserved to 1e-8 relative over the
    whole run (the issue's bound; round-off is about 1e-14), from the
    first step's on."""
    t, v = foam.liquid_volume(movingBed)
    assert len(v) > 50
    assert np.max(np.abs(v / v[0] - 1)) < 1e-8


def test_liquid_fraction_bounded(movingBed):
    """alpha stays in [0, 1] within 1e-6 while the bed moves through the
    interface (MULES bounds; the flux is made consistent with d(eps)/dt),
    with the tutorials' projection tolerance, 1e-6 (measured 2026-12-21:
    1 + 3.4e-8 as with 1e-10; 1e-4 gives 1 + 2.6e-7, 1e-3 1 + 5e-6)."""
    bounds = foam.alpha_bounds(movingBed)
    assert bounds[:, 0].min() > -1e-6
    assert bounds[:, 1].max() < 1 + 1e-6


def test_void_fraction_moves(movingBed):
    """The bed did move: after 1 s its cells are those of the box shifted
    by 0.1 m, at eps = 0.5 exactly."""
    eps1 = movingBed.field("voidFraction", "1")
    x = movingBed.cell_centres()[:, 0]
    z = movingBed.cell_centres()[:, 2]
    inBed = (x > 0.16) & (x < 0.29) & (z > 0.11) & (z < 0.32)
    assert np.allclose(eps1[inBed], 0.5, atol=1e-12)
    before = (x < 0.14) & (z > 0.11) & (z < 0.32)
    assert np.allclose(eps1[before], 1.0, atol=1e-12)
