"""Regression tests of the relaxed-reachability bound (hapx.reach); the property
(the bound never exceeds the first path plan's length) is in tests/test_paths.py."""

from __future__ import annotations

import pytest

from hapx.paths import read_path
from hapx.planner import encoding_files, solve_raw
from hapx.reach import Reachability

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
