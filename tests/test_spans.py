"""The first slices ground as one ``upto(hi)`` instance (hapx/solver/incremental.py,
``Planner.extend``) give the program that the first slice alone (``upto(start)``)
and one ``step(t)`` instance per slice after it give:
the same atoms and the same answer sets (their brave and cautious consequences), and
no more rules."""

from __future__ import annotations

from pathlib import Path

import clingo
from hypothesis import HealthCheck, given, settings

from hapx import api
from hapx.planning.explain import without_goals
from hapx.planning.paths import PATH_ENCODINGS, ROLLING_ENCODINGS
from hapx.planning.state import rolling_consts
from hapx.solver.encodings import encoding_files
from hapx.solver.multishot import Planner
from tests.answers import case_study_first_path, consequences
from tests.strategies import GenProblem, problems

ROOT = Path(__file__).resolve().parents[1]
BASE = encoding_files(["hapx_base", "online", "explain", "request"])


def _program(facts: str, encodings: list[str], consts: dict, horizon: int, spans: bool,
             steps: list[int], extra: str = ""
             ) -> tuple[set[str], int, list[frozenset[str] | None]]:
    """Ground to ``horizon`` in the calls ``steps`` (each grounds up to that step): the
    atoms, the number of rules, and the brave and cautious consequences at
    ``horizon``."""
    planner = Planner(facts, encodings, {**consts}, ["--heuristic=Domain"], extra,
                      spans=spans)
    for upto in steps:
        planner.extend(upto)
    planner.extend(horizon)
    atoms = {str(a.symbol) for a in planner.ctl.symbolic_atoms}
    answers = consequences(planner, horizon)  # None when there is no answer set
    rules = int(planner.ctl.statistics["problem"]["lp"]["rules"])
    return atoms, rules, answers


def _same(facts: str, encodings: list[str], consts: dict, horizon: int, steps: list[int],
          extra: str = ""):
    spans = _program(facts, encodings, consts, horizon, True, steps, extra)
    slices = _program(facts, encodings, consts, horizon, False, steps, extra)
    assert spans[0] == slices[0]  # the same atoms
    assert spans[2] == slices[2]  # the same union and intersection of the answer sets
    # the rules may differ in number only as the grounder simplifies them: which body
    # atoms it knew to be facts when it ground a rule (a span knows more, sooner)
    assert spans[1] <= slices[1]
    return spans


def test_the_case_study_rolling_program() -> None:
    """rolling.lp, as the path controller grounds it (no state switched in)."""
    facts = api.translate(str(ROOT / "domains/baall/domain.pddl"),
                          str(ROOT / "domains/baall/problem.pddl"))
    consts = {**rolling_consts({"past_window": 2, "max_actions": 1}, 2), "show_past": 0}
    atoms, _, _ = _same(without_goals(facts), encoding_files(ROLLING_ENCODINGS), consts, 9,
                        [2, 4])
    assert any(a.startswith("occ(") for a in atoms)


def test_the_case_study_first_path_in_spans() -> None:
    """The path program from the initial state: the same first plans (7 steps).
    (tests/test_incremental.py grounds the same program with and without its dead
    rules.)"""
    facts, path, extra = case_study_first_path()
    _, _, (brave, _) = _same(facts, encoding_files(PATH_ENCODINGS), path, 7, [0], extra)
    assert brave is not None and any(a.startswith("occ(") for a in brave)  # a plan of 7 steps


@settings(max_examples=25, deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(problems())
def test_random_problems_tree_program(gp: GenProblem) -> None:
    """The tree controller's program (branches, explanation, requests), ground in
    spans of several lengths, against one instance per slice."""
    consts = {"max_branch": 2, "strong_goals": 0, "weak_path": 0, "past_window": -1,
              "exo_mod": 10, "max_exo": -1, "max_actions": 0}
    _same(gp.facts, BASE, consts, 4, [0, 2])


def test_the_upto_part_is_there() -> None:
    from hapx.solver.multishot import _incremental

    text = _incremental(tuple(BASE))
    assert "#program upto(hi)." in text
    ctl = clingo.Control()
    ctl.add("base", [], text)  # it parses
