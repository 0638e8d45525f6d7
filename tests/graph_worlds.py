"""Possible-worlds judge of a plan *graph* (SPEC §6 ``graph``), node by node.

Independent of the encodings, like tests/reference.py (whose Problem enumerates
2^fluents states and so stops at 14 fluents): here the worlds are enumerated over the
fluents that ``init`` leaves open only, with the oneof (exactly one) and or (at least
one) groups pruning, and each world *walks* the graph from node 0, so the graph is
never unfolded:

* at an action node, every precondition of the action holds in the world's state;
* at a node with two out-edges (a sensing), the world follows the edge whose literal
  holds in its state at that step (before the step's effects);
* the effects of the actions of one step (nodes joined by ``steps`` 0) fire together,
  from the state at that step; complementary effects firing together are a conflict;
* the walk ends at a terminal node, which must be a goal node, where every goal
  literal (goal/1, sGoal/1) holds.

A node is judged against the worlds that reach it; ``reached`` counts them per node.
"""

from __future__ import annotations

import itertools
from collections import defaultdict
from dataclasses import dataclass, field
from typing import Any

import clingo

#: Worlds beyond this many are not enumerated (the judge fails instead).
MAX_WORLDS = 100_000


def _lit(sym: clingo.Symbol) -> tuple[str, bool]:
    if sym.type == clingo.SymbolType.Function and sym.name == "neg" and len(sym.arguments) == 1:
        return str(sym.arguments[0]), False
    return str(sym), True


def _text(lit: str) -> tuple[str, bool]:
    return _lit(clingo.parse_term(lit))


@dataclass
class GraphReport:
    violations: list[str] = field(default_factory=list)
    reached: dict[int, int] = field(default_factory=dict)  # node -> worlds reaching it
    worlds: int = 0
    at_goal: int = 0  # worlds that end at a goal node with the goal true

    @property
    def ok(self) -> bool:
        return not self.violations


class Facts:
    """The SPEC §2 facts a world walk needs."""

    def __init__(self, text: str) -> None:
        ctl = clingo.Control(["--warn=none"])
        ctl.add("base", [], text)
        ctl.ground([("base", [])])
        atoms: dict[str, list[list[clingo.Symbol]]] = defaultdict(list)
        for sa in ctl.symbolic_atoms:
            atoms[f"{sa.symbol.name}/{len(sa.symbol.arguments)}"].append(
                list(sa.symbol.arguments))
        self.fluents = sorted({str(a[0]) for a in atoms["fl/1"]})
        self.init = dict(_lit(a[0]) for a in atoms["init/1"])
        conds: dict[str, list[tuple[str, bool]]] = defaultdict(list)
        for e, lt in atoms["hasCond/2"]:
            conds[str(e)].append(_lit(lt))
        effs: dict[str, list[tuple[str, bool]]] = defaultdict(list)
        for e, lt in atoms["hasEff/2"]:
            effs[str(e)].append(_lit(lt))
        self.eps: dict[str, list[tuple[list[tuple[str, bool]], tuple[str, bool]]]] = \
            defaultdict(list)
        for a, e in atoms["hasEP/2"]:
            for eff in effs.get(str(e), []):
                self.eps[str(a)].append((conds.get(str(e), []), eff))
        self.pre: dict[str, list[tuple[str, bool]]] = defaultdict(list)
        for a, lt in atoms["hasPre/2"]:
            self.pre[str(a)].append(_lit(lt))
        self.oneof: dict[str, list[tuple[str, bool]]] = defaultdict(list)
        for g, lt in atoms["oneof/2"]:
            self.oneof[str(g)].append(_lit(lt))
        self.orclause: dict[str, list[tuple[str, bool]]] = defaultdict(list)
        for g, lt in atoms["orClause/2"]:
            self.orclause[str(g)].append(_lit(lt))
        self.goal = [_lit(a[0]) for a in atoms["goal/1"] + atoms["sGoal/1"]]

    def worlds(self) -> list[dict[str, bool]]:
        """Every initial state consistent with init, oneof and orClause."""
        open_ = [f for f in self.fluents if f not in self.init]
        groups = [("one", g) for g in self.oneof.values()] + [
            ("or", g) for g in self.orclause.values()]
        out: list[dict[str, bool]] = []

        def consistent(state: dict[str, bool], complete: bool) -> bool:
            for kind, g in groups:
                values = [state.get(f) for f, _ in g]
                true = sum(1 for (f, pos), v in zip(g, values, strict=True)
                           if v is not None and v == pos)
                undecided = sum(1 for v in values if v is None)
                if kind == "one" and (true > 1 or (true + undecided == 0)):
                    return False
                if kind == "or" and true + undecided == 0:
                    return False
                if complete and kind == "one" and true != 1:
                    return False
            return True

        def assign(i: int, state: dict[str, bool]) -> None:
            if len(out) > MAX_WORLDS:
                raise ValueError(f"more than {MAX_WORLDS} worlds")
            if not consistent(state, i == len(open_)):
                return
            if i == len(open_):
                out.append(dict(state))
                return
            for value in (False, True):
                state[open_[i]] = value
                assign(i + 1, state)
            del state[open_[i]]

        assign(0, dict(self.init))
        return out


def judge_graph(text: str, graph: dict[str, Any]) -> GraphReport:
    """Walk every world through the graph (see the module text)."""
    facts = Facts(text)
    action = {n["id"]: n["action"] for n in graph["nodes"]}
    out: dict[int, list[dict[str, Any]]] = defaultdict(list)
    for e in graph["edges"]:
        out[e["from"]].append(e)
    goal = set(graph["goal"])
    report = GraphReport()

    def holds(state: dict[str, bool], lt: tuple[str, bool]) -> bool:
        return state[lt[0]] == lt[1]

    for world in facts.worlds():
        report.worlds += 1
        state = dict(world)
        node, pending = 0, []  # pending: the effects of the step's actions so far
        for _ in itertools.count():
            report.reached[node] = report.reached.get(node, 0) + 1
            act = action[node]
            if act is None:
                if node not in goal:
                    report.violations.append(f"world {world}: ends at non-goal node {node}")
                elif not all(holds(state, g) for g in facts.goal):
                    report.violations.append(f"world ends at goal node {node}, goal false")
                else:
                    report.at_goal += 1
                break
            for p in facts.pre.get(act, []):
                if not holds(state, p):
                    report.violations.append(f"node {node} ({act}): precondition {p} false")
            pending += [eff for cond, eff in facts.eps.get(act, [])
                        if all(holds(state, c) for c in cond)]
            edges = out[node]
            if len(edges) == 1:
                nxt = edges[0]
            else:
                taken = [e for e in edges if holds(state, _text(e["literal"]))]
                if len(taken) != 1:
                    report.violations.append(f"node {node}: {len(taken)} results hold")
                    break
                nxt = taken[0]
            if nxt["steps"] > 0:  # the step is over: its effects fire together
                fired = dict(pending)
                if len(fired) < len(set(pending)):
                    report.violations.append(f"node {node}: complementary effects fire")
                state.update(fired)
                pending = []
            node = nxt["to"]
    return report


def malformed(graph: dict[str, Any]) -> list[str]:
    """What is wrong with the shape of a graph (empty: nothing): every edge's ends
    exist, a node of an action has one out-edge with a null literal or two with the
    two results of one fluent, a terminal node none, goal nodes are terminal nodes,
    ids are 0..n-1, node 0 is the root, and there is no cycle."""
    ids = [n["id"] for n in graph["nodes"]]
    bad = [] if ids == list(range(len(ids))) else ["ids are not 0..n-1"]
    action = {n["id"]: n["action"] for n in graph["nodes"]}
    out: dict[int, list[dict[str, Any]]] = defaultdict(list)
    for e in graph["edges"]:
        if e["from"] not in action or e["to"] not in action:
            bad.append(f"edge {e} has an end that is not a node")
        out[e["from"]].append(e)
    for n, act in action.items():
        edges = out.get(n, [])
        lits = sorted(str(e["literal"]) for e in edges)
        if act is None and edges:
            bad.append(f"terminal node {n} has out-edges")
        elif act is not None and len(edges) == 1 and edges[0]["literal"] is not None:
            bad.append(f"node {n}: its one out-edge has a literal")
        elif act is not None and len(edges) == 2 and not (
                lits[0] == f"neg({lits[1]})"):
            bad.append(f"node {n}: its two out-edges are not the two results {lits}")
        elif act is not None and len(edges) not in (1, 2):
            bad.append(f"node {n} has {len(edges)} out-edges")
    for g in graph["goal"]:
        if action.get(g, "missing") is not None:
            bad.append(f"goal {g} is not a terminal node")
    if graph["size"] != len(ids):
        bad.append("size is not the number of nodes")
    colour: dict[int, int] = {}

    def visit(n: int) -> None:  # depth-first, grey 1, black 2
        colour[n] = 1
        for e in out.get(n, []):
            if colour.get(e["to"]) == 1:
                bad.append(f"a cycle through {n}")
            elif e["to"] not in colour:
                visit(e["to"])
        colour[n] = 2

    if ids:
        visit(0)
        if len(colour) != len(ids):
            bad.append("a node that the root does not reach")
    return bad
