"""Benchmark results: the machine's description, JSON and Markdown in
bench/results/."""

import json
import os
import platform
import time
from pathlib import Path

from ..foam import PROJECT

RESULTS = PROJECT / "bench" / "results"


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


def write(result, md, name):
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / (name + ".json")).write_text(json.dumps(result, indent=2)
                                            + "\n")
    (RESULTS / (name + ".md")).write_text("\n".join(md))
