"""The seed's case study end to end, on the event stream (SPEC §3)."""

from __future__ import annotations

import pytest

from hapx.api import translate
from hapx.control.tree_control import Controller, Settings
from hapx.worlds.simulated import SimulatedWorld

DOMAIN = "domains/baall/domain.pddl"
PROBLEM = "domains/baall/problem.pddl"


def run(world: str, **kw) -> list[dict]:
    facts = translate(DOMAIN, PROBLEM)
    # no wall-clock budget to speak of: the horizon bounds the run, a slow machine is no failure
    settings = Settings(max_actions=1, budget=3600, **kw)
    ctl = Controller(facts, SimulatedWorld.from_file(facts, world), settings)
    ctl.run()
    return ctl.events


@pytest.fixture(scope="module")
def story() -> list[dict]:
    return run("domains/baall/world.lp")


def index(events: list[dict], **match) -> int:
    for i, e in enumerate(events):
        if all(e.get(k) == v for k, v in match.items()):
            return i
    raise AssertionError(f"no event {match} in\n" + "\n".join(map(str, events)))


def test_the_story_follows_the_seed(story: list[dict]) -> None:
    order = [
        index(story, event="plan", horizon=7),
        index(story, event="exec", action="doopen(d1,bedroom)", step=0, branch=0),
        index(story, event="sensed", literal="neg(open(d1))", step=1),
        index(story, event="plan", horizon=12),
        index(story, event="postdicted", literal="ab_doopen(d1)", step=0),
        index(story, event="exec", action="doopen(d2,bedroom)", step=2, branch=1),
        index(story, event="exec", action="drive(d2,bedroom,office)", step=4, branch=1),
        index(story, event="exec", action="doopen(d3,study)", step=6, branch=1),
        index(story, event="sensed", literal="neg(open(d3))", step=8),
        index(story, event="plan", horizon=13),
        index(story, event="explained", action="exoclosed(d3)", step=7),
        index(story, event="exec", action="doopen(d3,study)", step=8, branch=1),
        index(story, event="exec", action="drive(d3,study,hallway)", step=9, branch=1),
        index(story, event="exec", action="drive(d4,hallway,bathroom)", step=12, branch=1),
        index(story, event="goal", step=13),
    ]
    assert order == sorted(order)
    assert story[-1] == {"event": "goal", "step": 13}


def test_nothing_unexplained_or_unexpected(story: list[dict]) -> None:
    assert [e for e in story if e["event"] == "explained"] == [
        {"event": "explained", "action": "exoclosed(d3)", "step": 7}]
    assert [e["horizon"] for e in story if e["event"] == "plan"] == [7, 12, 13]
    # the wheelchair never tries the broken door a second time
    assert not [e for e in story if e["event"] == "exec" and "d1" in e["action"] and e["step"] > 1]


def test_a_world_where_nothing_goes_wrong_runs_the_first_plan_through() -> None:
    events = run("domains/baall/world_ok.lp")
    assert [e["horizon"] for e in events if e["event"] == "plan"] == [7]
    assert [e["action"] for e in events if e["event"] == "exec"] == [
        "doopen(d1,bedroom)", "monopen(d1,bedroom)", "drive(d1,bedroom,corridor)",
        "move(corridor,hallway)", "doopen(d4,hallway)", "monopen(d4,hallway)",
        "drive(d4,hallway,bathroom)"]
    assert events[-1] == {"event": "goal", "step": 7}
    assert not [e for e in events if e["event"] == "explained"]


def test_the_path_controller_postdicts_and_explains_the_same(story: list[dict]) -> None:
    """The default controller (paths from the knowledge state, a window of 2 steps)
    reports the tree controller's postdicted and explained events, steps included: an
    abnormality no action changes is known to have held since step 0, as the tree
    controller (which keeps the whole past) derives by backward inertia."""
    from hapx.control.path_control import OnlineController

    facts = translate(DOMAIN, PROBLEM)
    paths = OnlineController(facts, SimulatedWorld.from_file(facts, "domains/baall/world.lp"),
                             Settings(max_actions=1, budget=3600))
    paths.run()

    def told(events: list[dict]) -> list[dict]:
        return sorted((e for e in events if e["event"] in ("postdicted", "explained", "goal")),
                      key=lambda e: sorted(e.items()))

    assert told(paths.events) == told(story)
    assert len([e for e in story if e["event"] == "postdicted"]) == 4
