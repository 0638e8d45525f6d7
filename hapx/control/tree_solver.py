"""The online solver of the tree controller (``hapx.control.tree_control``).

One multi-shot solver (``hapx.solver.multishot.Planner``) over hapx_base.lp + online.lp +
explain.lp + request.lp (+ quality.lp with ``optimize``, + time.lp with durations
or deadlines), that the controller feeds with the lived narrative (``exec/3``,
``idle/2``, ``sensed/2``: the ``#external`` atoms of online.lp, made true as they
happen) and asks for plans:

* ``solve(horizon)``: a plan at that horizon with the narrative so far (the best
  one ``opt_budget`` seconds after the first with ``optimize``);
* ``plan_from(low)``: the first horizon from ``low`` on with a plan (iterative
  deepening); ``plan_growing``: the same, doubling the branch ids when they ran out;
* ``search_while(horizon, stop, key)``: the search while the robot acts, cancelled
  when ``stop`` is set (hapx.control.acting); ``judge(model, ...)``: the current plan with
  the narrative now.

A plan is a ``Model``: the answer set's atoms, its SPEC §3 plan object and its tree
(``hapx.model.plan.Plan``).  The controller (the loop) and the deadline bookkeeping
(``hapx.control.deadlines``) are elsewhere.
"""

from __future__ import annotations

import functools
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import clingo

from hapx.model.plan import Plan, maintenance_goals, plan_from_atoms
from hapx.planning.deepen import deepen
from hapx.solver.encodings import program
from hapx.solver.multishot import Planner
from hapx.solver.solve import solve_options

#: Branch ids kept free beyond the current branch when re-planning (``spare_ids``).
SPARE_IDS = 2


def _term(value: object) -> clingo.Symbol:
    if isinstance(value, clingo.Symbol):
        return value
    if isinstance(value, int):
        return clingo.Number(value)
    return clingo.parse_term(str(value))


@dataclass
class Model:
    """One answer set of the online program, with what the controller needs of it."""

    horizon: int
    atoms: Sequence[clingo.Symbol]
    plan: dict = field(default_factory=dict)
    cost: tuple[int, ...] = ()  # clingo's cost vector (quality.lp's levels), if optimised
    maintain: frozenset[str] = frozenset()  # mGoal/1 of the facts (the m-value)

    def has(self, name: str, *args: object) -> bool:
        target = clingo.Function(name, [_term(a) for a in args])
        return target in self._set

    def __post_init__(self) -> None:
        self._set = set(self.atoms)
        self.plan = plan_from_atoms(self.atoms, self.horizon, maintain=self.maintain)
        self.tree = Plan(self.plan)

    def actions_at(self, step: int, branch: int, exogenous: set[str]) -> list[str]:
        return [a for a in self.tree.actions_at(step, branch) if a not in exogenous]

    @functools.cached_property
    def durations(self) -> dict[tuple[int, int], int]:
        """Seconds each node (step, branch) takes by the plan (time.lp's nodeDur)."""
        return {
            (a.arguments[0].number, a.arguments[1].number): a.arguments[2].number
            for a in self.atoms
            if a.match("nodeDur", 3)
        }

    def node_duration(self, step: int, branch: int) -> int:
        """Seconds the node (step, branch) takes by the plan (0 without time.lp)."""
        return self.durations.get((step, branch), 0)

    def children(self, step: int, branch: int) -> list[tuple[int, str]]:
        """(child, fluent) of the split at node (step, branch), if any."""
        return [
            (child, literal[4:-1])  # the child's literal is neg(F)
            for child, literal in self.tree.children(step, branch)
            if literal
        ]

    def reaches_goal_below(self, step: int, branch: int) -> bool:
        """Some goal leaf lies in the subtree of node (step, branch)."""
        return self.tree.reaches_goal_below(step, branch)

    def plan_children(self) -> list[tuple[int, int, int]]:
        """(step, parent, child) of every split, from the plan."""
        return self.tree.splits

    def path_actions(self, step: int, branch: int) -> list[tuple[int, str]]:
        """The actions the plan projects from (step, branch) on, staying in ``branch``."""
        return self.tree.actions_from(step, branch)


def follow(model: Model, step: int, branch: int, sensed: list[str]) -> int:
    """The branch the real sensing results at node (step, branch) lead to in ``model``:
    the child of a split whose fluent was sensed false, else ``branch``."""
    for child, fluent in model.children(step, branch):
        if f"neg({fluent})" in sensed:
            return child
    return branch


class TreeSolver:
    """The tree controller's one running solver and the narrative fed to it."""

    def __init__(
        self,
        facts: str,
        settings: Any,
        timed: bool,
        took: list[tuple[int, int, int]],
        remaining: Callable[[], float],
    ) -> None:
        self.facts = facts
        self.s = settings
        self.timed = timed
        self.took = took  # (step, branch, seconds) of every executed node (hapx.control.deadlines)
        self.remaining = remaining  # seconds left of the run's budget
        self.encodings = program("tree", optimize=settings.optimize, timed=timed)
        self.consts: dict[str, int | str] = {
            "max_branch": settings.max_branch,
            "max_actions": settings.max_actions,
            "strong_goals": 0,
            "weak_path": 0 if settings.optimize else 1,
            "exo_mod": settings.exo_mod,
            "max_exo": settings.max_exo,
            "past_window": settings.past_window,
        }
        self.narrative: list[clingo.Symbol] = []  # exec/idle/sensed of the lived path
        self.planner: Planner | None = None
        self.took_grounded = 0  # how many of self.took the current solver has

    def reset(self) -> None:
        """A new solver at the next solve (new facts or more branch ids)."""
        self.planner = None

    def feed(self, atom: clingo.Symbol) -> None:
        """An event of the lived path: into the narrative, and true in the solver."""
        self.narrative.append(atom)
        if self.planner is not None and not self.s.from_scratch:
            self.planner.ctl.assign_external(atom, True)

    def _new_planner(self) -> Planner:
        self.took_grounded = 0
        return Planner(self.facts, self.encodings, self.consts, self.s.options, theory=self.timed,
                       spans=self.s.spans)

    def prepare(self, horizon: int, relax: bool = False) -> Planner:
        """The solver at ``horizon`` with the narrative so far (``relax``: ignore
        deadlines), ready to solve."""
        if self.s.from_scratch or self.planner is None:
            self.planner = self._new_planner()
        planner = self.planner
        planner.extend(horizon)
        for atom in self.narrative:
            planner.ctl.assign_external(atom, True)
        for t, b, d in self.took[self.took_grounded :]:
            planner.ground_part("took", [t, b, d])
        self.took_grounded = len(self.took)
        if self.timed:
            planner.ctl.assign_external(clingo.Function("relaxDeadlines"), relax)
        planner.set_horizon(horizon)
        return planner

    def solve(self, horizon: int, relax: bool = False) -> tuple[str, Model | None]:
        """Solve at ``horizon`` with the narrative so far (``relax``: ignore deadlines);
        the best plan ``opt_budget`` seconds after the first (with ``optimize``)."""
        planner = self.prepare(horizon, relax)
        best: list[tuple[Sequence[clingo.Symbol], tuple[int, ...]]] = []

        def on_model(model: clingo.Model) -> None:
            best[:] = [(model.symbols(shown=True), tuple(model.cost))]

        res = planner.solve(horizon, timeout=max(self.remaining(), 0.0), on_model=on_model,
                            settle=self.s.opt_budget)
        if best:
            return "plan", Model(horizon, best[0][0], cost=best[0][1],
                                 maintain=maintenance_goals(self.facts))
        if res.status == "timeout" or self.remaining() <= 0:
            return "timeout", None
        return "no-plan", None

    def plan_from(self, low: int, relax: bool = False) -> tuple[str, Model | None, int]:
        """The first horizon >= low with a plan, as in iterative deepening."""
        found = deepen(range(low, self.s.max_horizon + 1),
                       lambda h, _: self.solve(h, relax), lambda res: res[0])
        if found.status == "no-plan" or found.result is None or found.horizon is None:
            return "no-plan", None, self.s.max_horizon
        return found.status, found.result[1], found.horizon

    def spare_ids(self, branch: int) -> None:
        """Keep SPARE_IDS branch ids free for the splits still to come.  Child ids grow
        along a path, so the current branch id is about the number of ids the lived
        path has used; without spare ids every horizon up to max_horizon would be
        searched in vain before the ids are doubled (plan_growing)."""
        need = branch + SPARE_IDS
        have = int(self.consts["max_branch"])
        if have < need:
            self.consts["max_branch"] = max(2 * have, need)
            self.reset()  # a new solver with more ids: re-grounded once

    def plan_growing(self, low: int, retry_low: int) -> tuple[str, Model | None, int]:
        """``plan_from(low)``; when that finds nothing, perhaps the branch ids ran out:
        try again from ``retry_low`` with a solver that has twice as many (up to 16)."""
        status, model, horizon = self.plan_from(low)
        while model is None and status == "no-plan" and int(self.consts["max_branch"]) < 16:
            self.consts["max_branch"] = 2 * int(self.consts["max_branch"])
            self.reset()
            status, model, horizon = self.plan_from(retry_low)
        return status, model, horizon

    def search_while(
        self, horizon: int, stop: threading.Event, key: Callable[[Model], tuple]
    ) -> tuple[Model | None, bool]:
        """Search at ``horizon`` until ``stop`` (the world answered), the search is done,
        or opt_budget seconds after the first model.  With --optimize the last model is
        the best; without, models are enumerated and the one with the greatest ``key``
        is kept.  The model, and whether the search ended on its own (not interrupted
        by ``stop`` or the budget)."""
        planner = self.prepare(horizon)
        conf = solve_options(planner.ctl)
        saved = conf.models
        if not self.s.optimize:
            conf.models = 0  # every model: the strongest is kept
        best: list[Model] = []

        def on_model(m: clingo.Model) -> None:
            found = Model(horizon, m.symbols(shown=True), cost=tuple(m.cost),
                          maintain=maintenance_goals(self.facts))
            if self.s.optimize or not best or key(found) > key(best[0]):
                best[:] = [found]

        try:
            planner.solve(horizon, timeout=max(self.remaining(), 0.0), on_model=on_model,
                          stop=stop, settle=self.s.opt_budget)
        finally:
            conf.models = saved
        finished = not stop.is_set() and self.remaining() > 0
        return (best[0] if best else None), finished

    def judge(self, model: Model, step: int, branch: int) -> Model | None:
        """The current plan judged with the narrative now: its occurrences from node
        (step, branch) on fixed by assumptions (in its subtree as the plan has them,
        none elsewhere; before ``step`` the narrative fixes them), so that its strength
        and cost are those a plan found now would have.  None if the narrative no
        longer admits it."""
        planner = self.prepare(model.horizon)
        occurs = {a for a in model.atoms if a.match("occ", 3)}
        below = model.tree.below(step, branch)
        fixed = [
            (a.symbol, a.symbol in occurs and a.symbol.arguments[2].number in below)
            for a in planner.ctl.symbolic_atoms.by_signature("occ", 3)
            if a.symbol.arguments[1].number >= step
        ]
        judged: list[Model] = []

        def on_model(m: clingo.Model) -> None:
            judged[:] = [Model(model.horizon, m.symbols(shown=True), cost=tuple(m.cost),
                               maintain=model.maintain)]

        planner.solve(model.horizon, on_model=on_model, assumptions=fixed)
        return judged[0] if judged else None
