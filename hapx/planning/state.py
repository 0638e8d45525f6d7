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

import functools
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import clingo

from hapx.model.literal import complement
from hapx.model.problem import problem_of
from hapx.planning.explain import plain_facts
from hapx.solver.atoms import shown_atoms
from hapx.solver.encodings import MODES, encoding_files
from hapx.solver.multishot import Planner
from hapx.solver.solve import TOTALS, Consts, facts_of

#: The encodings of a state update.
UPDATE_ENCODINGS = MODES["update"]
ROLLING_UPDATE = MODES["rolling-update"]
#: The encodings of the initial state's update (step 0, nothing before it): no earlier
#: step to abduce an exogenous action at (explain.lp), to sense at (path.lp) or to
#: request one at (request.lp), and no state to start from (state.lp).  The same state
#: as UPDATE_ENCODINGS give (tests/test_initial_update.py), in less time (fewer rules
#: to ground and solve).
INITIAL_ENCODINGS = MODES["initial"]


@dataclass(frozen=True)
class KnowledgeState:
    """What the lived path knows at ``step``: (literal, step it is about) pairs and
    (effect proposition, step) pairs of the EPs applied within the window.

    ``still``: steps t < ``step`` over which the world stood still (what was executed
    at t has no effect proposition, and the problem has no exogenous action, so the
    world at t+1 is the world at t; ``still_steps``).  The programs see such a step
    merged with the step after it (``virtual``): the window of W steps reaches back
    over W steps at which something may have changed, however many sensing or idle
    steps lie between (medpks010: the stain, then ten inspections, postdicts with
    W = 2).  ``knows`` stays in real steps: knowledge about a merged step is kept at
    each of its real steps (the world was the same at all of them).  ``still_from``:
    ``still`` is complete from that step on; ``still_before`` still steps lay before
    it (the program needs their count to place the initial step)."""

    step: int
    knows: frozenset[tuple[str, int]]
    applied: frozenset[tuple[str, int]] = frozenset()
    initial: frozenset[str] = frozenset()  # knowsInit/3: literals known to hold initially
    touched: frozenset[str] = frozenset()  # touched/3: fluents an applied EP may have changed
    still: frozenset[int] = frozenset()
    still_from: int = 0
    still_before: int = 0

    def virtual(self, t: int) -> int:
        """The program's step for real step ``t`` (``still_from <= t <= step``, or 0):
        t plus the still steps from t on; the present is its own step."""
        later = sum(1 for q in self.still if q >= t)
        return t + later + (self.still_before if t <= 0 else 0)

    def initial_step(self) -> int | None:
        """The program's step of the initial state (its real step 0), or None when the
        state no longer covers it: then the effect propositions applied between it and
        ``still_from`` are not kept, and inertia from the initial state over them
        would be unsound (a state that never merged a step places it at 0: the
        window cuts it off)."""
        if self.still_from > 0:
            return None
        return self.virtual(0)

    def real_steps(self, lowest: int) -> dict[int, list[int]]:
        """Program step -> the real steps it stands for, for the program's steps from
        ``lowest`` to ``step`` (those whose real steps lie before ``still_from`` are
        left out: nothing is kept about them)."""
        out: dict[int, list[int]] = {}
        v, t = self.step, self.step
        while t >= self.still_from and v >= lowest:
            out.setdefault(v, []).append(t)
            t -= 1
            if t not in self.still:
                v -= 1
        return out

    def facts(self) -> str:
        """``state/2``, ``stateApp/2``, ``stateInit/1``, ``stateTouched/1`` facts for
        encodings/state.lp, at the program's steps (``virtual``)."""
        v = _program_steps(self)
        out = sorted({f"state({lit},{v(t)})." for lit, t in self.knows})
        out += sorted({f"stateApp({e},{v(t)})." for e, t in self.applied})
        out += [f"stateInit({lit})." for lit in sorted(self.initial)]
        out += [f"stateTouched({f})." for f in sorted(self.touched)]
        return "\n".join(out) + "\n"

    @functools.cached_property
    def literals(self) -> frozenset[str]:
        """Every literal it knows, about any step or about the initial state."""
        return frozenset(lit for lit, _ in self.knows) | self.initial

    def now(self) -> set[str]:
        """The literals known to hold at ``step``."""
        return {lit for lit, t in self.knows if t == self.step}


#: A still step's knowledge is kept at each of its real steps, but at no more than
#: this many real steps before the present besides the first (a robot idle for hours
#: keeps a state of bounded size).
KEEP_REAL = 64


def still_steps(facts: str) -> frozenset[str] | None:
    """The actions that may change the world (those with an effect proposition), or
    None when the world may change at any step (the problem has exogenous actions,
    ea/1, or requestable ones): then no step is still."""
    problem = problem_of(facts)
    if problem.all_exogenous or problem.requestable:
        return None
    return frozenset(problem.effect_propositions)


@dataclass
class Update:
    """The result of a state update."""

    state: KnowledgeState | None  # None: the narrative contradicts what is known
    explained: list[tuple[str, int]] = field(default_factory=list)
    ms: float = 0.0


#: The atoms a state is read from (update.lp's #show), by name: their arity.
_STATE_ATOMS = {"knows": 4, "app": 4, "knowsInit": 3, "touched": 3, "uBr": 2}
#: The exogenous actions an update abduced (explain.lp's #show).
_EXO_ATOMS = {"exoHappened": 3}


def state_from_atoms(atoms: Iterable[clingo.Symbol], step: int) -> KnowledgeState | None:
    """The state at ``step`` of branch 0 in a model (its shown atoms); None when the
    node is not valid."""
    knows, applied, initial, touched, valid = set(), set(), set(), set(), False
    at = str(step)
    for name, args in shown_atoms(atoms, _STATE_ATOMS):
        if name == "knows":
            if args[2] == at and args[3] == "0":
                knows.add((args[0], int(args[1])))
        elif name == "app":
            if args[2] == at and args[3] == "0":
                applied.add((args[0], int(args[1])))
        elif name == "knowsInit":
            if args[1] == at and args[2] == "0":
                initial.add(args[0])
        elif name == "touched":
            if args[1] == at and args[2] == "0":
                touched.add(args[0])
        elif name == "uBr":
            valid = valid or (args[0] == at and args[1] == "0")
    if not valid:
        return None
    return KnowledgeState(
        step, frozenset(knows), frozenset(applied), frozenset(initial), frozenset(touched)
    )


def update(
    facts: str,
    state: KnowledgeState | None,
    narrative: Sequence[clingo.Symbol],
    upto: int,
    consts: Consts,
    exo_allowed: int | None = None,
    still: Iterable[int] = (),
    *,
    direct_initial: bool = True,
    initial_encodings: Sequence[str] = INITIAL_ENCODINGS,
    spans: bool = True,
    extra: str = "",
    strict: bool = False,
) -> Update:
    """The state at step ``upto``, from ``state`` (None: the initial state, step 0)
    and the narrative (``exec(A,T,0)``, ``idle(T,0)``, ``sensed(L,T)``) of the steps
    from the state's step on: every step before ``upto`` executed or idle, sensing
    results up to ``upto``.  ``exo_allowed``: at most that many exogenous actions
    abduced in these steps (the seed's bound, rules (7a)-(7c), less those abduced
    before them): the update prefers the fewest (update.lp), so when even those are
    too many, no explanation within the bound exists.  ``still``: the steps from the
    state's step on over which the world stood still (KnowledgeState.still).

    The initial state is read off the facts when they decide it without reasoning
    (``initial_state``), unless ``direct_initial`` is False: the same state, without
    a program to ground and solve before the first plan.  Otherwise its program loads
    ``initial_encodings`` (UPDATE_ENCODINGS give the same state, in more time).
    tests/test_initial_update.py compares these ways.  ``spans``:
    hapx.solver.multishot.Planner's.  ``extra``: more rules, grounded once the steps
    up to ``upto`` are (a check's constraints, hapx.planning.expand.check_graph);
    ``strict``: a narrative atom that is no external of the program (an ``exec`` of an
    action that cannot be possible there) makes the update fail (state None) instead
    of being left out."""
    began = time.perf_counter()
    # (past_window = 0 makes hapx_base.lp inconsistent: the program says so)
    if (state is None and upto == 0 and not narrative and direct_initial
            and consts.get("past_window", -1) != 0):
        direct = initial_state(facts)
        if direct is not None:
            return Update(direct, [], (time.perf_counter() - began) * 1000)
    start = 0 if state is None else state.step
    consts = {**consts, "start": start, "max_branch": 0, "strong_goals": 0, "show_past": -1}
    if state is not None:
        consts["initial"] = initial_const(state)
    program = "" if state is None else state.facts()
    files = initial_encodings if state is None and upto == 0 else UPDATE_ENCODINGS
    planner = Planner(facts, encoding_files(files), consts, (), extra_program=program,
                      spans=spans)
    planner.extend(upto)
    if extra:  # grounded over the steps' atoms, which the program's own parts made
        planner.ctl.add("hapx_extra", [], extra)
        planner.ctl.ground([("hapx_extra", [])])
    for atom in narrative:
        if strict:
            found = planner.ctl.symbolic_atoms[atom]
            if found is None or not found.is_external:
                return Update(None, [], (time.perf_counter() - began) * 1000)
        planner.ctl.assign_external(atom, True)
    # nothing is decided at the step reached: its actions are the planner's business
    idle = clingo.Function("idle", [clingo.Number(upto), clingo.Number(0)])
    planner.ctl.assign_external(idle, True)
    planner.ctl.assign_external(_read_at(upto), True)
    return _solve_update(planner.ctl, upto, 0, exo_allowed, began, state, still)


def initial_state(facts: str) -> KnowledgeState | None:
    """The initial state (step 0, nothing sensed yet) read off the facts, when they
    decide it without reasoning; None when the update program has to (``update``).
    At step 0 nothing has happened, so hapx_base.lp's knowledge there is the least
    fixpoint of rule T1 (the init/1 literals) and the T2 rules on knowsInit/3, which
    derive a literal of a oneof/2 or orClause/2 group only from known literals of the
    group or from the complements of its other members (or from nothing, for a group
    of one).  So when no init/1 literal is a literal of a group, nor the complement of
    one, and every group has two members or more, the state is the init/1 literals,
    known about step 0 and about the initial state (knowsInit/3); when two of them
    are complementary the program reports the contradiction.  Facts that are not
    plain facts (rules, choices, externals) go to the program too."""
    if not plain_facts(facts):
        return None
    read = facts_of(facts)
    if any(read.atoms(name, arity) for name, arity in _PROGRAM_ATOMS):
        return None  # facts that say more than a problem: the program reads them
    init = {str(a[0]) for a in read.args("init", 1)}
    members: dict[str, set[str]] = {}
    for name in ("oneof", "orClause"):
        for group, lit in read.args(name, 2):
            members.setdefault(f"{name}/{group}", set()).add(str(lit))
    grouped = set().union(*members.values())
    if any(len(m) < 2 for m in members.values()):
        return None
    if any(complement(lit) in init or lit in grouped or complement(lit) in grouped
           for lit in init):
        return None
    return KnowledgeState(0, frozenset((lit, 0) for lit in init), initial=frozenset(init))


#: Atoms that a problem's facts do not hold, but that would change the knowledge at
#: step 0 if some facts did: the narrative, and the predicates the encodings derive it
#: from.  Facts with any of them go to the update program.
_PROGRAM_ATOMS = (("exec", 3), ("sensed", 2), ("occ", 3), ("knows", 4), ("knowsInit", 3),
                  ("app", 4), ("apply", 3), ("touched", 3), ("uBr", 2), ("brInvalid", 2),
                  ("state", 2), ("stateInit", 1))


def initial_const(state: KnowledgeState) -> int:
    """The constant ``initial`` of a program of ``state`` (hapx_base.lp): the step of
    the initial state, -1 for none."""
    step = state.initial_step()
    return -1 if step is None else step


def _read_at(step: int) -> clingo.Symbol:
    return clingo.Function("readAt", [clingo.Number(step)])


def _solve_update(
    ctl: clingo.Control,
    upto: int,
    offset: int,
    exo_allowed: int | None,
    began: float,
    base: KnowledgeState | None = None,
    still: Iterable[int] = (),
) -> Update:
    best: list[list[clingo.Symbol]] = []
    solving = time.perf_counter()
    # a synchronous solve, not hapx.solver.solve.Solver.solve's asynchronous one: an update has
    # no time-out, and a thread per solve would cost a large share of a short update
    with ctl.solve(yield_=True) as handle:
        for model in handle:
            best[:] = [model.symbols(shown=True)]
    TOTALS.solved((time.perf_counter() - solving) * 1000)
    ms = (time.perf_counter() - began) * 1000
    if not best:
        return Update(None, [], ms)
    atoms = best[0]
    explained = sorted(
        (args[0], int(args[1]) + offset) for _, args in shown_atoms(atoms, _EXO_ATOMS)
    )
    if exo_allowed is not None and len(explained) > max(exo_allowed, 0):
        return Update(None, explained, ms)
    state = state_from_atoms(atoms, upto - offset)
    if state is None:
        return Update(None, explained, ms)
    return Update(_real(state, upto, offset, base, still), explained, ms)


def _real(
    state: KnowledgeState, upto: int, offset: int, base: KnowledgeState | None,
    still: Iterable[int],
) -> KnowledgeState:
    """The state read from a program (its steps shifted by ``offset``, still steps
    merged as ``base`` merged them) in real steps, with ``base``'s still steps and
    ``still``."""
    merged = base if base is not None and base.still else None  # its still steps merged
    steps: dict[int, list[int]] = {}
    if merged is not None:
        lowest = min((t for _, t in state.knows), default=upto - offset) + offset
        steps = merged.real_steps(lowest)

    def real(t: int) -> list[int]:
        u = t + offset
        if merged is None or u > merged.step:
            return [u] if u >= 0 else []
        ts = steps.get(u, [])  # latest first: the first real step and the KEEP_REAL last
        return ts if len(ts) <= KEEP_REAL else [*ts[:KEEP_REAL], ts[-1]]

    knows = frozenset((lit, r) for lit, t in state.knows for r in real(t))
    applied = frozenset((e, r) for e, t in state.applied for r in real(t))
    old = base.still if base is not None else frozenset()
    every = old | {t for t in still if t < upto}
    if not every:
        return KnowledgeState(upto, knows, applied, state.initial, state.touched)
    kept = min((t for _, t in knows | applied), default=upto)
    before = (base.still_before if base is not None else 0) + sum(1 for t in every if t < kept)
    return KnowledgeState(
        upto, knows, applied, state.initial, state.touched,
        frozenset(t for t in every if t >= kept), kept, before,
    )


def state_externals(state: KnowledgeState, offset: int) -> set[clingo.Symbol]:
    """The externals of rolling.lp that make ``state`` the state of the program, its
    steps shifted by ``-offset`` (what falls before step 0 is left out): state/2,
    stateApp/2, stateInit/1, stateTouched/1, and initialStep/1 while the initial step
    is in the window.  A still step is the program's step after it
    (KnowledgeState.virtual)."""
    at = _program_steps(state)
    out = {
        external_atom("state", lit, at(t) - offset)
        for lit, t in state.knows
        if at(t) - offset >= 0
    }
    out |= {
        external_atom("stateApp", e, at(t) - offset)
        for e, t in state.applied
        if at(t) - offset >= 0
    }
    out |= {external_atom("stateInit", lit) for lit in state.initial}
    out |= {external_atom("stateTouched", f) for f in state.touched}
    origin = state.initial_step()
    if origin is not None and origin - offset >= 0:  # the initial state lies in the window
        out.add(clingo.Function("initialStep", [clingo.Number(origin - offset)]))
    return out


@functools.lru_cache(maxsize=1 << 16)
def external_atom(name: str, term: str, step: int | None = None) -> clingo.Symbol:
    """``name(term,step)`` (``name(term)`` without a step) as a symbol, made once: a
    state names the same literals at the same few program steps at every decision,
    and making a symbol costs clingo a call per argument."""
    args = [parse_term(term)] if step is None else [parse_term(term), clingo.Number(step)]
    return clingo.Function(name, args)


def _program_steps(state: KnowledgeState):
    """Real step -> the program's step, for the steps of ``state``."""
    if not state.still:
        return lambda t: t
    table = {t: v for v, ts in state.real_steps(-(1 << 30)).items() for t in ts}
    return lambda t: table[t] if t in table else state.virtual(t)


@functools.lru_cache(maxsize=1 << 16)
def parse_term(text: str) -> clingo.Symbol:
    """``clingo.parse_term``, once per text: a state names the same literals at every
    decision."""
    return clingo.parse_term(text)


def switch_externals(
    ctl: clingo.Control,
    on: set[clingo.Symbol],
    new: set[clingo.Symbol],
    literals: dict[clingo.Symbol, int],
) -> set[clingo.Symbol]:
    """Make exactly the externals ``new`` true (of those switched before, ``on``);
    the set now true.  ``literals``: the program literal of each external, filled
    here, so that a long run looks each one up once (by symbol, clingo's
    assign_external looks the atom up at every call); an atom that
    is no external of the program, yet, goes by symbol, as assign_external takes it."""
    atoms = ctl.symbolic_atoms
    for value, changed in ((False, on - new), (True, new - on)):
        for atom in changed:
            literal = literals.get(atom)
            if literal is None:
                found = atoms[atom]
                if found is not None and found.is_external:
                    literal = literals[atom] = found.literal
            ctl.assign_external(atom if literal is None else literal, value)
    return new


def rolling_consts(consts: Consts | None, window: int) -> dict[str, int | str]:
    """The constants of a rolling.lp program: the present is step ``window``, the
    window reaches back to step 0, the initial step comes as an external, one branch."""
    return {
        **(consts or {}),
        "start": window,
        "past_window": window,
        "initial": -1,
        "max_branch": 0,
        "strong_goals": 0,
        "weak_path": 0,
    }


class RollingUpdate:
    """State updates with one ground program (rolling.lp's shifted steps): the base
    state at step ``window``, the ``steps`` slices after it for the narrative; each
    update switches externals and solves, so its cost does not grow with the run.
    ``spans``: hapx.solver.multishot.Planner's."""

    def __init__(self, facts: str, window: int, consts: Consts, steps: int,
                 spans: bool = True) -> None:
        self.window, self.steps = window, steps
        all_consts = {**rolling_consts(consts, window), "show_past": -1}
        self.planner = Planner(facts, encoding_files(ROLLING_UPDATE), all_consts, (),
                               spans=spans)
        self.planner.ctl.enable_cleanup = False  # as hapx.planning.paths.RollingPlanner
        self.planner.extend(window + steps)
        self.on: set[clingo.Symbol] = set()
        self.literals: dict[clingo.Symbol, int] = {}  # switch_externals' look-ups

    def update(
        self,
        state: KnowledgeState,
        narrative: Sequence[clingo.Symbol],
        upto: int,
        exo_allowed: int | None = None,
        still: Iterable[int] = (),
    ) -> Update:
        began = time.perf_counter()
        if not 0 < upto - state.step <= self.steps:
            raise ValueError(f"a rolling update covers 1..{self.steps} steps")
        offset = state.step - self.window
        num = clingo.Number
        new = state_externals(state, offset)
        for atom in narrative:
            args = list(atom.arguments)
            where = 0 if atom.name == "idle" else 1
            args[where] = num(args[where].number - offset)
            new.add(clingo.Function(atom.name, args))
        for t in range(upto - offset, self.window + self.steps + 1):  # nothing planned
            new.add(clingo.Function("idle", [num(t), num(0)]))
        new.add(_read_at(upto - offset))  # update.lp: knowledge is shown there only
        self.on = switch_externals(self.planner.ctl, self.on, new, self.literals)
        return _solve_update(
            self.planner.ctl, upto, offset, exo_allowed, began, state, still
        )
