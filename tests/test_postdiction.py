"""One definition of "postdicted" (hapx.model.postdiction) for the path controller,
the tree controller and the plan pictures: on the seed's case study the three agree,
and the definition itself on small knowledge sets."""

from __future__ import annotations

import pytest

from hapx.api import translate
from hapx.control.path_control import make_controller
from hapx.control.settings import Settings
from hapx.model.postdiction import Postdictions, postdicted_in
from hapx.render import plan_tree_text
from hapx.solver.solve import facts_of
from hapx.worlds.simulated import SimulatedWorld

DOMAIN = "domains/baall/domain.pddl"
PROBLEM = "domains/baall/problem.pddl"
WORLD = "domains/baall/world.lp"


def test_knowledge_about_the_past_gained_later_is_postdicted_once() -> None:
    seen = Postdictions({"ab"})
    seen.initially([("neg(ab)", 0), ("f", 0)])
    assert seen.learnt([("neg(ab)", 0), ("neg(ab)", 1)], 1) == []  # known from the start
    seen = Postdictions({"ab"})
    seen.initially([("f", 0)])
    assert seen.learnt([("ab", 1)], 1) == []  # about the present: observed, not postdicted
    assert seen.learnt([("ab", 2), ("ab", 0), ("ab", 1), ("f", 0)], 2) == [("ab", 0)]
    assert seen.learnt([("ab", 0), ("ab", 3)], 3) == []  # once


def test_a_branch_has_its_parents_nodes_up_to_the_split() -> None:
    plan = {
        "branches": [{"step": 1, "parent": 0, "child": 1, "literal": "neg(o)"}],
        "knowledge": [
            {"literal": "ab", "step": 0, "at": 1, "branch": 0},  # parent's node, on the way
            {"literal": "ab", "step": 0, "at": 1, "branch": 1},  # not a node of branch 1
            {"literal": "neg(ab)", "step": 1, "at": 2, "branch": 1},
            {"literal": "neg(ab)", "step": 0, "at": 2, "branch": 0},  # another branch's
        ],
    }
    assert postdicted_in(plan, 1, {"ab"}) == [("ab", 0, 1), ("neg(ab)", 1, 2)]
    assert postdicted_in(plan, 0, {"ab"}) == [("ab", 0, 1), ("neg(ab)", 0, 2)]


@pytest.fixture(scope="module")
def runs() -> dict[bool, object]:
    facts = translate(DOMAIN, PROBLEM)
    done = {}
    for paths in (True, False):
        settings = Settings(max_actions=1, budget=3600, paths=paths)
        ctl = make_controller(facts, SimulatedWorld.from_file(facts, WORLD), settings)
        assert ctl.run()["event"] == "goal"
        done[paths] = ctl
    return done


def _postdicted(events: list[dict]) -> list[tuple[str, int]]:
    return [(e["literal"], e["step"]) for e in events if e["event"] == "postdicted"]


def test_the_controllers_and_the_pictures_agree_on_the_case_study(runs) -> None:
    path, tree = runs[True], runs[False]
    assert type(path).__name__ != type(tree).__name__  # both strategies ran
    # d1's opener was broken; that the others were not is learnt as each door opens
    assert _postdicted(path.events) == _postdicted(tree.events) == [
        ("ab_doopen(d1)", 0), ("neg(ab_doopen(d2))", 0), ("neg(ab_doopen(d3))", 0),
        ("neg(ab_doopen(d4))", 0)]
    # the tree controller's last plan holds the lived branch's knowledge over the run:
    # the pictures' reading of it (the same definition) finds what the events said
    abnormal = facts_of(translate(DOMAIN, PROBLEM)).strings("abnormal")
    _, branch = tree.path[-1]
    found = postdicted_in(tree.model.plan, branch, abnormal)
    assert [(lit, step) for lit, step, _ in found] == _postdicted(tree.events)
    assert "postdicted: ab_doopen(d1)@0" in plan_tree_text(tree.model.plan, abnormal)
