"""Online control with path plans from the knowledge state (the default controller).

The loop of the seed's architecture, with a planning core whose cost per decision
depends on what is left to do:

1. the controller keeps the knowledge state of the lived path
   (``hapx.planning.state.KnowledgeState``: what is known now about the last W steps);
2. it plans a *path* from that state (``hapx.planning.paths.plan_path``): sensing actions
   assume the result the plan needs, no branch ids are ground;
3. it executes the path's actions at once, gives the world's answers (executed
   actions, sensing results, monitoring reports) to ``hapx.planning.state.update``, which
   derives the new state with the h-approximation over the last steps, explains
   unexpected changes by abducing exogenous actions, and postdicts;
4. it keeps the path while the new state knows everything the path projected for
   this step (so every next action is still known to be executable), and plans a
   new path from the new state when it does not.

Nothing before the window is ground again, so neither a decision nor the memory
grows with the length of the run.  ``--optimize``, time (clingo-dl) and
``--from-scratch`` use the tree controller (``hapx.control.tree_control.Controller``), which
plans branching trees over the whole narrative.  ``make_controller`` chooses.

Goals may arrive while running (``goals``, SPEC §5): when one is reached, the next
is set at the step reached, and planning goes on from what is known then.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterable, Sequence
from typing import Any

import clingo

from hapx.control.acting import thinks
from hapx.control.core import Event, refused_facts
from hapx.control.lived_path import REDERIVE, LivedPathKnowledge
from hapx.control.prepare import PlanningWhileActing, observations
from hapx.control.settings import Settings
from hapx.control.tree_control import Controller
from hapx.model import events
from hapx.model.literal import complement
from hapx.model.problem import problem_of
from hapx.planning.explain import without_goals
from hapx.planning.paths import (
    SHORTEST,
    PathPlan,
    PathResult,
    lower_bound,
    plan_path,
    reachability,
    shortest_applies,
)
from hapx.planning.rolling import RollingPlanner
from hapx.planning.state import (
    KnowledgeState,
    RollingUpdate,
    still_steps,
)
from hapx.planning.window import DEFAULT_WINDOW, postdiction_window
from hapx.solver.solve import Consts
from hapx.worlds.world import Outcome, World

#: The past window of the rolling path planner when the caller does not choose one:
#: the same as DEFAULT_WINDOW (the smallest the case study needs), since a re-plan's
#: cost grows with the window.
PLAN_WINDOW = 2

#: Layers of relaxed reachability asked for when the bound is beyond the horizon: more
#: than any problem's literals, so that the layers reach their fixpoint first.
UNBOUNDED = 1_000_000

#: With Settings.grow_horizon, the steps searched beyond a relaxed bound that exceeds
#: max_horizon: at least this many, or a quarter of the bound; and the horizon grows
#: (doubling) to at most GROW_LIMIT times max_horizon, within the run's budget.
AHEAD_OF_BOUND = 5
GROW_LIMIT = 8

#: Up to this many ground actions the controller keeps one ground program per run
#: (rolling.lp: the state as externals, a decision is a solve); beyond, it grounds a
#: program per decision with the state as facts, which the grounder simplifies to
#: what is reachable from the state.  A rolling program costs more once and less at
#: every decision after: up to this size a run reaches its goal sooner with it, and
#: near the bound a program per decision costs so much at every decision that a
#: run's time budget runs out before the goal.
ROLLING_MAX_ACTIONS = 2000


class OnlineController(LivedPathKnowledge, PlanningWhileActing):
    """The path strategy: plan a path, act, update the knowledge state, re-plan when the
    world disagrees."""

    def __init__(
        self,
        facts: str,
        world: World,
        settings: Settings | None = None,
        on_event: Callable[[Event], None] | None = None,
        goals: Sequence[str] = (),
        schedule: str = "shortest",
        keep_history: bool = False,
        rolling: bool | None = None,
    ) -> None:
        super().__init__(facts, world, settings, on_event)
        self.base_facts = facts
        # the actions that may change the world (None: every step may, and no step is
        # merged with the next, hapx.planning.state.KnowledgeState.still)
        self.changing = still_steps(facts) if self.s.merge_still else None
        # an update re-derives REDERIVE steps back only to place an exogenous action
        # there: without any (ea/1), the state one step before is all the past says
        self.rederive = REDERIVE if self.problem.all_exogenous else 0
        self.window = (
            self.s.past_window
            if self.s.past_window > 0
            else postdiction_window(facts, merged=self.changing is not None)
        )
        # by default a path plan gets a shorter window than the state (its postdiction is
        # mostly about its own steps; the lived path's state keeps the whole window);
        # a wider window (the caller's, or the problem's postdiction_window) is used for
        # both: a problem that inspects many stains after one staining needs a window
        # as wide as the inspections, since a path postdicts over all of them
        self.plan_window = (self.window if self.window > DEFAULT_WINDOW
                            else min(self.window, PLAN_WINDOW))
        self.consts: Consts = {
            "past_window": self.window,
            "max_actions": self.s.max_actions,
            "exo_mod": self.s.exo_mod,
            "max_exo": self.s.max_exo,
        }
        self.schedule = schedule
        # the goals: the problem's own (in the facts), then the ones that arrive
        self.goal_queue = list(goals)
        self.goal_index = 0
        self.facts = facts
        self.goal_lits = self.problem.goal_literals
        self.maintain = list(self.problem.maintenance)  # maintenance goals: a plan's m-value
        if self.schedule == SHORTEST and not shortest_applies(facts):
            # requestable actions: their bound depends on the horizon itself, so the
            # lengths one by one
            self.schedule = "hinted"
        # the programs of a long run have no goal of their own: rolling.lp's goal/1
        # externals say which goal holds now, so one ground program serves every goal
        self.goalless = without_goals(facts)
        self.rolling: RollingPlanner | None = None
        if rolling is None:  # rolling.lp grounds every action at every step: small domains
            rolling = len(reachability(self.goalless).actions) <= ROLLING_MAX_ACTIONS
        self.rolling_ok = rolling
        self.updater: RollingUpdate | None = None
        self.update_ms: list[float] = []  # every state update of the lived path (ms)
        # the lived path's state per step: the last REDERIVE + 1 of them, or all of them
        # with keep_history (tests judge every state; a lifelong run must not grow)
        self.keep_history = keep_history
        self.states: dict[int, KnowledgeState] = {}
        self.narrative: list[clingo.Symbol] = []  # exec/idle/sensed of the lived path
        # the actions executed for the present goal: not hinted to the planner again
        # (hint.lp; the relaxation does not see what doing one again cannot tell)
        self.done: set[str] = set()
        self.plan: PathPlan | None = None
        self.state: KnowledgeState | None = None  # the lived path's, at the present step
        self.step_ms: list[float] = []  # every step: the world's answer to the next action
        self.answered = 0.0  # when the world last answered (perf_counter)
        self.explained: list[tuple[str, int]] = []  # abduced exogenous actions, in order
        self.exo_forgotten = 0  # how many of them lie before the window (and were dropped)
        self.requested: list[tuple[str, int]] = []  # requests the world carried out
        # planning while acting (prepare): per acted step (self.thinking), "step",
        # "outcomes" (how many outcomes other than the path's were foreseen), "prepared"
        # (how many got a plan before the answer), "interrupted" (the answer cancelled
        # one), "adopted"
        self.sensors = self.problem.sensors  # action -> the fluents it senses (hasKP/2)
        # monitors/2: the monitoring pseudo-fluent -> the fluent the world then reports
        self.monitors = self.problem.monitors

    # -- the narrative (RunCore) ----------------------------------------------------------
    def feed(self, atoms: Iterable[clingo.Symbol]) -> None:
        self.narrative.extend(atoms)

    def forget(self, atoms: set[clingo.Symbol]) -> list[clingo.Symbol]:
        self.narrative = [a for a in self.narrative if a not in atoms]
        return self.narrative

    # -- the loop -------------------------------------------------------------------
    def _run(self) -> Event:
        began = time.perf_counter()
        self.monitor(0)
        first = self._update(0)
        if first is None:
            return self.events[-1]
        state = first
        plan = self._new_plan(state, began)
        if plan is None:
            return self.events[-1]
        step = 0
        while True:
            if self._goal_known(state):
                done = self._goal_reached(step)
                if done is not None:
                    return done
                plan = self._new_plan(state, time.perf_counter())
                if plan is None:
                    return self.events[-1]
            if step >= plan.horizon:
                plan = self._new_plan(state, time.perf_counter())
                if plan is None:
                    return self.events[-1]
            actions = plan.actions_at(step)
            self.done.update(actions)
            self.plan, self.state = plan, state
            requests = [a for a in actions if a in self.requestable]
            outcome, (reports, prepared), refused = self.act(step, 0, actions)
            answered = self.answered
            self.requested += [(a, step) for a in requests if a not in refused]
            step += 1
            self.monitor(step, reports)
            new = self._update(step)
            if new is None:
                return self.events[-1]
            state = new
            if not self._agrees(plan, state):
                ready = prepared.get(observations(outcome, reports))
                if ready is not None and ready[0] == state:  # planned while acting
                    plan = self._adopt(ready[1], state, answered, step - 1)
                else:
                    plan = self._new_plan(state, answered)
                if plan is None:
                    return self.events[-1]
            else:
                self.decision_ms.append((time.perf_counter() - answered) * 1000)
            self.step_ms.append((time.perf_counter() - answered) * 1000)
            if self._goal_known(state):
                continue
            if self.remaining() <= 0:
                return self.fail("time budget exhausted")
            if self.s.max_steps and step >= self.s.max_steps:
                return self.fail(f"step limit {self.s.max_steps} reached without the goal")

    def execute(self, step: int, branch: int, actions: list[str]) -> tuple[Outcome, Any]:
        """The world's answer; meanwhile (when the world takes time) the plans for the
        outcomes the path does not assume (``_act_and_prepare``).  Besides the outcome:
        the monitoring reports of the next step when the worker asked for them, and the
        prepared plans."""
        # asked at every step: a world process tells with its first answers
        if thinks(self.s.think, self.world):  # plan for the other outcomes meanwhile
            assert self.plan is not None and self.state is not None
            outcome, reports, prepared = self._act_and_prepare(
                self.plan, self.state, step, actions)
        else:
            outcome, reports, prepared = self.world.execute(step, actions), None, {}
        self.answered = time.perf_counter()
        return outcome, (reports, prepared)

    def refuse(self, step: int, branch: int, refused: list[str]) -> None:
        """RunCore.refuse; the goal-less programs do not count on them either, and the
        rolling programs are made anew."""
        super().refuse(step, branch, refused)
        self.goalless += refused_facts(refused)
        self.rolling = None
        self.updater = None

    def _goal_known(self, state: KnowledgeState) -> bool:
        now = state.now()
        return all(lit in now for lit in self.goal_lits)

    def _goal_reached(self, step: int) -> Event | None:
        """The goal event; the next goal set, or the final event (None: go on)."""
        several = self.goal_queue or self.goal_index > 0
        event = self.emit(events.Goal(step, index=self.goal_index if several else None))
        if not self.goal_queue:
            return event
        self.goal_index += 1
        goal = self.goal_queue.pop(0)
        self.facts = _with_goal(self.base_facts, goal) + refused_facts(self.refused)
        self.goal_lits = problem_of(self.facts).goal_literals
        self.done = set()
        # the same ground programs: the state update has no goal, and the rolling
        # planner switches its goal/1 externals
        return None

    # -- planning -------------------------------------------------------------------
    def _agrees(self, plan: PathPlan, state: KnowledgeState) -> bool:
        """The path still holds: the state knows all the path projected about the
        present (so this step's actions are executable: their conditions are about the
        present; every step is checked anew, so no action whose conditions are unknown
        is executed), the sensing result it assumed at the last step came, nothing it
        assumed or projected about an earlier step is known false now (an explanation or
        a postdiction may say so later: the path's rest was planned on it), and the path
        goes on from here."""
        if state.step > plan.horizon:
            return False
        projected = plan.projected.get(state.step, frozenset())
        # what the path assumed of the sensing it did: known one step after it
        assumed = {(lit, t) for t, lit in plan.assumed.items() if t == state.step - 1}
        if not (projected <= state.knows and assumed <= state.knows):
            return False
        before = [(lit, t) for t, lit in plan.assumed.items() if t < state.step]
        before += [k for t, ks in plan.projected.items() if t < state.step for k in ks]
        return not any((complement(lit), t) in state.knows for lit, t in before)

    def _hint(self, state: KnowledgeState) -> int | None:
        """The steps the last path had left from ``state`` (``hint`` of the schedule):
        with the ``hinted`` schedule, a re-plan tries that length first; with
        ``shortest``, its one solve is at least that long (it still finds the shortest
        path: the solve minimises the goal step)."""
        if self.plan is None or self.schedule not in ("hinted", SHORTEST):
            return None
        return self.plan.horizon - state.step

    def _adopt(
        self, plan: PathPlan, state: KnowledgeState, since: float, acting: int
    ) -> PathPlan:
        """The path prepared while the actions of step ``acting`` ran, for exactly the
        state the world's answer gave: its ``plan`` event (``"acting"``), at once."""
        ms = (time.perf_counter() - since) * 1000
        self.decision_ms.append(ms)
        self.replan_ms.append(ms)
        self.thinking[-1]["adopted"] = True
        self.plan = plan
        self._plan_event(plan, state, ms, acting)
        return plan

    def _search(self, state: KnowledgeState, stop: threading.Event | None = None,
                horizon: int | None = None) -> PathResult:
        """A path from ``state`` to the goal (the rolling program, or one per state), at
        most ``horizon`` steps ahead (None: Settings.max_horizon)."""
        most = self.s.max_horizon if horizon is None else horizon
        remaining = max(self.remaining(), 0.0)
        if self.rolling_ok:
            if self.rolling is None:  # one ground program for the rest of this goal
                self.rolling = RollingPlanner(
                    self.goalless, self.plan_window, self.consts, self.s.options,
                    shortest=self.schedule == SHORTEST,
                    hints=self.s.hints, ahead=self.s.ahead, spans=self.s.spans,
                )
            return self.rolling.plan(
                state,
                max_horizon=most,
                timeout=remaining,
                schedule=self.schedule,
                goal=self.goal_lits,
                hint=self._hint(state),
                stop=stop,
                exo_used=self._exo_used(),
                done=self.done,
            )
        return plan_path(
            self.facts,
            state,
            max_horizon=most,
            consts=self.consts,
            options=self.s.options,
            timeout=remaining,
            schedule=self.schedule,
            stop=stop,
            exo_used=self._exo_used(),
            spans=self.s.spans,
        )

    def _new_plan(self, state: KnowledgeState, since: float) -> PathPlan | None:
        res = self._search(state)
        most = self.s.max_horizon
        relaxed: list[int | None] = []  # the relaxed bound without a horizon, once asked

        def unbounded() -> int | None:
            if not relaxed:
                relaxed.append(lower_bound(self.facts, state, UNBOUNDED))
            return relaxed[0]

        while (self.s.grow_horizon and res.plan is None and res.status != "timeout"
               and most < GROW_LIMIT * self.s.max_horizon):
            # the relaxed bound beyond the horizon, or no path within it: look further
            beyond = res.bound if res.bound is not None else unbounded()
            if beyond is None:
                break  # proven: the goal cannot become known
            most = max(2 * most, beyond + max(AHEAD_OF_BOUND, beyond // 4))
            res = self._search(state, horizon=most)
        ms = (time.perf_counter() - since) * 1000
        self.decision_ms.append(ms)
        if self.plan is not None:  # every plan after the first
            self.replan_ms.append(ms)
        if res.plan is None:
            if res.status == "timeout":
                self.fail("time budget exhausted while planning")
            elif res.bound is None:
                self.fail(self._unreachable(state, unbounded()))
            else:
                self.fail(
                    f"no plan from step {state.step} up to horizon"
                    f" {state.step + most}; a longer one may have a plan (--max-horizon)"
                )
            return None
        plan = res.plan
        self.plan = plan
        self._plan_event(plan, state, ms)
        return plan

    def _unreachable(self, state: KnowledgeState, beyond: int | None) -> str:
        """Why no path exists when relaxed reachability gives no bound within the
        horizon: ``beyond``, its bound without a horizon, is None (proven: its fixpoint
        lacks the goal), or lies beyond ``max_horizon`` (then the message names it and
        the option that lifts it)."""
        if beyond is None:
            return (f"no plan from step {state.step}: the goal cannot become known"
                    " (relaxed reachability reaches a fixpoint without it)")
        return (f"no plan from step {state.step}: the goal needs at least {beyond} steps"
                f" (relaxed reachability), more than the horizon bound {self.s.max_horizon}"
                " allows; raise it with --max-horizon")

    def _plan_event(
        self, plan: PathPlan, state: KnowledgeState, ms: float, acting: int | None = None
    ) -> None:
        self.emit(events.PathPlanEvent(
            horizon=plan.horizon,
            strength=None,
            m_value=plan.m_value(self.maintain),
            ms=round(ms, 1),
            exogenous=sum(  # requested (request.lp)
                a in self.requestable for acts in plan.actions.values() for a in acts
            ),
            actions=plan.length,
            from_=state.step,
            assumed=[
                events.Assumption(str(lit), t) for t, lit in sorted(plan.assumed.items())
            ],
            # the path itself (hapx.report draws it)
            occurrences=[
                events.Occurrence(a, t, 0)
                for t, acts in sorted(plan.actions.items())
                for a in acts
            ],
            acting=acting,  # prepared while the actions of this step ran
        ))


def _with_goal(facts: str, goal: str) -> str:
    """The facts with their goal/1 and sGoal/1 replaced by ``goal`` (ASP facts)."""
    return without_goals(facts) + goal


def make_controller(
    facts: str,
    world: World,
    settings: Settings | None = None,
    on_event: Callable[[Event], None] | None = None,
    goals: Sequence[str] = (),
) -> Controller | OnlineController:
    """The path controller, unless the settings need the tree controller: quality
    (optimize), time (durations or deadlines in the facts), or the from-scratch
    baseline."""
    settings = settings or Settings()
    tree = settings.optimize or settings.from_scratch or settings.paths is False
    if not tree and settings.timed is not False:
        tree = problem_of(facts).timed
    if tree:
        if goals:
            raise ValueError("goals that arrive while running need the path controller")
        return Controller(facts, world, settings, on_event)
    return OnlineController(facts, world, settings, on_event, goals)
