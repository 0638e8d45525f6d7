"""The plan of SPEC §3 as a type: its tree operations in one place.

A plan is the dictionary of ``plan --json`` (SPEC §3): ``occurrences`` (action,
step, branch), ``branches`` (a sensing split at ``step`` from ``parent`` into
``child``, the child taking ``literal``), ``leaves`` (branch, goal) and
``knowledge``.  ``Plan(d)`` wraps such a dictionary (it stays the JSON object, shared,
not copied) and indexes it once for the questions the controllers, the timed
planner and the pictures ask of a tree:

* ``actions_at(step, branch)``, ``actions_from(step, branch)``,
  ``children(step, branch)``, ``splits``;
* ``path_to(step, branch)``: the nodes from the root down to a node;
* ``below(step, branch)``: the branches of a node's subtree, and
  ``reaches_goal_below``;
* ``leaves`` (branch -> goal reached), ``goal_leaves``;
* ``postdictions(branch, abnormal)``: the abnormality literals about a step learnt
  later (the abnormal fluents: abnormal/1 of the facts);
* ``tree()``: the plan as linked ``Node`` objects for drawing (``hapx.render``).

A plan node is a pair (step, branch).  Branch 0 starts at step 0 (a path plan of
``hapx.control.path_control``: at ``start``); a child branch created by a split at step T starts at
step T+1 and shares its parent's path up to T.  At a split the sensing outcome
``neg(F)`` goes to the child branch and ``F`` stays in the parent.
"""

from __future__ import annotations

import functools
import itertools
from collections import defaultdict
from collections.abc import Collection, Iterable
from dataclasses import dataclass, field
from typing import Any, Literal

import clingo

from hapx.model.events import Branch, Knowledge, Leaf, NoPlan, Occurrence, PlanObject
from hapx.model.graph import graph_of_tree
from hapx.model.literal import complement
from hapx.model.postdiction import postdicted_in
from hapx.model.problem import problem_of
from hapx.solver.atoms import shown_atoms


@dataclass
class Node:
    """One node (step, branch) of the plan tree.

    ``outcomes`` lists the sensing outcomes at a split, each leading to the
    sub-tree of one branch; ``goal`` is None for an inner node and True or
    False for a leaf.
    """

    step: int
    branch: int
    actions: list[str] = field(default_factory=list)
    next: Node | None = None
    outcomes: list[tuple[str, Node]] = field(default_factory=list)
    goal: bool | None = None

    @property
    def is_leaf(self) -> bool:
        return self.goal is not None


def plan_tree(plan: dict[str, Any]) -> Node | None:
    """The plan as a tree of ``Node``s rooted at (start, 0); None when there is no plan."""
    if plan.get("status") != "plan":
        return None
    actions: dict[tuple[int, int], list[str]] = defaultdict(list)
    for occ in plan.get("occurrences", []):
        actions[(occ["step"], occ["branch"])].append(occ["action"])
    splits: dict[tuple[int, int], list[tuple[int, str]]] = defaultdict(list)
    for split in plan.get("branches", []):
        splits[(split["step"], split["parent"])].append((split["child"], split["literal"]))
    goals = {leaf["branch"]: bool(leaf["goal"]) for leaf in plan.get("leaves", [])}
    horizon = plan.get("horizon")
    if horizon is None:
        horizon = 1 + max((step for step, _ in [*actions, *splits]), default=-1)

    def branch_from(branch: int, start: int, on_path: frozenset[int]) -> Node:
        """The path of ``branch`` from step ``start`` on, down to its leaves."""
        own = [s for (s, b) in [*actions, *splits] if b == branch and s >= start]
        path = [
            Node(step, branch, sorted(actions.get((step, branch), [])))
            for step in range(start, max(own, default=start - 1) + 1)
        ]
        for i, node in enumerate(path):
            children = [
                (c, lit)
                for c, lit in sorted(splits.get((node.step, branch), []))
                if c not in on_path
            ]
            if children:
                below = on_path | {c for c, _ in children}
                stay = " & ".join(complement(lit) for _, lit in children)
                node.outcomes.append((stay, branch_from(branch, node.step + 1, below)))
                for child, literal in children:
                    node.outcomes.append((literal, branch_from(child, node.step + 1, below)))
                del path[i + 1 :]
                break
        else:
            path.append(Node(max(horizon, start), branch, goal=goals.get(branch, False)))
        for node, successor in itertools.pairwise(path):
            node.next = successor
        return path[0]

    return branch_from(0, plan.get("start", 0), frozenset({0}))


def _chain(node: Node | None):
    while node is not None:
        yield node
        node = node.next


class Plan:
    """A SPEC §3 plan dictionary with its tree operations (see the module text)."""

    def __init__(self, plan: dict[str, Any]) -> None:
        self.json = plan
        self.status: str = plan.get("status", "no-plan")
        self.horizon: int | None = plan.get("horizon")
        self.start: int = plan.get("start", 0)
        self._actions: dict[tuple[int, int], list[str]] = defaultdict(list)
        for occ in plan.get("occurrences", []):
            self._actions[(occ["step"], occ["branch"])].append(occ["action"])
        self._children: dict[tuple[int, int], list[tuple[int, str | None]]] = defaultdict(list)
        self._parent: dict[tuple[int, int], tuple[int, int]] = {}
        for b in plan.get("branches", []):
            self._children[(b["step"], b["parent"])].append((b["child"], b["literal"]))
            self._parent[(b["step"] + 1, b["child"])] = (b["step"], b["parent"])
        self.leaves: dict[int, bool] = {
            leaf["branch"]: bool(leaf["goal"]) for leaf in plan.get("leaves", [])
        }

    @property
    def found(self) -> bool:
        return self.status == "plan"

    @property
    def splits(self) -> list[tuple[int, int, int]]:
        """(step, parent, child) of every split."""
        return sorted((t, p, c) for (t, p), cs in self._children.items() for c, _ in cs)

    @property
    def goal_leaves(self) -> list[int]:
        return sorted(b for b, goal in self.leaves.items() if goal)

    def actions_at(self, step: int, branch: int) -> list[str]:
        """The actions of node (step, branch), sorted."""
        return sorted(self._actions.get((step, branch), []))

    def actions_from(self, step: int, branch: int) -> list[tuple[int, str]]:
        """(step, action) of every occurrence in ``branch`` at ``step`` or later, sorted."""
        return sorted(
            (t, a) for (t, b), acts in self._actions.items() if t >= step and b == branch
            for a in acts
        )

    def children(self, step: int, branch: int) -> list[tuple[int, str | None]]:
        """(child, literal the child takes) of the split at node (step, branch)."""
        return sorted(self._children.get((step, branch), []), key=lambda c: c[0])

    def path_to(self, step: int, branch: int) -> list[tuple[int, int]]:
        """The nodes (T,B) from the root down to node (step, branch)."""
        path = [(step, branch)]
        while path[-1][0] > self.start:
            t, b = path[-1]
            path.append(self._parent.get((t, b), (t - 1, b)))
        return path[::-1]

    def below(self, step: int, branch: int) -> set[int]:
        """The branches of the subtree of node (step, branch) (``branch`` among them)."""
        out = {branch}
        for t, b, c in self.splits:
            if t >= step and b in out:
                out.add(c)
        return out

    def reaches_goal_below(self, step: int, branch: int) -> bool:
        """Some goal leaf lies in the subtree of node (step, branch)."""
        return any(self.leaves.get(b, False) for b in self.below(step, branch))

    def postdictions(self, branch: int, abnormal: Collection[str]) -> list[tuple[str, int, int]]:
        return postdicted_in(self.json, branch, abnormal)

    @functools.cached_property
    def root(self) -> Node | None:
        return plan_tree(self.json)

    def tree(self) -> Node | None:
        """The plan as linked ``Node``s (None when there is no plan)."""
        return self.root


#: The atoms a plan object is read from, by name: their arity.
_PLAN_ATOMS = {
    "occ": 3, "nextBr": 3, "split": 3, "uBr": 2, "wGoal": 2, "knows": 4,
    "exoHappened": 3, "requested": 3, "strength": 2, "mVal": 2,
}


@functools.lru_cache(maxsize=16)
def maintenance_goals(facts: str) -> frozenset[str]:
    """The maintenance goal literals of the facts (mGoal/1)."""
    return frozenset(problem_of(facts).maintenance)


def plan_from_atoms(atoms: Iterable[clingo.Symbol | str], horizon: int,
                    maintain: Collection[str] = frozenset()) -> dict:
    """The SPEC §3 plan object of one answer set, as JSON (``plan_object``)."""
    return plan_object(atoms, horizon, maintain).to_json()


def plan_object(atoms: Iterable[clingo.Symbol | str], horizon: int,
                maintain: Collection[str] = frozenset()) -> PlanObject:
    """The SPEC §3 plan object of one answer set (its shown atoms, or their text: the
    output contract of the encodings).  ``maintain``: the maintenance goals (mGoal/1 of
    the facts), for the m-value when quality.lp, which measures it, is not loaded."""
    occ, nextbr, splits, leaves, wgoal, knowledge = [], [], {}, [], set(), []
    exo_occ: set[tuple[int, int, str]] = set()  # (step, branch, action)
    nodes: set[tuple[int, int]] = set()
    measured: dict[str, int] = {}
    at = str(horizon)
    for name, args in shown_atoms(atoms, _PLAN_ATOMS):
        if name == "knows":
            knowledge.append((int(args[3]), int(args[2]), int(args[1]), args[0]))
        elif name == "occ":
            occ.append((int(args[1]), int(args[2]), args[0]))
        elif name == "nextBr":
            nextbr.append((int(args[0]), int(args[1]), int(args[2])))
        elif name == "split":
            splits[(int(args[0]), int(args[1]))] = args[2]
        elif name == "uBr":
            step = int(args[0])
            if step <= horizon:
                nodes.add((step, int(args[1])))
            if step == horizon:
                leaves.append(int(args[1]))
        elif name == "wGoal" and args[0] == at:
            wgoal.add(int(args[1]))
        elif name in ("exoHappened", "requested"):  # the exogenous occurrences
            exo_occ.add((int(args[1]), int(args[2]), args[0]))
        elif name in ("strength", "mVal") and args[1] == at:
            measured[name] = int(args[0])
    occ.sort()
    nextbr.sort()
    knowledge.sort()
    own = [o for o in occ if o not in exo_occ]
    strength = measured.get("strength")
    if strength is None:  # quality.lp not loaded: the same figure, counted here
        strength = 100 * len(wgoal & set(leaves)) // len(leaves) if leaves else 0
    m_value = measured.get("mVal")
    if m_value is None:  # the same figure as quality.lp's mVal/2 (rule (10))
        held = {(lit, t, b) for b, t1, t, lit in knowledge if t == t1 and lit in maintain}
        m_sum = sum(1 for _, t, b in held if (t, b) in nodes)
        m_value = 100 * m_sum // len(nodes) if nodes else 0
    return PlanObject(
        status="plan",
        horizon=horizon,
        strength=strength,
        m_value=m_value,
        exogenous=sum(1 for o in occ if o in exo_occ),
        actions=len(own),
        occurrences=[Occurrence(a, t, b) for t, b, a in occ],
        branches=[
            Branch(t, b, c, f"neg({splits[(t, b)]})" if (t, b) in splits else None)
            for t, b, c in nextbr
        ],
        leaves=[Leaf(b, b in wgoal) for b in sorted(leaves)],
        knowledge=[Knowledge(lit, t, t1, b) for b, t1, t, lit in knowledge],
    )


def with_graph(plan: dict[str, Any], facts: str | None = None) -> dict[str, Any]:
    """``plan`` (changed in place) with SPEC §6's ``graph`` of its tree when it has none
    (hapx.model.graph; ``facts``: to put a step's sensing action last)."""
    if plan.get("status") == "plan" and "graph" not in plan:
        root = plan_tree(plan)
        if root is not None:
            sensors = problem_of(facts).sensors if facts is not None else None
            plan["graph"] = graph_of_tree(root, sensors).to_json()
    return plan


def no_plan(status: Literal["no-plan", "timeout"], horizon: int | None) -> dict:
    """The SPEC §3 object of no plan, as JSON."""
    return NoPlan(status, horizon).to_json()
