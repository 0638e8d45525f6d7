"""Planning while acting, for the path strategy: prepare the outcomes the path does
not assume.

While the world executes a step (in a worker thread, ``hapx.control.acting``), the
path controller foresees the observations other than those its path assumes
(``_outcomes``), derives the state each would give (``_hypothetical_update``) and
plans a path from it, so that when the world's answer is one of them the next
action is ready.  ``PlanningWhileActing`` holds those methods; the controller
provides ``narrative``, ``sensors``, ``monitors``, ``thinking``, ``world`` and the
state and planning methods they call.
"""

from __future__ import annotations

import threading

import clingo

from hapx.control.acting import Acting
from hapx.control.core import RunCore, sensed_atom
from hapx.model.literal import fluent_of
from hapx.planning.paths import PathPlan, PathResult
from hapx.planning.state import KnowledgeState, Update
from hapx.worlds.world import Outcome


class PlanningWhileActing(RunCore):
    """Plans for the outcomes a path does not assume (see the module text)."""

    # the path controller's, set in its __init__
    narrative: list[clingo.Symbol]
    states: dict[int, KnowledgeState]
    sensors: dict[str, tuple[str, ...]]
    monitors: dict[str, str]

    # the path controller's planning and knowledge
    def _goal_known(self, state: KnowledgeState) -> bool:
        raise NotImplementedError

    def _search(self, state: KnowledgeState, stop: threading.Event | None = None) -> PathResult:
        raise NotImplementedError

    def _update_from(self, base: KnowledgeState | None, narrative: list[clingo.Symbol],
                     since: int, step: int) -> Update:
        raise NotImplementedError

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
            real[0] = observations(outcome, reports)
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
                *(sensed_atom(lit, step) for lit in sensed),
                *(sensed_atom(lit, step + 1) for lit in reports),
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


def observations(outcome: Outcome, reports: list[str] | None) -> tuple | None:
    """The observations of one answer of the world, as ``_outcomes`` writes them; None
    when an action failed (a refused request changes the program: nothing prepared
    applies)."""
    if outcome.failed:
        return None
    return frozenset(outcome.sensed), frozenset(reports or ())
