#!/usr/bin/env python3
"""demVofFoam benchmarks: solvers run side by side, alternating, so that
machine drift cancels; ratios of medians are reported.

Usage (project environment sourced, demVofFoam built):

    bench/run.py all                  # every benchmark below, in turn
    bench/run.py fluid [--repeats N] [--refine R]
    bench/run.py coupling [--repeats N]
    bench/run.py scaling
    bench/run.py parallel [--repeats N]
    bench/run.py mppic [--repeats N]

Benchmarks:
  fluid     demVofFoam with no solids against interFoam, per time step, on
            OpenFOAM's damBreak refined R times in x and y (default 2).
  coupling  the Watts (1997) slide (full-stiffness grains, from the settled
            pile) coupled against the same case with the coupling switched
            off (no particles), per time step, and the split of a coupled
            step into DEM, mapping, forces, exchange and fluid solve.
  scaling   cost per cell-step and per particle-step as the mesh grows 8
            and 64 times and the grains 10 and 100 times (to 100 000).
  parallel  the Watts slide (soft grains) on two MPI ranks against one,
            wall-clock time to the same simulated time.
  mppic     MPPICInterFoam with one parcel per grain (202), started where
            the settled DEM pile is, on the same slope geometry (the
            Cartesian mesh with the fully solid cells removed; MPPIC has no
            static porosity) against the coupled demVofFoam, CPU time to
            the same simulated time.

Results go to bench/results/<name>.json and .md with the machine's
description.  Timing is the CPU time after each step that OpenFOAM's
timeInfo function object writes (the solver's ExecutionTime), from the
first time step to the last, so start-up and mesh reading do not count;
other numbers come from the solvers' data files (postProcessing), never
from their logs.
"""

import argparse
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"


def machine():
    cpu = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    mem = ""
    try:
        kb = int(Path("/proc/meminfo").read_text().split()[1])
        mem = "%.1f GiB" % (kb / 2**20)
    except (OSError, ValueError, IndexError):
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "memory": mem,
            "os": platform.platform(), "python": platform.python_version(),
            "openfoam": os.environ.get("WM_PROJECT_VERSION", ""),
            "date": time.strftime("%Y-%m-%d %H:%M")}


def run(cmd, cwd, log):
    with open(Path(cwd) / ("log." + log), "w") as out:
        subprocess.run(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT,
                       check=True, env=dict(os.environ, PWD=str(cwd)))
    return (Path(cwd) / ("log." + log)).read_text()


# OpenFOAM's timeInfo function object: the CPU time after every step
TIMING = """
functions
{
    timing
    {
        type            timeInfo;
        libs            ("libutilityFunctionObjects.so");
        writeControl    timeStep;
        writeInterval   1;
    }
}
"""


def add_timing(case):
    """Add the timing function object to a case's controlDict (merged with
    its functions)."""
    cd = Path(case) / "system" / "controlDict"
    cd.write_text(cd.read_text() + TIMING)


def read_table(path):
    """The numbers of a postProcessing file ('#' comments; vectors' brackets
    dropped)."""
    rows = [[float(x) for x in l.replace("(", " ").replace(")", " ").split()]
            for l in Path(path).read_text().splitlines()
            if l.strip() and not l.startswith("#")]
    if not rows:
        raise RuntimeError("no data in %s" % path)
    return rows


def step_times(case):
    """(number of time steps, CPU seconds from the first step to the end),
    from the timing function object."""
    cpu = [r[1] for r in read_table(Path(case) / "postProcessing" / "timing"
                                    / "0" / "timeInfo.dat")]
    if len(cpu) < 2:
        raise RuntimeError("fewer than two steps timed in %s" % case)
    return len(cpu) - 1, cpu[-1] - cpu[0]


def coupled_steps(case):
    """The rows of postProcessing/DEM/0/coupling.dat (one per CFD step, the
    start first)."""
    return read_table(Path(case) / "postProcessing" / "DEM" / "0"
                      / "coupling.dat")


def damBreak_case(work, refine, endTime):
    src = (Path(os.environ["FOAM_TUTORIALS"])
           / "multiphase/interFoam/laminar/damBreak/damBreak")
    case = work / "damBreak"
    if case.exists():
        shutil.rmtree(case)
    shutil.copytree(src, case)
    bm = case / "system" / "blockMeshDict"
    text = bm.read_text()

    def scale(m):
        nx, ny, nz = (int(v) for v in m.group(1).split())
        return "(%d %d %d)" % (nx * refine, ny * refine, nz)

    text = re.sub(r"\((\d+ \d+ \d+)\) simpleGrading", lambda m: scale(m)
                  + " simpleGrading", text)
    bm.write_text(text)
    subprocess.run(["foamDictionary", "-entry", "endTime", "-set",
                    str(endTime), "system/controlDict"], cwd=case,
                   check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["foamDictionary", "-entry", "writeInterval", "-set",
                    str(endTime), "system/controlDict"], cwd=case,
                   check=True, stdout=subprocess.DEVNULL)
    add_timing(case)
    run(["blockMesh"], case, "blockMesh")
    shutil.copy(case / "0" / "alpha.water.orig", case / "0" / "alpha.water")
    run(["setFields"], case, "setFields")
    return case


def bench_fluid(args):
    work = Path(args.work) / "fluid"
    work.mkdir(parents=True, exist_ok=True)
    base = damBreak_case(work, args.refine, args.endTime)
    ncells = int(re.search(r"nCells:\s*(\d+)",
                           (base / "constant" / "polyMesh" / "owner")
                           .read_text()).group(1))
    solvers = ["interFoam", "demVofFoam"]
    per_step = {s: [] for s in solvers}
    steps = {}
    for rep in range(args.repeats):
        order = solvers if rep % 2 == 0 else solvers[::-1]
        for solver in order:
            case = work / solver
            if case.exists():
                shutil.rmtree(case)
            shutil.copytree(base, case)
            run([solver], case, solver)
            n, cpu = step_times(case)
            steps.setdefault(solver, n)
            if n != steps[solver]:
                raise RuntimeError("%s took %d steps, before %d"
                                   % (solver, n, steps[solver]))
            per_step[solver].append(cpu / n)
            print("  %-11s run %d: %d steps, %.4f s/step"
                  % (solver, rep + 1, n, cpu / n), flush=True)
    med = {s: statistics.median(v) for s, v in per_step.items()}
    ratio = med["demVofFoam"] / med["interFoam"]
    ratios = [d / i for d, i in zip(per_step["demVofFoam"],
                                    per_step["interFoam"])]
    result = {
        "benchmark": "fluid",
        "description": "demVofFoam (no solids) vs interFoam per time step, "
                       "damBreak refined %dx%d" % (args.refine, args.refine),
        "cells": ncells, "endTime": args.endTime, "repeats": args.repeats,
        "steps": steps, "seconds_per_step": per_step,
        "median_seconds_per_step": med,
        "ratio_of_medians": ratio,
        "ratio_range": [min(ratios), max(ratios)],
        "limit": 1.15, "machine": machine(),
    }
    md = ["# fluid: demVofFoam with no solids against interFoam", "",
          "damBreak refined %dx%d (%d cells) to t = %g s, %d alternating "
          "runs each; CPU seconds per time step (timeInfo's cpuTime, first "
          "step to last)." % (args.refine, args.refine, ncells, args.endTime,
                         args.repeats), "",
          "| solver | steps | median s/step | runs |",
          "| --- | --- | --- | --- |"]
    for s in solvers:
        md.append("| %s | %d | %.5f | %s |" % (
            s, steps[s], med[s], ", ".join("%.5f" % v for v in per_step[s])))
    md += ["", "**ratio demVofFoam / interFoam = %.3f** (paired runs %.3f to "
           "%.3f; limit 1.15)" % (ratio, min(ratios), max(ratios)), "",
           "Machine: %(cpu)s, %(cores)s cores, %(memory)s; %(os)s; "
           "OpenFOAM %(openfoam)s; %(date)s" % result["machine"], ""]
    write(result, md, "fluid")
    print("ratio demVofFoam/interFoam = %.3f" % ratio)
    return ratio <= 1.15


SPLIT = ("DEM", "mapping", "forces", "exchange", "fluid")


def coupling_split(case):
    """Summed seconds of each part of the coupled steps (the solver's own
    timers, in coupling.dat's last five columns), over the time steps only
    (not the start)."""
    rows = [r[-5:] for r in coupled_steps(case)[1:]]
    if not rows:
        raise RuntimeError("no coupled steps in %s" % case)
    return {k: sum(r[i] for r in rows) for i, k in enumerate(SPLIT)}


def watts_case(work, variant):
    """The Watts tutorial with its settled pile, ready for the slide:
    variant 'full' (table 1 grains) or 'short' (soft grains)."""
    src = Path(os.environ["DEMVOF_PROJECT_DIR"]) / "tutorials/landslide/watts1997"
    case = work / ("watts_" + variant)
    if (case / "DEM" / "pile.restart").is_file():
        return case
    if case.exists():
        shutil.rmtree(case)
    shutil.copytree(src, case)
    args = ["./Allrun", "-prepare"] + (["-test"] if variant == "short" else [])
    print("  preparing the Watts case (%s): mesh, settling" % variant,
          flush=True)
    run(args, case, "Allrun")
    return case


def slide_copy(base, work, name, endTime, particles=True):
    case = work / name
    if case.exists():
        shutil.rmtree(case)
    shutil.copytree(base, case, ignore=shutil.ignore_patterns(
        "settle", "log.*", "postProcessing", "VTK", "processor*"))
    (case / "system" / "controlDict.variant").write_text(
        "endTime %g; writeInterval 100;\n" % endTime)
    add_timing(case)
    if not particles:
        (case / "constant" / "couplingProperties").write_text(
            "FoamFile { version 2.0; format ascii; class dictionary;"
            " object couplingProperties; }\n"
            "particles none;\nfaceVoidFraction { type min; }\n")
    return case


def alternate(variants, repeats, run_one):
    """Run every variant `repeats` times, in alternating order; returns
    {variant: [result, ...]}."""
    out = {v: [] for v in variants}
    for rep in range(repeats):
        order = variants if rep % 2 == 0 else variants[::-1]
        for v in order:
            out[v].append(run_one(v, rep))
    return out


def watts_bench(args, name, variant):
    """(work folder, prepared Watts case, slide time) of a benchmark."""
    work = Path(args.work) / name
    work.mkdir(parents=True, exist_ok=True)
    return work, watts_case(work, variant), args.slideTime


def bench_coupling(args):
    work, base, T = watts_bench(args, "coupling", "full")

    def run_one(v, rep):
        case = slide_copy(base, work, v, T, particles=(v == "coupled"))
        run(["demVofFoam"], case, "demVofFoam")
        n, cpu = step_times(case)
        res = {"steps": n, "seconds_per_step": cpu / n}
        if v == "coupled":
            split = coupling_split(case)
            res["split_seconds_per_step"] = {k: x / n for k, x in
                                             split.items()}
        print("  %-9s run %d: %d steps, %.4f s/step"
              % (v, rep + 1, n, cpu / n), flush=True)
        return res

    runs = alternate(["coupled", "uncoupled"], args.repeats, run_one)
    med = {v: statistics.median(r["seconds_per_step"] for r in runs[v])
           for v in runs}
    split = {k: statistics.median(r["split_seconds_per_step"][k]
                                  for r in runs["coupled"]) for k in SPLIT}
    total = sum(split.values())
    share = {k: split[k] / total for k in SPLIT}
    overhead = share["mapping"] + share["forces"] + share["exchange"]
    result = {
        "benchmark": "coupling",
        "description": "Watts slide, full-stiffness grains (DEM step 5e-7 s),"
                       " %g s from the settled pile: coupled vs no particles,"
                       " per time step; split of a coupled step" % T,
        "repeats": args.repeats, "runs": runs,
        "median_seconds_per_step": med,
        "ratio_coupled_uncoupled": med["coupled"] / med["uncoupled"],
        "split_median_seconds_per_step": split, "split_share": share,
        "coupling_share": overhead, "limit_coupling_share": 0.15,
        "machine": machine(),
    }
    md = ["# coupling: the Watts slide coupled and uncoupled", "",
          "Full-stiffness grains (table 1, DEM step 5e-7 s), %g s of the "
          "slide from the settled pile, %d alternating runs each; CPU "
          "seconds per time step (timeInfo's cpuTime, first step to last)."
          % (T, args.repeats), "",
          "| run | steps | median s/step |", "| --- | --- | --- |"]
    for v in ("coupled", "uncoupled"):
        md.append("| %s | %d | %.4f |" % (v, runs[v][0]["steps"], med[v]))
    md += ["", "**coupled / uncoupled = %.2f** per step" %
           result["ratio_coupled_uncoupled"], "",
           "Split of a coupled step (medians, s/step, solver timers):", "",
           "| part | s/step | share |", "| --- | --- | --- |"]
    for k in SPLIT:
        md.append("| %s | %.5f | %.1f %% |" % (k, split[k], 100 * share[k]))
    md += ["", "**coupling's own work (mapping + forces + exchange) = %.1f %%"
           " of a coupled step** (limit 15 %%)" % (100 * overhead), "",
           "Machine: %(cpu)s, %(cores)s cores, %(memory)s; %(os)s; "
           "OpenFOAM %(openfoam)s; %(date)s" % result["machine"], ""]
    write(result, md, "coupling")
    print("coupling share %.3f, coupled/uncoupled %.2f"
          % (overhead, result["ratio_coupled_uncoupled"]))
    return overhead <= 0.15


def scaling_case(work, name, n, layers):
    """Box 0.1 x 0.1 x 0.4 m of water, n x n x 4n cells, grains of 2 mm on
    a 3 mm lattice (1024 per layer), falling, 10 DEM steps per CFD step."""
    sys.path.insert(0, str(Path(os.environ["DEMVOF_PROJECT_DIR"]) / "tests"))
    import dem
    top = 0.0015 + 0.003 * layers
    case = dem.dem_box(
        work, name, (0.1, 0.1, 0.4), (n, n, 4 * n),
        "lattice sc 0.003\n"
        "region pile block 0.0015 0.0985 0.0015 0.0985 0.0015 %g units box\n"
        "create_atoms 1 region pile\n"
        "set atom * diameter 0.002 density 2500" % top,
        ENDTIME=0.02, DELTAT=1e-3, MAXDELTAT=1e-3, WRITEINTERVAL=1,
        VOIDFRACTION="kernel", DEMDT=1e-4, SKIN=0.0005)
    add_timing(case.path)
    run(["blockMesh"], case.path, "blockMesh")
    return case.path


def bench_scaling(args):
    work = Path(args.work) / "scaling"
    work.mkdir(parents=True, exist_ok=True)
    cases = [("mesh x1", 8, 1), ("mesh x8", 16, 1), ("mesh x64", 32, 1),
             ("grains x10", 8, 10), ("grains x100", 8, 100)]
    rows = []
    for label, n, layers in cases:
        path = scaling_case(work, label.replace(" ", "_"), n, layers)
        run(["demVofFoam"], path, "demVofFoam")
        steps, cpu = step_times(path)
        split = coupling_split(path)
        cells = 4 * n**3
        grains = int(coupled_steps(path)[0][1])
        row = {"case": label, "cells": cells, "grains": grains,
               "steps": steps, "seconds_per_step": cpu / steps,
               "split_seconds_per_step": {k: v / steps
                                          for k, v in split.items()}}
        row["fluid_per_cell_step"] = split["fluid"] / steps / cells
        row["coupling_per_grain_step"] = (
            (split["mapping"] + split["forces"] + split["exchange"])
            / steps / grains)
        row["DEM_per_grain_DEM_step"] = split["DEM"] / steps / 10 / grains
        rows.append(row)
        print("  %-11s %7d cells %7d grains: %.4f s/step" % (
            label, cells, grains, cpu / steps), flush=True)
    result = {"benchmark": "scaling",
              "description": "falling grains in a box of water; mesh x8, "
                             "x64 at 1024 grains; grains x10, x100 on the "
                             "smallest mesh",
              "rows": rows, "machine": machine()}
    md = ["# scaling: cost as the mesh and the grains grow", "",
          "A box of water 0.1 x 0.1 x 0.4 m, grains of 2 mm falling from a "
          "3 mm lattice, kernel void fraction, 20 CFD steps of 1 ms with 10 "
          "DEM steps each. Costs from the solver's timers, serial.", "",
          "| case | cells | grains | s/step | fluid us/cell-step | "
          "coupling us/grain-step | DEM us/grain-DEM-step |",
          "| --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        md.append("| %s | %d | %d | %.4f | %.3f | %.3f | %.3f |" % (
            r["case"], r["cells"], r["grains"], r["seconds_per_step"],
            1e6 * r["fluid_per_cell_step"],
            1e6 * r["coupling_per_grain_step"],
            1e6 * r["DEM_per_grain_DEM_step"]))
    md += ["", "Linear growth shows as constant costs per cell-step and per "
           "grain-step down the columns.", "",
           "Machine: %(cpu)s, %(cores)s cores, %(memory)s; %(os)s; "
           "OpenFOAM %(openfoam)s; %(date)s" % result["machine"], ""]
    write(result, md, "scaling")
    return True


def bench_parallel(args):
    work, base, T = watts_bench(args, "parallel", "short")
    T *= 2

    def run_one(v, rep):
        # OpenFOAM refuses case paths with spaces
        case = slide_copy(base, work, v.replace(" ", "_"), T)
        t0 = time.time()
        if v == "1 rank":
            run(["demVofFoam"], case, "demVofFoam")
        else:
            run(["decomposePar"], case, "decomposePar")
            t0 = time.time()
            run(["mpirun", "--oversubscribe", "-np", "2", "demVofFoam",
                 "-parallel"], case, "demVofFoam")
        wall = time.time() - t0
        n, cpu = step_times(case)
        print("  %-7s run %d: %d steps, %.1f s wall, %.4f s/step (rank 0)"
              % (v, rep + 1, n, wall, cpu / n), flush=True)
        return {"steps": n, "wall": wall, "seconds_per_step": cpu / n}

    runs = alternate(["1 rank", "2 ranks"], args.repeats, run_one)
    med = {v: statistics.median(r["wall"] for r in runs[v]) for v in runs}
    result = {"benchmark": "parallel",
              "description": "Watts slide, soft grains, %g s: 2 MPI ranks "
                             "vs 1, wall clock of the whole run" % T,
              "repeats": args.repeats, "runs": runs, "median_wall": med,
              "speedup": med["1 rank"] / med["2 ranks"],
              "machine": machine()}
    md = ["# parallel: two MPI ranks against one", "",
          "The Watts slide with soft grains (the short variant), %g s from "
          "the settled pile; wall-clock seconds of the whole run, %d "
          "alternating runs each." % (T, args.repeats), "",
          "| ranks | steps | median wall s | runs |", "| --- | --- | --- | --- |"]
    for v in ("1 rank", "2 ranks"):
        md.append("| %s | %d | %.1f | %s |" % (
            v, runs[v][0]["steps"], med[v],
            ", ".join("%.1f" % r["wall"] for r in runs[v])))
    md += ["", "**speed-up on 2 ranks = %.2f**" % result["speedup"], "",
           "Machine: %(cpu)s, %(cores)s cores, %(memory)s; %(os)s; "
           "OpenFOAM %(openfoam)s; %(date)s" % result["machine"], ""]
    write(result, md, "parallel")
    return True


# OpenFOAM's cloudInfo function object: MPPICInterFoam's parcels per step
PARCELS = """
functions
{
    parcels
    {
        type            cloudInfo;
        libs            ("liblagrangianFunctionObjects.so");
        clouds          (kinematicCloud);
        writeControl    timeStep;
        writeInterval   1;
    }
}
"""


def mppic_case(base, work, endTime):
    """MPPICInterFoam on the mesh, fields and gauges of the prepared Watts
    case, one parcel per grain at the settled pile's positions."""
    import pyvista
    case = work / "mppic"
    if case.exists():
        shutil.rmtree(case)
    case.mkdir()
    shutil.copytree(base / "system", case / "system")
    shutil.copytree(base / "constant", case / "constant")
    for f in (HERE / "cases" / "mppic").rglob("*"):
        if f.is_file():
            dst = case / f.relative_to(HERE / "cases" / "mppic")
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(f, dst)
    (case / "constant" / "couplingProperties").unlink()
    (case / "0").mkdir()
    for name in ("U", "p_rgh", "alpha.water"):
        shutil.copy(base / "0" / name, case / "0" / name)
    (case / "system" / "controlDict.variant").write_text(
        "application MPPICInterFoam; endTime %g; writeInterval 100;\n"
        "libs (\"libwaveModels.so\" \"libdemVofFoamFunctionObjects.so\");\n"
        % endTime)
    # The gauges and the liquid volume read demVofFoam's fields
    subprocess.run(["foamDictionary", "-entry", "functions", "-remove",
                    "system/controlDict"], cwd=case, check=True,
                   stdout=subprocess.DEVNULL)
    add_timing(case)
    cd = case / "system" / "controlDict"
    cd.write_text(cd.read_text() + PARCELS)
    vtks = sorted((base / "settle" / "VTK" / "particles").glob("*.vtk"),
                  key=lambda p: float(p.stem.split("_")[-1]))
    points = pyvista.read(str(vtks[-1])).points
    with open(case / "constant" / "kinematicCloudPositions", "w") as out:
        out.write("FoamFile { version 2.0; format ascii; class vectorField;"
                  " object kinematicCloudPositions; }\n%d\n(\n" % len(points))
        for p in points:
            out.write("(%.9g %.9g %.9g)\n" % tuple(p))
        out.write(")\n")
    return case, len(points)


def bench_mppic(args):
    work, base, T = watts_bench(args, "mppic", "full")

    def run_one(v, rep):
        if v == "demVofFoam":
            case = slide_copy(base, work, v, T)
            run(["demVofFoam"], case, "demVofFoam")
        else:
            case, n = mppic_case(base, work, T)
            run(["MPPICInterFoam"], case, "MPPICInterFoam")
            carried = read_table(case / "postProcessing" / "parcels" / "0"
                                 / "kinematicCloud.dat")[-1][1]
            if int(carried) != n:
                raise RuntimeError("MPPICInterFoam carries %d parcels, not %d"
                                   % (carried, n))
        n, cpu = step_times(case)
        print("  %-14s run %d: %d steps, %.1f s CPU"
              % (v, rep + 1, n, cpu), flush=True)
        return {"steps": n, "cpu": cpu}

    runs = alternate(["demVofFoam", "MPPICInterFoam"], args.repeats,
                     run_one)
    med = {v: statistics.median(r["cpu"] for r in runs[v]) for v in runs}
    result = {"benchmark": "mppic",
              "description": "Watts slide, %g s from the settled pile: "
                             "demVofFoam with LIGGGHTS (full-stiffness "
                             "grains, DEM step 5e-7 s) vs MPPICInterFoam, "
                             "one parcel per grain, CPU seconds to the same "
                             "simulated time" % T,
              "repeats": args.repeats, "runs": runs, "median_cpu": med,
              "ratio_demVofFoam_MPPIC": med["demVofFoam"]
              / med["MPPICInterFoam"],
              "machine": machine()}
    md = ["# mppic: demVofFoam + LIGGGHTS against MPPICInterFoam", "",
          "The Watts slide, %g s from the settled pile, %d alternating runs "
          "each; CPU seconds from the first time step to the last. "
          "MPPICInterFoam carries one parcel per grain (202) with "
          "Ergun / Wen-Yu drag and the implicit packing model in place of "
          "contacts, on the Cartesian mesh with the fully solid cells "
          "removed." % (T, args.repeats), "",
          "| solver | steps | median CPU s | runs |",
          "| --- | --- | --- | --- |"]
    for v in ("demVofFoam", "MPPICInterFoam"):
        md.append("| %s | %d | %.1f | %s |" % (
            v, runs[v][0]["steps"], med[v],
            ", ".join("%.1f" % r["cpu"] for r in runs[v])))
    md += ["", "**demVofFoam / MPPICInterFoam = %.2f** (time to the same "
           "simulated time)" % result["ratio_demVofFoam_MPPIC"], "",
           "Machine: %(cpu)s, %(cores)s cores, %(memory)s; %(os)s; "
           "OpenFOAM %(openfoam)s; %(date)s" % result["machine"], ""]
    write(result, md, "mppic")
    return True


def write(result, md, name):
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / (name + ".json")).write_text(json.dumps(result, indent=2)
                                            + "\n")
    (RESULTS / (name + ".md")).write_text("\n".join(md))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("benchmark", choices=["all", "fluid", "coupling",
                                              "scaling", "parallel", "mppic"])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--refine", type=int, default=2)
    parser.add_argument("--endTime", type=float, default=0.3)
    parser.add_argument("--slideTime", type=float, default=0.15)
    parser.add_argument("--work", default="/tmp/demVofFoam-bench")
    args = parser.parse_args()
    if not os.environ.get("FOAM_USER_APPBIN"):
        sys.exit("bench/run.py: source etc/bashrc first")
    benches = {"fluid": bench_fluid, "coupling": bench_coupling,
               "scaling": bench_scaling, "parallel": bench_parallel,
               "mppic": bench_mppic}
    names = list(benches) if args.benchmark == "all" else [args.benchmark]
    ok = True
    for name in names:
        print("== %s" % name, flush=True)
        ok = benches[name](args) and ok
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
