"""A failed run says why, and says only what is proven: "the goal cannot become known"
when relaxed reachability reaches its fixpoint without the goal; otherwise the bound
that was hit and the option that lifts it."""

from __future__ import annotations

from pathlib import Path

from hapx.api import translate
from hapx.control.path_control import make_controller
from hapx.control.settings import Settings
from hapx.worlds.simulated import SimulatedWorld

ROOT = Path(__file__).resolve().parents[1]
BAALL = ROOT / "domains" / "baall"

#: The door can only be sensed, never opened: its goal can never become known true.
STUCK = """
(define (domain stuck)
  (:types door)
  (:predicates (open ?d - door))
  (:action senseOpen :parameters (?d - door) :observe (open ?d)))
"""
STUCK_PROBLEM = """
(define (problem stuck1) (:domain stuck)
  (:objects d1 - door)
  (:init (not (open d1)))
  (:goal weak (open d1)))
"""


def _reason(facts: str, world: str, **settings: int) -> str:
    ctl = make_controller(facts, SimulatedWorld(facts, world),
                          Settings(max_actions=1, budget=3600, **settings))
    final = ctl.run()
    assert final["event"] == "failed", final
    return final["reason"]


def test_a_horizon_bound_below_the_relaxed_bound_is_named_with_its_option() -> None:
    facts = translate(str(BAALL / "domain.pddl"), str(BAALL / "problem.pddl"))
    world = (BAALL / "world.lp").read_text()
    reason = _reason(facts, world, max_horizon=3)
    assert "at least 5 steps" in reason and "horizon bound 3" in reason
    assert "--max-horizon" in reason and "cannot become known" not in reason
    # a bound the relaxation allows but the search did not reach is not a proof either
    reason = _reason(facts, world, max_horizon=5)
    assert "up to horizon 5" in reason and "--max-horizon" in reason


def test_a_goal_that_cannot_become_known_is_said_so(tmp_path: Path) -> None:
    domain, problem = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    domain.write_text(STUCK)
    problem.write_text(STUCK_PROBLEM)
    facts = translate(str(domain), str(problem))
    reason = _reason(facts, "", max_horizon=20)
    assert "cannot become known" in reason and "fixpoint" in reason
    assert "--max-horizon" not in reason


def test_a_growing_horizon_reaches_the_goal_where_the_bound_stops_the_run() -> None:
    """Settings.grow_horizon (``hapx online`` without --max-horizon): a state whose
    relaxed bound lies beyond max_horizon is searched up to that bound and some more."""
    facts = translate(str(BAALL / "domain.pddl"), str(BAALL / "problem.pddl"))
    world = (BAALL / "world.lp").read_text()
    ctl = make_controller(facts, SimulatedWorld(facts, world),
                          Settings(max_actions=1, budget=3600, max_horizon=3, grow_horizon=True))
    assert ctl.run()["event"] == "goal"
    assert max(e["horizon"] - e["from"] for e in ctl.events if e["event"] == "plan") > 3
