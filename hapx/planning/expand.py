"""Strong plans by AND-OR expansion of path plans, checked by the h-approximation.

The one-shot planner (hapx.planning.oneshot) grounds the whole branching tree: every action
at every step in every branch id.  Expansion builds the same kind of tree from
paths instead:

1. plan a *path* from the root's knowledge state with the path planner
   (hapx.planning.paths.plan_path: a sensing action assumes the result the path needs);
2. every sensing on the path whose fluent was not known-whether has another
   outcome: an *open node*, whose knowledge state is the path's history up to the
   sensing plus the other result (hapx.planning.state.update, the same encodings over those
   steps); plan a path from each open node, and so on (an AND over the outcomes of a
   sensing, an OR over the paths of a node);
3. an open node with no path within the horizon (or an outcome the h-approximation
   finds contradictory) fails: its parent plans another path, with the failed prefix
   forbidden (the actions of the path up to that sensing), and fails in turn when it
   has none;
4. a knowledge state solved once is solved for good: the memo maps it to its subtree.

Open nodes are independent, so they are planned in a pool of processes (``workers``,
hapx.planning.pool), or by the caller's runner (``pool``: Ray's actors,
hapx.raylayer), once there are several of them; a small problem never starts the
pool.  The answers are taken in the order asked for, so the tree does not depend on
where or how fast they ran.  ``AndOrSearch`` is that search: the nodes, the plans
pending, the memo and the counters of one expansion; ``expand`` runs it from the
initial state.

``plan_strong`` then checks the tree (hapx.planning.check): the one-shot encodings
with exactly the tree's occurrences, in pieces; the plan printed is that check's
model (SPEC §3), and a tree that fails it is a bug, ``ExpansionError``.  The check's
names (``assemble``, ``check_tree``, ``check_split``, ``PIECE_LEAVES``, ...) are
importable from here too.

Knowledge of a path is knowledge under a bounded past window (``past_window``,
hapx.planning.window.postdiction_window by default); the states and the check use the same
window, under which the state-based computation derives exactly what the one-shot
program derives on that path (hapx.planning.state).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Hashable, Sequence
from concurrent.futures import Future
from concurrent.futures import TimeoutError as FutureTimeout
from dataclasses import dataclass, field, replace

import clingo

from hapx.model.events import PlanGraph
from hapx.model.graph import GraphBuilder, fits, sensing_last
from hapx.model.literal import complement, fluent_of
from hapx.model.plan import no_plan
from hapx.model.problem import problem_of
from hapx.planning.check import (
    PIECE_LEAVES,
    ExpansionError,
    Subtree,
    _number,
    _pieces,
    assemble,
    check_split,
    check_tree,
)
from hapx.planning.paths import PathPlan, plan_path
from hapx.planning.pool import Runner, Tasks, default_workers
from hapx.planning.state import KnowledgeState, update
from hapx.planning.window import postdiction_window
from hapx.solver.solve import Consts

__all__ = [
    "MAX_TRIES",
    "PIECE_LEAVES",
    "AndOrSearch",
    "Expansion",
    "ExpansionError",
    "Stats",
    "Subtree",
    "_number",
    "_pieces",
    "assemble",
    "check_graph",
    "check_node",
    "check_split",
    "check_tree",
    "expand",
    "plan_node",
    "plan_strong",
]

#: Paths tried per node before it counts as failed (each one forbids a prefix).
MAX_TRIES = 12


@dataclass
class Stats:
    """The counters of one expansion."""

    paths: int = 0  # path plans found
    failed: int = 0  # open nodes without a path (or with a contradictory outcome)
    memo_hits: int = 0  # open nodes whose state was solved before
    reads_hits: int = 0  # of them: by the knowledge their sub-plan reads (Relevance)
    tasks: int = 0  # node plans run
    parallel: bool = False  # the pool (processes, or the caller's runner: Ray) was used
    ms: float = 0.0


@dataclass
class Expansion:
    """What ``expand`` found: the tree when the status is "plan", and the window its
    knowledge was computed under."""

    status: str  # "plan" | "no-plan" | "timeout"
    tree: Subtree | None
    stats: Stats
    window: int


# -- one node: a path and its open outcomes (run in a worker or here) -----------------


def _narrative(path: PathPlan, upto: int, last: str | None) -> list[clingo.Symbol]:
    """exec/idle of the path's steps from its start to ``upto`` (inclusive), the
    results it assumed before ``upto`` and ``last`` at ``upto``."""
    num, term = clingo.Number, clingo.parse_term
    out: list[clingo.Symbol] = []
    for t in range(path.start, upto + 1):
        acts = path.actions_at(t)
        out += [clingo.Function("exec", [term(a), num(t), num(0)]) for a in acts]
        if not acts:
            out.append(clingo.Function("idle", [num(t), num(0)]))
        lit = last if t == upto else path.assumed.get(t)
        if lit is not None:
            out.append(clingo.Function("sensed", [term(lit), num(t)]))
    return out


def plan_node(
    facts: str,
    state: KnowledgeState,
    forbidden: Sequence[str],
    max_horizon: int,
    consts: Consts,
    timeout: float | None,
) -> tuple[str, PathPlan | None, list[tuple[int, str, KnowledgeState | None]]]:
    """A path from ``state`` (the goal by step ``max_horizon``) that avoids the
    ``forbidden`` rules, and its open nodes: (sensing step, the other result, the state
    one step later; None when that result contradicts what the path knows)."""
    began = time.perf_counter()
    res = plan_path(
        facts,
        state,
        max_horizon=max_horizon - state.step,
        consts=consts,
        timeout=timeout,
        extra="".join(forbidden),
    )
    if res.plan is None:
        return res.status, None, []
    path = res.plan
    opens = []
    for t, lit in sorted(path.assumed.items()):
        if timeout is not None and time.perf_counter() - began > timeout:
            return "timeout", None, []
        other = complement(lit)
        new = update(facts, state, _narrative(path, t, other), t + 1, consts, 0)
        opens.append((t, other, new.state))
    return "plan", path, opens


def _forbid(path: PathPlan, upto: int) -> str:
    """A rule that forbids the path's actions from its start to step ``upto`` together."""
    body = [f"occ({a},{t},0)" for t in range(path.start, upto + 1) for a in path.actions_at(t)]
    return ":- " + ", ".join(body) + ".\n"


# -- knowledge states as memo keys ----------------------------------------------------


class StateKeys:
    """The memo key of a knowledge state: equal keys, equal futures.

    Two states with equal keys derive the same knowledge after the same steps and
    sensing results (so a sub-plan from one is a sub-plan from the other, and the
    check derives the same knowledge on both), because the key keeps everything of
    the state that a later step reads (hapx.planning.state: the window's knowledge and
    applied EPs, knowsInit/touched, the still steps), with two exceptions:

    * steps are relative to the state's own step, when the initial step is out of the
      past window (``step - initial_step() > window``: no later step recalls it, and
      a program of the state then reads no absolute step), so equal states at
      different steps are one key; otherwise the key keeps the absolute step;
    * then too, knowsInit/touched of a *settled* group of fluents are left out:
      fluents linked by oneof/or groups (transitively) of which every one is touched
      or has its initial value known.  An initial literal reaches the present only
      through an untouched fluent (hapx_base.lp: knowsInit and knows now are linked
      for untouched fluents, oneof/or propagation stays inside a group), and there is
      nothing left to learn about the untouched ones: their initial value is known,
      and so is their present value (the same literal, linked), which the key keeps;
      a touched fluent stays touched, and knowledge about the initial step, out of
      the window, is never derived again.  An untouched fluent of a settled group
      that a later step touches loses no knowledge that inertia would not keep (its
      value is known now, and only an applied EP that may change it blocks inertia,
      which touches it).  What is left out can therefore never make a difference.
    """

    def __init__(self, facts: str, window: int) -> None:
        problem = problem_of(facts)
        parent: dict[str, str] = {}

        def find(f: str) -> str:
            while parent.setdefault(f, f) != f:
                f = parent[f]
            return f

        for group in [*problem.oneof.values(), *problem.or_clauses.values()]:
            fluents = [fluent_of(lit) for lit in group]
            for f in fluents[1:]:
                parent[find(f)] = find(fluents[0])
        self.component = {f: find(f) for f in parent}
        self.members: dict[str, set[str]] = {}
        for f, c in self.component.items():
            self.members.setdefault(c, set()).add(f)
        self.window = window

    def relative(self, state: KnowledgeState) -> bool:
        """Whether no later step recalls the initial step (the state may be shifted)."""
        initial = state.initial_step()
        return initial is None or state.step - initial > self.window

    def key(self, state: KnowledgeState) -> Hashable:
        if not self.relative(state):
            return ("at", state)
        k = state.step
        fixed = {fluent_of(lit) for lit in state.initial} | state.touched
        dead = {c for c, fs in self.members.items() if fs <= fixed}

        def alive(fluent: str) -> bool:
            return self.component.get(fluent) not in dead

        return (
            "relative",
            frozenset((lit, t - k) for lit, t in state.knows),
            frozenset((e, t - k) for e, t in state.applied),
            frozenset(lit for lit in state.initial if alive(fluent_of(lit))),
            frozenset(f for f in state.touched if alive(f)),
            frozenset(t - k for t in state.still),
            state.still_from - k if state.still_from > 0 else None,
            state.still_before,
        )


class Relevance:
    """Memo keys restricted to what a solved sub-plan reads, so that a sub-plan is
    reused from states that differ only in knowledge it never looks at (doors: which
    door of a wall already passed was open).

    The fluents a subtree reads (``fluents``): those of its actions (executability
    conditions, the conditions and effects of their EPs, what they sense) and of the
    goal, closed under the oneof/or groups (their propagation links members) and under
    the EPs applied in the state's window that mention one of them (postdiction over
    them reads their other fluents).  Every h-approximation rule that derives
    knowledge of such a fluent then reads only knowledge of such fluents, the subtree's
    occurrences and those applied EPs (hapx_base.lp: an EP's rules read its own
    conditions and effect; the groups' rules their members; inertia one fluent), so
    two states with equal restricted keys derive the same knowledge of them after the
    subtree's actions and sensing results: its preconditions, sensing splits and goal
    hold from both.  The check of the whole plan (``plan_strong``) judges every reuse
    again with the one-shot rules."""

    def __init__(self, facts: str, keys: StateKeys) -> None:
        problem = problem_of(facts)
        self.keys = keys
        self.by_action: dict[str, frozenset[str]] = {}
        for action in problem.all_actions:
            lits = [*problem.preconditions.get(action, ())]
            for ep in problem.effect_propositions.get(action, ()):
                lits += [*ep.conditions, *([ep.effect] if ep.effect else [])]
            self.by_action[action] = frozenset(
                {fluent_of(lit) for lit in lits} | set(problem.sensors.get(action, ())))
        self.by_ep: dict[str, frozenset[str]] = {
            ep.name: frozenset(fluent_of(lit) for lit in
                               [*ep.conditions, *([ep.effect] if ep.effect else [])])
            for eps in problem.effect_propositions.values() for ep in eps}
        self.goal = frozenset(fluent_of(lit) for lit in problem.goal_literals)

    def fluents(self, tree: Subtree) -> frozenset[str]:
        read = set(self.goal)
        seen: set[int] = set()
        todo = [tree]
        while todo:
            st = todo.pop()
            if id(st) in seen:
                continue
            seen.add(id(st))
            for acts in st.path.actions.values():
                for a in acts:
                    read |= self.by_action.get(a, frozenset())
            todo += st.children.values()
        applied = [self.by_ep.get(e, frozenset()) for e, _ in tree.state.applied]
        while True:
            size = len(read)
            for f in list(read):
                component = self.keys.component.get(f)
                if component is not None:
                    read |= self.keys.members[component]
            for fluents in applied:
                if fluents & read:
                    read |= fluents
            if len(read) == size:
                return frozenset(read)

    def key(self, state: KnowledgeState, read: frozenset[str]) -> Hashable | None:
        """The state's key restricted to ``read`` (None: the state is not relative,
        its absolute step matters, and the exact key is the only one)."""
        if not self.keys.relative(state):
            return None
        k = state.step
        return (
            frozenset((lit, t - k) for lit, t in state.knows if fluent_of(lit) in read),
            frozenset((e, t - k) for e, t in state.applied
                      if self.by_ep.get(e, frozenset()) & read),
            frozenset(lit for lit in state.initial if fluent_of(lit) in read),
            frozenset(f for f in state.touched if f in read),
            frozenset(t - k for t in state.still),
            state.still_from - k if state.still_from > 0 else None,
            state.still_before,
        )


def shift_state(state: KnowledgeState, delta: int) -> KnowledgeState:
    """The state ``delta`` steps later (for a relative key, ``StateKeys``)."""
    return replace(
        state,
        step=state.step + delta,
        knows=frozenset((lit, t + delta) for lit, t in state.knows),
        applied=frozenset((e, t + delta) for e, t in state.applied),
        still=frozenset(t + delta for t in state.still),
        still_from=state.still_from + delta if state.still_from > 0 else 0,
    )


def shift_path(path: PathPlan, delta: int) -> PathPlan:
    return replace(
        path,
        start=path.start + delta,
        horizon=path.horizon + delta,
        goal_at=path.goal_at + delta,
        actions={t + delta: a for t, a in path.actions.items()},
        assumed={t + delta: lit for t, lit in path.assumed.items()},
        projected={t + delta: frozenset((lit, u + delta) for lit, u in known)
                   for t, known in path.projected.items()},
    )


def shift_tree(tree: Subtree, delta: int, state: KnowledgeState | None = None,
               done: dict[tuple[int, int], Subtree] | None = None) -> Subtree:
    """The subtree ``delta`` steps later (its shared subtrees shifted once);
    ``state``: the new root's own state (the key's, not the shifted one)."""
    if delta == 0 and state is None:
        return tree
    done = {} if done is None else done
    if state is None and (id(tree), delta) in done:
        return done[(id(tree), delta)]
    out = Subtree(
        state if state is not None else shift_state(tree.state, delta),
        shift_path(tree.path, delta),
        {t + delta: shift_tree(c, delta, None, done) for t, c in tree.children.items()},
    )
    if state is None:
        done[(id(tree), delta)] = out
    return out


# -- the tree of paths as a graph -----------------------------------------------------


def graph_of(tree: Subtree, sensors: dict[str, tuple[str, ...]]) -> PlanGraph:
    """The plan graph (hapx.model.graph) of an expanded tree, without unfolding it: a
    subtree the memo shares is visited once per step it is entered at."""
    builder = GraphBuilder()
    seen: dict[tuple[int, int], tuple[int, int, bool]] = {}

    def first(st: Subtree, t: int) -> tuple[int, int, bool]:
        """The graph node of the first action of ``st``'s path at or after ``t`` (or
        its goal), its step, and whether it is the goal."""
        key = (id(st), t)
        if key in seen:
            return seen[key]
        p = st.path
        x = t
        while x < p.horizon and not p.actions_at(x):
            x += 1
        if x >= p.horizon:
            found = (builder.terminal(True, x), x, True)
        else:
            targets: list[tuple[str | None, Subtree]]
            if x in p.assumed:
                lit = p.assumed[x]
                child = st.children[x]
                pos, neg = (st, child) if not lit.startswith("neg(") else (child, st)
                fluent = fluent_of(lit)
                targets = [(fluent, pos), (f"neg({fluent})", neg)]
            else:
                fluent, targets = None, [(None, st)]
            out = []
            for result, sub in targets:
                to, at, goal = first(sub, x + 1)
                out.append((result, to, 1 if goal else at - x))
            acts = sensing_last(p.actions_at(x), fluent, sensors)
            found = (builder.chain(acts, x, out), x, False)
        seen[key] = found
        return found

    return builder.graph(first(tree, tree.state.step)[0])


# -- the graph check: each distinct node once, the tree never unfolded ---------------

#: The rules of a node's check, added to the state update's program (update.lp: the
#: h-approximation from the node's state over its path's steps, the path's actions and
#: assumed results as the narrative): every action executed is possible (its
#: preconditions known), none is executed once the goal is known, and the goal is
#: known at the step read, the path's goal step.  (Grounded after the steps, in the
#: multi-shot form, which has no time/1 atoms: hapx.solver.incremental.)
NODE_CHECK = """
:- exec(A,T,0), not possible(A,T,0).
:- exec(A,T,0), not notGoal(T,0).
:- readAt(T), not wGoal(T,0).
"""


def check_node(
    facts: str, state: KnowledgeState, path: PathPlan, consts: Consts
) -> tuple[str | None, list[tuple[int, KnowledgeState | None]]]:
    """One node of the expanded tree judged from its own stored state (run in a worker
    or here): an error (None: none) and, per sensing of its path that has another
    outcome, the step and the state one step after it with that outcome, derived again
    (hapx.planning.state.update; None when the outcome contradicts the path)."""
    last = path.goal_at - 1
    narrative = (_narrative(path, last, path.assumed.get(last)) if last >= path.start
                 else [])
    got = update(facts, state, narrative, path.goal_at, consts, 0, extra=NODE_CHECK,
                 strict=True)
    if got.state is None:
        return (f"its path from step {path.start} to the goal at step {path.goal_at} has "
                "an action not known possible, an action after the goal, an outcome "
                "that contradicts it or no goal known at its end"), []
    opens = [(t, update(facts, state, _narrative(path, t, complement(lit)), t + 1, consts,
                        0).state)
             for t, lit in sorted(path.assumed.items())]
    return None, opens


def check_graph(
    facts: str,
    tree: Subtree,
    window: int,
    consts: Consts | None = None,
    *,
    workers: int | None = None,
    pool: Tasks | None = None,
) -> int:
    """The expanded tree judged node by node without unfolding it: every distinct
    subtree (the memo's shared ones once) by ``check_node`` from its stored state, and
    each open outcome's state derived again there compared with the stored state of
    the subtree it leads to (by ``StateKeys``: equal keys, equal futures; or by the
    keys restricted to what that subtree reads, ``Relevance``; a subtree the memo
    reused was planned from such a state, not this one).  Together these
    are the piece check's judgement path by path (hapx.planning.state derives on a
    path what the one-shot program derives), each node once.  The subtrees checked;
    ExpansionError at the first that fails.  ``pool``: the caller's runner (not
    closed here); otherwise a pool of ``workers`` processes."""
    keys = StateKeys(facts, window)
    relevance = Relevance(facts, keys)

    def same_future(state: KnowledgeState, child: Subtree) -> bool:
        """Equal keys, or equal keys restricted to what the child's subtree reads."""
        if keys.key(state) == keys.key(child.state):
            return True
        reads = relevance.fluents(child)
        mine = relevance.key(state, reads)
        return mine is not None and mine == relevance.key(child.state, reads)

    all_consts = {**(consts or {}), "past_window": window, "max_exo": 0}
    here = Runner(default_workers() if workers is None else workers)
    runner: Tasks = pool if pool is not None else here
    seen: set[int] = set()
    pending: dict[Future, Subtree] = {}

    def visit(st: Subtree) -> None:
        if id(st) not in seen:
            seen.add(id(st))
            pending[runner.submit(check_node, facts, st.state, st.path, all_consts)] = st

    try:
        visit(tree)
        while pending:
            fut = next(iter(pending))
            st = pending.pop(fut)
            error, opens = fut.result()
            where = f"the node at step {st.state.step} (path from {st.path.start})"
            if error is not None:
                raise ExpansionError(f"{where}: {error}")
            if [t for t, _ in opens] != sorted(st.children):
                raise ExpansionError(f"{where}: its open outcomes are at steps "
                                     f"{[t for t, _ in opens]}, its subtrees at "
                                     f"{sorted(st.children)}")
            for t, new in opens:
                child = st.children[t]
                if new is None or not same_future(new, child):
                    raise ExpansionError(f"{where}: the outcome of its sensing at step {t} "
                                         "is not the state its subtree was planned from")
                visit(child)
    finally:
        for fut in pending:
            fut.cancel()
        here.close()
    return len(seen)


# -- the AND-OR search ----------------------------------------------------------------


@dataclass
class _Node:
    """A node of the tree being built: a state, the path planned from it and the
    nodes of that path's open outcomes."""

    state: KnowledgeState
    parent: _Node | None
    at: int  # the sensing step in the parent's path (-1: the root)
    forbidden: list[str] = field(default_factory=list)
    path: PathPlan | None = None
    children: dict[int, _Node] = field(default_factory=dict)
    solved: Subtree | None = None
    generation: int = 0  # bumped at every re-plan: older children are stale
    tries: int = 0

    def live(self) -> bool:
        """The node is still part of the tree being built (no ancestor was re-planned
        since it was made)."""
        node = self
        while node.parent is not None:
            parent = node.parent
            if parent.children.get(node.at) is not node:
                return False
            node = parent
        return True


class AndOrSearch:
    """The AND-OR search of one expansion from ``root``: the tree of nodes being
    planned, the node plans pending (each with the node and the generation it was
    asked for), the memo of solved states, the states without a path, the counters
    and the runner of the node plans (sequential until a path has two or more open
    outcomes; then the pool of ``workers`` processes pays, or the caller's ``pool``:
    Ray's actors, hapx.raylayer)."""

    def __init__(
        self,
        facts: str,
        root: KnowledgeState,
        *,
        max_horizon: int,
        consts: Consts,
        time_limit: float | None,
        workers: int,
        began: float,
        pool: Tasks | None = None,
    ) -> None:
        self.facts = facts
        self.max_horizon = max_horizon
        self.consts = consts
        self.time_limit = time_limit
        self.workers = workers
        self.began = began  # time_limit counts from here
        self.stats = Stats()
        self.keys = StateKeys(facts, int(consts.get("past_window", 0) or 0))
        # state key -> a subtree solved from such a state (the shallowest found)
        self.memo: dict[Hashable, Subtree] = {}
        # state key -> the most steps left with which such a state had no path (no
        # prefix forbidden): with as many steps left or fewer it has none either
        self.dead: dict[Hashable, int] = {}
        self.shifted: dict[tuple[int, int], Subtree] = {}  # shift_tree's shared copies
        # the fluents a solved subtree reads -> its restricted state key -> the subtree
        self.relevance = Relevance(facts, self.keys)
        self.by_reads: dict[frozenset[str], dict[Hashable, Subtree]] = {}
        self.root = _Node(root, None, -1)
        # the plans asked for, oldest first: future -> the node, its generation then
        self.pending: dict[Future, tuple[_Node, int]] = {}
        # the node plans run here until a path has two or more open outcomes, then in
        # ``pool`` (the caller's, which the caller closes) or this runner's processes
        self.local = Runner(1)
        self.pool = pool
        self.runner: Tasks = self.local

    def run(self, progress: Callable[[str], None] | None = None) -> str:
        """Plans nodes until the root is solved, has failed or the time is up: "plan",
        "no-plan" or "timeout" (the tree is then ``self.root.solved``).

        The answers are taken in the order their plans were asked for, whichever
        finishes first: what the search does next (the memo, the dead states, the next
        plans asked for) then depends on the answers alone, so the tree is the same
        with one process, the pool or Ray's actors.  A worker that has finished goes on
        with the plans asked for meanwhile."""
        status = "no-plan"
        try:
            self.start(self.root)
            while self.pending:
                left = self.remaining()
                if left is not None and left <= 0:
                    status = "timeout"
                    break
                fut = next(iter(self.pending))  # the oldest plan asked for
                try:
                    answer = fut.result(timeout=left)
                except FutureTimeout:
                    status = "timeout"
                    break
                node, generation = self.pending.pop(fut)
                if generation != node.generation or not node.live():
                    continue  # a stale answer: the node was re-planned meanwhile
                if self.received(node, answer):
                    status = "timeout"
                    self.pending.clear()
                    break
                if progress and self.root.solved is None:
                    progress(
                        f"expansion: {self.stats.paths} paths, {self.stats.failed} failed, "
                        f"{len(self.pending)} open ({time.perf_counter() - self.began:.1f} s)"
                    )
        finally:
            for fut in self.pending:
                fut.cancel()
            self.local.close()
        return "plan" if self.root.solved is not None else status

    def remaining(self) -> float | None:
        """Seconds left of the time limit (None: no limit)."""
        if self.time_limit is None:
            return None
        return self.time_limit - (time.perf_counter() - self.began)

    def left(self, node: _Node) -> int:
        """The steps the node has left before the horizon."""
        return self.max_horizon - node.state.step

    def reused(self, node: _Node) -> Subtree | None:
        """A solved subtree of an equal state that fits in the steps the node has left
        (shifted to the node's step), or None.  The horizon does not matter otherwise:
        a sub-plan from a state is one from an equal state, whatever bound it was
        searched under."""
        hit = self.memo.get(self.keys.key(node.state))
        if hit is None:
            hit = self.reads_hit(node.state)
        if hit is None:
            return None
        delta = node.state.step - hit.state.step
        if hit.depth + delta > self.max_horizon:
            return None
        return shift_tree(hit, delta, done=self.shifted)

    def reads_hit(self, state: KnowledgeState) -> Subtree | None:
        """A solved subtree whose restricted key (``Relevance``) the state has, the
        shallowest of them, or None."""
        best: Subtree | None = None
        for reads, table in self.by_reads.items():
            rkey = self.relevance.key(state, reads)
            if rkey is None:
                return None
            hit = table.get(rkey)
            if hit is not None and (best is None or hit.depth - hit.state.step
                                    < best.depth - best.state.step):
                best = hit
        if best is not None:
            self.stats.reads_hits += 1
        return best

    def start(self, node: _Node) -> None:
        """Solve the node from the memo, fail it as a known dead state, or plan it."""
        hit = self.reused(node)
        if hit is not None:
            self.stats.memo_hits += 1
            node.solved = hit
            self.settle(node)
            return
        if not node.forbidden and self.dead.get(self.keys.key(node.state), -1) >= self.left(node):
            self.fail(node)
            return
        self.stats.tasks += 1
        left = self.remaining()
        fut = self.runner.submit(
            plan_node, self.facts, node.state, list(node.forbidden), self.max_horizon,
            self.consts, None if left is None else max(left, 0.01),
        )
        self.pending[fut] = (node, node.generation)

    def fail(self, node: _Node) -> None:
        """The node has no path: its parent plans another one without this prefix."""
        self.stats.failed += 1
        if not node.forbidden:
            key = self.keys.key(node.state)
            self.dead[key] = max(self.dead.get(key, -1), self.left(node))
        parent = node.parent
        if parent is None or not node.live():
            return
        assert parent.path is not None
        self.replan(parent, _forbid(parent.path, node.at))

    def replan(self, node: _Node, rule: str) -> None:
        """Plan the node again with ``rule`` forbidden too (its children are dropped)."""
        node.tries += 1
        node.forbidden.append(rule)
        node.path, node.children = None, {}
        node.generation += 1
        if node.tries > MAX_TRIES:
            self.fail(node)
            return
        self.start(node)

    def settle(self, node: _Node) -> None:
        """A node is solved: record it, and settle its parent when all are."""
        assert node.solved is not None
        key = self.keys.key(node.state)
        known = self.memo.get(key)
        if known is None or (node.solved.depth - node.state.step
                             < known.depth - known.state.step):
            self.memo[key] = node.solved
        reads = self.relevance.fluents(node.solved)
        rkey = self.relevance.key(node.state, reads)
        if rkey is not None:
            table = self.by_reads.setdefault(reads, {})
            there = table.get(rkey)
            if there is None or (node.solved.depth - node.state.step
                                 < there.depth - there.state.step):
                table[rkey] = node.solved
        parent = node.parent
        if parent is None or not node.live():
            return
        if all(c.solved is not None for c in parent.children.values()):
            assert parent.path is not None
            parent.solved = Subtree(
                parent.state,
                parent.path,
                {t: c.solved for t, c in parent.children.items()},  # type: ignore[misc]
            )
            self.settle(parent)

    def received(self, node: _Node, result: tuple) -> bool:
        """The node's plan (``plan_node``'s answer) taken in: its path and open children,
        a re-plan or a failure.  True when the plan ran out of time."""
        status, path, opens = result
        if status == "timeout":
            return True
        if path is None:
            self.fail(node)
            return False
        self.stats.paths += 1
        node.path = path
        bad = [t for t, _, st in opens if st is None]
        if bad:
            self.stats.failed += 1
            self.replan(node, _forbid(path, bad[0]))
            return False
        node.children = {t: _Node(st, node, t) for t, _, st in opens}
        if not node.children:
            node.solved = Subtree(node.state, path)
            self.settle(node)
            return False
        if not self.stats.parallel and self.workers > 1 and len(opens) > 1:
            self.stats.parallel = True
            if self.pool is not None:
                self.runner = self.pool
            else:
                self.local.workers = self.workers
        for child in list(node.children.values()):
            if node.children.get(child.at) is child:
                self.start(child)
        return False


def expand(
    facts: str,
    *,
    max_horizon: int = 12,
    past_window: int | None = None,
    consts: Consts | None = None,
    time_limit: float | None = None,
    workers: int | None = None,
    progress: Callable[[str], None] | None = None,
    pool: Tasks | None = None,
) -> Expansion:
    """The AND-OR expansion of path plans from the initial state: a tree whose every
    leaf knows the goal by step ``max_horizon``.  ``pool``: where the node plans run
    once there are several (the caller's runner, not closed here; None: a pool of
    ``workers`` processes)."""
    began = time.perf_counter()
    window = past_window if past_window and past_window > 0 else postdiction_window(facts)
    all_consts = {**(consts or {}), "past_window": window, "max_exo": 0}
    first = update(facts, None, [], 0, all_consts, 0)
    if first.state is None:
        return Expansion("no-plan", None, Stats(ms=(time.perf_counter() - began) * 1000),
                         window)
    search = AndOrSearch(
        facts,
        first.state,
        max_horizon=max_horizon,
        consts=all_consts,
        time_limit=time_limit,
        workers=default_workers() if workers is None else workers,
        began=began,
        pool=pool,
    )
    status = search.run(progress)
    search.stats.ms = (time.perf_counter() - began) * 1000
    return Expansion(status, search.root.solved, search.stats, window)


def plan_strong(
    facts: str,
    *,
    horizon: int | None = None,
    max_horizon: int = 12,
    past_window: int | None = None,
    consts: Consts | None = None,
    time_limit: float | None = None,
    workers: int | None = None,
    progress: Callable[[str], None] | None = None,
    pool: Tasks | None = None,
) -> dict:
    """A strong plan by expansion, checked (SPEC §3 plan object).  ``horizon``: the
    plan's horizon exactly (leaves that know the goal earlier stay idle).  ``pool``:
    the runner of the node plans and of the check's pieces (``expand``'s)."""
    began = time.perf_counter()
    most = horizon if horizon is not None else max_horizon
    found = expand(
        facts,
        max_horizon=most,
        past_window=past_window,
        consts=consts,
        time_limit=time_limit,
        workers=workers,
        progress=progress,
        pool=pool,
    )
    if found.tree is None:
        return no_plan("timeout" if found.status == "timeout" else "no-plan", most)
    depth = found.tree.depth if horizon is None else horizon
    graph = graph_of(found.tree, problem_of(facts).sensors)
    if not fits(graph):
        raise ExpansionError(
            f"the expanded plan unfolds to {graph.unfolded} occurrences, more than "
            "hapx.model.graph.UNFOLD_LIMIT: the check needs its tree"
        )
    plan = check_split(facts, found.tree, depth, found.window, consts, workers=workers,
                       pool=pool)
    plan["graph"] = graph.to_json()
    splits = plan["branches"]
    s = found.stats
    if progress:
        progress(
            f"expansion: {s.paths} paths, {s.failed} failed, {s.memo_hits} reused, "
            f"{len(splits) + 1} leaves, {graph.size} graph nodes, horizon {depth}, checked "
            f"({time.perf_counter() - began:.2f} s)"
        )
    return plan
