"""Strong plans by expansion (hapx.planning.expand): the tree is an h-approximation plan.

Every tree that ``plan_strong`` returns has passed the one-shot check (hapx_base.lp
with exactly its occurrences); here the possible-worlds reference judges it too:
knowledge sound at every node, every occurrence executable, every leaf's goal true
in every world of that leaf.
"""

from __future__ import annotations

import copy
import json
import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hapx.api import plan_facts, translate
from hapx.model.graph import tree_of_plan, unfold
from hapx.planning.expand import (
    ExpansionError,
    Subtree,
    _number,
    _pieces,
    assemble,
    check_split,
    check_tree,
    expand,
    plan_strong,
)
from tests.conftest import contingent_dir
from tests.door import DOOR
from tests.reference import Problem, check_plan, failure_message, postdictive
from tests.strategies import GenProblem, problems

ROOT = Path(__file__).resolve().parents[1]


def strong(facts: str) -> str:
    """The facts with every weak goal made strong."""
    return re.sub(r"^goal\(", "sGoal(", facts, flags=re.M)


def judge(facts: str, plan: dict) -> None:
    problem = Problem.from_facts(facts)
    report = check_plan(problem, plan)
    assert report.ok, failure_message(problem, plan, report, report.violations)
    assert plan["leaves"] and all(leaf["goal"] for leaf in plan["leaves"])


def blocks(name: str) -> str:
    """The facts of the shared benchmark ``name``."""
    d = contingent_dir() / name
    return translate(str(d / "domain.pddl"), str(d / "problem.pddl"))


# -- small cases ------------------------------------------------------------------


def test_door_without_a_strong_plan_is_reported_as_none() -> None:
    """The seed's door: a broken door never opens, so no strong plan exists; the
    failure branch learns the abnormality by postdiction and has no path."""
    found = expand(strong(DOOR), max_horizon=4, workers=1)
    assert found.status == "no-plan" and found.tree is None
    assert found.stats.paths >= 1 and found.stats.failed >= 1


SENSE_FIRST = """
fl(open(d1)). fl(open(d2)). fl(at(r)).
a(sense(d1)). a(go(d1)). a(go(d2)).
hasKP(sense(d1),open(d1)).
oneof(0,open(d1)). oneof(0,open(d2)).
hasPre(go(d1),open(d1)). hasPre(go(d2),open(d2)).
hasEP(go(d1),ep(go(d1),0)). hasEff(ep(go(d1),0),at(r)).
hasEP(go(d2),ep(go(d2),0)). hasEff(ep(go(d2),0),at(r)).
init(neg(at(r))).
sGoal(at(r)).
"""


def test_a_sensing_splits_the_tree_and_both_leaves_reach_the_goal() -> None:
    """Sense which of two doors is open, go through it: two leaves, each the goal; the
    branch ids are hapx_base.lp's (the check compares them), the reference agrees."""
    plan = plan_strong(SENSE_FIRST, max_horizon=4, workers=1)
    assert plan["status"] == "plan" and plan["horizon"] == 2
    assert [(b["step"], b["parent"], b["child"]) for b in plan["branches"]] == [(0, 0, 1)]
    assert plan["branches"][0]["literal"] == "neg(open(d1))"
    acts = {(o["action"], o["step"], o["branch"]) for o in plan["occurrences"]}
    assert acts == {("sense(d1)", 0, 0), ("go(d1)", 1, 0), ("go(d2)", 1, 1)}
    judge(SENSE_FIRST, plan)


def test_a_fixed_horizon_keeps_the_leaves_idle_after_the_goal() -> None:
    plan = plan_strong(SENSE_FIRST, horizon=4, workers=1)
    assert plan["status"] == "plan" and plan["horizon"] == 4
    assert max(o["step"] for o in plan["occurrences"]) == 1
    judge(SENSE_FIRST, plan)


def test_a_tree_that_fails_the_check_is_an_error() -> None:
    found = expand(SENSE_FIRST, max_horizon=4, workers=1)
    assert found.tree is not None
    occ, splits = assemble(found.tree)
    check_tree(SENSE_FIRST, occ, splits, 2, found.window)  # the tree itself passes
    with pytest.raises(ExpansionError, match="no model"):
        check_tree(SENSE_FIRST, [o for o in occ if o[2] != 1], splits, 2, found.window)
    with pytest.raises(ExpansionError, match="no model"):  # one step short of the goal
        check_tree(SENSE_FIRST, occ, splits, 1, found.window)


# -- the check in pieces --------------------------------------------------------------


def leaf_paths(tree: Subtree) -> list[Subtree]:
    """The subtrees of the tree, each once (a memo may share one between nodes)."""
    out, todo = [], [tree]
    while todo:
        node = todo.pop()
        if all(node is not o for o in out):
            out.append(node)
            todo += node.children.values()
    return out


def test_the_pieces_cover_every_leaf_once() -> None:
    found = expand(TWO_ROOMS, max_horizon=6, workers=1)
    assert found.tree is not None and found.tree.leaves == 4
    h = found.tree.depth
    whole = _number(found.tree, h)
    assert (whole.occ, whole.splits) == assemble(found.tree)
    leaves = sorted(s for (t, _), s in whole.sigs.items() if t == h)
    for most, count in ((1, 4), (2, 2), (3, 2), (4, 1)):
        cuts = _pieces(found.tree, h, most)
        assert len(cuts) == count
        got = sorted(s for cut in cuts for s in leaves if s[: len(cut)] == cut)
        assert got == leaves  # every leaf in exactly one piece
        for cut in cuts:
            piece = _number(found.tree, h, cut)
            # a cut node: its kept result sensed, the other branch invalid after it
            assert len(piece.narrative) == 2 * len(cut)
            assert sum(1 for (t, _) in piece.sigs if t == h) <= most


def test_the_check_in_pieces_fails_where_the_whole_check_fails() -> None:
    """An occurrence taken out of the tree, a sensing of the root's path (in every
    piece) or an action of one leaf's path (in one piece of four): the whole check
    and the pieces both fail."""
    found = expand(TWO_ROOMS, max_horizon=6, workers=1)
    assert found.tree is not None
    h, w = found.tree.depth, found.window
    plan = check_split(TWO_ROOMS, found.tree, h, w, leaves_per_piece=1, workers=2)
    occ, splits = assemble(found.tree)
    assert plan == check_tree(TWO_ROOMS, occ, splits, h, w)
    nodes = leaf_paths(found.tree)
    broken = sensings = 0
    for index, node in enumerate(nodes):
        for t, acts in node.path.actions.items():
            if not acts:
                continue
            # a sensing taken out: the check does not split there (a sensing of the
            # prefix that every piece shares); any other action: no model
            tree = copy.deepcopy(found.tree)
            target = leaf_paths(tree)[index]
            target.path.actions[t] = acts[1:]
            occ2, splits2 = assemble(tree)
            with pytest.raises(ExpansionError):
                check_tree(TWO_ROOMS, occ2, splits2, h, w)
            why = None if t in node.path.assumed else "no model"
            with pytest.raises(ExpansionError, match=why):
                check_split(TWO_ROOMS, tree, h, w, leaves_per_piece=1, workers=1)
            broken += 1
            sensings += t in node.path.assumed
    assert broken >= 5 and sensings >= 2
    # a sensing kept but its split taken out of the tree: the check splits there, with
    # one branch id fewer than it needs (no model), or elsewhere than the tree
    for index, node in enumerate(nodes):
        for t in list(node.path.assumed):
            tree = copy.deepcopy(found.tree)
            target = leaf_paths(tree)[index]
            del target.path.assumed[t], target.children[t]
            occ2, splits2 = assemble(tree)
            with pytest.raises(ExpansionError):
                check_tree(TWO_ROOMS, occ2, splits2, h, w)
            with pytest.raises(ExpansionError):
                check_split(TWO_ROOMS, tree, h, w, leaves_per_piece=1, workers=1)


def test_the_check_in_pieces_of_a_benchmark_is_the_whole_check() -> None:
    """medpks010 (11 leaves): pieces of 1, 2 and 8 leaves, in the pool and here, all
    give the whole check's plan."""
    facts = blocks("medpks010")
    found = expand(facts, max_horizon=14, workers=1)
    assert found.tree is not None and found.tree.leaves >= 8
    h, w = found.tree.depth, found.window
    occ, splits = assemble(found.tree)
    whole = check_tree(facts, occ, splits, h, w)
    for most, workers in ((1, 2), (2, 1), (8, 2)):
        assert check_split(facts, found.tree, h, w, leaves_per_piece=most,
                           workers=workers) == whole


# -- benchmarks small enough for the reference --------------------------------------


def test_blocks2_strong_plan_by_expansion_is_sound() -> None:
    facts = blocks("blocks2")
    plan = plan_strong(facts, max_horizon=8, workers=1)
    assert plan["status"] == "plan" and len(plan["leaves"]) >= 2
    judge(facts, plan)


TWO_ROOMS = """
fl(open(d1)). fl(open(d2)). fl(open(e1)). fl(open(e2)). fl(in(r)). fl(in(s)).
a(sense(d1)). a(sense(e1)). a(go(d1)). a(go(d2)). a(go(e1)). a(go(e2)).
hasKP(sense(d1),open(d1)). hasKP(sense(e1),open(e1)).
oneof(0,open(d1)). oneof(0,open(d2)). oneof(1,open(e1)). oneof(1,open(e2)).
hasPre(go(D),open(D)) :- a(go(D)).
hasEP(go(D),ep(go(D),0)) :- a(go(D)).
hasEff(ep(go(d1),0),in(r)). hasEff(ep(go(d2),0),in(r)).
hasEff(ep(go(e1),0),in(s)). hasEff(ep(go(e2),0),in(s)).
init(neg(in(r))). init(neg(in(s))).
sGoal(in(r)). sGoal(in(s)).
"""


def test_parallel_expansion_builds_the_same_tree() -> None:
    """Two independent doors to sense: the root's path has two open outcomes, so the
    pool is used; a node's path depends on its state only, so the tree is the one the
    sequential expansion builds, and the reference judges it sound."""
    alone = expand(TWO_ROOMS, max_horizon=6, workers=1)
    pooled = expand(TWO_ROOMS, max_horizon=6, workers=2)
    assert alone.tree is not None and pooled.tree is not None
    assert pooled.stats.parallel and not alone.stats.parallel
    assert assemble(pooled.tree) == assemble(alone.tree)
    assert alone.tree.leaves == 4
    judge(TWO_ROOMS, plan_strong(TWO_ROOMS, max_horizon=6, workers=2))


def test_cli_plan_json_and_dot_by_expansion(tmp_path: Path, capsys, contingent: Path) -> None:
    from hapx.cli import main

    d = contingent / "blocks2"
    dot = tmp_path / "tree.dot"
    code = main(["plan", str(d / "domain.pddl"), str(d / "problem.pddl"), "--json", "-q",
                 "--dot", str(dot)])
    plan = json.loads(capsys.readouterr().out)
    assert code == 0 and plan["status"] == "plan"
    assert {"horizon", "occurrences", "branches", "leaves", "knowledge"} <= set(plan)
    assert "digraph" in dot.read_text()
    code = main(["plan", str(d / "domain.pddl"), str(d / "problem.pddl"), "-q", "--one-shot",
                 "--json"])
    one_shot = json.loads(capsys.readouterr().out)
    assert code == 0 and one_shot["status"] == "plan"
    assert plan["horizon"] >= one_shot["horizon"]  # iterative deepening: the shortest


def test_optimize_uses_one_shot_only_when_small() -> None:
    said: list[str] = []
    facts = blocks("blocks2")
    plan = plan_facts(facts, optimize=True, max_horizon=6, progress=said.append)
    assert plan["status"] == "plan" and not any("--optimize" in s for s in said)
    doors = blocks("doors5")
    plan = plan_facts(doors, optimize=True, max_horizon=3, progress=said.append)
    assert any("too many for the one-shot optimiser" in s for s in said)
    assert plan["status"] == "no-plan"  # 25 leaves need far more than 3 steps


# -- property: random problems, expanded and judged -----------------------------------


def expand_and_judge(gp: GenProblem, stats: dict) -> None:
    facts = strong(gp.facts)
    stats["problems"] += 1
    plan = plan_strong(facts, max_horizon=3, workers=1)
    if plan["status"] != "plan":
        assert plan["status"] == "no-plan"
        return
    stats["plans"] += 1
    stats["split"] += bool(plan["branches"])
    judge(facts, plan)
    # the check as the issue states it (all facts, the choice rule free, the occurrences
    # constrained to the tree's) has the same single model as the committed one
    found = expand(facts, max_horizon=3, workers=1)
    assert found.tree is not None
    occ, splits = assemble(found.tree)
    literal = check_tree(facts, occ, splits, plan["horizon"], found.window, literal=True)
    assert unfold(plan["graph"], 0) == tree_of_plan(plan)
    plan = {k: v for k, v in plan.items() if k != "graph"}  # the checks print no graph
    assert literal == plan
    stats["literal"] += 1
    # and the check in pieces of one leaf each has the same model, mapped to the tree
    pieces = check_split(facts, found.tree, plan["horizon"], found.window,
                         leaves_per_piece=1, workers=1)
    assert pieces == plan


def test_expanded_trees_are_sound_and_not_vacuous() -> None:
    """Random problems (tests/strategies.py, goals made strong), expanded and judged by
    the reference; plans with splits must be among them."""
    stats = {"problems": 0, "plans": 0, "split": 0, "literal": 0}

    @settings(
        max_examples=60,
        deadline=None,
        database=None,
        derandomize=True,
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
    )
    @given(problems())
    def run(gp: GenProblem) -> None:
        expand_and_judge(gp, stats)

    run()
    print(f"\nexpansion sample: {stats}")
    assert stats["problems"] >= 60
    assert stats["plans"] >= 15, stats
    assert stats["split"] >= 3, stats
    assert stats["literal"] == stats["plans"]


@st.composite
def door_rows(draw) -> str:
    """Doors of which exactly one is open (a oneof), some sensed directly, some only
    by trying them (pushing a door opens it unless it is locked, a sensor tells
    whether the robot got through: postdiction); the goal, strong: through."""
    n = draw(st.integers(2, 3))
    doors = [f"d{i}" for i in range(n)]
    facts = {"fl(in(r)).", "init(neg(in(r))).", "sGoal(in(r)).", "a(look).",
             "hasKP(look,in(r))."}
    for d in doors:
        facts |= {f"fl(open({d})).", f"oneof(0,open({d})).", f"a(go({d})).",
                  f"hasEP(go({d}),ep(go({d}),0)).", f"hasEff(ep(go({d}),0),in(r))."}
        known_first = draw(st.booleans())
        if known_first:  # the robot may go only where it knows the door open
            facts.add(f"hasPre(go({d}),open({d})).")
        else:  # it may try; it gets through if the door is open
            facts.add(f"hasCond(ep(go({d}),0),open({d})).")
        if known_first or draw(st.booleans()):  # a door it must know has a sensor
            facts |= {f"a(sense({d})).", f"hasKP(sense({d}),open({d}))."}
    return "\n".join(sorted(facts)) + "\n"


def test_door_rows_expand_to_sound_branching_trees() -> None:
    """Every door row has a strong plan (try or sense each door in turn): expansion
    finds one, with splits and knowledge about the past learnt later (postdiction and
    backward inertia, tests.reference.postdictive), and the reference judges it sound."""
    stats = {"plans": 0, "split": 0, "postdiction": 0}

    @settings(max_examples=25, deadline=None, database=None, derandomize=True)
    @given(door_rows())
    def run(facts: str) -> None:
        plan = plan_strong(facts, max_horizon=8, workers=1)
        assert plan["status"] == "plan", facts
        judge(facts, plan)
        found = expand(facts, max_horizon=8, workers=1)
        assert found.tree is not None
        occ, splits = assemble(found.tree)
        whole = check_tree(facts, occ, splits, plan["horizon"], found.window)
        assert unfold(plan["graph"], 0) == tree_of_plan(plan)
        plan = {k: v for k, v in plan.items() if k != "graph"}  # the checks print no graph
        assert whole == plan == check_split(facts, found.tree, plan["horizon"],
                                            found.window, leaves_per_piece=1, workers=1)
        stats["plans"] += 1
        stats["split"] += bool(plan["branches"])
        stats["postdiction"] += bool(postdictive(plan))

    run()
    print(f"\ndoor rows: {stats}")
    assert stats["plans"] == 25 and stats["split"] >= 20, stats
    assert stats["postdiction"] >= 20, stats
