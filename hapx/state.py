"""The knowledge state of the lived path, and how one executed step updates it.

A robot that plans online only needs what its path knows *now*: knowledge about
the present and the last W steps (``knows(L,T,N,0)`` for ``N-W <= T <= N``) and the
effect propositions applied in that window (``app(E,T,N,0)``), as hapx_base.lp
derives them.  Every rule of the h-approximation that defines knowledge at step
T1 reads only knowledge at T1 or T1-1 (see hapx_base.lp), so this state is all
that the steps before N contribute: the controller keeps it, updates it with each
executed step, and plans from it (``encodings/state.lp``, ``-c start=N``) instead
of re-grounding the whole narrative.

The update is one small solve of the same encodings (hapx_base.lp, online.lp,
explain.lp, state.lp, path.lp) over the last steps, with the narrative of those
steps as externals and no goal: the knowledge it derives is exactly what the
one-shot program with the same past window derives on the lived path, so the
possible-worlds reference judges it as it judges the planner.  Unexpected changes
are explained there by abducing exogenous actions (explain.lp, fewest first); when
even that leaves the narrative inconsistent, the update reports a contradiction.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import clingo

from hapx.planner import Planner, encoding_files

#: The encodings of a state update.
UPDATE_ENCODINGS = ("hapx_base", "online", "explain", "state", "path")

#: Fewest abduced exogenous actions first (the seed's criterion @4).
FEWEST_EXO = "#minimize { 1@4,A,T,B : exoHappened(A,T,B) }.\n"


@dataclass(frozen=True)
class KnowledgeState:
    """What the lived path knows at ``step``: (literal, step it is about) pairs and
    (effect proposition, step) pairs of the EPs applied within the window."""

    step: int
    knows: frozenset[tuple[clingo.Symbol, int]]
    applied: frozenset[tuple[clingo.Symbol, int]] = frozenset()

    def facts(self) -> str:
        """``state/2`` and ``stateApp/2`` facts for encodings/state.lp."""
        out = [f"state({lit},{t})." for lit, t in sorted(self.knows)]
        out += [f"stateApp({e},{t})." for e, t in sorted(self.applied)]
        return "\n".join(out) + "\n"

    def now(self) -> set[clingo.Symbol]:
        """The literals known to hold at ``step``."""
        return {lit for lit, t in self.knows if t == self.step}

    def holds(self, literal: clingo.Symbol, step: int | None = None) -> bool:
        return (literal, self.step if step is None else step) in self.knows


@dataclass
class Update:
    """The result of a state update."""

    state: KnowledgeState | None  # None: the narrative contradicts what is known
    explained: list[tuple[clingo.Symbol, int]] = field(default_factory=list)
    ms: float = 0.0


def state_from_atoms(atoms: Iterable[clingo.Symbol], step: int) -> KnowledgeState | None:
    """The state at ``step`` of branch 0 in a model; None when the node is not valid."""
    knows, applied, valid = set(), set(), False
    for a in atoms:
        if a.match("knows", 4):
            if a.arguments[2].number == step and a.arguments[3].number == 0:
                knows.add((a.arguments[0], a.arguments[1].number))
        elif a.match("app", 4):
            if a.arguments[2].number == step and a.arguments[3].number == 0:
                applied.add((a.arguments[0], a.arguments[1].number))
        elif a.match("uBr", 2):
            valid = valid or (a.arguments[0].number == step and a.arguments[1].number == 0)
    if not valid:
        return None
    return KnowledgeState(step, frozenset(knows), frozenset(applied))


def update(
    facts: str,
    state: KnowledgeState | None,
    narrative: Sequence[clingo.Symbol],
    upto: int,
    consts: dict[str, object],
) -> Update:
    """The state at step ``upto``, from ``state`` (None: the initial state, step 0)
    and the narrative (``exec(A,T,0)``, ``idle(T,0)``, ``sensed(L,T)``) of the steps
    from the state's step on: every step before ``upto`` executed or idle, sensing
    results up to ``upto``."""
    import time

    began = time.perf_counter()
    start = 0 if state is None else state.step
    consts = {**consts, "start": start, "max_branch": 0, "strong_goals": 0}
    program = "" if state is None else state.facts()
    planner = Planner(
        facts, encoding_files(UPDATE_ENCODINGS), consts, (), extra_program=program + FEWEST_EXO
    )
    planner.extend(upto)
    ctl = planner.ctl
    for atom in narrative:
        ctl.assign_external(atom, True)
    # nothing is decided at the step reached: its actions are the planner's business
    ctl.assign_external(clingo.Function("idle", [clingo.Number(upto), clingo.Number(0)]), True)
    best: list[list[clingo.Symbol]] = []
    with ctl.solve(yield_=True) as handle:
        for model in handle:
            best[:] = [model.symbols(atoms=True)]
    ms = (time.perf_counter() - began) * 1000
    if not best:
        return Update(None, [], ms)
    atoms = best[0]
    explained = sorted(
        (a.arguments[0], a.arguments[1].number) for a in atoms if a.match("exoHappened", 3)
    )
    return Update(state_from_atoms(atoms, upto), explained, ms)
