"""The initial state's update (hapx.state.update at step 0 without a state) loads
hapx.state.INITIAL_ENCODINGS, not all of UPDATE_ENCODINGS: it must give the same
state (or the same contradiction) as the full set, with and without a sensing report
at step 0 that agrees or disagrees with the initial state."""

from __future__ import annotations

from pathlib import Path

import clingo
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hapx import api, state
from hapx.explain import without_goals
from hapx.planner import split_atom
from tests.strategies import GenProblem, neg, problems

BENCH = Path(__file__).resolve().parents[2] / "shared" / "benchmarks" / "contingent"
BAALL = Path(__file__).resolve().parents[1] / "domains" / "baall"


def _both(facts: str, narrative: list[clingo.Symbol], monkeypatch) -> tuple:
    """(the update with INITIAL_ENCODINGS, the update with UPDATE_ENCODINGS)."""
    small = state.update(facts, None, narrative, 0, {})
    with monkeypatch.context() as m:
        m.setattr(state, "INITIAL_ENCODINGS", state.UPDATE_ENCODINGS)
        full = state.update(facts, None, narrative, 0, {})
    return small, full


def _sensed(lit: str) -> clingo.Symbol:
    return clingo.Function("sensed", [clingo.parse_term(lit), clingo.Number(0)])


@settings(max_examples=80, deadline=None, database=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(problems(), st.data())
def test_initial_update_same_state_as_full_program(monkeypatch, gp: GenProblem, data) -> None:
    facts = without_goals(gp.facts)
    narrative = []
    sensed = sorted({split_atom(line[:-1], 2)[1][1] for line in gp.facts.splitlines()
                     if line.startswith("hasKP(")})
    if sensed and data.draw(st.booleans()):  # a report at step 0, of either value
        fl = data.draw(st.sampled_from(sensed))
        narrative.append(_sensed(data.draw(st.sampled_from([fl, neg(fl)]))))
    small, full = _both(facts, narrative, monkeypatch)
    assert small.state == full.state
    assert small.explained == full.explained == []


@pytest.mark.parametrize("name", ["wumpus05", "doors5", "medpks010", "unix1", "colorballs2-2",
                                  "blocks2", "localize5", "doors15", "wumpus10"])
def test_initial_update_same_state_on_benchmarks(name: str, monkeypatch) -> None:
    d = BENCH / name
    if not d.is_dir():  # the shared benchmarks sit beside the clone (README)
        pytest.fail(f"benchmark {d} missing")
    facts = without_goals(api.translate(str(d / "domain.pddl"), str(d / "problem.pddl")))
    small, full = _both(facts, [], monkeypatch)
    assert small.state is not None
    assert small.state == full.state


def test_initial_update_same_state_case_study(monkeypatch) -> None:
    facts = without_goals(api.translate(str(BAALL / "domain.pddl"), str(BAALL / "problem.pddl")))
    small, full = _both(facts, [], monkeypatch)
    assert small.state is not None and small.state.knows
    assert small.state == full.state
