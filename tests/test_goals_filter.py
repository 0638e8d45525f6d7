"""hapx.explain.without_goals: the line filter for the translator's facts says the same
as clingo's parser, and anything that is not one fact per line goes to the parser."""

from pathlib import Path

import pytest

from hapx import api
from hapx.explain import _without_goals_ast, without_goals
from tests.conftest import contingent_dir

ROOT = Path(__file__).resolve().parent.parent
PROBLEMS = sorted(contingent_dir().glob("*/domain.pddl")) + [
    ROOT / "domains/baall/domain.pddl"
]


def statements(program: str) -> list[str]:
    return sorted(line.strip() for line in program.splitlines() if line.strip()
                  and not line.lstrip().startswith("%"))


@pytest.mark.parametrize("domain", PROBLEMS, ids=lambda p: p.parent.name)
def test_the_line_filter_agrees_with_the_parser(domain: Path) -> None:
    facts = api.translate(str(domain), str(domain.with_name("problem.pddl")))
    kept = without_goals(facts)
    assert statements(kept) == statements(_without_goals_ast(facts))
    assert "goal(" not in kept and "sGoal(" not in kept
    assert len(statements(kept)) > 10


@pytest.mark.parametrize("program, kept", [
    ("goal(a).\nsGoal(f(x,y)).\ngoal(a,b).\nfl(a).\n", ["fl(a).", "goal(a,b)."]),
    ("goal(a). fl(b).\n", ["fl(b)."]),  # two facts on a line: the parser
    ("p :- q.\ngoal(a).\n", ["p :- q."]),  # a rule: the parser
    ("goal(f(a),b).\nsGoal(neg(open(d1))).\n", ["goal(f(a),b)."]),
])
def test_goals_are_dropped_and_nothing_else(program: str, kept: list[str]) -> None:
    assert statements(without_goals(program)) == kept
