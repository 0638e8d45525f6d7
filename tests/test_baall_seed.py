"""The seed's case study as the seed tells it (domains/baall_seed, `make demo`),
on the event stream of the default (path) controller, one action a step."""

from __future__ import annotations

import pytest

from hapx.api import translate
from hapx.control.path_control import make_controller
from hapx.control.tree_control import Settings
from hapx.worlds.simulated import SimulatedWorld

DOMAIN = "domains/baall_seed/domain.pddl"
PROBLEM = "domains/baall_seed/problem.pddl"


def run(world: str, max_actions: int = 1) -> list[dict]:
    facts = translate(DOMAIN, PROBLEM)
    events: list[dict] = []
    settings = Settings(max_actions=max_actions, budget=3600)
    make_controller(facts, SimulatedWorld.from_file(facts, world), settings, events.append).run()
    return events


@pytest.fixture(scope="module")
def story() -> list[dict]:
    return run("domains/baall_seed/world.lp")


def index(events: list[dict], **match) -> int:
    for i, e in enumerate(events):
        if all(e.get(k) == v for k, v in match.items()):
            return i
    raise AssertionError(f"no event {match} in\n" + "\n".join(map(str, events)))


def test_the_story_is_the_seeds(story: list[dict]) -> None:
    """The seed's section "Case Study": a first plan of horizon 7; d1 is opened, its
    open-state monitored, and ab_doOpen(d1) postdicted, knows(ab_doOpen(d1),0,1,0);
    the route via the office needs a plan of horizon 12; "Doors d2 and d3 are
    opened", then the chair drives through d2; Mary closes d3, sensed(neg(open(d3)),6)
    is explained as occ(exoClosed(d3),5,_) with a horizon of 13; d3 is opened again
    and the rest of the plan executed.  (Which of d2 and d3 is opened first the seed
    does not say: the two plans of horizon 12 are equally short.)"""
    opened = [i for i, e in enumerate(story) if e["event"] == "exec"
              and e["action"] in ("doopen(d2)", "doopen(d3)") and 2 <= e["step"] <= 5]
    assert len(opened) == 2, opened  # both doors, once each, before Mary closes d3
    assert {story[i]["action"] for i in opened} == {"doopen(d2)", "doopen(d3)"}
    drive = index(story, event="exec", action="drive(d2,bedroom,office)")
    explained = index(story, event="explained", action="exoclosed(d3)", step=5)
    through_d3 = index(story, event="exec", action="drive(d3,study,hallway)", step=11)
    order = [
        index(story, event="plan", horizon=7),
        index(story, event="exec", action="doopen(d1)", step=0),
        # the door's sensor: knows(ab_doopen(d1),0,1,0), the seed's atom
        index(story, event="sensed", literal="neg(open(d1))", step=1),
        index(story, event="postdicted", literal="ab_doopen(d1)", step=0),
        index(story, event="plan", horizon=12),
        # the smart home opens d2 and d3; the chair is in the bedroom all the while
        *opened,
        # sensed(neg(open(d3)),6), explained as occ(exoclosed(d3),5,_)
        index(story, event="sensed", literal="neg(open(d3))", step=6),
        explained,
        index(story, event="plan", horizon=13),
        through_d3,
        index(story, event="goal", step=13),
    ]
    assert opened[-1] < drive < order[-1]
    # d3 is opened again after Mary closed it, before the chair drives through it
    again = [i for i, e in enumerate(story) if e["event"] == "exec"
             and e["action"] == "doopen(d3)" and e["step"] > 6]
    assert again and explained < again[0] < through_d3, again
    assert order == sorted(order)
    assert [e["horizon"] for e in story if e["event"] == "plan"] == [7, 12, 13]
    assert [e for e in story if e["event"] == "explained"] == [
        {"event": "explained", "action": "exoclosed(d3)", "step": 5}]
    # the sensor's report about step 1 is known at step 1: postdicted before anything
    # is done at step 1's successor
    post = index(story, event="postdicted", literal="ab_doopen(d1)", step=0)
    assert [e["step"] for e in story[:post] if e["event"] == "exec"] == [0]


def test_without_the_concurrency_limit_mary_closes_d3_as_it_opens(tmp_path) -> None:
    # Without one action a step the plan from step 2 is shorter (horizon 10); Mary
    # closes d3 at the very step the chair's plan opens it: the concurrency rule forbids
    # abducing exoclosed(d3) beside doopen(d3), so the closed door is read as a broken
    # one (docs/ONLINE.md, "Closed at the very step it is opened"); with d1 broken too, no plan.
    # Horizon 10 has several plans, and which one the solver takes (the step at which it
    # opens d3) is the search's choice, so the world is made to fit it: a run without
    # Mary finds that step, and in the second run Mary closes d3 then.  The controller
    # is deterministic: until that step the second run sees what the first saw.
    broken = "true(at(bedroom)).\ntrue(ab_doopen(d1)).\n"
    calm = tmp_path / "calm.lp"
    calm.write_text(broken)
    first = run(str(calm), max_actions=0)
    assert [e["horizon"] for e in first if e["event"] == "plan"] == [7, 10]
    opens = next(e["step"] for e in first
                 if e["event"] == "exec" and e["action"] == "doopen(d3)")
    mary = tmp_path / "mary.lp"
    mary.write_text(f"{broken}happens(exoclosed(d3),{opens}).\n")
    events = run(str(mary), max_actions=0)
    assert [e["horizon"] for e in events if e["event"] == "plan"] == [7, 10]
    assert {"event": "exec", "action": "doopen(d3)", "step": opens, "branch": 0} in events
    assert [e for e in events if e["event"] == "postdicted"
            and e["literal"] == "ab_doopen(d3)" and e["step"] <= opens]
    assert not [e for e in events if e["event"] == "explained"]
    assert events[-1]["event"] == "failed"


def test_nothing_goes_wrong_the_first_plan_runs_through() -> None:
    events = run("domains/baall_seed/world_ok.lp")
    assert [e["horizon"] for e in events if e["event"] == "plan"] == [7]
    assert [e["action"] for e in events if e["event"] == "exec"][:3] == [
        "doopen(d1)", "senseopen(d1)", "drive(d1,bedroom,corridor)"]
    assert events[-1] == {"event": "goal", "step": 7}
