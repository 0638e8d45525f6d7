"""Exogenous actions in plans (encodings/request.lp; domains/maintenance): the
translator's :requestable, plans that request maintenance, the controller that sends
the request and re-plans when the world does not carry it out."""

from __future__ import annotations

from pathlib import Path

import pytest

from hapx.api import plan_facts, translate
from hapx.controller import Settings
from hapx.online import make_controller
from hapx.world import SimulatedWorld
from translator import InputError, translate_text

REPO = Path(__file__).resolve().parents[1]
DOMAIN = str(REPO / "domains/maintenance/domain.pddl")
PROBLEM = str(REPO / "domains/maintenance/problem.pddl")
DETOUR = str(REPO / "domains/maintenance/problem_detour.pddl")


def test_translator_marks_requestable_actions() -> None:
    facts = translate(DOMAIN, PROBLEM)
    assert "requestable(fixdoor(d1))." in facts and "ea(fixdoor(d1))." in facts
    assert "requestable(exoclosed(d1))." not in facts


def test_requestable_only_on_exogenous_actions() -> None:
    domain = Path(DOMAIN).read_text().replace(
        "(:action senseOpen\n     :parameters (?d - door)",
        "(:action senseOpen\n     :parameters (?d - door) :requestable",
    )
    with pytest.raises(InputError, match="requestable marks an exogenous action"):
        translate_text(domain, Path(PROBLEM).read_text())


def test_plan_requests_maintenance() -> None:
    plan = plan_facts(translate(DOMAIN, PROBLEM), max_horizon=5)
    assert plan["horizon"] == 3 and plan["exogenous"] == 1
    assert [(o["action"], o["step"]) for o in plan["occurrences"]] == [
        ("fixdoor(d1)", 0), ("doopen(d1)", 1), ("drive(d1,bedroom,bathroom)", 2)]
    assert plan["strength"] == 100


def test_plan_without_maintenance_is_preferred() -> None:
    best = plan_facts(translate(DOMAIN, DETOUR), horizon=3, optimize=True)
    assert best["exogenous"] == 0 and best["strength"] == 50
    assert "fixdoor(d1)" not in {o["action"] for o in best["occurrences"]}


def run(world: str) -> list[dict]:
    facts = translate(DOMAIN, PROBLEM)
    events: list[dict] = []
    world_ = SimulatedWorld.from_file(facts, str(REPO / "domains/maintenance" / world))
    make_controller(facts, world_, Settings(budget=600), events.append).run()
    return events


def test_online_sends_the_request_and_goes_on() -> None:
    events = run("world.lp")
    assert {"event": "request", "action": "fixdoor(d1)", "step": 0, "branch": 0} in events
    assert [e["exogenous"] for e in events if e["event"] == "plan"] == [1]
    assert events[-1] == {"event": "goal", "step": 3}


def test_online_refused_request_re_plans_without_it() -> None:
    events = run("world_refused.lp")
    kinds = [e["event"] for e in events]
    assert kinds.index("request") < kinds.index("refused")
    assert {"event": "refused", "action": "fixdoor(d1)", "step": 0} in events
    # the only door is broken and nobody repairs it: no plan without the request
    assert events[-1]["event"] == "failed" and "no plan from step 1" in events[-1]["reason"]
    assert kinds.count("request") == 1


def test_tree_controller_sends_the_request_too() -> None:
    facts = translate(DOMAIN, PROBLEM)
    events: list[dict] = []
    world = SimulatedWorld.from_file(facts, str(REPO / "domains/maintenance/world.lp"))
    make_controller(facts, world, Settings(budget=600, paths=False), events.append).run()
    assert {"event": "request", "action": "fixdoor(d1)", "step": 0, "branch": 0} in events
    assert events[-1] == {"event": "goal", "step": 3}


def test_tree_controller_refused_request_re_plans_without_it() -> None:
    """The tree controller too: a refused request leaves the narrative (the door is
    not fixed), the next plan may not request it again, and with the only door broken
    there is none: the run fails at step 1, before it opens the broken door."""
    facts = translate(DOMAIN, PROBLEM)
    events: list[dict] = []
    world = SimulatedWorld.from_file(facts, str(REPO / "domains/maintenance/world_refused.lp"))
    make_controller(facts, world, Settings(budget=600, paths=False), events.append).run()
    kinds = [e["event"] for e in events]
    assert {"event": "refused", "action": "fixdoor(d1)", "step": 0} in events
    assert kinds.count("request") == 1 and "exec" not in kinds
    assert events[-1]["event"] == "failed" and "no plan from step 1" in events[-1]["reason"]
