"""Running ParaView's pvpython on a case, as a user would, for the tests:
off-screen on a virtual X server (Debian's ParaView needs an X display).

One Xvfb serves every picture of a session.  It is started with
-displayfd, so that the display is known to accept connections before
the first pvpython connects: xvfb-run -a, started afresh for each picture,
picked a display whose previous server was still going away and lost the
connection now and then ("bad X server connection. DISPLAY=:99")."""

import atexit
import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np


_xvfb = {}


def display():
    """The display of the session's virtual X server, started on first use
    (None when there is no Xvfb: pvpython then uses $DISPLAY)."""
    if "display" in _xvfb:
        return _xvfb["display"]
    if not shutil.which("Xvfb"):
        _xvfb["display"] = None
        return None
    read, write = os.pipe()
    proc = subprocess.Popen(
        ["Xvfb", "-displayfd", str(write), "-screen", "0", "1600x1200x24",
         "-nolisten", "tcp"],
        pass_fds=(write,), stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL)
    os.close(write)
    with os.fdopen(read) as ready:
        number = ready.readline().strip()
    if not number.isdigit():
        proc.kill()
        raise RuntimeError("Xvfb -displayfd did not give a display "
                           "(exit %s)" % proc.poll())
    atexit.register(proc.terminate)
    _xvfb["display"] = ":" + number
    return _xvfb["display"]


def pvpython(case, script, *args, timeout=600):
    """Run script (a path) with pvpython in the case directory, on the
    session's virtual X server when there is one; its output (the log) is
    returned, and log.pvpython written.  Raises CalledProcessError on a
    failure."""
    cmd = ["pvpython", str(script)] + [str(a) for a in args]
    env = dict(os.environ)
    shown = display()
    if shown:
        env["DISPLAY"] = shown
    proc = subprocess.run(cmd, cwd=str(case.path), capture_output=True,
                          text=True, timeout=timeout, env=env)
    log = proc.stdout + proc.stderr
    (Path(case.path) / "log.pvpython").write_text(log)
    if proc.returncode != 0:
        raise subprocess.CalledProcessError(proc.returncode, cmd, log)
    return log


def last_json(log, prefix=""):
    """The JSON object on the last line of the log that starts with
    prefix."""
    lines = [l[len(prefix):] for l in log.splitlines()
             if l.startswith(prefix) and l[len(prefix):].startswith("{")]
    return json.loads(lines[-1])


def _pixels(png):
    """A PNG's RGB pixels as 8-bit values, and which are drawn (not the
    white background)."""
    import matplotlib.image
    img = matplotlib.image.imread(str(png))[..., :3]
    if img.dtype != np.uint8:
        img = np.round(img * 255).astype(np.uint8)
    return img, np.any(img < 245, axis=-1)


def picture_extent(png):
    """(width, height) of the box of a PNG's drawn pixels (not the white
    background), as fractions of the picture's."""
    drawn = _pixels(png)[1]
    rows, cols = np.nonzero(drawn.any(axis=1))[0], np.nonzero(
        drawn.any(axis=0))[0]
    if not len(rows):
        return 0.0, 0.0
    return ((cols[-1] - cols[0] + 1) / drawn.shape[1],
            (rows[-1] - rows[0] + 1) / drawn.shape[0])


def picture_stats(png):
    """(fraction of pixels that are not the white background, number of
    distinct colours) of a PNG."""
    img, drawn = _pixels(png)
    drawn = drawn.mean()
    colours = np.unique(img.reshape(-1, 3), axis=0).shape[0]
    return drawn, colours
