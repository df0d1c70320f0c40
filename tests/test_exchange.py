"""Momentum exchange where a landslide needs it: the explicit part of the
drag reaches each cell's velocity as the particles of that cell lose it,
and the kernel puts grains into the open volume of cut cells only.
"""

import numpy as np
import pytest

import foam
from test_fluid_core import coupling_properties

V_BED = 0.1     # bed velocity [m/s]


@pytest.fixture(scope="module")
def draggedBed(workdir):
    """A frozen bed of fine grains (0.1 mm, solid fraction 0.5: Ksl about
    2e7 kg/m3/s, Ksl dt / rho about 20) moving at 0.1 m/s through the still
    water of the 2D tank, submerged, 0.1 s."""
    case = foam.Case.copy(foam.CASES / "tank", workdir / "draggedBed")
    case.run("blockMesh")
    case.run("setFields")
    case.foam_dict("system/controlDict", "endTime", 0.1)
    case.foam_dict("system/controlDict", "writeInterval", 0.1)
    coupling_properties(case.path / "constant" / "couplingProperties", """
particles   frozenBed;

frozenBed
{
    diameter    1e-4;
    velocity    (%g 0 0);
    regions
    (
        bed
        {
            min             (0.1 -1 0.04);
            max             (0.26 1 0.16);
            solidFraction   0.5;
        }
    );
}

drag
{
    type        ErgunWenYu;
}
""" % V_BED)
    case.run("demVofFoam")
    return case


def test_fluid_moves_with_a_strongly_coupled_bed(draggedBed):
    """In every cell the bed covers, its edges included, the fluid moves
    with the bed within 1 %: the explicit drag Ksl U_p of a cell reaches
    that cell (placed through the faces, the edge cells got a fraction of
    it and lagged)."""
    case = draggedBed
    sp = case.field("particleFraction", "0.1")
    U = case.field("U", "0.1")
    inside = sp > 0.5 - 1e-9
    assert inside.sum() >= 20
    assert np.abs(U[inside, 0] - V_BED).max() < 0.01 * V_BED
    assert np.abs(U[inside, 2]).max() < 0.01 * V_BED
