"""Grains that leave the fluid mesh are deleted from LIGGGHTS, which then
sets up afresh (its atom arrays were compacted: neighbour lists and ghosts
are rebuilt, as after a restart).  The remaining grains must move on as in
LIGGGHTS alone deleting the same grains (postProcessing/DEM/<time>/
removedParticles.dat) at the same steps.

The case: 27 grains of 2 mm, packed 5 % overlapping (they push each other
apart: contacts throughout), thrown down through the open bottom of a
column whose fluid is a near vacuum (rho 1e-6 kg/m3: fluid forces 1e-9 of
the weights), so that LIGGGHTS alone can repeat the grains' motion.

Measured: LIGGGHTS 3.8 alone gives the same bits with 'run N pre no' after
delete_atoms as with a set-up run, even with lists rebuilt only every 20
steps; the set-up run is kept as the safe order, and this test guards the
removal itself (which grains, at which step, nothing else disturbed).
"""

import re

import numpy as np
import pytest

from demvof import dem

L = (0.02, 0.02, 0.04)
DEMDT = 1e-5
END = 0.03


def near_vacuum(case):
    """Open the column's bottom (dem.open_bottom) with no liquid in it or
    flowing in: the fluid a near vacuum; neighbour lists rebuilt every 20
    steps without a distance check (a skin of 1 mm covers that), so that
    lists left stale by a deletion would stay so until the next rebuild,
    and show."""
    dem.open_bottom(case, L, liquid=0)
    p = case.path
    t = (p / "0" / "alpha.water").read_text()
    (p / "0" / "alpha.water").write_text(
        re.sub(r"internalField\s+uniform\s+1;", "internalField   uniform 0;",
               t))
    tp = (p / "constant/transportProperties").read_text()
    tp = tp.replace("nu              1.48e-05;\n    rho             1;",
                    "nu              1e-05;\n    rho             1e-06;")
    (p / "constant/transportProperties").write_text(tp)
    dem_in = (p / "DEM/in.liggghts").read_text()
    dem_in = dem_in.replace("neigh_modify    delay 0",
                            "neigh_modify    delay 0 every 20 check no")
    (p / "DEM/in.liggghts").write_text(dem_in)


@pytest.fixture(scope="module")
def coupled(workdir):
    case = dem.dem_box(
        workdir, "removal", L, (4, 4, 8),
        "lattice sc 0.0019\n"
        "region box block 0.006 0.0117 0.006 0.0117 0.002 0.0077"
        " units box\n"
        "create_atoms 1 region box\n"
        "set atom * diameter 0.002 density 2500\n"
        "velocity all set 0 0 -0.2 units box",
        ENDTIME=END, DELTAT=2e-4, MAXDELTAT=2e-4, WRITEINTERVAL=END,
        DEMDT=DEMDT, VOIDFRACTION="divided", SKIN=1e-3)
    near_vacuum(case)
    text = (case.path / "constant/transportProperties").read_text()
    assert "rho             1e-06;" in text
    case.foam_dict("system/controlDict", "adjustTimeStep", "no")
    case.run("blockMesh")
    case.run("demVofFoam")
    return case


def test_some_grains_removed_some_stay(coupled):
    """The case does what it is for: grains removed at two steps or more,
    and grains left at the end."""
    events = dem.removals(coupled)
    gone = sum(len(t) for _, t in events)
    assert len(events) >= 2 and 0 < gone < 27
    _, last = dem.particle_series(coupled)[-1]
    assert last["id"].size == 27 - gone


def test_remaining_grains_as_liggghts_alone(coupled):
    """LIGGGHTS alone (the same input without the coupling fixes), deleting
    the same grains at the same steps and then running with set-up: the
    grains left at the end are where the coupled run has them, within
    1e-9 m, more than 100 DEM steps after the last removal."""
    events = dem.removals(coupled)
    total = int(round(END / DEMDT))
    assert total - events[-1][0] > 100
    p = coupled.path
    alone = (p / "DEM/in.liggghts").read_text()
    alone = re.sub(r"fix cfd2? all couple/cfd.*\n", "", alone)
    done = 0
    for step, tags in events:
        alone += ("run %d\ngroup gone id %s\n"
                  "delete_atoms group gone compress no\n"
                  "group gone delete\n" % (step - done,
                                            " ".join(map(str, tags))))
        done = step
    alone += ("run %d\n"
              "dump final all custom 1 DEM/alone.dump id x y z\n"
              "dump_modify final format \"%%d %%.17g %%.17g %%.17g\"\n"
              "run 0\n" % (total - done))
    (p / "DEM/in.alone").write_text(alone)
    coupled.run("liggghts", "-in", "DEM/in.alone", "-log", "log.alone",
                log="liggghtsAlone")

    rows = (p / "DEM/alone.dump").read_text().split("ITEM: ATOMS")[-1]
    data = np.array([[float(v) for v in r.split()]
                     for r in rows.strip().splitlines()[1:]])
    ids = data[:, 0].astype(int)
    t, last = dem.particle_series(coupled)[-1]
    assert t == pytest.approx(END, abs=1e-9)
    order = np.argsort(last["id"])
    assert np.array_equal(np.sort(ids), last["id"][order])
    mine = last["points"][order]
    theirs = data[np.argsort(ids), 1:4]
    assert np.max(np.abs(mine - theirs)) < 1e-9
