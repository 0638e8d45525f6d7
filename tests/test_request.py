"""Exogenous actions in plans (encodings/request.lp; domains/maintenance): the
translator's :requestable, plans that request maintenance, the controller that sends
the request and re-plans when the world does not carry it out."""

from __future__ import annotations

from pathlib import Path

import pytest

from hapx.api import plan_facts, translate
from hapx.control.path_control import make_controller
from hapx.control.tree_control import Settings
from hapx.worlds.simulated import SimulatedWorld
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
    there is none: the run fails at step 1, before it opens the broken door (the
    problem needs 3 steps: a horizon bound of 8 keeps the proof that none exists short)."""
    facts = translate(DOMAIN, PROBLEM)
    events: list[dict] = []
    world = SimulatedWorld.from_file(facts, str(REPO / "domains/maintenance/world_refused.lp"))
    settings = Settings(budget=600, paths=False, max_horizon=8)
    make_controller(facts, world, settings, events.append).run()
    kinds = [e["event"] for e in events]
    assert {"event": "refused", "action": "fixdoor(d1)", "step": 0} in events
    assert kinds.count("request") == 1 and "exec" not in kinds
    assert events[-1]["event"] == "failed" and "no plan from step 1" in events[-1]["reason"]


# -- the seed's bound (7a)-(7c) on the requests of path plans (encodings/pathexo.lp) --

TWO = str(REPO / "domains/maintenance/problem_two.pddl")


def _state_at(facts: str, step: int, consts: dict):
    """The lived path's state after ``step`` idle steps from the initial state."""
    import clingo

    from hapx.planning.state import update

    idle = [clingo.Function("idle", [clingo.Number(t), clingo.Number(0)]) for t in range(step)]
    return update(facts, None, idle, step, consts, 0).state


def _paths(consts: dict, used: int = 0, step: int = 0):
    """The path plan of plan_path and of the rolling program, from ``step``."""
    from hapx.planning.paths import plan_path
    from hapx.planning.rolling import RollingPlanner

    facts = translate(DOMAIN, TWO)
    consts = {"past_window": 2, **consts}
    state = _state_at(facts, step, consts)
    one = plan_path(facts, state, max_horizon=8, consts=consts, exo_used=used)
    rolling = RollingPlanner(facts, 2, consts).plan(state, max_horizon=8, exo_used=used)
    return one, rolling


def _requests(res) -> list[str]:
    return sorted(a for acts in res.plan.actions.values() for a in acts if a.startswith("fix"))


@pytest.mark.parametrize("planner", [0, 1], ids=["plan_path", "rolling"])
def test_path_needing_two_requests_is_bounded(planner: int) -> None:
    """Both doors on the only way are broken: two requests.  max_exo=1: no path (the
    planner would request both otherwise); max_exo=2: the path with both."""
    assert _paths({"max_exo": 1})[planner].status == "no-plan"
    res = _paths({"max_exo": 2})[planner]
    assert res.status == "plan" and _requests(res) == ["fixdoor(d1)", "fixdoor(d2)"]
    assert res.plan.horizon == 4


@pytest.mark.parametrize("planner", [0, 1], ids=["plan_path", "rolling"])
def test_lived_path_requests_count_against_the_bound(planner: int) -> None:
    """One exogenous action on the lived path already: max_exo=2 leaves one."""
    assert _paths({"max_exo": 2}, used=1)[planner].status == "no-plan"
    assert _paths({"max_exo": 3}, used=1)[planner].status == "plan"


@pytest.mark.parametrize("step, horizon", [(0, 5), (1, 5), (3, 8)])
@pytest.mark.parametrize("planner", [0, 1], ids=["plan_path", "rolling"])
def test_horizon_mod_n_at_the_absolute_horizon(planner: int, step: int, horizon: int) -> None:
    """exo_mod=3: two requests need an absolute horizon H with H mod 3 = 2.  From step
    0 (4 steps needed) that is 5, from step 1 it is 5, from step 3 (H >= 7) it is 8:
    the rolling program's shifted steps give the same horizon (its phase)."""
    res = _paths({"exo_mod": 3}, step=step)[planner]
    assert res.status == "plan" and res.plan.horizon == horizon
    assert _requests(res) == ["fixdoor(d1)", "fixdoor(d2)"]


def _run_two(settings: Settings) -> list[dict]:
    facts = translate(DOMAIN, TWO)
    events: list[dict] = []
    world = SimulatedWorld.from_file(facts, str(REPO / "domains/maintenance/world_two.lp"))
    make_controller(facts, world, settings, events.append).run()
    return events


def test_path_controller_two_requests_within_the_bound() -> None:
    events = _run_two(Settings(budget=600, max_exo=2))
    requests = [e["action"] for e in events if e["event"] == "request"]
    assert sorted(requests) == ["fixdoor(d1)", "fixdoor(d2)"]
    assert events[-1]["event"] == "goal"


def test_path_controller_bound_too_low_fails() -> None:
    events = _run_two(Settings(budget=600, max_exo=1))
    assert "request" not in [e["event"] for e in events]
    assert events[-1]["event"] == "failed" and "no plan from step 0" in events[-1]["reason"]


def test_path_controller_maintenance_with_the_bound() -> None:
    """domains/maintenance: one request at horizon 3 (3 mod 10 = 3); with max_exo=0 none."""
    assert run("world.lp")[-1] == {"event": "goal", "step": 3}
    facts = translate(DOMAIN, PROBLEM)
    events: list[dict] = []
    world = SimulatedWorld.from_file(facts, str(REPO / "domains/maintenance/world.lp"))
    make_controller(facts, world, Settings(budget=600, max_exo=0), events.append).run()
    assert events[-1]["event"] == "failed" and "request" not in [e["event"] for e in events]


# -- sensing as an exogenous action (domains/report: the smart home reports a door) --

REPORT = REPO / "domains/report"


@pytest.mark.parametrize("paths", [True, False])
def test_requested_report_is_sensing(paths: bool) -> None:
    """The chair cannot sense a door; it asks the smart home (a requestable exogenous
    action that observes), gets the result as a sensing result of that step, and
    drives through the open door (d2 in world.lp).  Both controllers: the path
    controller assumes a result, the tree controller branches on it."""
    facts = translate(str(REPORT / "domain.pddl"), str(REPORT / "problem.pddl"))
    assert "requestable(reportopen(d1))." in facts and "hasKP(reportopen(d1),open(d1))." in facts
    events: list[dict] = []
    world = SimulatedWorld.from_file(facts, str(REPORT / "world.lp"))
    make_controller(facts, world, Settings(budget=600, paths=paths), events.append).run()
    requests = [e for e in events if e["event"] == "request"]
    assert requests and requests[0]["step"] == 0
    door = requests[0]["action"][len("reportopen("):-1]
    result = "neg(open(d1))" if door == "d1" else "open(d2)"
    assert {"event": "sensed", "literal": result, "step": 0} in events
    drives = [(e["action"], e["step"]) for e in events
              if e["event"] == "exec" and e["action"].startswith("drive(")]
    assert drives == [("drive(d2,bedroom,office)", 1)]
    assert not any(e["event"] == "exec" and e["action"].startswith("drive(d1") for e in events)
    assert events[-1]["event"] == "goal" and events[-1]["step"] == 2


@pytest.mark.parametrize("paths", [True, False])
def test_refused_report_gives_no_result(paths: bool) -> None:
    """A report the smart home refuses brings no sensing result; the request leaves the
    narrative and is not sent again; the plan then asks about the other door, refused
    too, and with no other way to learn which door is open there is no plan: the run
    fails before driving through a door it does not know."""
    facts = translate(str(REPORT / "domain.pddl"), str(REPORT / "problem.pddl"))
    events: list[dict] = []
    world = SimulatedWorld.from_file(facts, str(REPORT / "world_refused.lp"))
    make_controller(facts, world, Settings(budget=600, paths=paths), events.append).run()
    kinds = [e["event"] for e in events]
    requested = [e["action"] for e in events if e["event"] == "request"]
    refused = [e["action"] for e in events if e["event"] == "refused"]
    assert sorted(requested) == sorted(refused) == ["reportopen(d1)", "reportopen(d2)"]
    assert "sensed" not in kinds
    assert not any(e["event"] == "exec" for e in events)
    assert events[-1]["event"] == "failed"


def test_requests_keep_the_ladder_of_lengths() -> None:
    """The bound on requests depends on the horizon itself (H mod exo_mod), so one
    solve at a longer length does not answer for the shorter ones: the schedule
    ``shortest`` is refused for a problem with requestable actions, and the path
    controller tries the lengths one by one there (``hinted``)."""
    from hapx.control.path_control import OnlineController
    from hapx.planning.paths import shortest_applies
    from hapx.planning.rolling import RollingPlanner

    facts = translate(DOMAIN, TWO)
    assert not shortest_applies(facts)
    with pytest.raises(ValueError, match="requestable"):
        RollingPlanner(facts, 2, {"past_window": 2}, shortest=True)
    assert RollingPlanner(facts, 2, {"past_window": 2}).shortest is False
    world = SimulatedWorld.from_file(facts, str(REPO / "domains/maintenance/world_two.lp"))
    assert OnlineController(facts, world, Settings(max_exo=2)).schedule == "hinted"
    assert shortest_applies(translate(str(REPO / "domains/baall/domain.pddl"),
                                      str(REPO / "domains/baall/problem.pddl")))
