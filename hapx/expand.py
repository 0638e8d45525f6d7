"""Strong plans by AND-OR expansion of path plans, checked by the h-approximation.

The one-shot planner (hapx.planner) grounds the whole branching tree: every action
at every step in every branch id.  Expansion builds the same kind of tree from
paths instead:

1. plan a *path* from the root's knowledge state with the path planner
   (hapx.paths.plan_path: a sensing action assumes the result the path needs);
2. every sensing on the path whose fluent was not known-whether has another
   outcome: an *open node*, whose knowledge state is the path's history up to the
   sensing plus the other result (hapx.state.update, the same encodings over those
   steps); plan a path from each open node, and so on (an AND over the outcomes of a
   sensing, an OR over the paths of a node);
3. an open node with no path within the horizon (or an outcome the h-approximation
   finds contradictory) fails: its parent plans another path, with the failed prefix
   forbidden (the actions of the path up to that sensing), and fails in turn when it
   has none;
4. a knowledge state solved once is solved for good: the memo maps it to its subtree.

Open nodes are independent, so they are planned in a pool of processes (``workers``)
once there are several of them; a small problem never starts the pool.

The tree is then an h-approximation plan: ``assemble`` numbers its branches as
hapx_base.lp does (idsUsed/nextBr: ids in the order of the splitting nodes, by step and
then by parent id; the positive result stays in the parent), and ``check_tree`` runs
the one-shot encodings (hapx_base.lp, strong goals) with exactly the tree's
occurrences: the tree is returned only if that program has a model in which every
leaf knows the goal, and the plan printed is that model's (SPEC §3).  A tree that
fails the check is a bug: ``ExpansionError``.

Knowledge of a path is knowledge under a bounded past window (``past_window``,
hapx.online.postdiction_window by default); the states and the check use the same
window, under which the state-based computation derives exactly what the one-shot
program derives on that path (hapx.state).
"""

from __future__ import annotations

import multiprocessing
import os
import time
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass, field

import clingo

from hapx.paths import PathPlan, plan_path
from hapx.planner import encoding_files, no_plan, plan_from_atoms
from hapx.state import KnowledgeState, update

#: Paths tried per node before it counts as failed (each one forbids a prefix).
MAX_TRIES = 12


class ExpansionError(RuntimeError):
    """The assembled tree is not an h-approximation strong plan (a bug, never output)."""


@dataclass
class Subtree:
    """A path from a node's state and, per sensing step of the path, the subtree of the
    outcome the path did not assume (it starts one step after the sensing)."""

    state: KnowledgeState
    path: PathPlan
    children: dict[int, Subtree] = field(default_factory=dict)

    @property
    def leaves(self) -> int:
        return 1 + sum(c.leaves for c in self.children.values())

    @property
    def depth(self) -> int:
        """The step at which the last leaf of this subtree knows the goal."""
        return max([self.path.goal_at, *(c.depth for c in self.children.values())])


@dataclass
class Stats:
    paths: int = 0  # path plans found
    failed: int = 0  # open nodes without a path (or with a contradictory outcome)
    memo_hits: int = 0  # open nodes whose state was solved before
    tasks: int = 0  # node plans run
    parallel: bool = False  # the process pool was used
    ms: float = 0.0


@dataclass
class Expansion:
    status: str  # "plan" | "no-plan" | "timeout"
    tree: Subtree | None
    stats: Stats
    window: int


# -- one node: a path and its open outcomes (run in a worker or here) -----------------


def _lit_fluent(lit: str) -> str:
    return lit[4:-1] if lit.startswith("neg(") else lit


def _complement(lit: str) -> str:
    return _lit_fluent(lit) if lit.startswith("neg(") else f"neg({lit})"


def _narrative(path: PathPlan, upto: int, last: str) -> list[clingo.Symbol]:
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
    consts: dict[str, object],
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
        other = _complement(lit)
        new = update(facts, state, _narrative(path, t, other), t + 1, consts, 0)
        opens.append((t, other, new.state))
    return "plan", path, opens


def _forbid(path: PathPlan, upto: int) -> str:
    """A rule that forbids the path's actions from its start to step ``upto`` together."""
    body = [f"occ({a},{t},0)" for t in range(path.start, upto + 1) for a in path.actions_at(t)]
    return ":- " + ", ".join(body) + ".\n"


# -- the AND-OR search ----------------------------------------------------------------


@dataclass
class _Node:
    state: KnowledgeState
    parent: _Node | None
    at: int  # the sensing step in the parent's path (-1: the root)
    forbidden: list[str] = field(default_factory=list)
    path: PathPlan | None = None
    children: dict[int, _Node] = field(default_factory=dict)
    solved: Subtree | None = None
    generation: int = 0  # bumped at every re-plan: older children are stale
    tries: int = 0


class _Runner:
    """Runs node plans here, or in a process pool once several are pending."""

    def __init__(self, workers: int) -> None:
        self.workers = workers
        self.pool: ProcessPoolExecutor | None = None

    def submit(self, fn: Callable, *args: object) -> Future:
        if self.pool is None and self.workers > 1:
            # fork: no re-import of the caller's main module, workers start at once (the
            # parent runs no solver while it forks: node plans run in the workers)
            methods = multiprocessing.get_all_start_methods()
            ctx = multiprocessing.get_context("fork" if "fork" in methods else "spawn")
            self.pool = ProcessPoolExecutor(max_workers=self.workers, mp_context=ctx)
        if self.pool is not None:
            return self.pool.submit(fn, *args)
        done: Future = Future()
        done.set_result(fn(*args))
        return done

    def close(self) -> None:
        """Stop the pool's workers (a node plan still running is not waited for)."""
        if self.pool is not None:
            workers = list(getattr(self.pool, "_processes", {}).values())
            self.pool.shutdown(wait=False, cancel_futures=True)
            for proc in workers:  # the processes this runner started, by their handle
                if proc.is_alive():
                    proc.terminate()
            for proc in workers:
                proc.join(5)


def expand(
    facts: str,
    *,
    max_horizon: int = 12,
    past_window: int | None = None,
    consts: dict[str, object] | None = None,
    time_limit: float | None = None,
    workers: int | None = None,
    progress: Callable[[str], None] | None = None,
) -> Expansion:
    """The AND-OR expansion of path plans from the initial state: a tree whose every
    leaf knows the goal by step ``max_horizon``."""
    from hapx.online import postdiction_window

    began = time.perf_counter()
    window = past_window if past_window and past_window > 0 else postdiction_window(facts)
    all_consts = {**(consts or {}), "past_window": window, "max_exo": 0}
    stats = Stats()
    first = update(facts, None, [], 0, all_consts, 0)
    if first.state is None:
        stats.ms = (time.perf_counter() - began) * 1000
        return Expansion("no-plan", None, stats, window)
    if workers is None:
        workers = min(2, os.cpu_count() or 1)
    memo: dict[KnowledgeState, Subtree] = {}
    dead: set[KnowledgeState] = set()
    root = _Node(first.state, None, -1)
    pending: dict[Future, tuple[_Node, int]] = {}
    # sequential until a node has two or more open outcomes: then the pool pays
    runner = _Runner(1)

    def remaining() -> float | None:
        return None if time_limit is None else time_limit - (time.perf_counter() - began)

    def start(node: _Node) -> None:
        if node.state in memo:
            stats.memo_hits += 1
            node.solved = memo[node.state]
            return settle(node)
        if node.state in dead and not node.forbidden:
            return fail(node)
        stats.tasks += 1
        left = remaining()
        fut = runner.submit(
            plan_node, facts, node.state, list(node.forbidden), max_horizon, all_consts,
            None if left is None else max(left, 0.01),
        )
        pending[fut] = (node, node.generation)

    def live(node: _Node) -> bool:
        """The node is still part of the tree being built."""
        while node.parent is not None:
            parent = node.parent
            if parent.children.get(node.at) is not node:
                return False
            node = parent
        return True

    def fail(node: _Node) -> None:
        stats.failed += 1
        if not node.forbidden:
            dead.add(node.state)
        parent = node.parent
        if parent is None or not live(node):
            return
        assert parent.path is not None
        replan(parent, _forbid(parent.path, node.at))

    def replan(node: _Node, rule: str) -> None:
        node.tries += 1
        node.forbidden.append(rule)
        node.path, node.children = None, {}
        node.generation += 1
        if node.tries > MAX_TRIES:
            return fail(node)
        start(node)

    def settle(node: _Node) -> None:
        """A node is solved: record it, and settle its parent when all are."""
        assert node.solved is not None
        memo.setdefault(node.state, node.solved)
        parent = node.parent
        if parent is None or not live(node):
            return
        if all(c.solved is not None for c in parent.children.values()):
            assert parent.path is not None
            parent.solved = Subtree(
                parent.state,
                parent.path,
                {t: c.solved for t, c in parent.children.items()},  # type: ignore[misc]
            )
            settle(parent)

    def received(node: _Node, result: tuple) -> str | None:
        status, path, opens = result
        if status == "timeout":
            return "timeout"
        if path is None:
            fail(node)
            return None
        stats.paths += 1
        node.path = path
        bad = [t for t, _, st in opens if st is None]
        if bad:
            stats.failed += 1
            replan(node, _forbid(path, bad[0]))
            return None
        node.children = {t: _Node(st, node, t) for t, _, st in opens}
        if not node.children:
            node.solved = Subtree(node.state, path)
            settle(node)
            return None
        if runner.workers == 1 and workers > 1 and len(opens) > 1:
            runner.workers = workers
            stats.parallel = True
        for child in list(node.children.values()):
            if node.children.get(child.at) is child:
                start(child)
        return None

    status = "no-plan"
    try:
        start(root)
        while pending:
            left = remaining()
            if left is not None and left <= 0:
                status = "timeout"
                break
            done, _ = wait(list(pending), timeout=left, return_when=FIRST_COMPLETED)
            if not done:
                status = "timeout"
                break
            for fut in done:
                node, generation = pending.pop(fut)
                if generation != node.generation or not live(node):
                    continue  # a stale answer: the node was re-planned meanwhile
                if received(node, fut.result()) == "timeout":
                    status = "timeout"
                    pending.clear()
                    break
            if progress and root.solved is None:
                progress(
                    f"expansion: {stats.paths} paths, {stats.failed} failed, "
                    f"{len(pending)} open ({time.perf_counter() - began:.1f} s)"
                )
    finally:
        runner.close()
    stats.ms = (time.perf_counter() - began) * 1000
    if root.solved is not None:
        return Expansion("plan", root.solved, stats, window)
    return Expansion(status, None, stats, window)


# -- the tree as an h-approximation plan ----------------------------------------------


def assemble(tree: Subtree) -> tuple[list[tuple[str, int, int]], list[tuple[int, int, int]]]:
    """The tree's occurrences (action, step, branch) and splits (step, parent, child),
    with the branch ids of hapx_base.lp: at each step the splitting nodes in order of
    their branch id get the next ids; the positive result stays in the parent."""
    # branch -> (subtree it follows, the step from which it follows it)
    follow: dict[int, Subtree] = {0: tree}
    occ: list[tuple[str, int, int]] = []
    splits: list[tuple[int, int, int]] = []
    horizon = tree.depth
    next_id = 1
    for t in range(tree.state.step, horizon):
        for b in sorted(follow):
            node = follow[b]
            occ += [(a, t, b) for a in node.path.actions_at(t)]
            if t in node.path.assumed:
                child = node.children[t]
                positive = not node.path.assumed[t].startswith("neg(")
                follow[b] = node if positive else child
                follow[next_id] = child if positive else node
                splits.append((t, b, next_id))
                next_id += 1
    return sorted(occ, key=lambda o: (o[1], o[2], o[0])), splits


def _restricted(facts: str, used: set[str]) -> str:
    """The facts without the actions the plan never uses (they cannot occur in the
    check, so the knowledge it derives is the same; the grounding is much smaller)."""
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], facts)
    ctl.ground([("base", [])])
    ep_of: dict[str, str] = {}
    for sa in ctl.symbolic_atoms.by_signature("hasEP", 2):
        ep_of[str(sa.symbol.arguments[1])] = str(sa.symbol.arguments[0])
    by_action = {("a", 1), ("hasEP", 2), ("hasPre", 2), ("hasKP", 2), ("ea", 1)}
    by_ep = {("hasCond", 2), ("hasEff", 2)}
    out = []
    for sa in ctl.symbolic_atoms:
        if not sa.is_fact:
            continue
        sym = sa.symbol
        sig = (sym.name, len(sym.arguments))
        if sig in by_action and str(sym.arguments[0]) not in used:
            continue
        if sig in by_ep and ep_of.get(str(sym.arguments[0])) not in used:
            continue
        out.append(f"{sym}.")
    return "\n".join(sorted(out)) + "\n"


#: The check's own rules: every occurrence of the tree is one the planner could have
#: chosen there (hapx_base.lp's choice rule: a valid node, the goal not reached, the
#: action possible), and every node of the tree is a node of the plan.
CHECK_RULES = """
:- occ(A,T,B), not uBr(T,B).
:- occ(A,T,B), not possible(A,T,B).
:- occ(A,T,B), not notGoal(T,B).
:- exec(tree,T,B), not uBr(T,B).
#show split/3.
"""


def _solve_shown(program: str, horizon: int, consts: dict[str, object]) -> list[list]:
    """Up to two models (their shown atoms: reading every atom of a large tree costs more
    than grounding it) of hapx_base.lp one-shot with ``program``."""
    args = ["2", "-c", f"horizon={horizon}"]
    for key, value in sorted(consts.items()):
        args += ["-c", f"{key}={value}"]
    ctl = clingo.Control(args, logger=lambda code, msg: None)
    ctl.load(encoding_files()[0])
    ctl.add("base", [], program)
    ctl.ground([("base", [])])
    found: list[list] = []
    with ctl.solve(yield_=True) as handle:
        for model in handle:
            found.append(model.symbols(shown=True))
    return found


def check_tree(
    facts: str,
    occ: Sequence[tuple[str, int, int]],
    splits: Sequence[tuple[int, int, int]],
    horizon: int,
    window: int,
    consts: dict[str, object] | None = None,
    start: int = 0,
    literal: bool = False,
) -> dict:
    """The one-shot encodings (hapx_base.lp, strong goals, max_branch = the splits)
    with the tree's occurrences as facts: the SPEC §3 plan of its model;
    ExpansionError when there is none, or when its branches are not the tree's.

    Every node of the tree is marked executed (``exec(tree,T,B)``, the encodings'
    own way of committing a node, as online.lp's narrative does), so the planner
    chooses nothing and the program is deterministic: the grounder derives the
    knowledge of the tree, and CHECK_RULES ask what the choice rule would have asked
    of each occurrence.

    ``literal=True``: the check as the issue states it, for the tests to compare: all
    the facts, the planner's choice rule free, and constraints that its occurrences be
    exactly the tree's (the same model; grounding every action in every branch)."""
    if literal:
        program = facts + "".join(f"fixedOcc({a},{t},{b}).\n" for a, t, b in occ)
        program += ":- occ(A,T,B), not fixedOcc(A,T,B).\n"
        program += ":- fixedOcc(A,T,B), not occ(A,T,B).\n#show split/3.\n"
    else:
        program = _restricted(facts, {a for a, _, _ in occ})
        program += "".join(f"occ({a},{t},{b}).\n" for a, t, b in occ)
        born = {0: start, **{c: t + 1 for t, _, c in splits}}
        program += "".join(
            f"exec(tree,{t},{b}).\n"
            for b, first in born.items()
            for t in range(first, horizon + 1)
        )
        program += CHECK_RULES
    all_consts = {
        **(consts or {}),
        "max_branch": len(splits),
        "strong_goals": 1,
        "past_window": window,
    }
    found = _solve_shown(program, horizon, all_consts)
    if not found:
        raise ExpansionError(
            f"the expanded tree ({len(splits) + 1} leaves, horizon {horizon}) is not an "
            "h-approximation strong plan: the one-shot check has no model"
        )
    if len(found) > 1:
        raise ExpansionError("the one-shot check of the expanded tree has several models")
    plan = plan_from_atoms(found[0], horizon)
    got = sorted((b["step"], b["parent"], b["child"]) for b in plan["branches"])
    if got != sorted(splits):
        raise ExpansionError(f"the check split the tree as {got}, the expansion as {splits}")
    if len(plan["leaves"]) != len(splits) + 1 or not all(x["goal"] for x in plan["leaves"]):
        raise ExpansionError("a leaf of the expanded tree does not know the goal")
    return plan


def plan_strong(
    facts: str,
    *,
    horizon: int | None = None,
    max_horizon: int = 12,
    past_window: int | None = None,
    consts: dict[str, object] | None = None,
    time_limit: float | None = None,
    workers: int | None = None,
    progress: Callable[[str], None] | None = None,
) -> dict:
    """A strong plan by expansion, checked (SPEC §3 plan object).  ``horizon``: the
    plan's horizon exactly (leaves that know the goal earlier stay idle)."""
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
    )
    if found.tree is None:
        return no_plan(found.status, most)
    occ, splits = assemble(found.tree)
    depth = found.tree.depth if horizon is None else horizon
    plan = check_tree(facts, occ, splits, depth, found.window, consts)
    s = found.stats
    if progress:
        progress(
            f"expansion: {s.paths} paths, {s.failed} failed, {s.memo_hits} reused, "
            f"{len(splits) + 1} leaves, horizon {depth}, checked "
            f"({time.perf_counter() - began:.2f} s)"
        )
    return plan
