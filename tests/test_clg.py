"""CLG-style inputs (SPEC §5): ``:hidden`` states as worlds, ``--state N``, and the
warning for a problem whose ``(:domain NAME)`` is not the domain's name.

The benchmarks (../shared/benchmarks/contingent) are used as they are; they carry no
hidden states, so tests/data/clg holds hidden-state files for two of them in the CLG
style (a file of ``(:hidden ...)`` clauses), and the problem-with-``:hidden`` form
is the real problem text with one ``:hidden`` section added.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from hapx.api import translate
from hapx.worlds.simulated import is_pddl_world, load_world
from tests.conftest import contingent_dir
from translator import InputError, hidden_state, translate_files, translate_text

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data" / "clg"
RUN = ROOT / "tools" / "run.py"


def bench(name: str) -> tuple[str, str]:
    d = contingent_dir() / name
    return str(d / "domain.pddl"), str(d / "problem.pddl")


def with_hidden(problem: str, hidden: str) -> str:
    """The problem's text with a :hidden section before its last parenthesis."""
    text = Path(problem).read_text()
    end = text.rstrip().rfind(")")
    return text[:end] + hidden + "\n" + text[end:]


def test_the_translator_ignores_hidden_sections_for_planning() -> None:
    domain, problem = bench("unix1")
    plain = translate_files(domain, problem)
    hidden = translate_text(Path(domain).read_text(), with_hidden(
        problem, "(:hidden (file-in-dir my-file sub21))\n(:hidden (file-in-dir my-file sub12))"))
    assert hidden.facts == plain.facts
    assert any(f.startswith("oneof(") for f in plain.facts)  # the state stays unknown


def test_a_file_of_hidden_clauses_state_by_state() -> None:
    domain, problem = bench("doors5")
    facts = translate(domain, problem)
    hidden = DATA / "doors5_hidden.pddl"
    states = [load_world(facts, hidden, domain=domain, problem=problem, state=n).state(0)
              for n in (1, 2, 3)]
    # the n-th clause, plus what :init knows true (the robot's place, columns 3 and 5)
    for state, (two, four) in zip(states, [("1", "5"), ("5", "1"), ("3", "3")], strict=True):
        assert {f"opened(p2_{two})", f"opened(p4_{four})", "at(p1_3)", "opened(p3_1)",
                "opened(p5_5)"} <= state
        assert {f"opened(p2_{i})" for i in "12345"} & state == {f"opened(p2_{two})"}
    assert load_world(facts, hidden, domain=domain, problem=problem).state(0) == states[0]
    assert hidden_state(domain, problem, hidden, 2)[0].fluent == "opened(p2_5)"


def test_a_problem_with_hidden_as_the_world(tmp_path) -> None:
    domain, problem = bench("unix1")
    world = tmp_path / "unix1_world.pddl"
    world.write_text(with_hidden(problem, "(:hidden (file-in-dir my-file sub21))"))
    facts = translate(domain, problem)
    state = load_world(facts, world, domain=domain, problem=problem).state(0)
    assert "file_in_dir(my_file,sub21)" in state and "is_cur_dir(root)" in state
    assert "file_in_dir(my_file,sub11)" not in state


def test_medpks_hidden_illness() -> None:
    domain, problem = bench("medpks010")
    facts = translate(domain, problem)
    hidden = DATA / "medpks010_hidden.pddl"
    one = load_world(facts, hidden, domain=domain, problem=problem, state=1).state(0)
    two = load_world(facts, hidden, domain=domain, problem=problem, state=2).state(0)
    assert one == {"ill(i7)", "stain(s0)"} and two == {"ill(i0)", "stain(s0)"}


@pytest.mark.parametrize("hidden, where, message", [
    ("(:hidden (opened p2-1) (opened p2-2) (opened p4-1))", "1:24",
     "oneof group 0 (opened(p2_1), opened(p2_2), opened(p2_3), opened(p2_4), "
     "opened(p2_5)) has 2 true literals"),
    ("(:hidden (opened p4-1))", "1:1", "oneof group 0"),
    ("(:hidden (opened p2-1) (not (at p1-3)) (opened p4-1))", "1:24",
     "init(at(p1_3)) is false in the world"),
    ("(:hidden (opened p2-1)\n  (opend p4-1))", "2:4", "unknown predicate opend"),
    ("(:hidden (opened p2-1) (opened p9-9))", "1:32", "undeclared object or constant p9-9"),
    ("(:hidden (opened p2-1) (adj p1-1 p1-3))", "1:24",
     "adj(p1_1,p1_3) is static (no action changes it) and :init says otherwise"),
    ("(:hidden (opened p2-1 p2-2))", "1:10", "wrong arity"),
    ("; nothing\n", "1:1", "no hidden state"),
    ("(:hidden (opened p2-1)) (oops)", "1:25", "expected (:hidden LITERAL...)"),
    ("(:hidden (opened p2-1) (opened p4-1)", "1:1", "unbalanced parentheses"),
])
def test_bad_hidden_states_name_file_line_and_column(tmp_path, hidden: str, where: str,
                                                     message: str) -> None:
    domain, problem = bench("doors5")
    facts = translate(domain, problem)
    world = tmp_path / "hidden.pddl"
    world.write_text(hidden + "\n")
    with pytest.raises(InputError) as err:
        load_world(facts, world, domain=domain, problem=problem)
    assert str(err.value).startswith(f"{world}:{where}: error: "), str(err.value)
    assert message in str(err.value)


def test_a_static_hidden_literal_that_agrees_with_init_is_fine(tmp_path) -> None:
    domain, problem = bench("doors5")
    world = tmp_path / "hidden.pddl"
    world.write_text("(:hidden (and (adj p1-1 p2-1) (opened p2-4) (opened p4-2)))")
    state = load_world(translate(domain, problem), world, domain=domain, problem=problem)
    assert {"opened(p2_4)", "opened(p4_2)"} <= state.state(0)


def test_which_files_are_clg_worlds(tmp_path) -> None:
    lp = tmp_path / "w"
    lp.write_text("% a world\ntrue(open(d1)).\n")
    clg = tmp_path / "h"
    clg.write_text("; states\n\n (:hidden (open d1))\n")
    assert not is_pddl_world(lp) and is_pddl_world(clg) and is_pddl_world("x.PDDL")


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(RUN), *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=120)


def test_cli_online_against_a_hidden_state() -> None:
    proc = run("online", *bench("doors5"), "--world", str(DATA / "doors5_hidden.pddl"),
               "--state", "3", "--json")
    assert proc.returncode == 0, proc.stderr
    events = [json.loads(line) for line in proc.stdout.splitlines()]
    # the robot finds the doors of the third state open and goes through them
    assert {"event": "sensed", "literal": "opened(p2_3)", "step": 0} in events
    assert {"event": "sensed", "literal": "opened(p4_3)", "step": 3} in events
    assert events[-1] == {"event": "goal", "step": 6}


@pytest.mark.parametrize("args, message", [
    (["--state", "4"], "doors5_hidden.pddl:1:1: error: --state 4: the file has 3 hidden"),
    (["--state", "0"], "--state 0: expected a number >= 1"),
])
def test_cli_bad_states(args: list[str], message: str) -> None:
    proc = run("online", *bench("doors5"), "--world", str(DATA / "doors5_hidden.pddl"), *args)
    assert proc.returncode == 2 and message in proc.stderr, proc.stderr
    assert "Traceback" not in proc.stderr


def test_cli_state_of_an_asp_world_is_refused() -> None:
    proc = run("online", "domains/door/domain.pddl", "domains/door/problem.pddl",
               "--world", "domains/baall/world.lp", "--state", "2")
    assert proc.returncode == 2
    assert "domains/baall/world.lp:1:1: error: --state 2: only a CLG world" in proc.stderr


# -- the domain name --------------------------------------------------------------------


def test_a_problem_for_another_domain_name_is_a_warning() -> None:
    domain = (ROOT / "domains/door/domain.pddl").read_text()
    problem = (ROOT / "domains/door/problem.pddl").read_text()
    right = translate_text(domain, problem)
    typo = translate_text(domain, problem.replace("(:domain door)", "(:domain dooor)"))
    assert typo.facts == right.facts and right.warnings == ()
    line = problem.splitlines().index(next(x for x in problem.splitlines()
                                           if "(:domain door)" in x)) + 1
    column = problem.splitlines()[line - 1].index("door)") + 1
    assert typo.warnings == (f"problem.pddl:{line}:{column}: warning: problem is for domain "
                             "dooor, but the domain file defines door",)


def test_cli_the_domain_name_warning_is_on_stderr(tmp_path) -> None:
    problem = tmp_path / "problem.pddl"
    problem.write_text((ROOT / "domains/door/problem.pddl").read_text()
                       .replace("(:domain door)", "(:domain dooor)"))
    proc = run("translate", "domains/door/domain.pddl", str(problem))
    assert proc.returncode == 0
    assert f"{problem}:" in proc.stderr and "warning: problem is for domain dooor" in proc.stderr
    assert "init(neg(open(d1)))." in proc.stdout
