"""The online controller on the door example: incremental and from scratch agree."""

from __future__ import annotations

import pytest

from hapx.api import translate
from hapx.control.tree_control import Controller, Settings
from hapx.worlds.simulated import SimulatedWorld

DOOR = ("domains/door/domain.pddl", "domains/door/problem.pddl")


def run(world: str, **kw) -> list[dict]:
    facts = translate(*DOOR)
    ctl = Controller(facts, SimulatedWorld(facts, world), Settings(max_horizon=5, **kw))
    ctl.run()
    return ctl.events


def strip(events: list[dict]) -> list[dict]:
    return [{k: v for k, v in e.items() if k != "ms"} for e in events]


@pytest.mark.parametrize("world", ["", "true(ab_doopen(d1))."])
def test_from_scratch_gives_the_same_plans_and_actions(world: str) -> None:
    assert strip(run(world)) == strip(run(world, from_scratch=True))


def test_working_door_reaches_the_goal() -> None:
    events = run("")
    assert events[-1] == {"event": "goal", "step": 2}
    assert {"event": "postdicted", "literal": "neg(ab_doopen(d1))", "step": 0} in events


def test_broken_door_fails_and_says_why() -> None:
    events = run("true(ab_doopen(d1)).")
    assert events[-1]["event"] == "failed"
    assert {"event": "postdicted", "literal": "ab_doopen(d1)", "step": 0} in events
    assert {"event": "sensed", "literal": "neg(open(d1))", "step": 1} in events


def test_with_optimize_the_controller_acts_on_the_optimal_plan() -> None:
    """quality.lp online: the plan event carries the optimum (2 actions, strength 50)."""
    events = run("", optimize=True, opt_budget=30)
    plans = [e for e in events if e["event"] == "plan"]
    assert plans[0]["actions"] == 2 and plans[0]["strength"] == 50, plans
    assert events[-1] == {"event": "goal", "step": 2}


@pytest.mark.parametrize("paths", [True, False])
def test_what_the_initial_state_knows_is_not_postdicted(paths: bool) -> None:
    """A door known to work from the start (init) is not reported as postdicted when
    it opens; a door whose working is learned by opening it is."""
    from hapx.control.path_control import make_controller
    from tests.door import DOOR as FACTS

    def postdicted(facts: str) -> list[dict]:
        ctl = make_controller(facts, SimulatedWorld(facts, ""),
                              Settings(max_horizon=5, paths=paths))
        final = ctl.run()
        assert final["event"] == "goal", ctl.events
        return [e for e in ctl.events if e["event"] == "postdicted"]

    assert postdicted(FACTS) == [
        {"event": "postdicted", "literal": "neg(ab_doopen(d1))", "step": 0}]
    assert postdicted(FACTS + "init(neg(ab_doopen(d1))).\n") == []
