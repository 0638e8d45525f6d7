"""Regression tests of the relaxed-reachability bound (hapx.planning.reach); the property
(the bound never exceeds the first path plan's length) is in tests/test_paths.py."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import clingo
import pytest
from hypothesis import HealthCheck, given, settings

from hapx.planning.paths import read_path
from hapx.planning.reach import Reachability
from hapx.solver.encodings import encoding_files
from hapx.solver.multishot import solve_raw
from tests.strategies import GenProblem, problems

#: Found by test_the_bound_is_a_lower_bound: act0 senses open(d1) and has an effect
#: conditional on it; the sensing result about step 0 is known at 1, so causation
#: makes neg(lit) known at 1 (a plan of one step), but the bound said 2.
SELF_SENSING = """a(act0). fl(lit). fl(open(d1)). fl(lit2). init(lit).
hasEP(act0,ep(act0,0)). hasCond(ep(act0,0),open(d1)). hasEff(ep(act0,0),neg(lit)).
hasKP(act0,open(d1)). oneof(0,open(d1)). oneof(0,lit2). sGoal(neg(lit)).
"""
#: The same with the sensing done by another action at the same step.
SENSING_BESIDE = SELF_SENSING.replace("hasKP(act0,open(d1)).", "a(look). hasKP(look,open(d1)).")


@pytest.mark.parametrize("facts", [SELF_SENSING, SENSING_BESIDE])
def test_sensing_a_condition_and_applying_the_effect_in_one_step(facts: str) -> None:
    path = encoding_files(["hapx_base", "path"])
    found = solve_raw(facts, 1, path, {"max_branch": 0, "strong_goals": 0}, limit=1)
    assert found and read_path(found[0][0], 0, 1, 0.0).goal_at == 1
    assert Reachability(facts).bound(["lit"]) == 1


def test_a_relaxed_plan_reaches_the_goal_by_itself() -> None:
    """relaxed_plan: the same bound as ``bound``, and its actions alone (the others
    taken out of the relaxation) still reach the goal: a relaxed plan, as FF's, not
    just some of the actions that were possible.  Many of them needed actions."""
    seen: Counter[str] = Counter()

    @settings(max_examples=150, deadline=None, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(problems())
    def prop(gp: GenProblem) -> None:
        reach = Reachability(gp.facts)
        init = [str(a.arguments[0]) for a in _atoms(gp.facts) if a.match("init", 1)]
        bound, plan = reach.relaxed_plan(init, most=8)
        assert bound == reach.bound(init, most=8)
        if bound is None:
            assert not plan
            return
        assert plan <= set(reach.actions)
        alone = Reachability(gp.facts)
        alone.actions = sorted(plan)
        assert alone.bound(init, most=8) is not None, (sorted(plan), gp.facts)
        seen["plans"] += bound > 0
        seen["actions"] += len(plan)

    prop()
    assert seen["plans"] >= 30, seen
    assert seen["actions"] >= 40, seen


def _atoms(facts: str) -> list[clingo.Symbol]:
    ctl = clingo.Control(logger=lambda c, m: None)
    ctl.add("base", [], facts)
    ctl.ground([("base", [])])
    return [a.symbol for a in ctl.symbolic_atoms]


_RELAXED = """
import sys
from hapx import api
from hapx.planning import paths
from hapx.planning.explain import without_goals
from hapx.planning.state import update
d = sys.argv[1]
facts = api.translate(d + "/domain.pddl", d + "/problem.pddl")
state = update(without_goals(facts), None, [], 0, {}).state
bound, plan = paths.reachability(facts).relaxed_plan(state.literals, None, 60, state.now())
print(bound, sorted(plan))
"""


def test_a_relaxed_plan_does_not_depend_on_string_hashes(contingent: Path) -> None:
    """The relaxed plan (the hints of a search) is the same in every process: Python
    hashes strings with a seed of its own in each one (PYTHONHASHSEED), so a plan
    read off the iteration order of a set of literals would differ from run to run
    (one wumpus05 state took 27, 28 or 34 steps, depending on the seed, before)."""
    import os
    import subprocess
    import sys

    seen = set()
    for seed in ("1", "2", "3", "4"):
        out = subprocess.run(
            [sys.executable, "-c", _RELAXED, str(contingent / "wumpus05")],
            env={**os.environ, "PYTHONHASHSEED": seed}, capture_output=True, text=True,
            check=True,
        ).stdout
        seen.add(out)
    assert len(seen) == 1, seen
