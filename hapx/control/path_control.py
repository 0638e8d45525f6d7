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

from hapx.control.acting import Acting, thinks
from hapx.control.core import Event, RunCore
from hapx.control.settings import Settings
from hapx.control.tree_control import Controller
from hapx.model import events
from hapx.model.literal import complement, fluent_of
from hapx.planning.explain import without_goals
from hapx.planning.paths import (
    SHORTEST,
    PathPlan,
    PathResult,
    RollingPlanner,
    plan_path,
    reachability,
    shortest_applies,
)
from hapx.planning.state import (
    KnowledgeState,
    RollingUpdate,
    Update,
    still_steps,
    update,
)
from hapx.planning.window import DEFAULT_WINDOW, postdiction_window
from hapx.solver.solve import facts_of
from hapx.worlds.world import Outcome, World

#: The past window of the rolling path planner when the caller does not choose one:
#: the same as DEFAULT_WINDOW (the smallest the case study needs), since a re-plan's
#: cost grows with the window.
PLAN_WINDOW = 2

#: How many steps before the last one a state update re-derives: an observation
#: at step N+1 may be explained by an exogenous action at step N-1 as well as N
#: (a sensing result of step N is about N; what changed it happened before N).
REDERIVE = 1


#: Up to this many ground actions the controller keeps one ground program per run
#: (rolling.lp: the state as externals, a decision is a solve); beyond, it grounds a
#: program per decision with the state as facts, which the grounder simplifies to
#: what is reachable from the state.  A rolling program costs more once and less at
#: every decision after: up to this size a run reaches its goal sooner with it, and
#: near the bound a program per decision costs so much at every decision that a
#: run's time budget runs out before the goal.
ROLLING_MAX_ACTIONS = 2000


def _term(text: str) -> clingo.Symbol:
    return clingo.parse_term(text)


def _num(n: int) -> clingo.Symbol:
    return clingo.Number(n)


class OnlineController(RunCore):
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
        self.rederive = REDERIVE if facts_of(facts).atoms("ea", 1) else 0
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
        self.consts = {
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
        self.goal_lits = _goal_literals(facts)
        self.maintain = facts_of(facts).strings("mGoal")  # maintenance goals: a plan's m-value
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
        self.sensors = _sensors(facts)  # action -> the fluents it senses (hasKP/2)
        # monitors/2: the monitoring pseudo-fluent -> the fluent the world then reports
        self.monitors = {str(m): str(f) for m, f in facts_of(facts).args("monitors", 2)}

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
                ready = prepared.get(_observed(outcome, reports))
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
        self.goalless += "".join(f"refused({a}).\n" for a in refused)
        self.rolling = None
        self.updater = None

    # -- knowledge ------------------------------------------------------------------
    def _exo_bound(self) -> int:
        """The most exogenous actions the lived path may have.  The
        seed's bound (rules (7a)-(7c)) is one of a plan's horizon H: at most
        H mod exo_mod (or max_exo) in the lived path and the plan together.  The lived
        path at step s belongs to plans of every horizon H >= s, and among
        s..s+exo_mod-1 one has the bound exo_mod-1; the tree controller, which
        deepens the horizon, finds its plan at such an H when the rest of the horizon
        allows.  So an explanation is admitted when some horizon admits it, and the
        path plan's own requests are bounded at its horizon (pathexo.lp).  The bound
        at s itself would refuse every explanation at step 10 with exo_mod 10."""
        return self.s.max_exo if self.s.max_exo >= 0 else self.s.exo_mod - 1

    def _exo_allowed(self, step: int, since: int) -> int:
        """How many exogenous actions an update of the steps from ``since`` to ``step``
        may abduce: the bound less those abduced before ``since``."""
        before = self.exo_forgotten + sum(
            1 for _, at in [*self.explained, *self.requested] if at < since
        )
        return self._exo_bound() - before

    def _exo_used(self) -> int:
        """The exogenous actions of the lived path so far, abduced or requested: a path
        plan's requests come on top of them within the seed's bound (pathexo.lp)."""
        return self.exo_forgotten + len(self.explained) + len(self.requested)

    def _update(self, step: int) -> KnowledgeState | None:
        """The state at ``step`` from the state one step before (or REDERIVE steps
        before, when the last step alone cannot explain what was observed and the
        problem has exogenous actions) and the narrative since; events for what was
        explained and postdicted.  None (and a
        failed event): a contradiction no exogenous action within the bound explains."""
        result = None
        for back in range(1, self.rederive + 2) if step > 0 else [0]:
            since = max(step - back, 0)
            base = self.states.get(since) if step > 0 else None
            if step > 0 and base is None:
                break
            result = self._update_from(base, self.narrative, since, step)
            self.update_ms.append(result.ms)
            if result.state is not None or since == 0:
                break
        if (result is None or result.state is None) and step > 0:
            result = self._believe_observations(step, result)
        if result is None or result.state is None:
            self.fail(
                f"contradiction at step {step}: the observations contradict what is known"
                " and no exogenous action within the bound explains them"
            )
            return None
        self.states[step] = result.state
        if not self.keep_history:  # a lifelong run keeps what the next update needs
            for old in [t for t in self.states if t < step - REDERIVE]:
                del self.states[old]
            # abduced exogenous actions before the window are only counted
            old_exo = [x for x in self.explained if x[1] < step - self.window]
            self.exo_forgotten += len(old_exo)
            self.explained = [x for x in self.explained if x not in old_exo]
            self.narrative = [a for a in self.narrative if _step_of(a) >= step - REDERIVE]
        for action, at in result.explained:
            if (action, at) not in self.explained:
                self.explained.append((action, at))
                self.report_explained((action, at), action, at)
        # what is known of the abnormalities: about the steps of the window, and about
        # step 0 (knowsInit/3: a fluent no applied EP may have changed since holds its
        # initial value, so the earliest step is 0, as the tree controller, which keeps
        # the whole past, derives by backward inertia)
        self.report_postdicted(
            [*result.state.knows, *((lit, 0) for lit in result.state.initial)], step)
        return result.state

    def _update_from(
        self,
        base: KnowledgeState | None,
        narrative: list[clingo.Symbol],
        since: int,
        step: int,
    ) -> Update:
        """The update from ``base`` (the state at ``since``; None: the initial state)
        to ``step`` with the narrative from ``since`` on: by the rolling update program
        (made at its first use), or by a program of its own for the initial state and
        when the controller grounds a program per decision."""
        narrative = [a for a in narrative if _step_of(a) >= since]
        allowed = self._exo_allowed(step, since)
        still = self._still(narrative, since, step)
        if base is None or not self.rolling_ok:
            return update(self.goalless, base, narrative, step, self.consts, allowed, still)
        if self.updater is None:
            self.updater = RollingUpdate(
                self.goalless, self.window, self.consts, self.rederive + 1
            )
        return self.updater.update(base, narrative, step, allowed, still)

    def _still(self, narrative: list[clingo.Symbol], since: int, step: int) -> list[int]:
        """The steps from ``since`` to ``step - 1`` over which the world stood still:
        nothing that may change it was executed (KnowledgeState.still)."""
        if self.changing is None:
            return []
        moved = {
            _step_of(a)
            for a in narrative
            if a.match("exec", 3) and str(a.arguments[0]) in self.changing
        }
        return [t for t in range(since, step) if t not in moved]

    def _believe_observations(self, step: int, failed: Update | None) -> Update | None:
        """A contradiction (SPEC §5): the observations of the last step contradict what
        the lived path knows and no exogenous action within the bound explains them.
        Print a ``contradiction`` event per observed fluent whose complement was known,
        and believe the observation (``_believe``)."""
        base = self.states.get(step - 1)
        if base is None:
            return failed
        # what was observed in the last step, by fluent: the earliest step it is about
        # (a sensing action's result is about its own step, a report about its step)
        observed: dict[str, tuple[str, int]] = {}
        for atom in self.narrative:
            if atom.match("sensed", 2) and atom.arguments[1].number >= step - 1:
                lit, at = str(atom.arguments[0]), atom.arguments[1].number
                fluent = fluent_of(lit)
                known = min(at, base.step)  # what the state knew of that step, or of now
                if complement(lit) in {x for x, t in base.knows if t == known}:
                    if fluent not in observed or at < observed[fluent][1]:
                        observed[fluent] = (lit, at)
        if not observed:
            return failed
        for _, (lit, at) in sorted(observed.items(), key=lambda x: (x[1][1], x[0])):
            self.emit(events.Contradiction(at, lit, complement(lit)))
        return self._believe(step, observed) or failed

    def _believe(self, step: int, observed: dict[str, tuple[str, int]]) -> Update | None:
        """The state at ``step`` that believes the observations (fluent -> the literal
        observed and the step it is about): the fluent changed just before that step
        for a reason the model does not know.  That change is an action of its own,
        executed the step before (unexplained(F): an effect proposition with the
        observed literal as effect and no condition), so inertia over that step is
        blocked, what was known before stays (and with it the executability of what
        was executed), and the update derives the rest as usual.  It is no
        explanation and does not count as one.  The state keeps nothing about the
        doubted fluents before the change: the plans and updates after it do not know
        the change, and would carry the old value over it.  When even that update has
        no model (an action of the robot had an effect on the fluent at the step of
        the change), the doubted fluents are forgotten before the observation."""
        since = max(min(at for _, at in observed.values()) - 1, 0)
        base = self.states.get(since)
        if base is None:
            return None
        changes = ""
        for fluent, (lit, at) in sorted(observed.items()):
            if at > 0:
                act = f"unexplained({fluent})"
                changes += (f"a({act}). ea({act}). hasEP({act},ep({act},0)). "
                            f"hasEff(ep({act},0),{lit}). exec({act},{at - 1},0).\n")
        narrative = [a for a in self.narrative if _step_of(a) >= since]
        allowed = self._exo_allowed(step, since)
        doubted = set(observed)
        result = update(self.goalless + changes, base, narrative, step, self.consts, allowed)
        if result.state is None:  # forget the doubted fluents instead
            base = self.states.get(step - 1)
            if base is None:
                return None
            forgetful = KnowledgeState(
                base.step,
                frozenset(k for k in base.knows if fluent_of(k[0]) not in doubted),
                base.applied,
                frozenset(lit for lit in base.initial if fluent_of(lit) not in doubted),
                base.touched | doubted,
            )
            narrative = [a for a in self.narrative if _step_of(a) >= step - 1]
            result = update(self.goalless, forgetful, narrative, step, self.consts,
                            self._exo_allowed(step, step - 1))
            if result.state is None:
                return result
        st = result.state
        result.state = KnowledgeState(
            st.step,
            frozenset(
                (lit, t) for lit, t in st.knows
                if fluent_of(lit) not in doubted or t >= observed[fluent_of(lit)][1]
            ),
            frozenset((e, t) for e, t in st.applied if "unexplained(" not in e),
            frozenset(lit for lit in st.initial if fluent_of(lit) not in doubted),
            st.touched | doubted,
        )
        return result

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
        self.facts = _with_goal(self.base_facts, goal) + "".join(
            f"refused({a}).\n" for a in self.refused)
        self.goal_lits = _goal_literals(self.facts)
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

    # -- planning while acting -------------------------------------------------------
    def _act_and_prepare(
        self, plan: PathPlan, state: KnowledgeState, step: int, actions: list[str]
    ) -> tuple[Outcome, list[str], dict]:
        """Execute the step in a worker thread (hapx.control.acting, monitoring the next step
        too) and meanwhile prepare, for each outcome the path does not assume
        (``_outcomes``), the state it would give and a path from there.  A plan for an
        outcome that the world's answer is not is cancelled at once.  The outcome, the
        reports, and {observations: (state, path)} of the prepared plans."""
        outcomes = self._outcomes(plan, state, step, actions)
        record = {"step": step, "outcomes": len(outcomes), "prepared": 0,
                  "interrupted": False, "adopted": False, "done": False}
        self.thinking.append(record)
        stop = threading.Event()  # set by the worker: interrupt the plan being made
        got = threading.Event()  # the answer is in (real)
        current: list[tuple | None] = [None]  # the outcome being planned for
        real: list[tuple | None] = [None]

        def answered(outcome: Outcome, reports: list[str] | None) -> None:  # the worker
            real[0] = _observed(outcome, reports)
            got.set()
            if real[0] != current[0]:
                stop.set()  # the plan being made is for another outcome: interrupt it

        acting = Acting(self.world, step, actions, monitor=True, on_answer=answered)
        prepared: dict = {}
        for observed in outcomes:
            current[0] = observed
            stop.clear()
            if got.is_set() and real[0] != observed:  # answered, and not this outcome
                record["interrupted"] = bool(prepared) or observed is not outcomes[0]
                break
            sensed, reports = observed
            narrative = [
                *self.narrative,
                *(clingo.Function("sensed", [_term(lit), _num(step)]) for lit in sensed),
                *(clingo.Function("sensed", [_term(lit), _num(step + 1)]) for lit in reports),
            ]
            hypothetical = self._hypothetical_update(step + 1, narrative)
            if hypothetical is None or self._goal_known(hypothetical):
                continue
            res = self._search(hypothetical, stop)
            if res.plan is not None:
                prepared[observed] = (hypothetical, res.plan)
                record["prepared"] += 1
            elif stop.is_set():
                record["interrupted"] = True
                break
        current[0] = None
        record["done"] = True
        outcome, answered_reports = acting.result()
        assert answered_reports is not None
        return outcome, answered_reports, prepared

    def _outcomes(
        self, plan: PathPlan, state: KnowledgeState, step: int, actions: list[str]
    ) -> list[tuple[frozenset[str], frozenset[str]]]:
        """The observations (sensing results at ``step``, monitoring reports of
        ``step + 1``) the path expects of this step, with the value of one observed
        fluent flipped: one outcome per fluent, sensed fluents first.  What the path
        expects: the result it assumes, else what the state knows; the reports of every
        fluent whose monitoring fluent (monitors/2) it projects for step + 1, with the
        value it projects.  Then,
        for a sensed fluent that is also reported, the outcome where the report alone
        differs (it changed right after it was sensed).  No outcomes when it cannot
        tell what the path expects: an outcome not foreseen is planned for after the
        answer, as without thinking."""
        now = state.now()
        sensed: list[str] = []
        for action in actions:
            for f in self.sensors.get(action, ()):
                assumed = plan.assumed.get(step)
                if assumed in (f, f"neg({f})"):
                    sensed.append(assumed)
                elif f in now or f"neg({f})" in now:
                    sensed.append(f if f in now else f"neg({f})")
                else:
                    return []
        projected = {lit for lit, t in plan.projected.get(step + 1, ()) if t == step + 1}
        reports: list[str] = []
        for lit in sorted(projected):
            if lit in self.monitors:
                f = self.monitors[lit]
                if f in projected or f"neg({f})" in projected:
                    reports.append(f if f in projected else f"neg({f})")
                else:
                    return []
        def flip(lits: list[str], f: str) -> frozenset[str]:
            return frozenset(
                (f"neg({f})" if lit == f else f) if fluent_of(lit) == f else lit for lit in lits
            )

        out = []
        for f in dict.fromkeys(fluent_of(lit) for lit in [*sensed, *reports]):
            out.append((flip(sensed, f), flip(reports, f)))
        # a sensed fluent that changes right after it was sensed (Mary closes the door
        # the chair has just seen open): the report alone differs
        for f in dict.fromkeys(fluent_of(lit) for lit in sensed):
            if any(fluent_of(lit) == f for lit in reports):
                out.append((frozenset(sensed), flip(reports, f)))
        return out

    def _hypothetical_update(
        self, step: int, narrative: list[clingo.Symbol]
    ) -> KnowledgeState | None:
        """The state at ``step`` that ``narrative`` would give, by the first update that
        ``_update`` tries (from the state one step before); no events, nothing kept."""
        base = self.states.get(step - 1)
        if base is None:
            return None
        return self._update_from(base, narrative, step - 1, step).state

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

    def _search(self, state: KnowledgeState, stop: threading.Event | None = None) -> PathResult:
        """A path from ``state`` to the goal (the rolling program, or one per state)."""
        remaining = max(self.remaining(), 0.0)
        if self.rolling_ok:
            if self.rolling is None:  # one ground program for the rest of this goal
                self.rolling = RollingPlanner(
                    self.goalless, self.plan_window, self.consts, self.s.options,
                    shortest=self.schedule == SHORTEST,
                )
            return self.rolling.plan(
                state,
                max_horizon=self.s.max_horizon,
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
            max_horizon=self.s.max_horizon,
            consts=self.consts,
            options=self.s.options,
            timeout=remaining,
            schedule=self.schedule,
            stop=stop,
            exo_used=self._exo_used(),
        )

    def _new_plan(self, state: KnowledgeState, since: float) -> PathPlan | None:
        res = self._search(state)
        ms = (time.perf_counter() - since) * 1000
        self.decision_ms.append(ms)
        if self.plan is not None:  # every plan after the first
            self.replan_ms.append(ms)
        if res.plan is None:
            if res.status == "timeout":
                self.fail("time budget exhausted while planning")
            elif res.bound is None:
                self.fail(
                    f"no plan from step {state.step}: the goal cannot become known"
                    " (relaxed reachability)"
                )
            else:
                self.fail(
                    f"no plan from step {state.step} up to horizon"
                    f" {state.step + self.s.max_horizon}"
                )
            return None
        plan = res.plan
        self.plan = plan
        self._plan_event(plan, state, ms)
        return plan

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


def _observed(outcome: Outcome, reports: list[str] | None) -> tuple | None:
    """The observations of one answer of the world, as ``_outcomes`` writes them; None
    when an action failed (a refused request changes the program: nothing prepared
    applies)."""
    if outcome.failed:
        return None
    return frozenset(outcome.sensed), frozenset(reports or ())


def _sensors(facts: str) -> dict[str, list[str]]:
    """action -> the fluents it senses (hasKP/2 of the facts)."""
    out: dict[str, list[str]] = {}
    for action, fluent in facts_of(facts).args("hasKP", 2):
        out.setdefault(str(action), []).append(str(fluent))
    return out


def _step_of(atom: clingo.Symbol) -> int:
    if atom.match("idle", 2):
        return atom.arguments[0].number
    return atom.arguments[1].number


def _goal_literals(facts: str) -> list[str]:
    lits = _literals(facts, "goal", "sGoal")
    return sorted({*lits["goal"], *lits["sGoal"]})


def _literals(facts: str, *names: str) -> dict[str, list[str]]:
    """The arguments of the facts' ``name/1`` atoms, for each name (goal/1, sGoal/1,
    mGoal/1, requestable/1), from one grounding of the facts."""
    read = facts_of(facts)
    return {name: read.strings(name) for name in names}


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
        read = facts_of(facts)
        tree = bool(read.atoms("deadline", 2) or read.atoms("duration", 3))
    if tree:
        if goals:
            raise ValueError("goals that arrive while running need the path controller")
        return Controller(facts, world, settings, on_event)
    return OnlineController(facts, world, settings, on_event, goals)
