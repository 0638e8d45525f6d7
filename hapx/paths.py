"""Weak plans as paths from a knowledge state (encodings/path.lp, state.lp, reach.lp).

``plan_path(facts, state, ...)`` finds a path plan from what the lived path knows
at ``state.step``: hapx_base.lp with path.lp (a sensing action assumes the result
it needs instead of splitting) and state.lp (the root is the state), in one
multi-shot solver extended step by step.  The horizon search starts at the lower
bound of reach.lp (relaxed reachability of knowledge) instead of at zero, so the
short horizons that cannot work are never proved unsatisfiable one by one; when
reach.lp finds no bound, there is no plan at any horizon and nothing is solved.
The horizons are tried as ``schedule`` says: ``"linear"`` (bound, bound+1, ...)
or ``"geometric"`` (bound, then each horizon half as long again), see
``horizons``; ``make bench`` compares them.
"""

from __future__ import annotations

import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field

import clingo

from hapx.planner import Planner, encoding_files
from hapx.state import KnowledgeState

PATH_ENCODINGS = ("hapx_base", "path", "state")


@dataclass
class PathPlan:
    """A path plan from node (start, 0) to the goal, with its assumptions."""

    start: int
    horizon: int  # absolute: the goal is known at step ``goal_at`` <= horizon
    goal_at: int
    actions: dict[int, list[str]]  # step -> the agent's actions (sorted)
    assumed: dict[int, clingo.Symbol]  # step -> the sensing result the plan assumes
    projected: dict[int, frozenset[tuple[clingo.Symbol, int]]]  # step -> knowledge there
    ms: float = 0.0
    atoms: list[clingo.Symbol] = field(default_factory=list, repr=False)

    @property
    def length(self) -> int:
        return sum(len(a) for a in self.actions.values())

    def actions_at(self, step: int) -> list[str]:
        return self.actions.get(step, [])

    def occurrences(self) -> list[tuple[int, str]]:
        return [(t, a) for t in sorted(self.actions) for a in self.actions[t]]


@dataclass
class PathResult:
    status: str  # "plan" | "no-plan" | "timeout"
    plan: PathPlan | None
    horizon: int | None  # the last horizon tried
    bound: int | None  # reach.lp's lower bound (steps after start); None: unreachable
    ms: float = 0.0
    tried: list[int] = field(default_factory=list)


def lower_bound(facts: str, state: KnowledgeState, max_layer: int) -> int | None:
    """reach.lp: the fewest steps after ``state.step`` at which every goal literal may
    be known; None when no number of steps up to ``max_layer`` can."""
    ctl = clingo.Control(
        ["-c", f"start={state.step}", "-c", f"max_layer={max_layer}"], logger=lambda c, m: None
    )
    ctl.load(encoding_files(["reach"])[0])
    ctl.add("base", [], facts)
    ctl.add("base", [], state.facts())
    ctl.ground([("base", [])])
    for atom in ctl.symbolic_atoms.by_signature("bound", 1):
        return atom.symbol.arguments[0].number
    return None


def horizons(bound: int, most: int, schedule: str = "linear") -> Iterator[int]:
    """Path lengths to try, from ``bound`` up to ``most``: every one (``linear``), or
    each about 1.5 times the last (``geometric``, as Rintanen's algorithm B/C skip
    ahead): a longer horizon still finds a short plan, since the goal may be
    reached before the horizon and the path then stays idle."""
    h = max(bound, 0)
    while h <= most:
        yield h
        if schedule == "geometric":
            h = max(h + 1, (3 * h + 1) // 2)
        else:
            h += 1


def plan_path(
    facts: str,
    state: KnowledgeState,
    *,
    max_horizon: int,
    consts: dict[str, object] | None = None,
    options: Sequence[str] = (),
    timeout: float | None = None,
    schedule: str = "linear",
    extra_program: str = "",
) -> PathResult:
    """A path plan from ``state`` reaching the goal within ``max_horizon`` steps of it
    (the longest path tried; horizons are absolute in the plan)."""
    began = time.perf_counter()
    bound = lower_bound(facts, state, max_horizon)
    if bound is None:
        return PathResult("no-plan", None, None, None, (time.perf_counter() - began) * 1000)
    all_consts = {
        **(consts or {}),
        "start": state.step,
        "max_branch": 0,
        "strong_goals": 0,
        "weak_path": 0,
    }
    planner = Planner(
        facts,
        encoding_files(PATH_ENCODINGS),
        all_consts,
        options,
        extra_program=state.facts() + extra_program,
    )
    tried: list[int] = []
    status = "no-plan"
    for length in horizons(bound, max_horizon, schedule):
        remaining = None
        if timeout is not None:
            remaining = timeout - (time.perf_counter() - began)
            if remaining <= 0:
                status = "timeout"
                break
        horizon = state.step + length
        tried.append(length)
        found: list[list[clingo.Symbol]] = []

        def keep(model: clingo.Model) -> None:
            found[:] = [model.symbols(atoms=True)]

        res = planner.solve(horizon, timeout=remaining, on_model=keep)
        if found:
            ms = (time.perf_counter() - began) * 1000
            return PathResult("plan", read_path(found[0], state.step, horizon, ms), length,
                              bound, ms, tried)
        if res.status == "timeout":
            status = "timeout"
            break
    ms = (time.perf_counter() - began) * 1000
    return PathResult(status, None, tried[-1] if tried else None, bound, ms, tried)


def read_path(atoms: list[clingo.Symbol], start: int, horizon: int, ms: float) -> PathPlan:
    """The path plan of one answer set of hapx_base.lp + path.lp + state.lp."""
    exogenous = {str(a.arguments[0]) for a in atoms if a.match("ea", 1)}
    actions: dict[int, list[str]] = {}
    assumed: dict[int, clingo.Symbol] = {}
    projected: dict[int, set[tuple[clingo.Symbol, int]]] = {}
    goal_at = horizon
    for a in atoms:
        if a.match("occ", 3) and a.arguments[2].number == 0:
            name = str(a.arguments[0])
            if name not in exogenous:
                actions.setdefault(a.arguments[1].number, []).append(name)
        elif a.match("assumed", 3) and a.arguments[2].number == 0:
            assumed[a.arguments[1].number] = a.arguments[0]
        elif a.match("knows", 4) and a.arguments[3].number == 0:
            projected.setdefault(a.arguments[2].number, set()).add(
                (a.arguments[0], a.arguments[1].number)
            )
        elif a.match("wGoal", 2) and a.arguments[1].number == 0:
            goal_at = min(goal_at, a.arguments[0].number)
    return PathPlan(
        start,
        horizon,
        goal_at,
        {t: sorted(v) for t, v in actions.items()},
        assumed,
        {t: frozenset(v) for t, v in projected.items()},
        ms,
        atoms,
    )
