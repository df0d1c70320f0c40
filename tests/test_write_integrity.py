"""Write times are complete or recognisably incomplete, and a restart either
continues exactly or stops with a message naming the file.

The case: 27 grains of 2 mm (2500 kg/m3) settling in a closed box of water,
LIGGGHTS reading ${restart} (DEM/first.restart on the first run), binary
fields, written at 0.01, 0.02 and 0.03 s.  Each test copies the continuous
run up to a time, damages it as a kill, a full disk or a user would, and
runs again from the latest time.  "Continues exactly" is checked against
the continuous run bit for bit (fields and grains); "stops" means a
non-zero status within seconds, a message naming the file, no time
directory changed.
"""

import hashlib
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from demvof import dem
from demvof import foam

GRAINS = ("lattice sc 0.005\n"
          "region grains block 0.0025 0.0175 0.0025 0.0175 0.02 0.03 "
          "units box\n"
          "create_atoms 1 region grains\n"
          "set atom * diameter 0.002 density 2500")
L = (0.02, 0.02, 0.04)
N = (5, 5, 10)
FIELDS = ("U", "p_rgh", "alpha.water", "phi", "voidFraction")
RESTART = Path("uniform") / "DEM" / "liggghts.restart"


def box(workdir, name, **params):
    values = dict(ENDTIME=0.03, DELTAT=5e-4, MAXDELTAT=5e-4,
                  WRITEINTERVAL=0.01, VOIDFRACTION="kernel")
    values.update(params)
    case = dem.restart_box(workdir, name, L, N, GRAINS, **values)
    case.run("blockMesh")
    return case


@pytest.fixture(scope="module")
def continuous(workdir):
    case = box(workdir, "integrity_continuous")
    case.run("demVofFoam")
    assert case.times() == ["0", "0.01", "0.02", "0.03"]
    return case


def clone(case, workdir, name, upto):
    """The case with its outputs up to time upto, set to continue."""
    dst = Path(workdir) / ("integrity_" + name)
    if dst.exists():
        shutil.rmtree(dst)
    shutil.copytree(case.path, dst, symlinks=True,
                    ignore=shutil.ignore_patterns("log.*", "postProcessing"))
    new = foam.Case(dst)
    for root in [dst] + sorted(dst.glob("processor*")):
        for t in foam.Case(root).times():
            if float(t) > float(upto) + 1e-12:
                shutil.rmtree(root / t)
    for f in (dst / "VTK" / "particles").glob("particles_*.vtk"):
        if float(f.name[10:-4]) > float(upto) + 1e-12:
            f.unlink()
    new.foam_dict("system/controlDict", "startFrom", "latestTime")
    return new


def snapshot(case):
    out = {}
    for root in [case.path] + sorted(case.path.glob("processor*")):
        for t in foam.Case(root).times():
            for f in sorted((root / t).rglob("*")):
                if f.is_file():
                    out[str(f.relative_to(case.path))] = hashlib.sha1(
                        f.read_bytes()).hexdigest()
    return out


def run_broken(case, timeout=120, np=1):
    """Run from the latest time: status, log, time directories unchanged?"""
    before = snapshot(case)
    proc = case.run("demVofFoam", check=False, timeout=timeout, np=np)
    text = case.log("demVofFoam")
    after = snapshot(case)
    kept = all(after.get(k) == v for k, v in before.items())
    return proc.returncode, text, kept


def assert_continues_exactly(case, continuous, t="0.03"):
    for f in FIELDS:
        assert (case.path / t / f).read_bytes() == \
            (continuous.path / t / f).read_bytes(), f
    a = dem.read_particles(continuous.path / "VTK/particles" /
                           ("particles_%s.vtk" % t))
    b = dem.read_particles(case.path / "VTK/particles" /
                           ("particles_%s.vtk" % t))
    assert np.array_equal(a["id"], b["id"]) and a["id"].size == 27
    assert np.array_equal(a["points"], b["points"])
    assert np.array_equal(a["velocity"], b["velocity"])


# ------------------------------------------------------ the good restart


def test_restart_continues_grains_exactly(continuous, workdir):
    """From the complete time 0.02: the grains and fields at 0.03 are the
    continuous run's, bit for bit; the grains did move since the start (a
    reset to the initial pile would be seen)."""
    case = clone(continuous, workdir, "good", 0.02)
    case.run("demVofFoam")
    assert_continues_exactly(case, continuous)
    first = dem.particle_series(continuous)
    moved = np.abs(first[-1][1]["points"] - first[0][1]["points"]).max()
    assert moved > 1e-4


def test_record_lists_state(continuous):
    """The completion record of a time names its files and the grains."""
    text = (continuous.path / "0.02" / "uniform" / "demVofFoam").read_text()
    assert re.search(r"complete\s+(1|true);", text)
    for f in FIELDS:
        assert f in text
    assert re.search(r"nParticles\s+27;", text)
    assert re.search(r"step\s+\"2000\";", text)
    size = (continuous.path / "0.02" / RESTART).stat().st_size
    assert re.search(r"bytes\s+\"%d\";" % size, text)


# ------------------------------------------------ damaged LIGGGHTS restart


def emptied(case):
    (case.path / "0.02" / RESTART).write_bytes(b"")


def removed(case):
    (case.path / "0.02" / RESTART).unlink()


def truncated(case):
    f = case.path / "0.02" / RESTART
    f.write_bytes(f.read_bytes()[:6000])


def flipped(case):
    f = case.path / "0.02" / RESTART
    b = bytearray(f.read_bytes())
    b[-100] ^= 0xFF
    f.write_bytes(bytes(b))


@pytest.mark.parametrize("damage", [emptied, removed, truncated, flipped],
                         ids=lambda d: d.__name__)
def test_damaged_restart_stops(continuous, workdir, damage):
    """An emptied, removed, truncated or altered LIGGGHTS restart: the run
    stops at once (it used to loop forever, or reset the grains) with a
    message naming the file; the log stays small."""
    case = clone(continuous, workdir, "restart_" + damage.__name__, 0.02)
    damage(case)
    status, log, kept = run_broken(case, timeout=60)
    assert status != 0
    assert re.search(r"LIGGGHTS' restart \S*0\.02/uniform/DEM/"
                     r"liggghts\.restart\"? of the start time 0\.02 is damaged",
                     log), log[-3000:]
    assert kept and case.latest_time() == "0.02"
    logs = sum(f.stat().st_size for f in case.path.rglob("log.*"))
    assert logs < 1e6


def test_input_ignoring_restart_stops(continuous, workdir):
    """A DEM input that reads its first file instead of ${restart}: the
    grains would restart from the initial pile; it is an error naming the
    restart and the input."""
    case = clone(continuous, workdir, "ignoring", 0.02)
    f = case.path / "DEM" / "in.liggghts"
    f.write_text(f.read_text().replace("read_restart    ${restart}",
                                       "read_restart    DEM/first.restart"))
    status, log, kept = run_broken(case)
    assert status != 0 and kept
    assert re.search(r"After the DEM input \S*in\.liggghts\S* LIGGGHTS holds "
                     r"27 grains at DEM step 0; the restart \S*0\.02/uniform"
                     r"/DEM/liggghts\.restart\"? holds 27 at step 2000", log), \
        log[-3000:]


def test_input_changing_grains_stops(continuous, workdir):
    """An input that reads ${restart} and then changes the grains (their
    velocities here) before the first run: an error, not a silent
    different state."""
    case = clone(continuous, workdir, "changing", 0.02)
    f = case.path / "DEM" / "in.liggghts"
    f.write_text(f.read_text().replace("run 0", "velocity all set 0 0 0\n"
                                       "run 0"))
    status, log, kept = run_broken(case)
    assert status != 0 and kept
    assert "and the grains differ" in log


# ------------------------------------------------- damaged write times


def test_incomplete_time_stops(continuous, workdir):
    """A time without its completion record (a kill during its write): the
    run stops, names it and the newest complete time, changes nothing."""
    case = clone(continuous, workdir, "incomplete", 0.02)
    (case.path / "0.02" / "uniform" / "demVofFoam").unlink()
    status, log, kept = run_broken(case)
    assert status != 0 and kept
    assert "The start time 0.02" in log and "is incomplete" in log
    assert "The newest complete time is 0.01" in log


@pytest.mark.parametrize("field", ["phi", "alpha.water", "voidFraction"])
def test_lost_field_stops(continuous, workdir, field):
    """A field of the complete time removed (phi would be recomputed
    silently, voidFraction re-derived): an error naming it."""
    case = clone(continuous, workdir, "lost_" + field, 0.02)
    (case.path / "0.02" / field).unlink()
    status, log, kept = run_broken(case)
    assert status != 0 and kept
    assert "has lost files since" in log
    assert "%s (missing)" % field in log


def test_cut_short_field_stops(continuous, workdir):
    """A field cut short after it was written (a copy that failed): named
    before OpenFOAM tries to parse it."""
    case = clone(continuous, workdir, "cutShort", 0.02)
    f = case.path / "0.02" / "U"
    f.write_bytes(f.read_bytes()[:1500])
    status, log, kept = run_broken(case)
    assert status != 0 and kept
    assert "U (cut short)" in log


def test_copied_time_stops(continuous, workdir):
    """A time directory copied to another time's name: its record belongs
    to another time."""
    case = clone(continuous, workdir, "copied", 0.02)
    shutil.copytree(case.path / "0.02", case.path / "0.025")
    status, log, kept = run_broken(case)
    assert status != 0 and kept
    assert re.search(r"belongs to the time 0\.02\d*, not to 0\.025", log)


def test_unmarked_time_accepted_on_request(workdir):
    """A fluid-only time written by another solver has no record: refused,
    and accepted with -acceptUnmarkedTime."""
    case = foam.Case.copy(foam.CASES / "tank", workdir / "integrity_unmarked")
    case.foam_dict("system/controlDict", "endTime", 0.02)
    case.foam_dict("system/controlDict", "writeInterval", 0.01)
    case.run("blockMesh")
    case.run("setFields")
    case.run("demVofFoam")
    (case.path / "0.02" / "uniform" / "demVofFoam").unlink()
    case.foam_dict("system/controlDict", "startFrom", "latestTime")
    case.foam_dict("system/controlDict", "endTime", 0.03)
    proc = case.run("demVofFoam", check=False)
    assert proc.returncode != 0
    assert "is incomplete" in case.log("demVofFoam")
    case.run("demVofFoam", "-acceptUnmarkedTime")
    assert case.latest_time() == "0.03"


# ------------------------------------------------------- write failures


def strace_run(case, path, error="ENOSPC", timeout=120):
    """Run demVofFoam with every write to `path` failing with `error`."""
    args = ["strace", "-f", "-qq", "-o", "/dev/null", "-P", str(path),
            "-e", "trace=write", "-e", "inject=write:error=%s" % error,
            "demVofFoam"]
    before = snapshot(case)
    proc = case.run(*args, check=False, timeout=timeout, log="demVofFoam")
    return proc.returncode, case.log("demVofFoam"), \
        all(snapshot(case).get(k) == v for k, v in before.items())


def test_full_disk_during_restart_write_stops(continuous, workdir):
    """Every write to the new LIGGGHTS restart fails (a full disk): the run
    stops naming the file; the new time has no record, 0.02 is intact and a
    run from it continues exactly."""
    case = clone(continuous, workdir, "fullRestart", 0.02)
    status, log, kept = strace_run(case, case.path / "0.03" / RESTART)
    assert status != 0 and kept
    assert re.search(r"LIGGGHTS could not write its restart \S*0\.03/uniform"
                     r"/DEM/liggghts\.restart\"? completely", log), log[-3000:]
    assert not (case.path / "0.03" / "uniform" / "demVofFoam").exists()
    status, log, _ = run_broken(case)
    assert status != 0 and "The start time 0.03" in log
    shutil.rmtree(case.path / "0.03")
    case.run("demVofFoam")
    assert_continues_exactly(case, continuous)


def test_full_disk_during_field_write_stops(continuous, workdir):
    """Every write to the new U fails: the run stops naming the time."""
    case = clone(continuous, workdir, "fullField", 0.02)
    status, log, kept = strace_run(case, case.path / "0.03" / "U")
    assert status != 0 and kept
    assert "Writing time 0.03 failed" in log
    assert "The last complete time, 0.02, is as it was" in log
    assert not (case.path / "0.03" / "uniform" / "demVofFoam").exists()


def test_unwritable_particle_directory_stops(workdir):
    """VTK/particles is a plain file: the run stops at the first write,
    naming it (the series used to be rewritten empty, exit 0)."""
    case = box(workdir, "integrity_vtk", ENDTIME=0.01)
    (case.path / "VTK").mkdir()
    (case.path / "VTK" / "particles").write_text("not a directory\n")
    proc = case.run("demVofFoam", check=False)
    log = case.log("demVofFoam")
    assert proc.returncode != 0
    assert re.search(r"Cannot create the directory \S*VTK/particles", log)
    assert not (case.path / "0.01" / "uniform" / "demVofFoam").exists()


# --------------------------------------------------------- kill anywhere


def write_calls(case):
    """The indices of the write() calls of a run from 0.02 to 0.03 that go
    to the files of time 0.03 (strace -y names each descriptor's file)."""
    trace = case.path / "trace.txt"
    case.run("strace", "-f", "-qq", "-y", "-e", "trace=write", "-o",
             str(trace), "demVofFoam", log="demVofFoam_trace")
    calls = [line for line in trace.read_text().splitlines()
             if " write(" in line]
    into = [i for i, line in enumerate(calls) if "/0.03/" in line]
    return into


@pytest.fixture(scope="module")
def killPoints(continuous, workdir):
    case = clone(continuous, workdir, "killTrace", 0.02)
    into = write_calls(case)
    assert len(into) > 20
    first, last = into[0], into[-1]
    # 20 points from the first write into 0.03 to just past its last
    return [int(round(k)) for k in np.linspace(first, last + 1, 20)] \
        + [last + 2]


def test_kill_at_20_points_of_a_write(continuous, workdir, killPoints):
    """SIGKILL at 21 points of the write of 0.03 (from its first file to
    after its record), then a restart from the latest time: it either
    continues exactly as the continuous run, or stops with the message
    that 0.03 is incomplete; never exit 0 with another state."""
    outcomes = []
    for k, n in enumerate(killPoints):
        case = clone(continuous, workdir, "kill%d" % k, 0.02)
        case.run("strace", "-f", "-qq", "-o", "/dev/null", "-e",
                 "trace=write", "-e", "inject=write:signal=KILL:when=%d" %
                 (n + 1), "demVofFoam", check=False, log="demVofFoam_killed")
        complete = (case.path / "0.03" / "uniform" / "demVofFoam").exists()
        proc = case.run("demVofFoam", check=False)
        log = case.log("demVofFoam")
        if proc.returncode == 0:
            assert complete, "exit 0 from an incomplete time (kill %d)" % n
            assert_continues_exactly(case, continuous)
            outcomes.append("continued")
        else:
            assert "The start time 0.03" in log and "is incomplete" in log, \
                log[-2000:]
            assert (case.path / "0.02" / "uniform" / "demVofFoam").exists()
            outcomes.append("stopped")
    assert "stopped" in outcomes


# ------------------------------------------------------ bounded output


def test_no_line_per_dem_step(continuous):
    """couple_every 0: LIGGGHTS prints nothing per DEM step; 3000 DEM steps
    of the case leave under 100 kB of LIGGGHTS log."""
    log = (continuous.path / "DEM" / "log.liggghts").read_text()
    assert "CFD Coupling established" not in log
    assert (continuous.path / "DEM" / "log.liggghts").stat().st_size < 1e5


def test_couple_every_one_is_made_quiet(workdir):
    """An input with couple_every 1 (which prints a line per DEM step): the
    solver sets it to 0 and says so once."""
    case = box(workdir, "integrity_quiet", ENDTIME=0.005)
    f = case.path / "DEM" / "in.liggghts"
    f.write_text(f.read_text().replace("couple_every 0", "couple_every 1"))
    case.run("demVofFoam")
    assert "couple_every 1 in \"DEM/in.liggghts\" would print a line every" \
        in case.log("demVofFoam")
    assert "CFD Coupling established" not in \
        (case.path / "DEM" / "log.liggghts").read_text()


def test_runaway_output_stops(workdir):
    """A DEM input that prints without end: stopped within seconds, with a
    message, its log bounded (it used to fill the disk)."""
    case = box(workdir, "integrity_runaway", ENDTIME=0.01)
    f = case.path / "DEM" / "in.liggghts"
    f.write_text(f.read_text().replace(
        "run 0", "label again\nprint \"the same warning, again and again\"\n"
        "jump SELF again\nrun 0"))
    proc = case.run("demVofFoam", check=False, timeout=120)
    log = case.log("demVofFoam")
    assert proc.returncode != 0
    assert "a message repeated without end" in log
    total = sum(f.stat().st_size for f in (case.path / "DEM").glob("log*"))
    assert total < 200e6


# ------------------------------------------------------- input defects


@pytest.mark.parametrize("entry", ["drag DiFelice;", "voidFraction centre;"])
def test_model_name_as_word_is_an_error(workdir, entry):
    """'drag DiFelice;' instead of a dictionary: an error that shows the
    form (the default model used to run instead)."""
    key, name = entry.rstrip(";").split()
    case = box(workdir, "integrity_word_" + key, ENDTIME=0.005)
    cp = case.path / "constant" / "couplingProperties"
    text = re.sub(r"\n%s\s*\{[^}]*\}" % key, "\n" + entry, cp.read_text())
    cp.write_text(text)
    proc = case.run("demVofFoam", check=False)
    log = case.log("demVofFoam")
    assert proc.returncode != 0
    assert "'%s' in" % key in log and "must be a dictionary: write " \
        "%s { type %s; }" % (key, name) in log


def test_dem_step_above_maxDeltaT_is_refused(workdir):
    """DEM timestep 5e-4 s with maxDeltaT 1e-4 s: refused, naming both."""
    case = box(workdir, "integrity_maxDeltaT", ENDTIME=0.005, DEMDT=5e-4,
               MAXDELTAT=1e-4, DELTAT=1e-4)
    proc = case.run("demVofFoam", check=False)
    log = case.log("demVofFoam")
    assert proc.returncode != 0
    assert re.search(r"maxDeltaT = 0\.0001 in \S*controlDict\"? is less than the"
                     r" DEM time step 0\.0005", log)


def test_endTime_below_one_dem_step_is_refused(workdir):
    case = box(workdir, "integrity_shortEnd", ENDTIME=2e-6)
    proc = case.run("demVofFoam", check=False)
    assert proc.returncode != 0
    assert "is less than half a DEM time step" in case.log("demVofFoam")


def test_endTime_not_overshot(workdir):
    """A DEM step (3e-5 s) that does not divide the CFD steps into endTime:
    the last step ends on endTime to within half a DEM step (it used to
    pass it by up to a CFD step)."""
    case = box(workdir, "integrity_endTime", ENDTIME=0.0101, DEMDT=3e-5,
               WRITEINTERVAL=1)
    case.run("demVofFoam")
    times = dem.coupling(case)[:, 0]
    assert abs(times[-1] - 0.0101) <= 1.5e-5 + 1e-12


def test_grain_leaving_liggghts_box_is_counted(workdir):
    """A grain that falls out of LIGGGHTS' box (no floor wall; the box is
    the mesh): LIGGGHTS deletes it; demVofFoam counts and reports it."""
    case = dem.restart_box(
        workdir, "integrity_vanish", L, N,
        "create_atoms 1 single 0.0101 0.0102 0.004 units box\n"
        "set atom * diameter 0.002 density 2500",
        ENDTIME=0.1, DELTAT=5e-4, MAXDELTAT=5e-4, WRITEINTERVAL=0.1,
        VOIDFRACTION="kernel")
    f = case.path / "DEM" / "in.liggghts"
    f.write_text(re.sub(r"fix walls all wall/gran .* zplane 0\.0\n", "",
                        f.read_text()))
    case.run("blockMesh")
    case.run("demVofFoam")
    log = case.log("demVofFoam")
    assert re.search(r"DEM: 1 particles left LIGGGHTS' simulation box", log) \
        or re.search(r"removed 1 particles that left the fluid mesh", log)
    t, parts = dem.particle_series(case)[-1]
    assert parts.get("id", np.array([])).size == 0


def test_zero_particles_message(workdir):
    """A DEM input that creates no grain: the message says so."""
    case = box(workdir, "integrity_none", ENDTIME=0.005)
    # LIGGGHTS alone, with no grains
    create = case.path / "DEM" / "in.create"
    text = create.read_text()
    create.write_text(re.sub(r"lattice.*?set atom \* diameter 0\.002 density "
                             r"2500\n", "", text, flags=re.S))
    dem.write_first_restart(case)
    proc = case.run("demVofFoam", check=False)
    log = case.log("demVofFoam")
    if proc.returncode != 0:
        assert "LIGGGHTS holds no particles" in log
        assert not re.search(r"[^\x09\x0a\x0d\x20-\x7e]", log)


def test_serial_case_named_processor(workdir):
    """A serial case whose directory is named processor...: its DEM input
    is found in it (not in the parent directory)."""
    case = box(Path(workdir) / "integrity_named", "processorLike",
               ENDTIME=0.005, WRITEINTERVAL=0.005)
    case.run("demVofFoam")
    assert (case.path / "DEM" / "log.liggghts").is_file()


# ------------------------------------------------- changing the rank count


def decompose(case, n, *args):
    case.decompose_dict(n)
    case.run("decomposePar", "-latestTime", *args)


def assert_grains_follow(case, continuous, t="0.03", tol=1e-7):
    """The grains at t follow the continuous serial run to round-off of the
    parallel sums (tol in metres); a reset to the first pile would be off
    by 0.1 mm or more."""
    a = dem.read_particles(continuous.path / "VTK/particles" /
                           ("particles_%s.vtk" % t))
    b = dem.read_particles(case.path / "VTK/particles" /
                           ("particles_%s.vtk" % t))
    assert np.array_equal(a["id"], b["id"]) and a["id"].size == 27
    assert np.abs(a["points"] - b["points"]).max() < tol


def test_serial_to_parallel_keeps_grains(continuous, workdir):
    """decomposePar at the complete time 0.02, then 2 ranks: LIGGGHTS'
    restart is found through processor0/0.02/uniform (decomposePar links
    the time's uniform/)."""
    case = clone(continuous, workdir, "serialToParallel", 0.02)
    decompose(case, 2)
    case.run("demVofFoam", np=2)
    assert "restarting LIGGGHTS from" in case.log("demVofFoam")
    assert_grains_follow(case, continuous)


@pytest.fixture(scope="module")
def parallel(workdir):
    """2 ranks from 0 to 0.02."""
    case = box(workdir, "integrity_parallel", ENDTIME=0.02)
    case.decompose_dict(2)
    case.run("decomposePar")
    case.run("demVofFoam", np=2)
    return case


def test_parallel_to_serial_keeps_grains(parallel, continuous, workdir):
    """reconstructPar, then a serial run: reconstructPar carries
    processor0's uniform/ (record and restart) to 0.02/."""
    case = clone(parallel, workdir, "parallelToSerial", 0.02)
    case.foam_dict("system/controlDict", "endTime", 0.03)
    case.run("reconstructPar", "-latestTime")
    shutil.rmtree(case.path / "processor0")
    shutil.rmtree(case.path / "processor1")
    case.run("demVofFoam")
    assert_grains_follow(case, continuous)


def test_parallel_to_other_rank_count_keeps_grains(parallel, continuous,
                                                   workdir):
    """2 ranks, reconstructPar, decomposePar -force on 3 ranks: the grains
    go on."""
    case = clone(parallel, workdir, "parallelTo3", 0.02)
    case.foam_dict("system/controlDict", "endTime", 0.03)
    case.run("reconstructPar", "-latestTime")
    decompose(case, 3, "-force")
    case.run("demVofFoam", np=3)
    assert_grains_follow(case, continuous)


# ------------------------------------- static solid, function objects, dt


@pytest.fixture(scope="module")
def slope(workdir):
    """The 2D tank with a 45 degree porous-solid slope (test_static_solid's
    case), filled from the bottom, written at 0.1 and 0.2 s."""
    case = foam.Case.copy(foam.CASES / "slopeTank", workdir / "integrity_slope")
    for k, v in (("endTime", 0.2), ("writeInterval", 0.1)):
        case.foam_dict("system/controlDict", k, v)
    case.prepare_slope_tank()
    case.run("demVofFoam")
    return case


def test_lost_solidFraction_stops(slope, workdir):
    """The latest time's solidFraction removed: the static slope would be
    dropped (liquid volume off by percents); an error naming it."""
    case = clone(slope, workdir, "lostSolid", 0.2)
    case.foam_dict("system/controlDict", "endTime", 0.3)
    (case.path / "0.2" / "solidFraction").unlink()
    status, log, kept = run_broken(case)
    assert status != 0 and kept
    assert "solidFraction (missing)" in log


def test_unwritable_postProcessing_stops(slope, workdir):
    """postProcessing is a plain file: the wave gauge cannot write its
    series; the run stops naming the file (it used to go on without it)."""
    case = clone(slope, workdir, "postProcessing", 0.1)
    shutil.rmtree(case.path / "0.2", ignore_errors=True)
    pp = case.path / "postProcessing"
    shutil.rmtree(pp, ignore_errors=True)
    pp.write_text("not a directory\n")
    status, log, kept = run_broken(case)
    assert status != 0 and kept
    assert "The function object 'gauges'" in log and "did not start" in log
    assert "is not, in fact, a directory" in log


def test_deltaT_edit_during_a_run_is_used(workdir):
    """A fixed deltaT edited in controlDict while the run goes on
    (runTimeModifiable yes): the new step is used from the next step, and
    said (OpenFOAM's Time ignored it once the solver had set one)."""
    case = box(workdir, "integrity_deltaT", ENDTIME=0.5, DELTAT=2e-4,
               WRITEINTERVAL=1)
    for k, v in (("adjustTimeStep", "no"), ("runTimeModifiable", "yes")):
        case.foam_dict("system/controlDict", k, v)
    # an edit seen at the next step (OpenFOAM waits 10 s by default)
    with open(case.path / "system" / "controlDict", "a") as f:
        f.write("\nOptimisationSwitches { fileModificationSkew 0; }\n")
    logfile = case.path / "log.demVofFoam"
    with open(logfile, "w") as out:
        proc = subprocess.Popen(["demVofFoam"], cwd=case.path, stdout=out,
                                stderr=subprocess.STDOUT)
        for _ in range(600):
            t = dem.coupled_time(case)
            if t is not None and t >= 0.01 - 1e-9:
                break
            proc.poll()
            assert proc.returncode is None
            __import__("time").sleep(0.05)
        case.foam_dict("system/controlDict", "deltaT", 1e-3)
        assert proc.wait(timeout=300) == 0
    log = logfile.read_text()
    assert "deltaT = 0.001 s from" in log
    times = dem.coupling(case)[:, 0]
    steps = np.diff(times)
    assert steps[0] == pytest.approx(2e-4, rel=1e-9)
    assert steps[-1] == pytest.approx(1e-3, rel=1e-9)
    assert abs(times[-1] - 0.5) <= 0.5e-3 + 1e-12


def test_kernel_too_coarse_message(workdir):
    """Grains too large for the kernel model: the message does not suggest
    the kernel model it already uses."""
    case = dem.restart_box(
        workdir, "integrity_kernel", L, (20, 20, 40),
        "create_atoms 1 single 0.0101 0.0102 0.02 units box\n"
        "set atom * diameter 0.005 density 2500",
        ENDTIME=0.005, DELTAT=1e-4, MAXDELTAT=1e-4, WRITEINTERVAL=1,
        VOIDFRACTION="kernel")
    case.run("blockMesh")
    proc = case.run("demVofFoam", check=False)
    log = case.log("demVofFoam")
    assert proc.returncode != 0
    assert "too large for the void fraction model 'kernel'" in log
    assert "Use a coarser mesh or smaller grains" in log
    assert "Use 'type kernel;'" not in log


def test_unwritable_liggghts_log_message(workdir):
    """LIGGGHTS' log cannot be created (here a directory stands in its
    place): the message names it and the keyword, instead of 'LIGGGHTS
    stopped ... (no message)'."""
    case = box(workdir, "integrity_logPath", ENDTIME=0.005)
    (case.path / "DEM" / "log.liggghts").mkdir()
    proc = case.run("demVofFoam", check=False)
    log = case.log("demVofFoam")
    assert proc.returncode != 0
    assert re.search(r"Cannot write LIGGGHTS' log \S*DEM/log\.liggghts", log)
