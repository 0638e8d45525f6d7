"""The multi-shot form of the encodings is committed (encodings/incremental/, written
by ``make docs``) so that a reviewer reads it as a file, and it is current: the
runner derives the same text (hapx.solver.incremental)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

from hapx.api import translate
from hapx.solver.incremental import COMMITTED, committed_text

REPO = Path(__file__).resolve().parents[1]
DIR = REPO / "encodings" / "incremental"


@pytest.mark.parametrize("name", sorted(COMMITTED))
def test_the_committed_multishot_form_is_current(name: str) -> None:
    path = DIR / f"{name}.lp"
    assert path.exists(), f"{path} is missing: run `make docs`"
    assert path.read_text() == committed_text(name), "run `make docs`"


#: Debian's clingo (package gringo, which .ci/run installs): its application runs
#: ``#include <incmode>.`` (the Python module's ``python -m clingo`` solves once)
CLINGO = "/usr/bin/clingo" if Path("/usr/bin/clingo").exists() else shutil.which("clingo")


@pytest.mark.skipif(CLINGO is None, reason="Debian's clingo (package gringo) is not installed")
def test_the_committed_form_runs_under_clingos_incmode(tmp_path: Path) -> None:
    """Plain clingo runs the committed file with its incmode (base, then step(t) and
    check(t) with query(t) until a model): the door's plan, at horizon 2."""
    facts = tmp_path / "door.lp"
    facts.write_text(translate("domains/door/domain.pddl", "domains/door/problem.pddl"))
    out = subprocess.run([CLINGO, str(DIR / "hapx_base.lp"),
                          str(facts), "-c", "imax=6", "--outf=0", "-V0"],
                         capture_output=True, text=True, timeout=60)
    assert "occ(doopen(d1),0,0)" in out.stdout, (out.stdout, out.stderr)
    assert "UNSATISFIABLE" not in out.stdout, out.stdout
    assert "occ(doopen(d1),1,0)" in out.stdout or "occ(senseopen(d1),1,0)" in out.stdout, (
        out.stdout)
