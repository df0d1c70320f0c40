"""The surfaceElevation function object (wave gauges) reads a horizontal
free surface exactly: on a Cartesian grid, whose cells are right prisms
(the liquid part of a chord is alpha times the chord), and on a sheared,
rotated grid, whose cells are cut by bisection on their exact volume under
a plane.  The liquid fraction is setAlphaField's exact one for a plane.
"""

import pytest

from demvof import data
from demvof import foam

LEVEL = 0.0123                  # the surface's height, on no face or node
GAUGES = {
    "cartesian": [(0.07, 0.01, 0), (0.2311, 0.01, 0), (0.43, 0.01, 0)],
    "tilted": [(0.3, 0.01, 0), (0.4, 0.01, 0), (0.45, 0.01, 0)],
}


def gauges_function(locations):
    return """
functions
{
    gauges
    {
        type            surfaceElevation;
        libs            ("libdemVofFoamFunctionObjects.so");
        locations       (%s);
        writeControl    timeStep;
        writeInterval   1;
    }
}
""" % " ".join("(%g %g %g)" % p for p in locations)


@pytest.fixture(scope="module", params=sorted(GAUGES))
def level(request, workdir):
    """The closed tank, water below z = LEVEL, one step at rest.  Tilted:
    the mesh sheared by 22 degrees and rotated by 30 degrees about y (as in
    test_fluid_core), thin cells (2 cm by 7 mm) whose faces are neither
    horizontal nor vertical; Cartesian: the tank lowered by 0.1 m, 2 cm
    cells."""
    name = request.param
    case = foam.Case.copy(foam.CASES / "tank", workdir / ("se_" + name))
    if name == "tilted":
        case.prepare_tilted_tank()
    else:
        case.run("blockMesh")
        case.run("transformPoints", "-translate", "(0 0 -0.1)")
    (case.path / "system" / "setAlphaFieldDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary;"
        " object setAlphaFieldDict; }\n"
        "field alpha.water;\ntype plane;\n"
        "origin (0 0 %.17g);\ndirection (0 0 1);\n" % LEVEL)
    case.run("setAlphaField")
    case.close_tank_at_rest()
    case.foam_dict("system/controlDict", "endTime", 0.001)
    case.foam_dict("system/controlDict", "writeInterval", 1)
    case.foam_dict("system/controlDict", "adjustTimeStep", "no")
    cd = case.path / "system" / "controlDict"
    cd.write_text(cd.read_text() + gauges_function(GAUGES[name]))
    case.run("demVofFoam")
    return name, case


def test_gauges_read_a_plane_surface(level):
    """Every gauge reads LEVEL: to 1e-12 m on the Cartesian grid (alpha
    times the chord), to 1e-8 m on the tilted one (the bisection stops at
    1e-7 of a cell's height, 2 cm here; 1 mm off would be a cut cell read
    as a prism)."""
    name, case = level
    t, eta = data.elevation(case.path)
    assert t[-1] == pytest.approx(0.001)
    tol = 1e-12 if name == "cartesian" else 1e-8
    assert eta[-1] == pytest.approx([LEVEL] * len(GAUGES[name]), abs=tol)
