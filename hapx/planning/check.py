"""The expanded tree as an h-approximation plan, checked by the one-shot encodings.

hapx.planning.expand builds a strong plan as a tree of path plans (``Subtree``); the
tree is output only as the model of the one-shot encodings that has exactly its
occurrences, so that what is printed is an h-approximation plan (SPEC §3) and not
the expansion's own account of it.

``assemble`` numbers the tree's branches as hapx_base.lp does (idsUsed/nextBr: ids in
the order of the splitting nodes, by step and then by parent id; the positive result
stays in the parent), and ``check_tree`` runs the one-shot encodings (hapx_base.lp,
strong goals) with exactly the tree's occurrences: the plan is returned only if that
program has a model in which every leaf knows the goal, and the plan is that model's.
A tree that fails the check is a bug: ``ExpansionError``.  ``check_split`` is the
same check with the tree cut at its first sensing nodes into pieces of at most
``PIECE_LEAVES`` leaves, each piece the one-shot program with the shared prefix (the
cut results as the narrative's sensed/brInvalid), two at a time; the pieces have
their models iff the whole program has its model, and the plan is the union of the
pieces' models in the tree's branch ids (see the comment above ``check_split``; the
tests compare it with the whole check).  The whole program grounds, for every
splitting node, every branch id as a candidate child: a tree with many leaves
grounds a very large program, and its pieces together take much less time (two at a
time, on two cores).

Knowledge of a path is knowledge under a bounded past window (``window``,
hapx.planning.window.postdiction_window by default); the expansion's states and the
check use the same window, under which the state-based computation derives exactly
what the one-shot program derives on that path (hapx.planning.state).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import clingo

from hapx.model.literal import fluent_of
from hapx.model.plan import plan_from_atoms
from hapx.planning.paths import PathPlan
from hapx.planning.pool import Runner, Tasks, default_workers
from hapx.planning.state import KnowledgeState
from hapx.solver.atoms import split_atom
from hapx.solver.encodings import encoding_files
from hapx.solver.solve import Consts, Solver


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


# -- the tree as an h-approximation plan ----------------------------------------------


def assemble(tree: Subtree) -> tuple[list[tuple[str, int, int]], list[tuple[int, int, int]]]:
    """The tree's occurrences (action, step, branch) and splits (step, parent, child),
    with the branch ids of hapx_base.lp: at each step the splitting nodes in order of
    their branch id get the next ids; the positive result stays in the parent."""
    # branch -> the subtree whose path it follows at the current step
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
    return _compared(plan_from_atoms(found[0], horizon), splits)


def _compared(plan: dict, splits: Sequence[tuple[int, int, int]]) -> dict:
    """``plan`` when it splits where the tree does and every leaf knows the goal;
    ExpansionError otherwise."""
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
    pool: Tasks | None = None,
) -> dict:
    """``check_tree`` of the whole tree, as pieces of at most ``leaves_per_piece``
    leaves checked in a pool of ``workers`` processes, or in ``pool`` (a caller's
    runner, not closed here), when there are several (see the comment above): the
    same plan object, ExpansionError when any piece fails."""
    whole = _number(tree, horizon)
    ids = {(t, s): b for (t, b), s in whole.sigs.items()}
    cuts = _pieces(tree, horizon, leaves_per_piece)
    restricted = _restricted(facts, {a for a, _, _ in whole.occ})
    all_consts = {**(consts or {}), "strong_goals": 1, "past_window": window}
    if workers is None:
        workers = default_workers()
    here = Runner(workers if len(cuts) > 1 else 1)
    runner: Tasks = pool if pool is not None and len(cuts) > 1 else here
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
        for fut in futures:
            fut.cancel()  # a failed piece: the others are not waited for
        here.close()
    for got in seen.values():
        atoms += got
    return _compared(plan_from_atoms(atoms, horizon), whole.splits)
