"""The stamps of the tutorials' READMEs: every table of results and every
figure names the commit its numbers were recorded at.

A README's *block* is a table (consecutive lines starting with `|`) or a
run of figures (`![...](...)` lines with only blank lines between them).
Each block outside a set-up section (a heading with "Set-up": inputs, not
results) is followed, on its next non-blank line, by a stamp

    *Recorded at `82ed1a9` (2026-12-25)...*

the commit whose code gave the numbers and its date; the rest of the line
may say more (columns from another commit).  Run as a script it lists the
blocks whose stamp is older than the last change to the solver's sources
(`src`, `applications`; any change, comments included): the numbers a
change may have made stale.

Usage:
    python -m demvof.stamps [--root DIR]     # the stale blocks
"""

import argparse
import re
import subprocess
from pathlib import Path

STAMP = re.compile(r"^\*Recorded at `([0-9a-f]{7,40})` \((\d{4}-\d{2}-\d{2})\)")
FIGURE = re.compile(r"!\[[^\]]*\]\([^)]*\)")
SOURCES = ("src", "applications")


def readmes(root):
    """The tutorials' READMEs under the repository `root`."""
    return sorted(Path(root).glob("tutorials/*/*/README.md"))


def blocks(path):
    """(first line, last line, kind, heading, stamp) of every block of the
    README `path` (lines from 1; kind "table" or "figure"; stamp the match
    on the next non-blank line or None); set-up sections left out."""
    lines = Path(path).read_text(encoding="utf-8").splitlines()
    found = []
    heading = ""
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("#"):
            heading = line
        kind = ("table" if line.startswith("|")
                else "figure" if FIGURE.search(line) else None)
        if kind is None:
            i += 1
            continue
        j = i
        while True:
            k = j + 1
            if kind == "figure":
                while k < len(lines) and not lines[k].strip():
                    k += 1
                if k < len(lines) and FIGURE.search(lines[k]):
                    j = k
                    continue
            elif k < len(lines) and lines[k].startswith("|"):
                j = k
                continue
            break
        k = j + 1
        while k < len(lines) and not lines[k].strip():
            k += 1
        stamp = STAMP.match(lines[k]) if k < len(lines) else None
        if "Set-up" not in heading:
            found.append((i + 1, j + 1, kind, heading, stamp))
        i = j + 1
    return found


def git(root, *args):
    """The output of git in `root`, or None where it fails."""
    try:
        out = subprocess.run(("git",) + args, cwd=root, capture_output=True,
                             text=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        return None
    return out.stdout.strip()


def stale(root):
    """(README, line, stamp's commit, commits to the sources since) of the
    stamped blocks whose commit is older than the sources' last change."""
    result = []
    for path in readmes(root):
        for first, last, kind, heading, stamp in blocks(path):
            if stamp is None:
                continue
            since = git(root, "rev-list", "--count",
                        stamp.group(1) + "..HEAD", "--", *SOURCES)
            if since and int(since) > 0:
                result.append((path, first, stamp.group(1), int(since)))
    return result


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--root", default=Path(__file__).resolve().parents[2])
    a = p.parse_args()
    root = Path(a.root)
    for path, line, commit, since in stale(root):
        print("%s:%d: recorded at %s, %d change(s) to %s since"
              % (path.relative_to(root), line, commit, since,
                 " ".join(SOURCES)))


if __name__ == "__main__":
    main()
