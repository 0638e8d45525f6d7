"""The initial state's update (hapx.planning.state.update at step 0 without a state) loads
hapx.planning.state.INITIAL_ENCODINGS, not all of UPDATE_ENCODINGS: it must give the same
state (or the same contradiction) as the full set, with and without a sensing report
at step 0 that agrees or disagrees with the initial state."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import clingo
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hapx import api
from hapx.planning import state
from hapx.planning.explain import plain_facts, without_goals
from hapx.solver.atoms import split_atom
from tests.strategies import GenProblem, neg, problems

BAALL = Path(__file__).resolve().parents[1] / "domains" / "baall"


def _both(facts: str, narrative: list[clingo.Symbol]) -> tuple:
    """(the update with INITIAL_ENCODINGS, the update with UPDATE_ENCODINGS), both by
    the program (not read off the facts: ``direct_initial=False``)."""
    small = state.update(facts, None, narrative, 0, {}, direct_initial=False)
    full = state.update(facts, None, narrative, 0, {}, direct_initial=False,
                        initial_encodings=state.UPDATE_ENCODINGS)
    return small, full


def _program(facts: str) -> state.Update:
    """The initial state's update by the program."""
    return state.update(facts, None, [], 0, {}, direct_initial=False)


def _sensed(lit: str) -> clingo.Symbol:
    return clingo.Function("sensed", [clingo.parse_term(lit), clingo.Number(0)])


@settings(max_examples=80, deadline=None, database=None)
@given(problems(), st.data())
def test_initial_update_same_state_as_full_program(gp: GenProblem, data) -> None:
    facts = without_goals(gp.facts)
    narrative = []
    sensed = sorted({split_atom(line[:-1], 2)[1][1] for line in gp.facts.splitlines()
                     if line.startswith("hasKP(")})
    if sensed and data.draw(st.booleans()):  # a report at step 0, of either value
        fl = data.draw(st.sampled_from(sensed))
        narrative.append(_sensed(data.draw(st.sampled_from([fl, neg(fl)]))))
    small, full = _both(facts, narrative)
    assert small.state == full.state
    assert small.explained == full.explained == []


@pytest.mark.parametrize("name", ["wumpus05", "doors5", "medpks010", "unix1", "colorballs2-2",
                                  "blocks2", "localize5", "doors15", "wumpus10"])
def test_initial_update_same_state_on_benchmarks(name: str, contingent: Path) -> None:
    d = contingent / name
    facts = without_goals(api.translate(str(d / "domain.pddl"), str(d / "problem.pddl")))
    small, full = _both(facts, [])
    assert small.state is not None
    assert small.state == full.state


def test_initial_update_same_state_case_study() -> None:
    facts = without_goals(api.translate(str(BAALL / "domain.pddl"), str(BAALL / "problem.pddl")))
    small, full = _both(facts, [])
    assert small.state is not None and small.state.knows
    assert small.state == full.state


# -- the initial state read off the facts (hapx.planning.state.initial_state) -------------------

def test_direct_initial_state_is_the_programs() -> None:
    """When the facts decide the initial state, it is the state the program derives,
    and update() returns it.  Most random problems' initial states are read off the
    facts (the generator puts no init/1 literal in a group); the cases the program
    must decide are below."""
    seen: Counter[str] = Counter()

    @settings(max_examples=80, deadline=None, database=None)
    @given(problems())
    def prop(gp: GenProblem) -> None:
        facts = without_goals(gp.facts)
        direct = state.initial_state(facts)
        if direct is None:
            seen["program"] += 1
            return
        seen["direct"] += 1
        assert direct == _program(facts).state
        assert state.update(facts, None, [], 0, {}).state == direct

    prop()
    assert seen["direct"] >= 40, seen


_BASE = "fl(p).\nfl(q).\nfl(r).\na(x).\nhasEP(x,ep(x,0)).\nhasEff(ep(x,0),p).\n"


def _facts(extra: str) -> str:
    """_BASE and ``extra``, one fact per line as the translator writes them."""
    return _BASE + extra.replace(". ", ".\n") + "\n"


@pytest.mark.parametrize("extra, derived", [
    # a known member of a oneof group: the others are known false
    ("oneof(0,p). oneof(0,q). init(p).", "neg(q)"),
    # all members but one known false: the last one held
    ("oneof(0,p). oneof(0,q). init(neg(p)).", "q"),
    # an or-clause with the complement of one member known
    ("orClause(0,p). orClause(0,neg(q)). init(q).", "p"),
    # a group of one: its member held
    ("oneof(0,r).", "r"),
])
def test_initial_state_left_to_the_program_when_groups_tell_more(
        extra: str, derived: str) -> None:
    facts = _facts(extra)
    assert plain_facts(facts)  # left to the program for what the groups tell
    assert state.initial_state(facts) is None
    program = _program(facts).state
    assert program is not None and (derived, 0) in program.knows
    assert state.update(facts, None, [], 0, {}).state == program


def test_a_rule_that_derives_facts_is_read_as_its_facts() -> None:
    """The grounder decides ``init(p) :- fl(q).``: the facts are plain, and the state
    read off them is the program's."""
    facts = _BASE + "init(p) :- fl(q).\n"
    assert plain_facts(facts)
    direct = state.initial_state(facts)
    assert direct is not None and ("p", 0) in direct.knows
    assert direct == _program(facts).state


@pytest.mark.parametrize("extra", [
    "{ init(p) }.",  # a choice: init(p) may be false
    "#external init(p).",
])
def test_initial_state_left_to_the_program_for_rules(extra: str) -> None:
    facts = _BASE + extra + "\n"
    assert not plain_facts(facts)
    assert state.initial_state(facts) is None
    assert state.update(facts, None, [], 0, {}).state == _program(facts).state


def test_initial_state_left_to_the_program_for_a_contradiction() -> None:
    facts = _facts("init(p). init(neg(p)).")
    assert plain_facts(facts)
    assert state.initial_state(facts) is None
    assert _program(facts).state is None
    assert state.update(facts, None, [], 0, {}).state is None


def test_initial_state_left_to_the_program_for_an_empty_window() -> None:
    """past_window = 0 makes hapx_base.lp inconsistent: update() says so, as the
    program does."""
    facts = _facts("init(p).")
    assert state.initial_state(facts) is not None
    assert state.update(facts, None, [], 0, {"past_window": 0},
                        direct_initial=False).state is None
    assert state.update(facts, None, [], 0, {"past_window": 0}).state is None
    assert state.update(facts, None, [], 0, {"past_window": 1}).state is not None


def test_initial_state_read_off_facts_beside_groups() -> None:
    """Groups that no init/1 literal touches: the state is read off the facts."""
    facts = _facts("oneof(0,p). oneof(0,q). init(neg(r)).")
    direct = state.initial_state(facts)
    assert direct is not None and direct.knows == {("neg(r)", 0)}
    assert direct == _program(facts).state


def test_initial_state_left_to_the_program_with_a_report() -> None:
    """A sensing report at step 0 goes through the program (it may contradict)."""
    facts = _facts("a(s). hasKP(s,q). init(q).")
    report = state.update(facts, None, [_sensed("neg(q)")], 0, {})
    assert report.state is None  # the report contradicts what is known


@pytest.mark.parametrize("name", ["wumpus05", "doors5", "medpks010", "unix1", "colorballs2-2",
                                  "blocks2", "localize5", "doors15", "wumpus10"])
def test_direct_initial_state_on_benchmarks(name: str, contingent: Path) -> None:
    d = contingent / name
    facts = without_goals(api.translate(str(d / "domain.pddl"), str(d / "problem.pddl")))
    direct = state.initial_state(facts)
    assert direct is not None
    assert direct == _program(facts).state


def test_direct_initial_state_case_study() -> None:
    facts = without_goals(api.translate(str(BAALL / "domain.pddl"), str(BAALL / "problem.pddl")))
    direct = state.initial_state(facts)
    assert direct is not None and direct.knows
    assert direct == _program(facts).state
