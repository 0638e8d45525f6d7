"""Path plans from any state with one ground program per run (encodings/rolling.lp).

The path controller keeps one ``RollingPlanner`` per run while the problem is small
enough (hapx.control.path_control.ROLLING_MAX_ACTIONS): the present is shifted to
step ``window``, the knowledge state is switched in as externals, and a decision is
a solve of the same ground program (hapx.planning.paths plans from a program of its
own per state).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Iterable, Sequence

import clingo

from hapx.planning.paths import (
    AHEAD,
    SHORTEST,
    PathResult,
    check_shortest,
    exo_used_atom,
    ground_extent,
    horizons,
    literal_term,
    lower_bound,
    reachability,
    search,
    shortest_applies,
)
from hapx.planning.state import KnowledgeState, rolling_consts, state_externals, switch_externals
from hapx.solver.encodings import program
from hapx.solver.multishot import Planner
from hapx.solver.solve import Consts


class RollingPlanner:
    """Path plans from any state with one ground program (encodings/rolling.lp):
    the steps are shifted so that the present is step ``window``; the state is
    switched in as externals; slices are ground once, up to the longest horizon
    asked for.  The cost of a decision is a solve.

    ``hints``: hint the actions of a relaxed plan to the solver (encodings/hint.lp);
    False: hapx_base.lp's heuristic alone (bench/run.py compares the two).  ``ahead``:
    the slices ground beyond a length that needs grounding, when ``plan`` is not told
    (AHEAD).  ``spans``: hapx.solver.multishot.Planner's."""

    def __init__(
        self,
        facts: str,
        window: int,
        consts: Consts | None = None,
        options: Sequence[str] = (),
        shortest: bool | None = None,
        hints: bool = True,
        ahead: int = AHEAD,
        spans: bool = True,
    ) -> None:
        self.facts = facts
        self.window = window
        self.hints, self.ahead, self.spans = hints, ahead, spans
        # encodings/goalstep.lp: plan() takes the schedule "shortest" (None: when
        # shortest_applies); False: the others, which solve one length after the other
        if shortest is None:
            shortest = shortest_applies(facts)
        elif shortest:
            check_shortest(facts)
        self.shortest = shortest
        self.consts = dict(consts or {})
        self._program = (
            program("rolling-path", shortest=shortest),
            {**rolling_consts(consts, window), "show_past": 0, "fixed_past": 0},
            tuple(options),
        )
        # rolling.lp's knowable/1, from the first state (None: every literal, also
        # once the program was built again without it)
        self.knowable: frozenset[str] | None = None
        self.rebuilt = 0  # programs built again for a state outside knowable/1
        self._new_program()

    def _new_program(self) -> None:
        files, consts, options = self._program
        self.planner = Planner(self.facts, files, consts, options, late=("knowable",),
                               spans=self.spans)
        self.planner.idle_beyond = True  # rolling.lp's beyond/1
        # no clean-up of the grounder's atoms after each solve (clingo's default): at
        # the next change of an external it goes over every atom of the grounder to
        # drop those the solver fixed, which serves a later grounding; this program is
        # ground once and solved at every decision, and switching the externals costs
        # much less without it
        self.planner.ctl.enable_cleanup = False
        self.on: set[clingo.Symbol] = set()  # the state externals now true
        self.literals: dict[clingo.Symbol, int] = {}  # switch_externals' look-ups

    def _fit(self, state: KnowledgeState, goal: Sequence[str]) -> None:
        """Before the first plan: the knowable literals of the run, from ``state``.
        Later: a state that knows a literal outside them (a believed observation that
        contradicted what was known), or a goal outside them (rolling.lp has goal/1
        externals for the knowable literals only), gets a program of its own, without
        knowable/1."""
        if self.planner.grounded < self.window:
            if self.knowable is None and not self.rebuilt:
                self.knowable = reachability(self.facts).knowable(state.literals)
                if not set(goal) <= self.knowable:
                    # a goal no state can know: every literal keeps its externals
                    self.knowable = None
                    return
                self.planner.solver.add(
                    "".join(f"knowable({lit}).\n" for lit in sorted(self.knowable)))
            return
        if self.knowable is not None and not (
            state.literals <= self.knowable and set(goal) <= self.knowable
        ):
            self.knowable = None
            self.rebuilt += 1
            self._new_program()

    def _switch(self, state: KnowledgeState, goal: Sequence[str], exo_used: int = 0,
                hint: frozenset[str] = frozenset()) -> int:
        """Make ``state`` the state and ``goal`` the goal of the program, with the
        allowance of exogenous actions (pathexo.lp: ``exo_used`` of the lived path, and
        the phase of the shifted steps) and the actions ``hint`` tries first
        (hint.lp); the offset of the state's steps."""
        offset = state.step - self.window
        new = state_externals(state, offset)
        new |= {clingo.Function("goal", [literal_term(lit)]) for lit in goal}
        new |= {clingo.Function("hint", [literal_term(action)]) for action in hint}
        exo_mod = int(self.consts.get("exo_mod", 10))
        new.add(exo_used_atom(self.consts, exo_used))
        new.add(clingo.Function("exoPhase", [clingo.Number(offset % exo_mod)]))
        self.on = switch_externals(self.planner.ctl, self.on, new, self.literals)
        return offset

    def plan(
        self,
        state: KnowledgeState,
        *,
        max_horizon: int,
        timeout: float | None = None,
        schedule: str | None = None,
        goal: Sequence[str] = (),
        hint: int | None = None,
        stop: threading.Event | None = None,
        exo_used: int = 0,
        ahead: int | None = None,
        done: Iterable[str] = (),
    ) -> PathResult:
        """A path from ``state`` to ``goal`` (literals, weak: the goal/1 externals of
        rolling.lp; the facts' own goals when empty); ``stop``, ``exo_used``: as
        plan_path's; ``ahead``: as search's (None: the planner's).  ``schedule``:
        ``shortest`` when the program has goalstep.lp (None: that one, or else
        ``linear``)."""
        if schedule is None:
            schedule = SHORTEST if self.shortest else "linear"
        if ahead is None:
            ahead = self.ahead
        if (schedule == SHORTEST) != self.shortest:
            raise ValueError(f"schedule {schedule!r} with a RollingPlanner(shortest="
                             f"{self.shortest}): the program decides whether solves "
                             "minimise the goal step")
        began = time.perf_counter()
        goal = list(goal) or reachability(self.facts).goal
        relaxed: frozenset[str] = frozenset()
        if self.hints:
            bound, relaxed = reachability(self.facts).relaxed_plan(
                state.literals, goal, max_horizon, state.now())
        else:
            bound = lower_bound(self.facts, state, max_horizon, goal)
        if bound is None:
            return PathResult("no-plan", None, None, None, (time.perf_counter() - began) * 1000)
        self._fit(state, goal)
        if self.planner.grounded < self.window:
            # the first plan: the window's slices (the externals exist from there on) and
            # those of the first lengths to try, in one call to the grounder
            first = next(horizons(bound, max_horizon, schedule, hint), bound)
            self.planner.extend(ground_extent(self.planner, self.window, first, max_horizon, ahead))
        hinted = relaxed.difference(done)
        self.planner.hinted = bool(hinted)  # search follows them first (_solve)
        offset = self._switch(state, goal, exo_used, hinted)
        return search(
            self.planner, self.window, offset, bound, max_horizon, schedule, began, timeout,
            hint, stop, ahead,
        )
