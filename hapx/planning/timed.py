"""Timed planning: action durations, deadlines and makespan with clingo-dl.

``plan_timed(facts, ...)`` solves ``hapx_base.lp`` (and ``quality.lp`` with
``optimize``) together with ``encodings/time.lp`` under clingo-dl 1.5: one fresh
one-shot solver per horizon, horizons ``min_horizon, ..., max_horizon``
(iterative deepening, like ``hapx.planning.oneshot.plan``) or just ``horizon``.  It returns
the SPEC §3 plan object, extended by

* ``"start"`` on every occurrence: the start time (seconds) of its node;
* ``"starts"``: ``[{"step", "branch", "start"}]`` for every valid node of the tree;
* ``"makespan"``: the largest start time (the worst-case time to run the plan);
* ``"time_bound"``: ``"max"`` (pessimistic durations) or ``"min"`` (optimistic);
* ``"deadlines"``: ``[{"literal", "seconds", "latest"}]``, ``latest`` the latest
  start, over the goal leaves, of the first node on the leaf's path that knows
  the literal (``None`` when the plan has no goal leaf).

Start times are read from clingo-dl's assignment (variables ``s(T,B)``); time.lp
fixes them exactly (each node starts when its predecessor ends).

Makespan minimisation (``minimize_makespan``, default: on with ``optimize``) is the
lowest priority, below quality.lp's four criteria.  clingo-dl's Python module
(1.5.0) offers no ``--minimize-variable`` option, so the optimum is sought by
bounding.  The first solve finds the optimum of the ASP criteria (clingo's own
optimisation); then, keeping that cost (``opt-mode=enum,COST``), the program part
``bound(b)`` with ``&diff{ makespan - 0 } <= b`` is grounded for b = makespan - 1 and
solved again, until no plan is left.  The last plan is optimal.

clingo-dl's own options (``--propagate=...``, ``--dl-heuristic=...``, ``--rdl``,
``--shift-constraints``, ``--compute-components``) may be given among ``options``;
they configure the theory, the rest goes to clingo.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import clingo

from hapx.model.events import Deadline, NodeStart, NoPlan, PlanObject
from hapx.model.plan import Plan, plan_object
from hapx.model.problem import facts_without, problem_of
from hapx.planning.deepen import deepen
from hapx.solver.encodings import program
from hapx.solver.solve import PLAN, Consts, Solver, solve_options

TIME_BOUNDS = ("max", "min")
#: clingo-dl's own options (without the leading ``--``); flags take ``no-`` as well.
BOUND_PROGRAM = "#program bound(b). &diff{ makespan - 0 } <= b."


@dataclass
class TimedResult:
    """One horizon's outcome: status and, for a plan, its atoms and DL assignment."""

    status: str  # "plan" | "no-plan" | "timeout"
    atoms: Sequence[clingo.Symbol] = field(default_factory=list)
    values: dict[str, int] = field(default_factory=dict)  # str(variable) -> value
    solves: int = 0
    nodes: list[tuple[int, int]] = field(default_factory=list)  # valid nodes (T,B)
    deadlines: list[tuple[str, int]] = field(default_factory=list)  # deadline(L,S) facts

    def __post_init__(self) -> None:
        for a in self.atoms:  # one pass: symbol names are C calls
            name = a.name
            if name == "uBr" and len(a.arguments) == 2:
                self.nodes.append((a.arguments[0].number, a.arguments[1].number))
        self.nodes.sort()
        self.deadlines.sort()


class TimedSolver:
    """One clingo-dl solver for one horizon (one shot, plus makespan bounds)."""

    def __init__(
        self,
        facts: str,
        horizon: int,
        encodings: Sequence[str],
        consts: Consts | None = None,
        options: Sequence[str] = (),
    ) -> None:
        self.solver = Solver({"horizon": horizon, **(consts or {})}, options, theory=True)
        self.ctl = self.solver.ctl
        self.solver.load(encodings)
        self.solver.add(facts)
        self.solver.add(BOUND_PROGRAM)
        self.solver.ground()
        self.horizon = horizon
        self.deadlines = [(str(lit), s) for lit, s in problem_of(facts).deadlines]

    def _solve(self, deadline: float | None) -> tuple[str, TimedResult | None, list[int]]:
        timeout = None if deadline is None else max(0.0, deadline - time.perf_counter())
        res = self.solver.solve(timeout)
        if res.found:
            return PLAN, TimedResult(PLAN, res.atoms, res.values,
                                     deadlines=list(self.deadlines)), res.cost
        return res.status, None, []

    def solve(self, minimize_makespan: bool, deadline: float | None = None) -> TimedResult:
        """The (best) plan at this horizon; with ``minimize_makespan`` the fastest one."""
        status, best, cost = self._solve(deadline)
        if best is None:
            return TimedResult(status, solves=1)
        best.solves = 1
        if not minimize_makespan:
            return best
        if cost:  # keep the optimum of the ASP criteria while the makespan shrinks
            solve_options(self.ctl).opt_mode = "enum," + ",".join(map(str, cost))
        solve_options(self.ctl).models = "1"
        while True:
            span = makespan_of(best)
            if span <= 0:
                return best
            self.solver.ground([("bound", [span - 1])])
            status, better, _ = self._solve(deadline)
            best.solves += 1
            if better is None:
                return best
            better.solves = best.solves
            best = better


def node_starts(res: TimedResult) -> dict[tuple[int, int], int]:
    """Start time of every valid node (T,B) of a solved horizon."""
    return {(t, b): res.values.get(f"s({t},{b})", 0) for t, b in res.nodes}


def makespan_of(res: TimedResult) -> int:
    return max(node_starts(res).values(), default=0)


def path_nodes(plan: dict, step: int, branch: int) -> list[tuple[int, int]]:
    """The nodes (T,B) from the root to node (step, branch) of a plan object."""
    return Plan(plan).path_to(step, branch)


def _deadline_report(plan: PlanObject, starts: dict[tuple[int, int], int],
                     deadlines: Sequence[tuple[str, int]]) -> list[Deadline]:
    known = {(k.literal, k.step, k.branch) for k in plan.knowledge if k.step == k.at}
    goal_leaves = [leaf.branch for leaf in plan.leaves if leaf.goal]
    tree = Plan(plan.to_json())
    out = []
    for literal, seconds in deadlines:
        firsts = []
        for leaf in goal_leaves:
            path = tree.path_to(plan.horizon, leaf)
            first = next((n for n in path if (literal, *n) in known), None)
            if first is not None:
                firsts.append(starts[first])
        out.append(Deadline(literal, seconds, max(firsts) if firsts else None))
    return out


def timed_plan_object(res: TimedResult, horizon: int, time_bound: str) -> PlanObject:
    """The SPEC §3 plan object of a solved horizon, with start times and makespan."""
    plan = plan_object(res.atoms, horizon)
    starts = node_starts(res)
    for occ in plan.occurrences:
        occ.start = starts.get((occ.step, occ.branch), 0)
    plan.starts = [NodeStart(t, b, s) for (t, b), s in sorted(starts.items())]
    plan.makespan = max(starts.values(), default=0)
    plan.time_bound = time_bound
    plan.deadlines = _deadline_report(plan, starts, res.deadlines)
    return plan


def _deadline_facts(facts: str) -> list[str]:
    """``"L within S s"`` for each deadline(L,S) fact."""
    return [f"{lit} within {seconds} s" for lit, seconds in problem_of(facts).deadlines]


def plan_timed(
    facts: str,
    horizon: int | None = None,
    max_horizon: int = 12,
    max_branch: int = 7,
    *,
    min_horizon: int = 0,
    max_actions: int = 0,
    weak: bool = False,
    optimize: bool = False,
    minimize_makespan: bool | None = None,
    time_bound: str = "max",
    options: Sequence[str] = (),
    time_limit: float | None = None,
    progress: Callable[[str], None] | None = None,
    diagnose: bool = True,
) -> dict:
    """Iterative deepening with time: the timed plan of the shortest horizon.

    Returns the plan object described in the module docstring, or ``{"status":
    "no-plan" | "timeout", "horizon": H, "reason": ...}``.  With ``diagnose`` and
    deadlines, a failure is checked once more at the last horizon without the
    deadlines (minimising the makespan), and the reason says whether the deadlines
    are what rules plans out, and how fast the fastest plan there is.
    """
    if time_bound not in TIME_BOUNDS:
        raise ValueError(f"time_bound must be one of {TIME_BOUNDS}, not {time_bound!r}")
    if minimize_makespan is None:
        minimize_makespan = optimize
    encodings = program("plan", optimize=optimize, timed=True)
    consts = {
        "max_branch": max_branch,
        "max_actions": max_actions,
        "strong_goals": 0 if weak else 1,
        "time_bound": time_bound,
    }
    start = time.perf_counter()
    deadline = None if time_limit is None else start + time_limit
    horizons = [horizon] if horizon is not None else list(range(min_horizon, max_horizon + 1))

    def told(h: int, res: TimedResult, seconds: float) -> None:
        if progress:
            progress(
                f"horizon {h}: {res.status} ({seconds:.2f} s, {res.solves} solve"
                f"{'s' if res.solves != 1 else ''}, timed)"
            )

    found = deepen(
        horizons,
        lambda h, _: TimedSolver(facts, h, encodings, consts, options).solve(
            minimize_makespan, deadline),
        lambda res: res.status, time_limit, told)
    h = found.horizon
    if found.status == "timeout":
        when = "before" if found.before else "at"
        return NoPlan("timeout", h, f"time limit reached {when} horizon {h}").to_json()
    if found.status == "plan" and found.result is not None and h is not None:
        plan = timed_plan_object(found.result, h, time_bound)
        plan.ms = round((time.perf_counter() - start) * 1000, 1)
        return plan.to_json()
    last = h
    span = f"horizon {last}" if len(horizons) == 1 else f"horizons {horizons[0]}..{last}"
    reason = f"no plan at {span}"
    deadlines = _deadline_facts(facts)
    if deadlines:
        reason += (
            f" meets the deadline{'s' if len(deadlines) > 1 else ''}: "
            f"{', '.join(deadlines)} (durations: {time_bound})"
        )
        if diagnose and last is not None:
            free = facts_without(facts, [("deadline", 2)])
            plain = program("plan", timed=True)  # the fastest, quality aside
            check = TimedSolver(free, last, plain, consts, options).solve(True, deadline)
            if check.status == "plan":
                reason += (
                    f"; without the deadlines the fastest plan at horizon "
                    f"{last} takes {makespan_of(check)} s"
                )
            elif check.status == "no-plan":
                reason += f"; there is no plan at horizon {last} even without them"
    return NoPlan("no-plan", last, reason).to_json()


def start_times_text(plan: dict) -> str:
    """A "start times" section for the text output: each node's start and actions."""
    if plan.get("status") != "plan":
        reason = plan.get("reason")
        return f"{reason}\n" if reason else ""
    actions: dict[tuple[int, int], list[str]] = {}
    for occ in plan["occurrences"]:
        actions.setdefault((occ["step"], occ["branch"]), []).append(occ["action"])
    lines = [f"start times (durations: {plan['time_bound']}, makespan {plan['makespan']} s):"]
    width = len(str(plan["makespan"]))
    for node in plan["starts"]:
        key = (node["step"], node["branch"])
        if key in actions:
            lines.append(
                f"  t={node['start']:>{width}} s  step {node['step']} [b{node['branch']}]"
                f"  {', '.join(sorted(actions[key]))}"
            )
    leaves = {leaf["branch"]: leaf["goal"] for leaf in plan["leaves"]}
    for node in plan["starts"]:
        if node["step"] == plan["horizon"]:
            what = "GOAL" if leaves.get(node["branch"]) else "no goal"
            lines.append(
                f"  t={node['start']:>{width}} s  step {node['step']} [b{node['branch']}]  {what}"
            )
    for d in plan["deadlines"]:
        met = "no goal leaf" if d["latest"] is None else f"known by {d['latest']} s"
        lines.append(f"  deadline {d['literal']} within {d['seconds']} s: {met}")
    return "\n".join(lines) + "\n"
