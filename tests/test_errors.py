"""Errors in the facts, not UNSATISFIABLE (SPEC §6, encodings/errors.lp): each check
through plain clingo (the drop-in encodings show the error/1 atom, and nothing is
planned) and through the ``hapx check`` command (a message naming the fact, with
its line, and exit status 2)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import clingo
import pytest

from hapx.model.errors import fact_errors

REPO = Path(__file__).resolve().parents[1]
ENC = REPO / "encodings"
DOOR = """a(doopen(d1)).
a(senseopen(d1)).
fl(ab_doopen(d1)).
fl(open(d1)).
goal(open(d1)).
hasCond(ep(doopen(d1),0),neg(ab_doopen(d1))).
hasEP(doopen(d1),ep(doopen(d1),0)).
hasEff(ep(doopen(d1),0),open(d1)).
hasKP(senseopen(d1),open(d1)).
init(neg(open(d1))).
"""

#: (what is added to the door's facts, constants, the error's text)
CASES = [
    ("init(open(d1)).", {}, "complementary initial literals"),
    ("oneof(g1,open(d1)).", {}, "a oneof group needs two members or more"),
    ("orClause(g1,open(d1)).", {}, "an or-clause needs two literals or more"),
    ("hasEff(ep(ghost,0),open(d1)).", {}, "an effect of an undeclared effect proposition"),
    ("hasCond(ep(ghost,0),open(d1)).", {}, "a condition of an undeclared effect proposition"),
    ("hasEP(ghost,ep(ghost,0)). hasEff(ep(ghost,0),open(d1)).", {},
     "an effect proposition of an undeclared action"),
    ("a(noop). hasEP(noop,ep(noop,0)).", {}, "an effect proposition without an effect"),
    ("hasEff(ep(doopen(d1),0),neg(ab_doopen(d1))).", {},
     "an effect proposition with two effects"),
    ("hasPre(ghost,open(d1)).", {}, "an executability condition of an undeclared action"),
    ("hasKP(ghost,open(d1)).", {}, "a sensing action that is not declared"),
    ("ea(ghost).", {}, "an exogenous action that is not declared"),
    ("requestable(doopen(d1)).", {}, "a requestable action that is not exogenous"),
    ("hasKP(senseopen(d1),closed(d1)).", {}, "not a declared fluent"),
    ("hasPre(doopen(d1),at(d1)).", {}, "not a literal of a declared fluent"),
    ("hasCond(ep(doopen(d1),0),neg(stuck)).", {}, "not a literal of a declared fluent"),
    ("init(shut(d1)).", {}, "not a literal of a declared fluent"),
    ("oneof(g1,open(d1)). oneof(g1,open(d2)).", {}, "not a literal of a declared fluent"),
    ("goal(open(d2)).", {}, "not a literal of a declared fluent"),
    ("sGoal(neg(open(d2))).", {}, "not a literal of a declared fluent"),
    ("", {"horizon": -1}, "the constant horizon must be 0 or more"),
    ("", {"max_branch": -1}, "the constant max_branch must be 0 or more"),
    ("", {"max_exo": -2}, "the constant max_exo must be -1"),
    ("", {"exo_mod": 0}, "the constant exo_mod must be 1 or more"),
    ("", {"past_window": 0}, "the constant past_window must be -1 (no bound) or 1 or more"),
]
IDS = [f"{i}:{text[:30]}" for i, (_, _, text) in enumerate(CASES)]


def _clingo(files: list[Path], facts: str, consts: dict[str, int]) -> tuple[str, list[str]]:
    """Plain clingo (the Python module, as a clingo user runs the files): the result
    and the shown atoms of the one answer set."""
    consts = {"horizon": 3, **consts}
    ctl = clingo.Control(["--warn=none", *[f"-c{k}={v}" for k, v in consts.items()]])
    for f in files:
        ctl.load(str(f))
    ctl.add("base", [], facts)
    ctl.ground([("base", [])])
    shown: list[str] = []
    result = ctl.solve(on_model=lambda m: shown.extend(str(s) for s in m.symbols(shown=True)))
    return ("SAT" if result.satisfiable else "UNSAT"), shown


@pytest.mark.parametrize("main", ["hapx_base.lp", "hpx.lp"])
@pytest.mark.parametrize(("extra", "consts", "text"), CASES, ids=IDS)
def test_plain_clingo_shows_the_error(main: str, extra: str, consts: dict, text: str) -> None:
    result, shown = _clingo([ENC / main, ENC / "explain.lp"], DOOR + extra + "\n", consts)
    assert result == "SAT", f"{main} with {extra} {consts}: UNSATISFIABLE instead of an error"
    errors = [a for a in shown if a.startswith("error(")]
    assert any(f'"{text}' in a for a in errors), (errors, text)
    assert not [a for a in shown if a.startswith(("occ(", "knows("))], shown


def test_correct_facts_have_no_error() -> None:
    assert fact_errors(DOOR, {"horizon": 3}) == []
    result, shown = _clingo([ENC / "hapx_base.lp"], DOOR, {})
    assert result == "SAT" and not [a for a in shown if a.startswith("error(")]


@pytest.mark.parametrize(("extra", "consts", "text"), CASES, ids=IDS)
def test_hapx_check_names_the_fact_and_exits_2(tmp_path: Path, extra: str, consts: dict,
                                             text: str) -> None:
    facts = tmp_path / "facts.lp"
    facts.write_text(DOOR + extra + "\n")
    cmd = [sys.executable, "tools/run.py", "check", str(facts),
           *[f"--const={k}={v}" for k, v in consts.items()]]
    out = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=60)
    assert out.returncode == 2, (out.stdout, out.stderr)
    assert "Traceback" not in out.stderr
    lines = out.stderr.splitlines()
    mine = [line for line in lines if text in line]
    assert mine, lines
    if extra:  # a fact: its file and line (the added facts are on line 11)
        assert mine[0].startswith(f"{facts}:11:"), mine
    else:  # a constant: its value
        assert mine[0].startswith("hapx: error:") and str(next(iter(consts.values()))) in mine[0]


def test_hapx_check_of_correct_facts_exits_0(tmp_path: Path) -> None:
    facts = tmp_path / "facts.lp"
    facts.write_text(DOOR)
    out = subprocess.run([sys.executable, "tools/run.py", "check", str(facts)], cwd=REPO,
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert "no errors" in out.stdout
