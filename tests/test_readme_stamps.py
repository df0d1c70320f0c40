"""Every table of results and every figure of a tutorial's README names the
commit its numbers were recorded at, so that a change to the coupling
shows which READMEs it made stale (`python -m demvof.stamps` lists them).
It reads files only.

- Each block (a table, a run of figures) outside a set-up section is
  followed by a stamp: *Recorded at `<commit>` (<date>)*.
- Where the repository's history is at hand, each stamp's commit is one of
  its commits, of that date.
"""

from pathlib import Path

import pytest

from demvof import stamps

ROOT = Path(__file__).resolve().parents[1]
READMES = stamps.readmes(ROOT)


def test_the_tutorials_have_readmes():
    assert len(READMES) >= 6


@pytest.mark.parametrize("path", READMES,
                         ids=[p.parent.name for p in READMES])
def test_every_result_is_stamped(path):
    missing = ["line %d (%s, %s)" % (first, kind, heading.strip("# "))
               for first, last, kind, heading, stamp in stamps.blocks(path)
               if stamp is None]
    assert not missing, "%s: no *Recorded at `<commit>` (<date>)* after %s" \
        % (path.relative_to(ROOT), "; ".join(missing))


def commit_date(commit):
    """The committer date of `commit`, or None where git has no such
    commit (a shallow clone)."""
    return stamps.git(ROOT, "show", "-s", "--format=%cs", commit + "^{commit}")


@pytest.mark.parametrize("path", READMES,
                         ids=[p.parent.name for p in READMES])
def test_every_stamp_is_a_commit_of_its_date(path):
    if stamps.git(ROOT, "rev-parse", "--is-shallow-repository") != "false":
        pytest.skip("the repository's whole history is not at hand")
    wrong = []
    for first, last, kind, heading, stamp in stamps.blocks(path):
        if stamp is None:
            continue
        date = commit_date(stamp.group(1))
        if date != stamp.group(2):
            wrong.append("line %d: %s (%s): %s" % (
                first, stamp.group(1), stamp.group(2),
                "no such commit" if date is None else "committed " + date))
    assert not wrong, "%s: %s" % (path.relative_to(ROOT), "; ".join(wrong))
