"""Plan quality (seed rules (9)-(11)): the m-value is reported without --optimize,
the same figure quality.lp computes, and @2 decides between plans equal above it
(domains/kitchen: a :maintain goal)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from hapx.api import plan_facts, translate
from hapx.control.path_control import make_controller
from hapx.control.tree_control import Settings
from hapx.planning.paths import PathPlan
from hapx.worlds.simulated import SimulatedWorld

REPO = Path(__file__).resolve().parents[1]
KITCHEN = [str(REPO / "domains/kitchen/domain.pddl"), str(REPO / "domains/kitchen/problem.pddl")]
DOOR = [str(REPO / "domains/door/domain.pddl"), str(REPO / "domains/door/problem.pddl")]
THROUGH_KITCHEN = ":- not occ(drive(bedroom,kitchen),0,0)."


def test_kitchen_has_a_maintenance_goal() -> None:
    assert "mGoal(neg(at(kitchen)))." in translate(*KITCHEN)


def test_m_value_without_optimize_is_the_real_one() -> None:
    # the route @2 rejects: neg(at(kitchen)) known at nodes 0 and 2 of 0..2
    kitchen = plan_facts(translate(*KITCHEN) + THROUGH_KITCHEN, horizon=2)
    assert kitchen["occurrences"][0]["action"] == "drive(bedroom,kitchen)"
    assert kitchen["m_value"] == 66
    # the same figure as quality.lp's mVal/2
    measured = plan_facts(translate(*KITCHEN) + THROUGH_KITCHEN, horizon=2, optimize=True)
    assert measured["m_value"] == 66


def test_m_value_at_2_chooses_the_route_out_of_the_kitchen() -> None:
    best = plan_facts(translate(*KITCHEN), max_horizon=4, optimize=True)
    assert best["horizon"] == 2 and best["strength"] == 100 and best["actions"] == 2
    assert [o["action"] for o in best["occurrences"]] == [
        "drive(bedroom,livingroom)",
        "drive(livingroom,bathroom)",
    ]
    assert best["m_value"] == 100


def test_m_value_counts_knowledge_at_the_nodes_own_step() -> None:
    # door: mGoal(open(d1)) known at (2,0) only, of 4 nodes (quality.toml, first case)
    facts = translate(*DOOR) + "mGoal(open(d1))."
    for optimize in (False, True):
        assert plan_facts(facts, horizon=2, optimize=optimize)["m_value"] == 25


def test_cli_plan_json_reports_the_m_value() -> None:
    proc = subprocess.run(
        [sys.executable, "tools/run.py", "plan", *KITCHEN, "--json", "--optimize"],
        cwd=REPO, capture_output=True, text=True, timeout=60,
    )
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["m_value"] == 100


def test_path_m_value() -> None:
    path = PathPlan(
        start=3, horizon=5, goal_at=5, actions={}, assumed={},
        projected={3: frozenset({("a", 3)}), 4: frozenset({("a", 3), ("b", 4)}),
                   5: frozenset({("a", 5), ("b", 5)})},
    )
    # nodes 3, 4, 5; a about the present at 3 and 5, b at 4 and 5: 4 of 3 nodes
    assert path.m_value(["a", "b"]) == 133
    assert path.m_value(["a"]) == 66
    assert path.m_value([]) == 0


def test_online_plan_events_carry_the_m_value() -> None:
    """Both controllers take the route that keeps Paul out of the kitchen (m-value 100):
    the tree controller optimising quality.lp, the path controller among its shortest
    paths (encodings/goalstep.lp, level 0); through the kitchen it is as short."""
    facts = translate(*KITCHEN)
    for settings in (Settings(), Settings(optimize=True)):
        world = SimulatedWorld.from_file(facts, str(REPO / "domains/kitchen/world.lp"))
        events: list[dict] = []
        final = make_controller(facts, world, settings, on_event=events.append).run()
        assert final["event"] == "goal", events
        plans = [e for e in events if e["event"] == "plan"]
        assert plans and all(e["m_value"] == 100 for e in plans), plans
