"""Plans as graphs (SPEC §6 ``graph``): equal sub-plans stored once.

A plan tree (SPEC §3) writes every sub-plan out again wherever it is needed; its
graph has one node per *distinct* action occurrence: two occurrences are one node
when the action and everything after it (the actions, the sensing results and where
they lead, the steps between) are the same, wherever in the tree, at whatever step
they lie.  The graph is built bottom-up by hash-consing (``GraphBuilder.node``: a node
is its action and its out-edges, so equal sub-plans get equal keys), which merges
every equal sub-plan, and it is built without unfolding the tree: ``graph_of_tree``
reads a plan tree (``hapx.model.plan.plan_tree``, the one-shot planners' plans),
hapx.planning.expand builds it from its tree of paths, whose shared sub-trees
(the memo of knowledge states) it visits once.

The graph (``PlanGraph``):

* node 0 is the root; a node of an action has out-edges to what comes next: one
  with ``literal`` null, or, at a sensing that splits the plan, one per result
  (the literal the result makes known); ``steps`` is how many steps later the
  next node is (0: a concurrent action at the same step; the sensing action is the
  last of its step);
* a *terminal* node (``action`` null) ends a path: ``goal`` lists the terminal nodes
  at which the goal is known (the graph has one such node: all are equal); a weak
  plan's leaf without the goal is another terminal node, not in ``goal``.  The edge
  to a terminal node has ``steps`` 1: the path ends after its last action (a plan
  tree's leaf lies at the horizon, idle after that action: ``unfold`` has no
  occurrence there either);
* a node's ``step`` is the earliest step at which a path reaches it;
* ``size`` = the nodes (action and terminal nodes): the plan's size as CPOR counts
  it; ``unfolded`` = the action occurrences of the tree the graph unfolds to.

``unfold`` gives the tree back (occurrences and splits with hapx_base.lp's branch
ids, leaves): a graph built from a tree unfolds to exactly that tree.  A tree with
more than ``UNFOLD_LIMIT`` occurrences is not unfolded (``fits``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from hapx.model.events import GraphEdge, GraphNode, PlanGraph
from hapx.model.literal import fluent_of

#: A plan whose tree has at most this many action occurrences keeps its tree keys
#: (SPEC §3) beside the graph and is checked path by path; a larger one is a graph only.
UNFOLD_LIMIT = 5000

#: The key of a node: its action (None: terminal) and its out-edges (literal, node,
#: steps), or for a terminal node whether the goal is known there.
_Key = tuple[Any, ...]


class GraphBuilder:
    """Nodes made once per key: ``node`` returns the id of an equal node when there is one."""

    def __init__(self) -> None:
        self.ids: dict[_Key, int] = {}
        self.keys: list[_Key] = []
        self.steps: list[int] = []

    def _intern(self, key: _Key, step: int) -> int:
        found = self.ids.get(key)
        if found is None:
            found = self.ids[key] = len(self.keys)
            self.keys.append(key)
            self.steps.append(step)
        elif step < self.steps[found]:
            self.steps[found] = step
        return found

    def node(self, action: str, step: int, out: Sequence[tuple[str | None, int, int]]) -> int:
        """The node of ``action`` at ``step`` followed by ``out``: (literal, node, steps)."""
        return self._intern((action, tuple(out)), step)

    def terminal(self, goal: bool, step: int) -> int:
        return self._intern((None, goal), step)

    def chain(self, actions: Sequence[str], step: int,
              out: Sequence[tuple[str | None, int, int]]) -> int:
        """The nodes of the actions of one step (the last one followed by ``out``, each
        other by the next one at the same step); ``actions`` not empty."""
        nxt = self.node(actions[-1], step, out)
        for action in reversed(actions[:-1]):
            nxt = self.node(action, step, [(None, nxt, 0)])
        return nxt

    def graph(self, root: int) -> PlanGraph:
        """The graph of the nodes reachable from ``root``, numbered breadth-first (the
        root is 0; the out-edges of a node in the order given)."""
        order = [root]
        number = {root: 0}
        for old in order:
            key = self.keys[old]
            if key[0] is None:
                continue
            for _, to, _ in key[1]:
                if to not in number:
                    number[to] = len(order)
                    order.append(to)
        nodes, edges, goal = [], [], []
        below: dict[int, int] = {}  # old id -> action occurrences of its unfolding
        for old in sorted(order):  # children before parents (ids are made bottom-up)
            key = self.keys[old]
            below[old] = 0 if key[0] is None else 1 + sum(below[to] for _, to, _ in key[1])
        for old in order:
            key, new = self.keys[old], number[old]
            nodes.append(GraphNode(new, key[0], self.steps[old]))
            if key[0] is None:
                if key[1]:
                    goal.append(new)
                continue
            edges += [GraphEdge(new, number[to], lit, steps) for lit, to, steps in key[1]]
        return PlanGraph(nodes, edges, goal, len(nodes), below[root])


def sensing_last(actions: Sequence[str], fluent: str | None,
                 sensors: Mapping[str, Sequence[str]]) -> list[str]:
    """The actions of one step in graph order: sorted, the one that senses ``fluent``
    (the step's split) last."""
    out = sorted(actions)
    if fluent is not None:
        out.sort(key=lambda a: fluent in sensors.get(a, ()))
    return out


def graph_of_tree(root: Any, sensors: Mapping[str, Sequence[str]] | None = None) -> PlanGraph:
    """The graph of a plan tree (``hapx.model.plan.plan_tree``'s root ``Node``);
    ``sensors``: action -> the fluents it senses (to put a step's sensing action last;
    without it, the step's last action in sorted order carries the split)."""
    builder = GraphBuilder()
    known = sensors or {}

    def skip(node: Any) -> Any:
        """The first node at or after ``node`` on its path with actions, or its leaf."""
        while not node.is_leaf and not node.actions:
            if node.outcomes:  # not made by the encodings: a split needs a sensing
                raise ValueError(f"a split at step {node.step} without a sensing action")
            node = node.next
        return node

    def first(node: Any) -> int:
        """The graph node of ``node`` (one with actions, or a leaf)."""
        if node.is_leaf:
            return builder.terminal(bool(node.goal), node.step)
        out = []
        for lit, sub in node.outcomes or [(None, node.next)]:
            nxt = skip(sub)
            out.append((lit, first(nxt), 1 if nxt.is_leaf else nxt.step - node.step))
        fluent = fluent_of(node.outcomes[-1][0].split(" & ")[0]) if node.outcomes else None
        return builder.chain(sensing_last(node.actions, fluent, known), node.step, out)

    return builder.graph(first(skip(root)))


def fits(graph: Mapping[str, Any] | PlanGraph) -> bool:
    """Whether the graph's tree is small enough to unfold (``UNFOLD_LIMIT``)."""
    unfolded = graph.unfolded if isinstance(graph, PlanGraph) else graph["unfolded"]
    return bool(unfolded <= UNFOLD_LIMIT)


def unfold(graph: Mapping[str, Any], start: int = 0
           ) -> tuple[list[tuple[str, int, int]], list[tuple[int, int, int, str]],
                      dict[int, bool]]:
    """The tree of a graph (JSON): its occurrences (action, step, branch), splits (step,
    parent, child, the child's literal) with hapx_base.lp's branch ids (at each step the
    splitting branches in the order of their id get the next ids; the positive result
    stays in the parent), and leaves (branch -> goal known)."""
    actions = {n["id"]: n["action"] for n in graph["nodes"]}
    out: dict[int, list[tuple[str | None, int, int]]] = {}
    for e in graph["edges"]:
        out.setdefault(e["from"], []).append((e["literal"], e["to"], e["steps"]))
    goal = set(graph["goal"])
    follow: dict[int, tuple[int, int]] = {0: (0, start)}  # branch -> (node, its step)
    occ: list[tuple[str, int, int]] = []
    splits: list[tuple[int, int, int, str]] = []
    leaves: dict[int, bool] = {}
    next_id = 1
    t = start
    while follow:
        for b in sorted(follow):
            node, at = follow[b]
            while at == t and actions[node] is not None:
                occ.append((actions[node], t, b))
                edges = out.get(node, [])
                if len(edges) == 1:
                    _, node, steps = edges[0]
                    at = t + steps
                    continue
                if len(edges) != 2:
                    raise ValueError(f"node {node} has {len(edges)} out-edges")
                (l1, n1, s1), (l2, n2, s2) = edges
                if (l1 or "").startswith("neg("):
                    (l1, n1, s1), (l2, n2, s2) = (l2, n2, s2), (l1, n1, s1)
                if l2 is None:
                    raise ValueError(f"a sensing result of node {node} has no literal")
                follow[next_id] = (n2, t + s2)
                splits.append((t, b, next_id, l2))
                next_id += 1
                node, at = n1, t + s1
            if actions[node] is None:
                leaves[b] = node in goal
                del follow[b]
            else:
                follow[b] = (node, at)
        t += 1
    return sorted(occ, key=lambda o: (o[1], o[2], o[0])), splits, leaves


def tree_of_plan(plan: Mapping[str, Any]
                 ) -> tuple[list[tuple[str, int, int]], list[tuple[int, int, int, str]],
                            dict[int, bool]]:
    """The same three of a plan's tree keys (SPEC §3), to compare with ``unfold``."""
    occ = sorted(((o["action"], o["step"], o["branch"]) for o in plan["occurrences"]),
                 key=lambda o: (o[1], o[2], o[0]))
    splits = [(b["step"], b["parent"], b["child"], b["literal"]) for b in plan["branches"]]
    return occ, splits, {leaf["branch"]: leaf["goal"] for leaf in plan["leaves"]}
