"""Plan graphs (SPEC §6 ``graph``, hapx.model.graph): equal sub-plans stored once.

The graph of a plan unfolds to exactly the plan's tree, is well-formed, and every
world of the possible-worlds judge (tests/graph_worlds.py, node by node, the graph
never unfolded) walks it to a goal node; ``plan --json`` keeps the tree keys beside it.
"""

from __future__ import annotations

import copy
import functools
import json

from hapx.api import plan_facts, translate
from hapx.model.graph import UNFOLD_LIMIT, tree_of_plan, unfold
from hapx.planning.expand import plan_strong
from tests.conftest import contingent_dir
from tests.graph_worlds import judge_graph, malformed


def facts_of(name: str) -> str:
    d = contingent_dir() / name
    return translate(str(d / "domain.pddl"), str(d / "problem.pddl"))


@functools.lru_cache(maxsize=2)
def expanded(name: str) -> tuple[str, dict]:
    """The shared benchmark's facts and its strong plan by expansion (once per run)."""
    facts = facts_of(name)
    return facts, plan_strong(facts, max_horizon=40, workers=1)


def test_doors5_graph_is_smaller_and_unfolds_to_the_tree() -> None:
    facts, plan = expanded("doors5")
    assert plan["status"] == "plan"
    graph = plan["graph"]
    actions = sum(1 for n in graph["nodes"] if n["action"] is not None)
    assert actions < plan["actions"], (actions, plan["actions"])
    assert graph["size"] == len(graph["nodes"]) == actions + len(graph["goal"])
    assert graph["unfolded"] == plan["actions"] <= UNFOLD_LIMIT
    assert unfold(graph, 0) == tree_of_plan(plan)


def test_graphs_are_well_formed() -> None:
    """The expansion's graph, a one-shot plan's and a weak one-shot plan's (with a leaf
    that misses the goal: a terminal node not in ``goal``)."""
    cases = {"expansion doors5": expanded("doors5")[1],
             "one-shot blocks2": plan_facts(facts_of("blocks2"), one_shot=True,
                                            max_horizon=8)}
    weak = plan_facts(facts_of("blocks2"), weak=True, max_horizon=8)
    cases["weak blocks2"] = weak
    splits = 0
    for name, plan in cases.items():
        assert plan["status"] == "plan", name
        assert malformed(plan["graph"]) == [], name
        assert unfold(plan["graph"], 0) == tree_of_plan(plan), name
        splits += sum(1 for e in plan["graph"]["edges"] if e["literal"] is not None) // 2
    assert splits >= 3


def test_malformed_finds_what_is_wrong() -> None:
    """The shape check is not vacuous: a dangling edge, a cycle and a lost result."""
    graph = expanded("doors5")[1]["graph"]
    dangling = copy.deepcopy(graph)
    dangling["edges"][0]["to"] = len(graph["nodes"]) + 5
    cyclic = copy.deepcopy(graph)
    null = next(e for e in cyclic["edges"] if e["literal"] is None and e["from"] > 0)
    null["to"] = 0
    lost = copy.deepcopy(graph)
    sensing = next(e for e in lost["edges"] if e["literal"] is not None)
    lost["edges"].remove(sensing)
    found = {name: malformed(g) for name, g in
             {"dangling": dangling, "cyclic": cyclic, "lost": lost}.items()}
    assert all(found.values()), found


def test_every_world_walks_the_doors5_graph_to_the_goal() -> None:
    """The possible-worlds judge, node by node: each node against the worlds that reach
    it; every world ends at the goal node, every action node is reached by some world."""
    facts, plan = expanded("doors5")
    graph = plan["graph"]
    report = judge_graph(facts, graph)
    assert report.ok, report.violations[:5]
    assert report.worlds > 1 and report.at_goal == report.worlds
    actions = {n["id"] for n in graph["nodes"] if n["action"] is not None}
    assert actions <= set(report.reached)
    merged = sum(1 for n in actions
                 if sum(1 for e in graph["edges"] if e["to"] == n) > 1)
    assert merged >= 1  # nodes that several edges reach: a graph, not a tree


def test_the_judge_rejects_a_wrong_sensing_result() -> None:
    """Swapping the results of a sensing sends worlds down the wrong sub-plan."""
    facts, plan = expanded("doors5")
    graph = copy.deepcopy(plan["graph"])
    a, b = [e for e in graph["edges"] if e["literal"] is not None][:2]
    a["to"], b["to"] = b["to"], a["to"]
    assert not judge_graph(facts, graph).ok


def test_plan_json_keeps_the_tree_keys_for_small_plans(capsys) -> None:
    from hapx.cli import main

    d = contingent_dir() / "blocks2"
    for extra in ([], ["--one-shot"]):
        code = main(["plan", str(d / "domain.pddl"), str(d / "problem.pddl"), "--json", "-q",
                     *extra])
        plan = json.loads(capsys.readouterr().out)
        assert code == 0 and plan["status"] == "plan", extra
        assert {"occurrences", "branches", "leaves", "knowledge", "graph"} <= set(plan)
        assert unfold(plan["graph"], 0) == tree_of_plan(plan)


def test_the_graph_check_judges_each_node_once_and_rejects_wrong_trees() -> None:
    """hapx.planning.expand.check_graph, the check that never unfolds: doors5's and
    medpks010's expanded trees pass it (as they pass the piece check), each subtree
    checked once; a path without its last action, and a sensing whose subtree was
    planned from another outcome's state (a wrong memo reuse), fail it."""
    from dataclasses import replace

    import pytest

    from hapx.planning.expand import ExpansionError, Subtree, check_graph, expand

    rejected = reads_hits = 0
    for name in ("doors5", "medpks010"):
        facts = facts_of(name)
        found = expand(facts, max_horizon=40, workers=1)
        tree = found.tree
        assert tree is not None, name
        distinct, todo = set(), [tree]
        while todo:
            st = todo.pop()
            if id(st) not in distinct:
                distinct.add(id(st))
                todo += st.children.values()
        assert check_graph(facts, tree, found.window, workers=1) == len(distinct) > 1, name
        # doors5 reuses a subtree planned from a state that differs in what the
        # subtree never reads (Relevance): the check above judged that reuse too
        reads_hits += found.stats.reads_hits
        path = tree.path
        last = max(t for t in path.actions if path.actions[t])
        cut = Subtree(tree.state, replace(path, actions={**path.actions, last: []}),
                      tree.children)
        with pytest.raises(ExpansionError, match="not known possible"):
            check_graph(facts, cut, found.window, workers=1)
        rejected += 1
        # the first open outcome's subtree put where a later one's is (or a grandchild's)
        first, *rest = sorted(tree.children)
        other = (tree.children[rest[0]] if rest
                 else next(iter(tree.children[first].children.values())))
        wrong = Subtree(tree.state, path, {**tree.children, first: other})
        with pytest.raises(ExpansionError, match="not the state its subtree was planned"):
            check_graph(facts, wrong, found.window, workers=1)
        rejected += 1
    assert rejected == 4
    assert reads_hits >= 1
