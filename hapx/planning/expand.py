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

Open nodes are independent, so they are planned in a pool of processes (``workers``)
once there are several of them; a small problem never starts the pool.

The tree is then an h-approximation plan: ``assemble`` numbers its branches as
hapx_base.lp does (idsUsed/nextBr: ids in the order of the splitting nodes, by step and
then by parent id; the positive result stays in the parent), and ``check_tree`` runs
the one-shot encodings (hapx_base.lp, strong goals) with exactly the tree's
occurrences: the tree is returned only if that program has a model in which every
leaf knows the goal, and the plan printed is that model's (SPEC §3).  A tree that
fails the check is a bug: ``ExpansionError``.  ``plan_strong`` runs that check as
``check_split``: the tree cut at its first sensing nodes into pieces of at most
``PIECE_LEAVES`` leaves, each piece the one-shot program with the shared prefix (the
cut results as the narrative's sensed/brInvalid), two at a time; the pieces have
their models iff the whole program has its model, and the plan is the union of the
pieces' models in the tree's branch ids (see the comment above ``check_split``; the
tests compare it with the whole check).  The whole program grounds, for every
splitting node, every branch id as a candidate child: a tree with many leaves
grounds a very large program, and its pieces together take much less time (two at a
time, on two cores).

Knowledge of a path is knowledge under a bounded past window (``past_window``,
hapx.planning.window.postdiction_window by default); the states and the check use the same
window, under which the state-based computation derives exactly what the one-shot
program derives on that path (hapx.planning.state).
"""

from __future__ import annotations

import multiprocessing
import os
import time
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass, field

import clingo

from hapx.model.literal import complement, fluent_of
from hapx.model.plan import no_plan, plan_from_atoms
from hapx.planning.paths import PathPlan, plan_path
from hapx.planning.state import KnowledgeState, update
from hapx.planning.window import postdiction_window
from hapx.solver.atoms import split_atom
from hapx.solver.encodings import encoding_files
from hapx.solver.solve import Consts, Solver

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
    consts: Consts | None = None,
    time_limit: float | None = None,
    workers: int | None = None,
    progress: Callable[[str], None] | None = None,
) -> Expansion:
    """The AND-OR expansion of path plans from the initial state: a tree whose every
    leaf knows the goal by step ``max_horizon``."""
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
    solver = Solver(given_options=["--warn=none"], defaults=False)
    solver.add(facts)
    solver.ground()
    ctl = solver.ctl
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
#:
#: Every other node (T,B) of the program's range (steps start..horizon, ids
#: 0..max_branch) is marked too, executed by no one and invalid (the narrative's
#: brInvalid/2): in the tree's model no such node is valid (the splits are compared
#: with the tree's below), so the model is the same; but the grounder then drops the
#: choice rule there (otherwise every action at every node a child id might take) and
#: every rule about a node that only a split at another step could create.
CHECK_RULES = """
exec(none,T,B) :- time(T), br(B), not exec(tree,T,B).
brInvalid(T-1,B) :- time(T), T > start, br(B), not exec(tree,T,B).
:- occ(A,T,B), not uBr(T,B).
:- occ(A,T,B), not possible(A,T,B).
:- occ(A,T,B), not notGoal(T,B).
:- exec(tree,T,B), not uBr(T,B).
#show split/3.
"""


def _solve_shown(program: str, horizon: int,
                 consts: Consts) -> list[Sequence[clingo.Symbol]]:
    """Up to two models (their shown atoms: reading every atom of a large tree costs more
    than grounding it) of hapx_base.lp one-shot with ``program``."""
    solver = Solver({"horizon": horizon, **consts}, models=2, defaults=False)
    solver.load(encoding_files()[:1])
    solver.add(program)
    solver.ground()
    return solver.solve(read="shown", keep="all").models


def check_tree(
    facts: str,
    occ: Sequence[tuple[str, int, int]],
    splits: Sequence[tuple[int, int, int]],
    horizon: int,
    window: int,
    consts: Consts | None = None,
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


# -- the check split into pieces ---------------------------------------------------
#
# The knowledge at a node of the one-shot program depends only on the node's own path
# from the root (its occurrences and the sensing results that lead to it: a child
# inherits its parent's knowledge at the split, nothing else crosses branches); every
# constraint is about one node; and the branch ids are a function of where the tree
# splits (idsUsed/nextBr).  So the check of the whole tree is the conjunction of
# checks of *pieces*: a piece is the tree with, at its first few sensing nodes, one
# outcome kept and the other cut off, and the narrative's own vocabulary (online.lp)
# says so: sensed(L,T) the kept result at that node, brInvalid(T,B) the cut branch.
# Each piece is the one-shot program with the piece's occurrences, marks and splits;
# every node of the tree is a valid node of some piece with exactly its knowledge,
# its occurrences and its split, so the pieces all have their model iff the whole
# check has its model, and that model is the union of the pieces' models, mapped to
# the tree's branch ids (the ids a node has in a piece differ; a node is named by the
# step and the outcomes of the sensings on its path, its *signature*).  The nodes
# before the cuts are in several pieces: their atoms must agree.  The whole tree's
# splits, leaves and goals are then compared as check_tree compares them.

Sig = tuple[tuple[int, bool], ...]  # the outcomes (step, positive?) on a node's path


@dataclass
class _Numbered:
    """A tree (or a piece of it) numbered as hapx_base.lp numbers it."""

    occ: list[tuple[str, int, int]]
    splits: list[tuple[int, int, int]]
    sigs: dict[tuple[int, int], Sig]  # valid node (step, branch) -> its signature
    spans: dict[int, tuple[int, int]]  # branch -> first and last step it is valid
    narrative: list[str]  # sensed/2 and brInvalid/2 facts of the cuts


def _number(tree: Subtree, horizon: int, cut: Sig = ()) -> _Numbered:
    """``assemble``'s numbering of the piece that takes the outcomes ``cut`` at the
    first ``len(cut)`` sensing nodes of its path (``()``: the whole tree), with the
    signature of every valid node."""
    follow: dict[int, Subtree] = {0: tree}
    sig: dict[int, Sig] = {0: ()}
    first = tree.state.step
    spans: dict[int, list[int]] = {0: [first, horizon]}
    occ: list[tuple[str, int, int]] = []
    splits: list[tuple[int, int, int]] = []
    sigs: dict[tuple[int, int], Sig] = {}
    narrative: list[str] = []
    next_id = 1
    for t in range(first, horizon):
        for b in sorted(follow):
            node, s = follow[b], sig[b]
            sigs[(t, b)] = s
            occ += [(a, t, b) for a in node.path.actions_at(t)]
            if t not in node.path.assumed:
                continue
            lit = node.path.assumed[t]
            child = node.children[t]
            positive = not lit.startswith("neg(")
            pos, neg = (node, child) if positive else (child, node)
            c = next_id
            next_id += 1
            splits.append((t, b, c))
            follow[b], sig[b] = pos, (*s, (t, True))
            follow[c], sig[c] = neg, (*s, (t, False))
            spans[c] = [t + 1, horizon]
            if len(s) < len(cut):  # a cut node: one outcome kept
                step, keep = cut[len(s)]
                if step != t or cut[: len(s)] != s:
                    raise ValueError(f"the cut {cut} is not a path of the tree")
                fluent = fluent_of(lit)
                gone = c if keep else b
                narrative.append(f"sensed({fluent if keep else f'neg({fluent})'},{t}).")
                narrative.append(f"brInvalid({t},{gone}).")
                spans[gone][1] = t
                del follow[gone], sig[gone]
    for b in follow:
        sigs[(horizon, b)] = sig[b]
    valid = {b: (lo, hi) for b, (lo, hi) in spans.items() if lo <= hi}
    return _Numbered(sorted(occ, key=lambda o: (o[1], o[2], o[0])), splits, sigs, valid,
                     narrative)


def _pieces(tree: Subtree, horizon: int, most: int) -> list[Sig]:
    """Cuts that split the tree into pieces of at most ``most`` leaves (a piece with
    one leaf cannot be cut further), the largest first."""
    leaves = [s for (t, _), s in _number(tree, horizon).sigs.items() if t == horizon]
    out: list[tuple[int, Sig]] = []
    todo: list[Sig] = [()]
    while todo:
        cut = todo.pop()
        under = [s for s in leaves if s[: len(cut)] == cut]
        if len(under) <= max(most, 1) or all(len(s) == len(cut) for s in under):
            out.append((len(under), cut))
            continue
        step = min(s[len(cut)][0] for s in under if len(s) > len(cut))
        todo += [(*cut, (step, True)), (*cut, (step, False))]
    return [cut for _, cut in sorted(out, key=lambda x: (-x[0], x[1]))]


_BRANCH_ARG = {"occ": (1, 2), "split": (0, 1), "uBr": (0, 1), "wGoal": (0, 1), "knows": (2, 3)}


def _check_piece(
    restricted: str,
    piece: _Numbered,
    horizon: int,
    consts: Consts,
    ids: dict[tuple[int, Sig], int],
    shared: int,
) -> tuple[str | None, dict[tuple[int, int], frozenset[str]], list[str]]:
    """One piece checked (run in a worker or here): an error, or the atoms of its
    model with the tree's branch ids: those of the nodes before its last cut (``shared``
    outcomes on their path: other pieces have them too) by node, the others in a list."""
    program = restricted
    program += "".join(f"occ({a},{t},{b}).\n" for a, t, b in piece.occ)
    program += "".join(
        f"exec(tree,{t},{b}).\n" for b, (lo, hi) in piece.spans.items() for t in range(lo, hi + 1)
    )
    program += "\n".join(piece.narrative) + "\n" + CHECK_RULES
    found = _solve_shown(program, horizon, {**consts, "max_branch": len(piece.splits)})
    if len(found) != 1:
        return ("no model" if not found else "several models"), {}, []
    if sorted(piece.splits) != sorted(_splits_of(found[0])):
        return "the piece splits elsewhere than the tree", {}, []
    by_node: dict[tuple[int, int], set[str]] = {}
    own: list[str] = []
    for atom in found[0]:
        text = str(atom)
        name, args = split_atom(text)
        if name == "nextBr":
            t, b = int(args[0]), int(args[1])
            node = (t, b)
            if node not in piece.sigs:
                return f"{text} is about a node that is not in the tree", {}, []
            s = piece.sigs[node]
            args = [args[0], str(ids[(t, s)]), str(ids[(t + 1, (*s, (t, False)))])]
        elif name in _BRANCH_ARG:
            at, where = _BRANCH_ARG[name]
            node = (int(args[at]), int(args[where]))
            if node not in piece.sigs:
                return f"{text} is about a node that is not in the tree", {}, []
            args[where] = str(ids[(node[0], piece.sigs[node])])
        else:
            continue
        mapped = f"{name}({','.join(args)})"
        s = piece.sigs[node]
        if len(s) < shared:
            by_node.setdefault((node[0], ids[(node[0], s)]), set()).add(mapped)
        else:
            own.append(mapped)
    return None, {n: frozenset(a) for n, a in by_node.items()}, own


def _splits_of(atoms: Sequence[clingo.Symbol]) -> list[tuple[int, int, int]]:
    return [
        (a.arguments[0].number, a.arguments[1].number, a.arguments[2].number)
        for a in atoms
        if a.name == "nextBr" and len(a.arguments) == 3
    ]


#: Pieces of at most this many leaves: the one-shot grounding of a tree grows with the
#: square of its branches (every branch id a candidate child of every splitting node).
PIECE_LEAVES = 8


def check_split(
    facts: str,
    tree: Subtree,
    horizon: int,
    window: int,
    consts: Consts | None = None,
    *,
    leaves_per_piece: int = PIECE_LEAVES,
    workers: int | None = None,
) -> dict:
    """``check_tree`` of the whole tree, as pieces of at most ``leaves_per_piece``
    leaves checked in a pool of ``workers`` processes (see the comment above): the
    same plan object, ExpansionError when any piece fails."""
    whole = _number(tree, horizon)
    ids = {(t, s): b for (t, b), s in whole.sigs.items()}
    cuts = _pieces(tree, horizon, leaves_per_piece)
    restricted = _restricted(facts, {a for a, _, _ in whole.occ})
    all_consts = {**(consts or {}), "strong_goals": 1, "past_window": window}
    if workers is None:
        workers = min(2, os.cpu_count() or 1)
    runner = _Runner(workers if len(cuts) > 1 else 1)
    futures = [
        runner.submit(_check_piece, restricted, _number(tree, horizon, cut), horizon,
                      all_consts, ids, len(cut))
        for cut in cuts
    ]
    seen: dict[tuple[int, int], frozenset[str]] = {}
    atoms: list[str] = []
    try:
        for cut, fut in zip(cuts, futures, strict=True):
            error, by_node, own = fut.result()
            if error is not None:
                raise ExpansionError(
                    f"the expanded tree ({len(whole.splits) + 1} leaves, horizon {horizon}) "
                    f"is not an h-approximation strong plan: the check of its piece {cut} "
                    f"has {error}" if "model" in error else f"piece {cut}: {error}"
                )
            atoms += own
            for node, got in by_node.items():
                if seen.setdefault(node, got) != got:
                    raise ExpansionError(f"two pieces disagree about the node {node}")
    finally:
        runner.close()
    for got in seen.values():
        atoms += got
    plan = plan_from_atoms(atoms, horizon)
    found = sorted((b["step"], b["parent"], b["child"]) for b in plan["branches"])
    if found != sorted(whole.splits):
        raise ExpansionError(f"the check split the tree as {found}, the expansion as "
                             f"{whole.splits}")
    if len(plan["leaves"]) != len(whole.splits) + 1 or not all(x["goal"] for x in plan["leaves"]):
        raise ExpansionError("a leaf of the expanded tree does not know the goal")
    return plan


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
        return no_plan("timeout" if found.status == "timeout" else "no-plan", most)
    depth = found.tree.depth if horizon is None else horizon
    plan = check_split(facts, found.tree, depth, found.window, consts, workers=workers)
    splits = plan["branches"]
    s = found.stats
    if progress:
        progress(
            f"expansion: {s.paths} paths, {s.failed} failed, {s.memo_hits} reused, "
            f"{len(splits) + 1} leaves, horizon {depth}, checked "
            f"({time.perf_counter() - began:.2f} s)"
        )
    return plan
