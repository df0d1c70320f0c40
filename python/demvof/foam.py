"""OpenFOAM cases for the demVofFoam tests, tutorials and benchmarks: copy,
set up and run them, read their fields and data files.

Everything here needs the project environment (``. etc/bashrc``); bin/test
sets it up.  A missing OpenFOAM, demVofFoam or LIGGGHTS is a failure, never a
skip.
"""

import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np

from .data import (alpha_bounds, liquid_volume, read_dat,  # noqa: F401
                   read_internal_field)

PROJECT = Path(__file__).resolve().parents[2]
TUTORIALS = PROJECT / "tutorials"
CASES = PROJECT / "tests" / "cases"


class FoamError(RuntimeError):
    """A case step that failed: the command, its status and its log tail."""


def environment():
    """Check the project environment; raise (never skip) if incomplete."""
    missing = [v for v in ("WM_PROJECT_DIR", "FOAM_USER_APPBIN",
                           "DEMVOF_PROJECT_DIR") if not os.environ.get(v)]
    if missing:
        raise RuntimeError(
            "project environment not set (%s): run the tests with bin/test "
            "or source etc/bashrc" % ", ".join(missing))
    solver = Path(os.environ["FOAM_USER_APPBIN"]) / "demVofFoam"
    if not solver.is_file():
        raise RuntimeError("%s not built: run ./Allwmake" % solver)
    for tool in ("blockMesh", "interFoam", "mpirun"):
        if shutil.which(tool) is None:
            raise RuntimeError("%s not on PATH: run bin/deps" % tool)
    return os.environ


class Case:
    """An OpenFOAM case directory."""

    def __init__(self, path):
        self.path = Path(path)

    @classmethod
    def copy(cls, src, dst):
        """Copy a case (tutorial or test case) to dst, without outputs."""
        src, dst = Path(src), Path(dst)
        if dst.exists():
            shutil.rmtree(dst)
        shutil.copytree(src, dst, symlinks=True, ignore=shutil.ignore_patterns(
            "log.*", "processor*", "postProcessing", "*.png",
            "[1-9]*", "0.[0-9]*", "polyMesh"))
        return cls(dst)

    def run(self, *args, log=None, check=True, timeout=3600, env=None,
            np=1):
        """Run a command in the case; its output goes to log.<name>."""
        args = [str(a) for a in args]
        if np > 1:
            args = ["mpirun", "--oversubscribe", "-np", str(np)] + args + [
                "-parallel"]
        name = log or Path(args[0] if np == 1 else args[4]).name
        logfile = self.path / ("log." + name)
        full_env = dict(os.environ, PWD=str(self.path))
        if env:
            full_env.update(env)
        with open(logfile, "w") as out:
            proc = subprocess.run(args, cwd=self.path, stdout=out,
                                  stderr=subprocess.STDOUT, timeout=timeout,
                                  env=full_env)
        if check and proc.returncode != 0:
            tail = "".join(logfile.read_text(errors="replace")
                           .splitlines(True)[-40:])
            raise FoamError("%s failed in %s (status %d):\n%s"
                            % (" ".join(args), self.path, proc.returncode,
                               tail))
        return proc

    def render(self, **values):
        """Replace @KEY@ in every text file of the case by values[KEY];
        a placeholder left without a value is an error."""
        for f in self.path.rglob("*"):
            if not f.is_file() or "polyMesh" in f.parts:
                continue
            try:
                text = f.read_text()
            except UnicodeDecodeError:
                continue
            new = re.sub(r"@([A-Z0-9_]+)@",
                         lambda m: str(values[m.group(1)])
                         if m.group(1) in values else m.group(0), text)
            left = re.findall(r"@([A-Z0-9_]+)@", new)
            if left:
                raise KeyError("%s: no value for %s" % (f, ", ".join(left)))
            if new != text:
                f.write_text(new)

    def decompose_dict(self, n, split="z"):
        """system/decomposeParDict: n subdomains, simple, along split."""
        counts = ["1", "1", "1"]
        counts["xyz".index(split)] = str(n)
        (self.path / "system" / "decomposeParDict").write_text(
            "FoamFile { version 2.0; format ascii; class dictionary;"
            " object decomposeParDict; }\n"
            "numberOfSubdomains %d;\nmethod simple;\n"
            "coeffs { n (%s); }\n" % (n, " ".join(counts)))

    def prepare_slope_tank(self):
        """Mesh of the slopeTank case: blockMesh, the static slope, its
        solid cells removed, the water set."""
        self.run("blockMesh")
        self.run("setSolidFraction")
        self.run("subsetMesh", "-overwrite", "fluidCells", "-patch", "slope")
        self.run("setFields")

    def prepare_tilted_tank(self):
        """Mesh of the tank case sheared by 22 degrees and rotated by 30
        degrees about y, with thin cells (2 cm by 7 mm) whose faces are
        neither horizontal nor vertical: blockMesh, transformPoints."""
        bmd = self.path / "system" / "blockMeshDict"
        text = bmd.read_text()
        text = text.replace(
            "(0 0 0.4) (0.5 0 0.4) (0.5 0.02 0.4) (0 0.02 0.4)",
            "(0.16 0 0.4) (0.66 0 0.4) (0.66 0.02 0.4) (0.16 0.02 0.4)")
        text = text.replace("(25 1 20)", "(25 1 60)")
        bmd.write_text(text)
        self.run("blockMesh")
        self.run("transformPoints", "-rotate-angle", "((0 1 0) 30)")

    def close_tank_at_rest(self):
        """The tank case full or partly full of water at rest: the
        pressure referenced in cell 0 (its pRefPoint may lie outside a
        moved mesh), and the pressure solvers held to 20 iterations: at
        rest the residual is round-off normalised by a field balanced to
        round-off, O(1), and GAMG otherwise runs to its 1000 iterations in
        every solve without changing the answer."""
        subprocess.run(["foamDictionary", "-entry", "PIMPLE.pRefPoint",
                        "-remove", "system/fvSolution"], cwd=self.path,
                       check=True, stdout=subprocess.DEVNULL)
        self.foam_dict("system/fvSolution", "PIMPLE.pRefCell", 0)
        for solver in ("p_rgh", "p_rghFinal"):
            self.foam_dict("system/fvSolution", "solvers.%s.maxIter" % solver,
                           20)

    def log(self, name):
        return (self.path / ("log." + name)).read_text(errors="replace")

    def foam_dict(self, file, entry, value):
        """Set an entry of a dictionary with foamDictionary."""
        subprocess.run(["foamDictionary", "-entry", entry, "-set", str(value),
                        str(file)], cwd=self.path, check=True,
                       stdout=subprocess.DEVNULL)

    def add_liquid_output(self):
        """Add the liquidVolume and alphaBounds function objects to
        system/controlDict (merged with its functions)."""
        cd = self.path / "system" / "controlDict"
        cd.write_text(cd.read_text() + LIQUID_FUNCTIONS)

    def times(self):
        """The time directories, as floats, sorted (0 included)."""
        out = []
        for p in self.path.iterdir():
            if p.is_dir():
                try:
                    out.append((float(p.name), p.name))
                except ValueError:
                    pass
        return [name for _, name in sorted(out)]

    def latest_time(self):
        return self.times()[-1]

    def field(self, name, time=None):
        """Internal field values of a written field (ascii)."""
        time = time if time is not None else self.latest_time()
        return read_internal_field(self.path / str(time) / name)

    def cell_centres(self, time="0"):
        """Cell centres, written with postProcess -func writeCellCentres."""
        c = self.path / str(time) / "C"
        if not c.exists():
            self.run("postProcess", "-func", "writeCellCentres", "-time",
                     str(time), log="writeCellCentres")
        return read_internal_field(c)

    def cell_volumes(self, time="0"):
        v = self.path / str(time) / "V"
        if not v.exists():
            self.run("postProcess", "-func", "writeCellVolumes", "-time",
                     str(time), log="writeCellVolumes")
        return read_internal_field(v)


_number = r"[-+0-9.eEinfa]+"


def write_scalar_field(path, name, values, patches, location="0"):
    """Write a volScalarField; patches maps each patch to its type
    (zeroGradient, empty, ...)."""
    values = np.asarray(values, float)
    body = "\n".join("%.17g" % v for v in values)
    bcs = "\n".join("    %s\n    {\n        type %s;\n    }" % (p, t)
                    for p, t in patches.items())
    Path(path).write_text(
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
        "    class volScalarField;\n    location \"%s\";\n"
        "    object %s;\n}\n\ndimensions [0 0 0 0 0 0 0];\n\n"
        "internalField nonuniform List<scalar>\n%d\n(\n%s\n)\n;\n\n"
        "boundaryField\n{\n%s\n}\n" % (location, name, values.size, body,
                                       bcs))


# OpenFOAM's function objects for the liquid, every time step: its volume
# sum(eps alpha V) and the bounds of alpha (Case.add_liquid_output)
LIQUID_FUNCTIONS = """
functions
{
    liquidVolume
    {
        type            volFieldValue;
        libs            ("libfieldFunctionObjects.so");
        fields          (alpha.water);
        operation       weightedVolIntegrate;
        weightField     voidFraction;
        regionType      all;
        writeFields     false;
        log             false;
        writePrecision  15;
        writeControl    timeStep;
        writeInterval   1;
    }
    alphaBounds
    {
        type            fieldMinMax;
        libs            ("libfieldFunctionObjects.so");
        fields          (alpha.water);
        location        false;
        log             false;
        writePrecision  15;
        writeControl    timeStep;
        writeInterval   1;
    }
}
"""
