#!/usr/bin/env python3
"""demVofFoam benchmarks: solvers run side by side, alternating, so that
machine drift cancels; ratios of medians are reported.

Usage (project environment sourced, demVofFoam built):

    bench/run.py fluid [--repeats N] [--refine R]

Benchmarks:
  fluid   demVofFoam with no solids against interFoam, per time step, on
          OpenFOAM's damBreak refined R times in x and y (default 2).

Results go to bench/results/<name>.json and .md with the machine's
description.  Timing is the solver's own ExecutionTime (CPU seconds), from
the first time step to the last, so start-up and mesh reading do not count.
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


def step_times(logtext):
    """(number of time steps, CPU seconds from the first step to the end)."""
    times = [float(x) for x in
             re.findall(r"^ExecutionTime = (\S+) s", logtext, re.M)]
    if len(times) < 2:
        raise RuntimeError("no ExecutionTime lines in the log")
    return len(times) - 1, times[-1] - times[0]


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
    run(["blockMesh"], case, "blockMesh")
    shutil.copy(case / "0" / "alpha.water.orig", case / "0" / "alpha.water")
    run(["setFields"], case, "setFields")
    return case


def bench_fluid(args):
    work = Path(args.work) / "fluid"
    work.mkdir(parents=True, exist_ok=True)
    base = damBreak_case(work, args.refine, args.endTime)
    ncells = int(re.search(r"nCells: (\d+)",
                           (base / "log.blockMesh").read_text()).group(1))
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
            text = run([solver], case, solver)
            n, cpu = step_times(text)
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
          "runs each; CPU seconds per time step (ExecutionTime, first step "
          "to last)." % (args.refine, args.refine, ncells, args.endTime,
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


def write(result, md, name):
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / (name + ".json")).write_text(json.dumps(result, indent=2)
                                            + "\n")
    (RESULTS / (name + ".md")).write_text("\n".join(md))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("benchmark", choices=["fluid"])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--refine", type=int, default=2)
    parser.add_argument("--endTime", type=float, default=0.3)
    parser.add_argument("--work", default="/tmp/demVofFoam-bench")
    args = parser.parse_args()
    if not os.environ.get("FOAM_USER_APPBIN"):
        sys.exit("bench/run.py: source etc/bashrc first")
    ok = {"fluid": bench_fluid}[args.benchmark](args)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
