"""hapx.planning.explain.without_goals: plain facts written anew from their ground atoms
say the same as clingo's parser, and a program that leaves atoms open (a choice, an
external) goes to the parser."""

from pathlib import Path

import pytest

from hapx import api
from hapx.model.problem import statements_without
from hapx.planning.explain import GOALS, without_goals
from hapx.solver.solve import facts_of
from tests.conftest import contingent_dir

ROOT = Path(__file__).resolve().parent.parent
PROBLEMS = sorted(contingent_dir().glob("*/domain.pddl")) + [
    ROOT / "domains/baall/domain.pddl"
]


def _parsed(program: str) -> str:
    """The goal-less program by clingo's parser, statement by statement."""
    return statements_without(program, GOALS)


def statements(program: str) -> list[str]:
    return sorted(line.strip() for line in program.splitlines() if line.strip()
                  and not line.lstrip().startswith("%"))


@pytest.mark.parametrize("domain", PROBLEMS, ids=lambda p: p.parent.name)
def test_the_ground_facts_agree_with_the_parser(domain: Path) -> None:
    facts = api.translate(str(domain), str(domain.with_name("problem.pddl")))
    kept = without_goals(facts)
    assert statements(kept) == statements(_parsed(facts))
    assert "goal(" not in kept and "sGoal(" not in kept
    assert len(statements(kept)) > 10


def atoms(program: str) -> list[str]:
    """The ground atoms of a program (its meaning, for programs without choices)."""
    read = facts_of(program)
    return sorted(str(a) for group in read.by_signature.values() for a in group)


@pytest.mark.parametrize("program, kept", [
    ("goal(a).\nsGoal(f(x,y)).\ngoal(a,b).\nfl(a).\n", ["fl(a)", "goal(a,b)"]),
    ("goal(a). fl(b).\n", ["fl(b)"]),  # two facts on a line
    ("p :- q.\ngoal(a).\n", []),  # a rule that derives nothing
    ("p(X) :- fl(X).\nfl(c).\ngoal(a).\n", ["fl(c)", "p(c)"]),  # one that derives a fact
    ("goal(f(a),b).\nsGoal(neg(open(d1))).\n", ["goal(f(a),b)"]),
])
def test_goals_are_dropped_and_nothing_else(program: str, kept: list[str]) -> None:
    assert atoms(without_goals(program)) == kept


def test_a_program_with_open_atoms_goes_to_the_parser() -> None:
    program = "{ p }.\n#external e.\ngoal(a).\nfl(b).\n"
    assert not facts_of(program).plain
    kept = without_goals(program)
    assert statements(kept) == statements(_parsed(program))
    assert "goal(" not in kept and "{ p }." in kept and "#external e." in kept
