"""Time online: the controller with time.lp (clingo-dl) in its multi-shot solver.

domains/commute: home -> hub by roll (10 s); hub -> office by the ramp (one step, 60 s)
or by the lift (three steps, 3-5 s each; planning takes the longest, 5 s); deadline:
at(office) within 100 s.  The worlds say how long actions really took (took/3).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st

from hapx.api import translate
from hapx.control.tree_control import Controller, Settings
from hapx.worlds.simulated import SimulatedWorld

REPO = Path(__file__).resolve().parents[1]
COMMUTE = REPO / "domains" / "commute"
FACTS = translate(str(COMMUTE / "domain.pddl"), str(COMMUTE / "problem.pddl"))
DEADLINE = 100
# the domain's graph with the durations the planner assumes (the longest)
EDGES = {
    "home": [("hub", 10)],
    "hub": [("office", 60), ("floor1", 5)],
    "floor1": [("floor2", 5)],
    "floor2": [("office", 5)],
    "office": [],
}


def run(world: str, **kw: object) -> tuple[dict, list[dict], Controller]:
    events: list[dict] = []
    ctl = Controller(
        FACTS,
        SimulatedWorld(FACTS, world),
        Settings(max_horizon=6, budget=120, **kw),
        on_event=events.append,
    )
    final = ctl.run()
    return final, events, ctl


def kinds(events: list[dict], kind: str) -> list[dict]:
    return [e for e in events if e["event"] == kind]


def test_on_time_the_plan_is_kept_and_starts_are_reported() -> None:
    final, events, ctl = run("true(at(home)).")
    assert ctl.timed
    assert final == {"event": "goal", "step": 2, "start": 70}
    assert [(e["action"], e["start"]) for e in kinds(events, "exec")] == [
        ("roll(home,hub)", 0),
        ("takeramp(hub,office)", 10),
    ]
    [plan] = kinds(events, "plan")
    assert plan["deadlines"] == [{"literal": "at(office)", "seconds": 100, "latest": 70}]
    assert not kinds(events, "took")  # everything took its nominal time


def test_a_slow_action_forces_a_replan_onto_the_faster_route() -> None:
    final, events, ctl = run("true(at(home)). took(roll(home,hub),0,50).")
    assert kinds(events, "took") == [{"event": "took", "step": 0, "seconds": 50, "planned": 10}]
    first, second = kinds(events, "plan")
    assert first["horizon"] == 2 and second["horizon"] == 4
    assert second["deadlines"][0]["latest"] == 65  # 50 s + 3 lift steps of (at most) 5 s
    assert [e["action"] for e in kinds(events, "exec")] == [
        "roll(home,hub)",
        "takelift(hub,floor1)",
        "takelift(floor1,floor2)",
        "takelift(floor2,office)",
    ]
    assert final == {"event": "goal", "step": 4, "start": 65}
    assert len(ctl.replan_ms) == 1


def test_quicker_than_planned_keeps_the_plan() -> None:
    final, events, ctl = run(
        "true(at(home)). took(roll(home,hub),0,2). took(takeramp(hub,office),1,30)."
    )
    assert len(kinds(events, "plan")) == 1 and not ctl.replan_ms
    assert final == {"event": "goal", "step": 2, "start": 32}


def test_unreachable_on_every_plan_fails_with_the_reason() -> None:
    final, events, _ = run("true(at(home)). took(roll(home,hub),0,90).")
    assert final["event"] == "failed"
    reason = final["reason"]
    assert reason.startswith("deadline unreachable on every plan up to horizon 6")
    assert "at(office) within 100 s" in reason and "clock 90 s at step 1" in reason


def test_a_deadline_passed_at_the_last_action_is_missed_not_reached() -> None:
    final, _, _ = run("true(at(home)). took(takeramp(hub,office),1,95).")
    assert final == {
        "event": "failed",
        "reason": "deadline missed: at(office) within 100 s; clock 105 s at step 2",
    }


def test_from_scratch_gives_the_same_run() -> None:
    world = "true(at(home)). took(roll(home,hub),0,50)."
    _, inc, _ = run(world)
    _, scratch, _ = run(world, from_scratch=True)
    strip = [{k: v for k, v in e.items() if k != "ms"} for e in inc]
    assert strip == [{k: v for k, v in e.items() if k != "ms"} for e in scratch]


def test_untimed_problems_run_without_time() -> None:
    door = REPO / "domains" / "door"
    facts = translate(str(door / "domain.pddl"), str(door / "problem.pddl"))
    events: list[dict] = []
    ctl = Controller(
        facts,
        SimulatedWorld(facts, ""),
        Settings(max_horizon=4),
        on_event=events.append,
    )
    final = ctl.run()
    assert not ctl.timed and final["event"] == "goal"
    assert all("start" not in e and "deadlines" not in e for e in events)


def test_cli_online_timed_text(tmp_path: Path) -> None:
    out = subprocess.run(
        [
            sys.executable,
            str(REPO / "tools" / "run.py"),
            "online",
            str(COMMUTE / "domain.pddl"),
            str(COMMUTE / "problem.pddl"),
            "--world",
            str(COMMUTE / "world_slow.lp"),
            "--max-horizon",
            "6",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert out.returncode == 0, out.stderr
    assert "step  0  took 50 s (planned 10 s)" in out.stdout
    assert "deadline at(office) within 100 s: by 65 s" in out.stdout
    assert "GOAL reached at t=65 s" in out.stdout


def fastest_rest(position: str) -> int:
    """The planner's (pessimistic) seconds from ``position`` to the office."""
    best = {position: 0}
    todo = [position]
    while todo:
        here = todo.pop()
        for there, seconds in EDGES[here]:
            if best[here] + seconds < best.get(there, 10**9):
                best[there] = best[here] + seconds
                todo.append(there)
    return best.get("office", 10**9)


@settings(max_examples=20, deadline=None, database=None)
@given(
    roll=st.integers(0, 120),
    ramp=st.integers(0, 120),
    lift=st.lists(st.integers(0, 12), min_size=3, max_size=3),
)
def test_random_real_durations(roll: int, ramp: int, lift: list[int]) -> None:
    """The goal is only claimed on time, on the real clock; a failure is a real one."""
    world = ["true(at(home)).", f"took(roll(home,hub),0,{roll})."]
    world += [f"took(takeramp(hub,office),1,{ramp})."]
    world += [
        f"took(takelift({a},{b}),{t},{s})."
        for t, (a, b), s in zip(
            (1, 2, 3),
            [("hub", "floor1"), ("floor1", "floor2"), ("floor2", "office")],
            lift,
            strict=True,
        )
    ]
    sim = SimulatedWorld(FACTS, " ".join(world))
    events: list[dict] = []
    ctl = Controller(FACTS, sim, Settings(max_horizon=5, budget=120), on_event=events.append)
    final = ctl.run()
    # the clock is the sum of what the world said each executed action took
    real = {0: roll, **{t: s for t, s in zip((1, 2, 3), lift, strict=True)}}
    execs = kinds(events, "exec")
    clock = 0
    for e in execs:
        assert e["start"] == clock
        clock += ramp if e["action"].startswith("takeramp") else real[e["step"]]
    if final["event"] == "goal":
        assert final["start"] == clock <= DEADLINE
        assert "at(office)" in sim.state(final["step"])
    else:
        reason = final["reason"]
        assert reason.startswith("deadline"), reason
        where = next(lit[3:-1] for lit in sim.state(len(execs)) if lit.startswith("at("))
        if reason.startswith("deadline missed"):
            assert clock > DEADLINE
        else:  # no route from where the robot is meets the deadline, even planned
            assert clock + fastest_rest(where) > DEADLINE, (clock, where)
