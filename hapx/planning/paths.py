"""Weak plans as paths from a knowledge state (encodings/path.lp, state.lp).

``plan_path(facts, state, ...)`` finds a path plan from what the lived path knows
at ``state.step``: hapx_base.lp with path.lp (a sensing action assumes the result
it needs instead of splitting) and state.lp (the root is the state), in one
multi-shot solver extended step by step.  The horizon search starts at the lower
bound of hapx.planning.reach (relaxed reachability of knowledge) instead of at zero, so the
short horizons that cannot work are never proved unsatisfiable one by one; when
there is no bound, there is no plan at any horizon and nothing is solved.
The horizons are tried as ``schedule`` says: ``"shortest"`` (the default of the
controller: one solve, AHEAD steps beyond the bound (or a re-plan's hint), that
minimises the goal step, encodings/goalstep.lp; a longer one only when it has no
plan), ``"linear"`` (bound, bound+1, ...), ``"hinted"`` (linear, but a re-plan
first tries the length the last path had left) or ``"geometric"`` (bound, then each
horizon half as long again), see ``horizons``; ``make bench`` compares them.
"""

from __future__ import annotations

import functools
import threading
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field, replace

import clingo

from hapx.model.problem import problem_of
from hapx.planning.reach import Reachability
from hapx.planning.state import (
    KnowledgeState,
    initial_const,
    parse_term,
)
from hapx.solver.atoms import shown_atoms
from hapx.solver.encodings import MODES, program
from hapx.solver.multishot import Planner, SolveResult
from hapx.solver.solve import Consts, solve_options

PATH_ENCODINGS = MODES["path"]
ROLLING_ENCODINGS = MODES["rolling-path"]
#: A solve that follows the hints for this many conflicts without ending goes on
#: without them (hint.lp's hinting/0 off; what it learnt is kept): a relaxed plan can
#: mislead a long search, above all the proof that a length has no path.
HINT_CONFLICTS = 1000
#: The schedule that minimises the goal step in one solve (encodings/goalstep.lp).
SHORTEST = "shortest"


def shortest_applies(facts: str) -> bool:
    """Whether one solve at a longer length answers for the shorter ones, so that the
    schedule ``shortest`` finds what a ladder of lengths finds.  Not with requestable
    exogenous actions (request.lp): the seed's bound (7a)-(7c) allows  H mod exo_mod
    of them at the horizon H itself (pathexo.lp), which is not monotone in H (with
    exo_mod = 3, horizon 5 allows two requests, horizon 6 none)."""
    return not problem_of(facts).requestable


def check_shortest(facts: str) -> None:
    if not shortest_applies(facts):
        raise ValueError(
            "the schedule 'shortest' needs a problem without requestable exogenous "
            "actions: their bound depends on the horizon itself (pathexo.lp); use "
            "'hinted' or 'linear'"
        )

#: When a search must ground further, it grounds this many slices beyond the length it
#: tries next, in the same call: a call to the grounder costs more than the slices in
#: it (each new instance of a step rule indexes the whole domain of every predicate it
#: reads), and the relaxed bound is often a few steps short, so the next lengths come
#: for little.  rolling.lp's beyond/1 keeps them from slowing down shorter solves.
#: The default of RollingPlanner's ``ahead``; 0: only the slices the next length needs.
AHEAD = 2


@dataclass
class PathPlan:
    """A path plan from node (start, 0) to the goal, with its assumptions."""

    start: int
    horizon: int  # absolute: the goal is known at step ``goal_at`` <= horizon
    goal_at: int
    actions: dict[int, list[str]]  # step -> the agent's actions (sorted)
    assumed: dict[int, str]  # step -> the sensing result the plan assumes
    projected: dict[int, frozenset[tuple[str, int]]]  # step -> knowledge about it there
    ms: float = 0.0

    @property
    def length(self) -> int:
        return sum(len(a) for a in self.actions.values())

    def actions_at(self, step: int) -> list[str]:
        return self.actions.get(step, [])

    def m_value(self, maintain: Sequence[str]) -> int:
        """The seed's m-value (rule (10), as quality.lp counts it) of the path: 100 *
        (pairs of a node (T,0), start <= T <= horizon, and a maintenance goal known
        there about T) / (number of nodes)."""
        nodes = range(self.start, self.horizon + 1)
        held = sum(
            1 for t in nodes for lit in set(maintain) if (lit, t) in self.projected.get(t, ())
        )
        return 100 * held // len(nodes)


@dataclass
class PathResult:
    status: str  # "plan" | "no-plan" | "timeout"
    plan: PathPlan | None
    horizon: int | None  # the last horizon tried
    bound: int | None  # hapx.planning.reach's lower bound (steps after start); None: unreachable
    ms: float = 0.0
    tried: list[int] = field(default_factory=list)


@functools.lru_cache(maxsize=8)
def reachability(facts: str) -> Reachability:
    """The relaxed-reachability index of a problem's facts (built once per problem)."""
    return Reachability(facts)


def lower_bound(
    facts: str, state: KnowledgeState, max_layer: int, goal: Sequence[str] | None = None
) -> int | None:
    """hapx.planning.reach: the fewest steps after ``state.step`` at which every goal literal
    (the facts' own, or ``goal``) may be known; None when no number of steps up to
    ``max_layer`` can."""
    return reachability(facts).bound(state.literals, goal=goal, most=max_layer,
                                     now=state.now())


def horizons(
    bound: int, most: int, schedule: str = "linear", hint: int | None = None
) -> Iterator[int]:
    """Path lengths to try, from ``bound`` up to ``most``: every one (``linear``), or
    each about 1.5 times the last (``geometric``, as Rintanen's algorithm B/C skip
    ahead): a longer horizon still finds a short plan, since the goal may be
    reached before the horizon and the path then stays idle.  (``shortest`` does
    not try lengths one by one; ``search`` chooses its lengths.  Here it counts as
    ``hinted``: the first length the first plan grounds for.)

    ``hint`` (a re-plan: the length the last path had left): tried first when it is
    above ``bound``.  A plan within ``hint`` steps is then found in one solve (it may
    be longer than the shortest); when there is none, no shorter length has one
    either, and the schedule goes on from ``hint + 1``."""
    h = max(bound, 0)
    if hint is not None and h < hint <= most:
        h = hint
    while h <= most:
        yield h
        if schedule == "geometric":
            h = max(h + 1, (3 * h + 1) // 2)
        else:
            h += 1


def exo_used_atom(consts: Consts | None, used: int) -> clingo.Symbol:
    """pathexo.lp's ``exoUsed(U)`` for ``used`` exogenous actions of the lived path,
    clamped at the largest bound (its externals go no further; more leave nothing)."""
    consts = consts or {}
    exo_mod, max_exo = int(consts.get("exo_mod", 10)), int(consts.get("max_exo", -1))
    cap = max_exo if max_exo >= 0 else exo_mod
    return clingo.Function("exoUsed", [clingo.Number(min(max(used, 0), cap))])


def state_planner(
    facts: str,
    state: KnowledgeState,
    consts: Consts | None = None,
    options: Sequence[str] = (),
    exo_used: int = 0,
    extra: str = "",
    shortest: bool = False,
    spans: bool = True,
) -> Planner:
    """The path program of one state (encodings/state.lp with the state as facts, its
    first step the state's), nothing ground yet: plan_path's.  ``shortest``: with
    encodings/goalstep.lp (the schedule ``shortest``); ``spans``: Planner's."""
    all_consts = {
        **(consts or {}),
        "start": state.step,
        "initial": initial_const(state),
        "max_branch": 0,
        "strong_goals": 0,
        "weak_path": 0,
        "show_past": 0,  # a path is checked against what it projected about each present
        "fixed_past": 0,  # it reads the present only: no past of fixed fluents (hapx_base.lp)
    }
    return Planner(
        facts,
        program("path", shortest=shortest),
        all_consts,
        options,
        extra_program=f"{state.facts()}{exo_used_atom(consts, exo_used)}.\n{extra}",
        spans=spans,
    )


def plan_path(
    facts: str,
    state: KnowledgeState,
    *,
    max_horizon: int,
    consts: Consts | None = None,
    options: Sequence[str] = (),
    timeout: float | None = None,
    schedule: str = "linear",
    extra: str = "",
    stop: threading.Event | None = None,
    exo_used: int = 0,
    spans: bool = True,
) -> PathResult:
    """A path plan from ``state`` reaching the goal within ``max_horizon`` steps of it
    (the longest path tried; horizons are absolute in the plan).  ``extra``: more rules
    for the program (hapx.planning.expand forbids paths it has found wanting with them).
    ``stop``: give up (a time-out) as soon as it is set (hapx.control.acting).  ``exo_used``:
    the exogenous actions of the lived path so far, abduced or requested: with the
    path's requests at most the seed's bound (7a)-(7c) at the horizon (pathexo.lp).
    ``spans``: hapx.solver.multishot.Planner's."""
    began = time.perf_counter()
    if schedule == SHORTEST:
        check_shortest(facts)
    bound = lower_bound(facts, state, max_horizon)
    if bound is None:
        return PathResult("no-plan", None, None, None, (time.perf_counter() - began) * 1000)
    planner = state_planner(facts, state, consts, options, exo_used, extra,
                            shortest=schedule == SHORTEST, spans=spans)
    # one program for one state: no slices ahead (without rolling.lp's beyond/1 they
    # would leave a shorter length's solve their choices to search)
    return search(planner, state.step, 0, bound, max_horizon, schedule, began, timeout,
                  stop=stop, ahead=0)


def search(
    planner: Planner,
    start: int,
    offset: int,
    bound: int,
    max_horizon: int,
    schedule: str,
    began: float,
    timeout: float | None,
    hint: int | None = None,
    stop: threading.Event | None = None,
    ahead: int | None = None,
) -> PathResult:
    """Try the path lengths of ``horizons`` in ``planner`` (whose program starts at step
    ``start``; ``offset`` is added to the steps it reports): the first plan found, or
    no plan, or a time-out (grounding is checked slice by slice, solving by clingo).
    ``ahead``: slices ground beyond a length that needs grounding (AHEAD).  With the
    schedule ``shortest`` (``planner`` loads encodings/goalstep.lp) the lengths are
    those of ``shortest_lengths`` and each solve's last model is its shortest path."""
    ahead = AHEAD if ahead is None else ahead
    tried: list[int] = []
    status = "no-plan"
    if schedule == SHORTEST:
        lengths = shortest_lengths(planner, start, bound, max_horizon, hint, ahead)
    else:
        lengths = horizons(bound, max_horizon, schedule, hint)
    for length in lengths:
        horizon = start + length
        # shortest_lengths has the slices ahead in its lengths already
        extent = (start + length if schedule == SHORTEST
                  else ground_extent(planner, start, length, max_horizon, ahead))
        if not _ground_until(planner, extent, began, timeout):
            status = "timeout"
            break
        remaining = None if timeout is None else timeout - (time.perf_counter() - began)
        if (remaining is not None and remaining <= 0) or (stop is not None and stop.is_set()):
            status = "timeout"
            break
        tried.append(length)
        found: list[Sequence[clingo.Symbol]] = []
        # goalstep.lp's cost is the goal step less start: a path at the lower bound is
        # the shortest, and the solve ends there without proving it (its second
        # level, the maintenance goals not known, is at best 0)
        enough = (bound, 0) if schedule == SHORTEST else ()
        res = _solve(planner, horizon, remaining, found, stop, enough)
        if found:
            ms = (time.perf_counter() - began) * 1000
            path = read_path(found[0], start, horizon, ms, offset)
            if schedule == SHORTEST:  # the path ends where it reaches the goal
                path = _ending_at_goal(path)
            return PathResult("plan", path, length, bound, ms, tried)
        if res.status == "timeout":
            status = "timeout"
            break
    ms = (time.perf_counter() - began) * 1000
    return PathResult(status, None, tried[-1] if tried else None, bound, ms, tried)


def _solve(planner: Planner, horizon: int, timeout: float | None,
           found: list[Sequence[clingo.Symbol]], stop: threading.Event | None,
           enough: Sequence[int]) -> SolveResult:
    """One solve at ``horizon``, its last (best) model's shown atoms in ``found``.  With
    hints (``planner.hinted``: hint.lp's externals are on), first for at most
    HINT_CONFLICTS conflicts; when that ends the search neither with the answer nor
    with a model good enough, the rest of the search goes without them: for a model
    better than the best so far (clasp's initial bound), or for any."""
    if not planner.hinted:
        return planner.solve(horizon, timeout=timeout, on_model=_keeper(found), stop=stop,
                             good_enough=enough)
    began = time.perf_counter()
    conf = solve_options(planner.ctl)
    hinting = clingo.Function("hinting")
    planner.ctl.assign_external(hinting, True)
    conf.solve_limit = str(HINT_CONFLICTS)
    try:
        res = planner.solve(horizon, timeout=timeout, on_model=_keeper(found), stop=stop,
                            good_enough=enough)
    finally:
        conf.solve_limit = "umax"
    last = planner.last  # set by the solve just made
    assert last is not None and last.result is not None
    summary = last.result
    if (summary.exhausted or summary.interrupted
            or res.status == "timeout" or (stop is not None and stop.is_set())):
        return res
    cost = last.cost
    if found and (not cost or cost[: len(enough)] <= list(enough)[: len(cost)]):
        return res  # the first model of a search without optimisation, or good enough
    planner.ctl.assign_external(hinting, False)
    planner.unhinted += 1
    if timeout is not None:
        timeout = max(timeout - (time.perf_counter() - began), 0.0)
    before = list(found)
    if found and cost:
        # models no worse than the best so far on the highest level, strictly better
        # when it is the only one (clasp's initial bound is one per level)
        conf.opt_mode = f"opt,{cost[0] - 1 if len(cost) == 1 else cost[0]}"
    try:
        res = planner.solve(horizon, timeout=timeout, on_model=_keeper(found), stop=stop,
                            good_enough=enough)
    finally:
        conf.opt_mode = "opt"
    if not found and before:  # nothing better: the best model of the hinted search
        found[:] = before
        return SolveResult("plan", horizon, {}, res.ms)
    return res


def _ending_at_goal(path: PathPlan) -> PathPlan:
    """``path`` with its horizon at its goal step: a solve of the schedule
    ``shortest`` is at a length that may lie beyond the goal, and the steps after the
    goal are idle (as the path of a ladder of lengths, whose horizon is its goal step)."""
    return replace(
        path,
        horizon=path.goal_at,
        projected={t: k for t, k in path.projected.items() if t <= path.goal_at},
    )


def shortest_lengths(
    planner: Planner, start: int, bound: int, most: int, hint: int | None, ahead: int
) -> Iterator[int]:
    """The lengths the schedule ``shortest`` solves at, each solve minimising the goal
    step (encodings/goalstep.lp), so that one solve answers for every length up to
    its own: at least the greater of the bound and the hint (a re-plan: the length
    the last path had left, which a path of that length usually still reaches), and
    up to ``ahead`` more as far as slices are ground already (``ahead`` more, ground
    now, when none is); when that has no plan, ``ahead + 1`` longer, or, when more
    slices are ground already, as far as they go but at most half as long again (a
    re-plan whose bound is far below its path then reaches the path's length in fewer
    solves without a plan and fewer groundings than by ``ahead + 1`` at a time), up to
    ``most``.  The steps after the length are idle (rolling.lp's beyond/1)."""
    low = max(bound, 0)
    if hint is not None and low < hint <= most:
        low = hint
    if low > most:
        return
    # within ahead of the least length, not the whole ground extent: a solve far
    # beyond the path leaves the solver free steps to search, which makes it much
    # slower late in a long run, when many slices are ground; and no grounding when
    # slices from the least length on are ground (a call to the grounder late in a run
    # costs several times the same slices in the first call)
    length = low + ahead
    ground = planner.grounded - start
    if ground >= low:  # slices from the least length on are ground: no more grounding
        length = min(length, ground)
    length = min(length, most)
    while True:
        yield length
        if length >= most:
            return
        # no plan within length: ahead + 1 longer, or as far as slices are ground
        # already (no grounding), up to half as long again
        ground = planner.grounded - start
        length = min(max(length + ahead + 1, min(ground, (3 * length + 1) // 2)), most)


def ground_extent(planner: Planner, start: int, length: int, most: int, ahead: int) -> int:
    """The last step to ground before trying ``length``: none more when its slices are
    ground, else ``ahead`` slices beyond it (at most up to the longest length)."""
    horizon = start + length
    if planner.grounded >= horizon:
        return horizon
    return min(horizon + ahead, start + most)


def literal_term(text: str) -> clingo.Symbol:
    return parse_term(text)


def _keeper(found: list[Sequence[clingo.Symbol]]) -> Callable[[clingo.Model], None]:
    """An on_model callback that keeps the shown atoms of the last model in ``found``."""

    def keep(model: clingo.Model) -> None:
        found[:] = [model.symbols(shown=True)]

    return keep


def _ground_until(planner: Planner, horizon: int, began: float, timeout: float | None) -> bool:
    """Ground the slices up to ``horizon`` while there is time: grounding cannot be
    interrupted, so with a time-out the slices go in batches that the last batch's
    time per slice says will fit (at least one).  False: out of time."""
    while planner.grounded < horizon:
        if timeout is None:
            planner.extend(horizon)
            break
        left = timeout - (time.perf_counter() - began)
        if left <= 0:
            return False
        fit = int(left * 1000 / planner.slice_ms) if planner.slice_ms > 0 else 1
        planner.extend(min(horizon, planner.grounded + max(1, fit // 2)))
    return True


#: The atoms a path is read from, by name: their arity.
_PATH_ATOMS = {"occ": 3, "knows": 4, "assumed": 3, "wGoal": 2}


def read_path(
    atoms: Iterable[clingo.Symbol], start: int, horizon: int, ms: float, offset: int = 0
) -> PathPlan:
    """The path plan of one answer set (its shown atoms) of hapx_base.lp + path.lp +
    state.lp; ``offset`` is added to every step (rolling.lp's shifted steps)."""
    actions: dict[int, list[str]] = {}
    assumed: dict[int, str] = {}
    projected: dict[int, set[tuple[str, int]]] = {}
    goal_at = horizon
    for name, args in shown_atoms(atoms, _PATH_ATOMS):
        if name == "occ" and args[2] == "0":
            actions.setdefault(int(args[1]) + offset, []).append(args[0])
        elif name == "knows" and args[3] == "0":  # about the present only (show_past = 0)
            about = int(args[1]) + offset
            if about >= 0:  # rolling.lp: nothing about the steps before the initial state
                projected.setdefault(int(args[2]) + offset, set()).add((args[0], about))
        elif name == "assumed" and args[2] == "0":
            assumed[int(args[1]) + offset] = args[0]
        elif name == "wGoal" and args[1] == "0":
            goal_at = min(goal_at, int(args[0]))
    start, horizon, goal_at = start + offset, horizon + offset, goal_at + offset
    return PathPlan(
        start,
        horizon,
        goal_at,
        {t: sorted(v) for t, v in actions.items()},
        assumed,
        {t: frozenset(v) for t, v in projected.items()},
        ms,
    )
