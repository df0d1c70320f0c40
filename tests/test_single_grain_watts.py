"""A lone Watts grain (1.2 cm, 2220 kg/m3) settling in still water on the
Watts grid (2 cm cells, d/dx = 0.6) and on one twice as fine (1 cm, d/dx =
1.2), with the default drag (ErgunWenYu) and the kernel void fraction.

A grain the size of a cell hinders itself: its own volume lowers eps_p in
its cells (the drag law's voidage factor) and its own displacement flow
rises through them (more slip).  Both shrink with the kernel's volume, as
(d/2R)^3.  With the kernel radius R = 3 d (radiusRatio 6) the grain falls
at its Newton-regime terminal velocity (Re about 8000) on both grids and
its drag stays steady as it crosses cells.  Measured with the default R = d
(radiusRatio 2): 0.92 and 0.58 of the terminal velocity (on the 1 cm grid
eps_p falls below 0.8: the Ergun branch), and with R = 2 d: 0.94, 0.96.
"""

import numpy as np
import pytest

from demvof import dem

D = 0.012
RHO_P = 2220.0
L = (0.1, 0.1, 1.0)
END = 1.0


@pytest.fixture(scope="module", params=[0.02, 0.01])
def grain(request, workdir):
    dx = request.param
    n = int(round(L[0] / dx))
    particles = (
        "create_atoms 1 single 0.0513 0.0497 0.9 units box\n"
        "set atom * diameter %g density %g" % (D, RHO_P))
    case = dem.dem_box(workdir, "wattsGrain_%g" % dx, L,
                       (n, n, int(round(L[2] / dx))), particles,
                       ENDTIME=END, MAXDELTAT=2e-3, WRITEINTERVAL=0.02,
                       DRAG="ErgunWenYu", VOIDFRACTION="kernel", DEMDT=1e-5)
    props = case.path / "constant" / "couplingProperties"
    text = props.read_text()
    assert "type        kernel;" in text
    props.write_text(text.replace("type        kernel;",
                                  "type        kernel;\n    radiusRatio 6;"))
    case.run("blockMesh")
    if dx < 0.015:
        # the fine grid on two ranks; the grain crosses z = 0.5 at 0.6 s
        case.decompose_dict(2, "z")
        case.run("decomposePar")
        case.run("demVofFoam", np=2)
    else:
        case.run("demVofFoam")
    series = dem.particle_series(case)
    t = np.array([s for s, _ in series])
    z = np.array([p["points"][0, 2] for _, p in series])
    w = np.array([p["velocity"][0, 2] for _, p in series])
    f = np.array([p["fluidForce"][0, 2] for _, p in series])
    # after it reached its speed, before it nears the floor
    late = (t > 0.6) & (z > 0.1)
    assert late.sum() >= 10
    return dx, -w[late], z[late], f[late]


def test_terminal_velocity(grain):
    """Mean speed within 5 % of the Newton-regime terminal velocity of
    the drag law for a lone grain (Schiller-Naumann, Cd 0.44: 0.66 m/s).
    Measured: 0.995 (2 cm), 0.997 (1 cm)."""
    dx, speed, _, _ = grain
    ut = dem.terminal_velocity(D, RHO_P)
    assert np.mean(speed) == pytest.approx(ut, rel=0.05)


def test_drag_steady_across_cells(grain):
    """Over the sampled times the grain falls through 10-30 cells; the
    fluid force on it (drag and buoyancy, written every 0.02 s at points
    all over the cells) varies by less than 5 % while the speed holds:
    the grain's own volume and displacement do not change with where it
    is in its cell.  Its mean is the weight (steady fall) within 2 %."""
    dx, speed, z, force = grain
    assert np.ptp(z) > 10 * dx
    assert np.ptp(speed) < 0.05 * np.mean(speed)
    weight = RHO_P * 9.81 * np.pi / 6 * D**3
    assert np.ptp(force) < 0.05 * weight
    assert np.mean(force) == pytest.approx(weight, rel=0.02)
