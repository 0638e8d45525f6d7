"""Show a conditional plan: an indented text tree and a Graphviz picture.

Input is the plan dictionary of SPEC §3 (``plan --json``): ``occurrences``
(action, step, branch), ``branches`` (a sensing split at ``step`` from
``parent`` into ``child``, the child taking ``literal``), ``leaves`` (branch,
goal) and ``knowledge``.

A plan node is a pair (step, branch).  Branch 0 starts at step 0; a child
branch created by a split at step T starts at step T+1 and shares its
parent's path up to T.  At a split the sensing outcome ``neg(F)`` goes to the
child branch and ``F`` stays in the parent.  Each branch ends in a leaf at
the horizon, marked GOAL or "no goal"; steps after a branch's last action
are not drawn.

The door plan, as text::

    plan: horizon 2, 2 actions, 2 branches, strength 100
    step 0 [b0]  doopen(d1)
    step 1 [b0]  senseopen(d1)
      if open(d1):
        step 2 [b0]  GOAL  postdicted: neg(ab_doopen(d1))@0
      if neg(open(d1)):
        step 2 [b1]  no goal  postdicted: ab_doopen(d1)@0
"""

from __future__ import annotations

import shutil
from collections.abc import Collection
from pathlib import Path
from typing import Any, NamedTuple

import graphviz

from hapx.model.plan import Node, _chain, plan_tree
from hapx.model.postdiction import postdicted_in

#: Suffixes that ``write_dot`` renders with Graphviz's ``dot`` when it is installed.
RENDERED_FORMATS = ("png", "svg", "pdf")

def _summary(plan: dict[str, Any]) -> str:
    parts = [f"horizon {plan.get('horizon', '?')}"]
    n_actions = plan.get("actions", len(plan.get("occurrences", [])))
    parts.append(f"{n_actions} action{'s' if n_actions != 1 else ''}")
    n_branches = 1 + len(plan.get("branches", []))
    parts.append(f"{n_branches} branch{'es' if n_branches != 1 else ''}")
    if plan.get("strength") is not None:
        parts.append(f"strength {plan['strength']}")
    for key, label in (("m_value", "m-value"), ("exogenous", "exogenous actions")):
        if plan.get(key):
            parts.append(f"{label} {plan[key]}")
    return ", ".join(parts)


def _unreached(plan: dict[str, Any], root: Node) -> list[int]:
    reached: set[int] = set()

    def visit(node: Node) -> None:
        for n in _chain(node):
            reached.add(n.branch)
            for _, sub in n.outcomes:
                visit(sub)

    visit(root)
    mentioned = {o["branch"] for o in plan.get("occurrences", [])}
    mentioned |= {b["child"] for b in plan.get("branches", [])}
    return sorted(mentioned - reached)


def _starts(plan: dict[str, Any]) -> dict[tuple[int, int], int]:
    """Start time (seconds) of every node of a timed plan (``plan --timed``); else {}."""
    return {(n["step"], n["branch"]): n["start"] for n in plan.get("starts", [])}


def plan_tree_text(plan: dict[str, Any], abnormal: Collection[str] = frozenset()) -> str:
    """The plan as an indented tree, one line per step and branch (module docstring);
    a leaf names the ``abnormal`` literals postdicted on its path (abnormal/1 of the
    facts: hapx.planning.explain.abnormal_fluents)."""
    root = plan_tree(plan)
    if root is None:
        status = plan.get("status", "no-plan")
        horizon = plan.get("horizon")
        return f"no plan ({status}" + (f", horizon {horizon})" if horizon is not None else ")")
    lines = [f"plan: {_summary(plan)}"]
    width = len(str(plan.get("horizon", 0)))
    starts = _starts(plan)

    def emit(node: Node, indent: str) -> None:
        for n in _chain(node):
            at = starts.get((n.step, n.branch))
            clock = f" t={at} s" if at is not None else ""
            head = f"{indent}step {n.step:>{width}} [b{n.branch}]{clock}  "
            if n.is_leaf:
                text = "GOAL" if n.goal else "no goal"
                earliest: dict[str, int] = {}  # each literal once, at its earliest step
                for lit, t, _ in postdicted_in(plan, n.branch, abnormal):
                    earliest[lit] = min(earliest.get(lit, t), t)
                if earliest:
                    text += "  postdicted: " + ", ".join(
                        f"{lit}@{t}" for lit, t in sorted(earliest.items())
                    )
                lines.append(head + text)
            else:
                lines.append(head + (", ".join(n.actions) if n.actions else "(no action)"))
            for literal, sub in n.outcomes:
                lines.append(f"{indent}  if {literal}:")
                emit(sub, indent + "    ")

    emit(root, "")
    unreached = _unreached(plan, root)
    if unreached:
        lines.append("not reached from branch 0: " + ", ".join(f"b{b}" for b in unreached))
    return "\n".join(lines) + "\n"


def _node_id(node: Node) -> str:
    return f"s{node.step}b{node.branch}" + ("_leaf" if node.is_leaf else "")


def plan_graph(
    plan: dict[str, Any],
    *,
    lived: frozenset[tuple[int, int]] = frozenset(),
    marked: tuple[int, int] | None = None,
    marked_label: str = "",
    id_prefix: str = "",
) -> graphviz.Digraph:
    """The plan as a ``graphviz.Digraph``: nodes (step, branch), labelled splits; a
    plan with a ``graph`` (SPEC §6) is drawn as that graph (``graph_nodes``) unless a
    run's path is marked on it (``lived``, ``marked``: a run lives nodes of the tree)
    or it is timed (the start times are a tree node's, ``starts``).

    A path plan (``hapx.control.path_control``) starts at ``plan["start"]`` and labels the edge
    after a sensing step with the result it assumes (``plan["assumed"]``).  For a
    run report (``hapx.report``): the nodes ``lived`` (step, branch) and the edges
    between them are drawn bold blue, the node ``marked`` (where the world
    disagreed) orange with ``marked_label``; every SVG id starts with ``id_prefix``.
    """
    dot = graphviz.Digraph(
        "plan",
        graph_attr={"rankdir": "TB", **({"id": f"{id_prefix}graph"} if id_prefix else {})},
        node_attr={"shape": "box", "style": "rounded", "fontsize": "11"},
        edge_attr={"fontsize": "10"},
    )
    if (plan.get("graph") and not lived and marked is None and not plan.get("starts")
            and plan.get("status") == "plan"):
        graph_nodes(dot, plan, id_prefix)
        return dot
    root = plan_tree(plan)
    if root is None:
        dot.node("none", plan_tree_text(plan).strip(), shape="plaintext")
        return dot
    title = f"plan: {_summary(plan)}"
    if plan.get("makespan") is not None:
        title += f", makespan {plan['makespan']} s"
    dot.attr(label=title, labelloc="t")

    starts = _starts(plan)
    assumed = {a["step"]: a["literal"] for a in plan.get("assumed", [])}

    def look(n: Node) -> dict[str, str]:
        """Attributes of a lived or marked node (and its SVG id)."""
        attrs = {"id": id_prefix + _node_id(n)} if id_prefix else {}
        if (n.step, n.branch) == marked:
            attrs.update(color="darkorange3", penwidth="3")
            if not n.goal:  # a goal leaf stays green
                attrs.update(style="filled,bold", fillcolor="orange")
        elif (n.step, n.branch) in lived:
            attrs.update(color="royalblue3", penwidth="3")
        return attrs

    def edge(a: Node, b: Node, label: str | None) -> None:
        on_path = {(a.step, a.branch), (b.step, b.branch)} <= lived | {marked}
        attrs = {"color": "royalblue3", "penwidth": "3"} if on_path else {}
        dot.edge(_node_id(a), _node_id(b), **({"label": label} if label else {}), **attrs)

    def add(node: Node) -> None:
        for n in _chain(node):
            label = f"step {n.step}, b{n.branch}"
            if (n.step, n.branch) in starts:
                label += f", t={starts[(n.step, n.branch)]} s"
            extra = [marked_label] if marked_label and (n.step, n.branch) == marked else []
            if n.is_leaf:
                shape = {"shape": "doublecircle", "style": "filled", "fillcolor": "palegreen",
                         "color": "darkgreen"} if n.goal else {
                         "shape": "box", "style": "filled,dashed", "fillcolor": "mistyrose",
                         "color": "red3"}
                lines = [label, "GOAL" if n.goal else "no goal", *extra]
                dot.node(_node_id(n), "\\n".join(lines), **{**shape, **look(n)})
            else:
                lines = [label, *(n.actions or ["(no action)"]), *extra]
                dot.node(_node_id(n), "\\n".join(lines), **look(n))
            if n.next is not None:
                sensed = assumed.get(n.step)
                edge(n, n.next, f"assume {sensed}" if sensed else None)
            for literal, sub in n.outcomes:
                edge(n, sub, literal)
                add(sub)

    add(root)
    return dot


def graph_nodes(dot: graphviz.Digraph, plan: dict[str, Any], id_prefix: str = "") -> None:
    """The plan's graph (SPEC §6 ``graph``) into ``dot``: a node per action occurrence
    (its action and the earliest step it is reached at), the edges after a sensing
    labelled with its results, the goal node a green double circle (a terminal node
    without the goal: red, dashed)."""
    graph = plan["graph"]
    title = f"plan graph: {_summary(plan)}, {graph['size']} nodes"
    dot.attr(label=title, labelloc="t")
    goal = set(graph["goal"])
    for n in graph["nodes"]:
        name = f"{id_prefix}g{n['id']}"
        if n["action"] is not None:
            dot.node(name, f"{n['action']}\\nstep {n['step']}",
                     **({"id": name} if id_prefix else {}))
        elif n["id"] in goal:
            dot.node(name, "GOAL", shape="doublecircle", style="filled",
                     fillcolor="palegreen", color="darkgreen",
                     **({"id": name} if id_prefix else {}))
        else:
            dot.node(name, "no goal", style="filled,dashed", fillcolor="mistyrose",
                     color="red3", **({"id": name} if id_prefix else {}))
    for e in graph["edges"]:
        attrs = {"label": e["literal"]} if e["literal"] else {}
        dot.edge(f"{id_prefix}g{e['from']}", f"{id_prefix}g{e['to']}", **attrs)


def plan_dot(plan: dict[str, Any]) -> str:
    """Graphviz DOT source of the plan (see ``plan_graph``)."""
    return plan_graph(plan).source


class Written(NamedTuple):
    """What ``write_dot`` wrote: the file, its format, and a line to tell the user."""

    path: Path
    format: str
    message: str


def write_dot(plan: dict[str, Any], path: str | Path) -> Written:
    """Write the plan picture to ``path``.

    A ``.png``, ``.svg`` or ``.pdf`` path is rendered in that format when
    Graphviz's ``dot`` is on PATH; without ``dot`` the DOT source goes to the
    same name with ``.dot`` instead, and the message says so.  Any other path
    gets the DOT source as it is.
    """
    path = Path(path)
    fmt = path.suffix.lower().lstrip(".")
    if fmt in RENDERED_FORMATS:
        if shutil.which("dot") is not None:
            path.write_bytes(plan_graph(plan).pipe(format=fmt))
            return Written(path, fmt, f"wrote {path}")
        fallback = path.with_suffix(".dot")
        fallback.write_text(plan_dot(plan), encoding="utf-8")
        return Written(
            fallback,
            "dot",
            f"Graphviz 'dot' is not installed: wrote DOT source to {fallback} instead of {path}",
        )
    path.write_text(plan_dot(plan), encoding="utf-8")
    return Written(path, "dot", f"wrote DOT source to {path}")
