"""Planning while acting (hapx/control/acting.py): the world executes a step in a worker
thread while the controller plans.  The tree controller extends the horizon and keeps
a stronger plan (the seed's extension); the path controller prepares the path for the
outcome its path does not assume.  The worlds here answer when the controller has
done its thinking (or has just begun it), so no test depends on how fast the
machine is."""

from __future__ import annotations

import json
import time
from pathlib import Path

from hapx.api import translate
from hapx.cli import main
from hapx.control.path_control import OnlineController
from hapx.control.tree_control import Controller, Settings
from hapx.worlds.simulated import SimulatedWorld
from hapx.worlds.world import Outcome

REPO = Path(__file__).resolve().parents[1]


def problem(name: str) -> tuple[str, SimulatedWorld]:
    d = REPO / "domains" / name
    facts = translate(str(d / "domain.pddl"), str(d / "problem.pddl"))
    return facts, SimulatedWorld.from_file(facts, str(d / "world.lp"))


class GatedWorld:
    """A simulated world whose steps take time: ``execute(t)`` answers once the
    controller's thinking record for step t says ``until`` (or after a minute)."""

    takes_time = True

    def __init__(self, inner: SimulatedWorld, until: str) -> None:
        self.inner, self.until = inner, until
        self.controller: Controller | OnlineController | None = None
        self.waited: list[bool] = []  # per step: the condition came (not the minute)

    def monitor(self, step: int) -> list[str]:
        return self.inner.monitor(step)

    def state(self, step: int) -> frozenset[str]:
        return self.inner.state(step)

    def execute(self, step: int, actions: list[str]) -> Outcome:
        end = time.monotonic() + 60
        came = False
        while time.monotonic() < end and not came:
            records = self.controller.thinking if self.controller else []
            record = records[-1] if records and records[-1]["step"] == step else None
            came = self._ready(record)
            if not came:
                time.sleep(0.005)
        self.waited.append(came)
        return self.inner.execute(step, actions)

    def _ready(self, record: dict | None) -> bool:
        if self.until == "now":  # a world that takes time but answers at once
            return True
        if record is None:
            return False
        if self.until == "started":  # answer as soon as the search is under way
            return bool(record.get("horizons")) or record.get("done", False)
        return record.get("found") is not None or record.get("done", False)


def run(controller_class, name: str, until: str | None, **settings) -> tuple[list[dict], object]:
    facts, inner = problem(name)
    world = GatedWorld(inner, until) if until else inner
    events: list[dict] = []
    ctl = controller_class(facts, world, Settings(budget=600, **settings), events.append)
    if until:
        world.controller = ctl
    ctl.run()
    return events, ctl


def plans(events: list[dict]) -> list[dict]:
    return [e for e in events if e["event"] == "plan"]


def test_tree_extension_finds_a_stronger_plan_while_acting() -> None:
    """twodoors, one action a step, d1 broken: the first plan (horizon 3) opens d1 and
    has strength 50; while doopen(d1) runs, a longer plan that tries d2 as well is
    found and kept, so the failure of d1 needs no re-plan."""
    events, ctl = run(Controller, "twodoors", "found", optimize=True, max_actions=1,
                      max_horizon=8)
    first, *later = plans(events)
    assert (first["horizon"], first["strength"]) == (3, 50) and "acting" not in first
    during = [p for p in later if p.get("acting") == 0]
    assert during, "no plan was found while the first action ran"
    assert during[0]["horizon"] > 3 and during[0]["strength"] > 50
    assert during[0]["from"] == 1
    assert ctl.thinking[0]["adopted"] and ctl.thinking[0]["found"] == during[0]["horizon"]
    assert {"event": "sensed", "literal": "neg(open(d1))", "step": 3} in events
    assert ctl.replan_ms == []  # the stronger plan covered the broken door
    assert events[-1] == {"event": "goal", "step": 5}


def test_tree_without_thinking_re_plans_on_the_broken_door() -> None:
    events, ctl = run(Controller, "twodoors", None, optimize=True, max_actions=1,
                      max_horizon=8)
    assert ctl.thinking == [] and all("acting" not in p for p in plans(events))
    assert len(ctl.replan_ms) == 1 and events[-1]["event"] == "goal"


def test_tree_sensing_that_needs_a_re_plan_interrupts_the_extension() -> None:
    """baall, the tree controller: the world answers as soon as the extension is under
    way; at step 1 the monitored door d1 is closed (broken), which needs a re-plan: the
    extension is cancelled and the run goes on to the goal by the office."""
    events, ctl = run(Controller, "baall", "started", paths=False, max_actions=1)
    step1 = next(r for r in ctl.thinking if r["step"] == 1)
    assert step1["interrupted"] and step1["replan"] and not step1["adopted"]
    assert all(r["interrupted"] or r["done"] for r in ctl.thinking)
    assert {"event": "sensed", "literal": "neg(open(d1))", "step": 1} in events
    assert events[-1] == {"event": "goal", "step": 13}


def without_times(events: list[dict]) -> list[dict]:
    return [{k: v for k, v in e.items() if k not in ("ms", "acting")} for e in events]


def test_path_controller_prepares_the_failed_assumptions() -> None:
    """baall, the path controller: while monopen(d1) runs (step 1), the path assumes
    the door open; the plan for the door closed is prepared and used at once when the
    world says so, as is the plan for d3 closed by Mary at step 7.  The run is the
    one without thinking, event for event (only ms and acting differ)."""
    events, ctl = run(OnlineController, "baall", "done", max_actions=1)
    gated = ctl.world.waited
    assert all(gated)
    adopted = [p for p in plans(events) if "acting" in p]
    assert [(p["acting"], p["from"], p["horizon"]) for p in adopted] == [(1, 2, 12), (7, 8, 13)]
    assert [r["step"] for r in ctl.thinking if r["adopted"]] == [1, 7]
    plain, plain_ctl = run(OnlineController, "baall", None, max_actions=1)
    assert plain_ctl.thinking == []
    assert without_times(events) == without_times(plain)


def test_path_controller_without_thinking_on_a_world_that_takes_time() -> None:
    events, ctl = run(OnlineController, "baall", "now", max_actions=1, think=False)
    assert ctl.thinking == [] and all("acting" not in p for p in plans(events))
    assert events[-1] == {"event": "goal", "step": 13}


def test_act_seconds_on_the_command_line(capsys) -> None:
    d = REPO / "domains" / "twodoors"
    args = ["online", str(d / "domain.pddl"), str(d / "problem.pddl"), "--world",
            str(d / "world.lp"), "--tree", "--concurrency", "1", "--json"]
    assert main([*args, "--act-seconds", "0.05"]) == 0
    events = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert events[-1] == {"event": "goal", "step": events[-1]["step"]}
    for e in plans(events):  # SPEC §3's plan event, with acting where found acting
        assert {"horizon", "strength", "ms"} <= set(e)
        assert isinstance(e.get("acting", 0), int)
    assert main([*args, "--act-seconds", "0.05", "--no-think"]) == 0
    assert all("acting" not in json.loads(line)
               for line in capsys.readouterr().out.splitlines())


def test_act_seconds_bad_input(capsys) -> None:
    d = REPO / "domains" / "twodoors"
    base = ["online", str(d / "domain.pddl"), str(d / "problem.pddl")]
    assert main([*base, "--world", str(d / "world.lp"), "--act-seconds", "-1"]) == 2
    assert "--act-seconds -1.0: expected seconds >= 0" in capsys.readouterr().err
    assert main([*base, "--world-cmd", "true", "--act-seconds", "1"]) == 2
    assert "--act-seconds needs a simulated --world" in capsys.readouterr().err


def test_simulated_world_takes_time() -> None:
    facts, world = problem("twodoors")
    assert not world.takes_time
    slow = SimulatedWorld.from_file(facts, str(REPO / "domains/twodoors/world.lp"),
                                    act_seconds=0.01)
    assert slow.takes_time
    assert slow.execute(0, ["doopen(d1)"]).took == {"doopen(d1)": 1}  # took unchanged
