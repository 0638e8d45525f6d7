"""What both online strategies share: the run, its events, and what the world is told
and tells.

A strategy (``hapx.control.path_control``: path plans from the knowledge state;
``hapx.control.tree_control``: plan trees in one solver fed with the narrative) decides
what to do next; ``RunCore`` does everything around that decision the same way for
both:

* the events of SPEC §3 (``emit``, ``fail``: made of the types of
  ``hapx.model.events``, recorded and passed on as their JSON objects) and the run's
  frame (``run``: a fault of the world ends it with a ``failed`` event; the time budget);
* one step in the world (``act``): the ``exec``/``request`` events and the narrative
  atoms of the actions (or ``idle``), the world's answer (``execute``, which a
  strategy overrides to plan while the world acts), refused requests, sensing results;
* monitoring reports (``monitor``), an event when one changed;
* refused requests (``refuse``): they leave the narrative, and ``refused/1`` facts
  (encodings/request.lp) keep the plans of the rest of the run from counting on them;
* the reports of postdicted abnormalities (one definition,
  ``hapx.model.postdiction``) and of explained exogenous actions, once each.

The narrative itself (``exec/3``, ``idle/2``, ``sensed/2`` atoms) is fed to each
strategy's programs by its ``feed``; ``forget`` takes atoms out of it.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Hashable, Iterable
from typing import Any

import clingo

from hapx.control.settings import Settings
from hapx.model import events
from hapx.model.postdiction import Postdictions
from hapx.model.problem import problem_of
from hapx.worlds.world import Outcome, World, WorldError

#: An event as its JSON object (``hapx.model.events``: the types it is made from).
Event = dict[str, Any]


def exec_atom(action: str, step: int, branch: int) -> clingo.Symbol:
    return clingo.Function(
        "exec", [clingo.parse_term(action), clingo.Number(step), clingo.Number(branch)])


def idle_atom(step: int, branch: int) -> clingo.Symbol:
    return clingo.Function("idle", [clingo.Number(step), clingo.Number(branch)])


def refused_facts(actions: Iterable[str]) -> str:
    """The ``refused/1`` facts of requests the world did not carry out (request.lp)."""
    return "".join(f"refused({a}).\n" for a in actions)


def sensed_atom(literal: str, step: int) -> clingo.Symbol:
    return clingo.Function("sensed", [clingo.parse_term(literal), clingo.Number(step)])


class RunCore:
    """The shared part of an online controller; a strategy subclasses it and provides
    ``_run`` (the loop), ``facts`` (the facts its programs are made of), ``feed`` and
    ``forget`` (its narrative)."""

    def __init__(self, facts: str, world: World, settings: Settings | None,
                 on_event: Callable[[Event], None] | None) -> None:
        self.world = world
        self.s = settings or Settings()
        self.on_event = on_event or (lambda e: None)
        self.events: list[Event] = []
        self.start = time.perf_counter()
        self.problem = problem_of(facts)
        self.requestable = set(self.problem.requestable)  # request.lp: sent, not awaited
        self.exogenous = set(self.problem.exogenous)  # the ones the agent does not send
        self.refused: list[str] = []  # requests the world did not carry out, in order
        self.postdictions = Postdictions(self.problem.abnormal)
        self._explained: set[Hashable] = set()
        self.last_report: set[str] = set()  # the monitoring reports of the last step
        self.replan_ms: list[float] = []  # solve time of every re-plan
        self.decision_ms: list[float] = []  # from the world's answer to the next decision
        # planning while acting: one record per step that was thought over
        self.thinking: list[dict] = []

    # -- what a strategy provides -----------------------------------------------------
    facts: str

    def _run(self) -> Event:
        raise NotImplementedError

    def feed(self, atoms: Iterable[clingo.Symbol]) -> None:
        """Add narrative atoms to the strategy's programs."""
        raise NotImplementedError

    def forget(self, atoms: set[clingo.Symbol]) -> list[clingo.Symbol]:
        """Take ``atoms`` out of the narrative; the narrative left."""
        raise NotImplementedError

    # -- the run and its events ---------------------------------------------------------
    def run(self) -> Event:
        """Act until the goal (the ``goal`` event) or a failure (``failed``; a fault of
        the world, ``WorldError``, is one: its message is the reason)."""
        try:
            return self._run()
        except WorldError as fault:
            return self.fail(f"world fault: {fault}")

    def emit(self, event: events.Event) -> Event:
        """Record ``event`` and pass it on, as its JSON object (SPEC §3); that object."""
        out = event.to_json()
        self.events.append(out)
        self.on_event(out)
        return out

    def fail(self, reason: str) -> Event:
        return self.emit(events.Failed(reason))

    def remaining(self) -> float:
        """Seconds left of the run's budget."""
        return self.s.budget - (time.perf_counter() - self.start)

    # -- one step in the world ----------------------------------------------------------
    def act(self, step: int, branch: int, actions: list[str],
            clock: int | None = None) -> tuple[Outcome, Any, list[str]]:
        """Execute ``actions`` at node (step, branch): their events and narrative, the
        world's answer (``execute``), refusals and sensing results.  ``clock``: the
        robot's clock at the start of the step (timed runs).  Returns the outcome, what
        ``execute`` found besides it, and the requests refused."""
        for action in actions:
            kind = events.Request if action in self.requestable else events.Exec
            self.emit(kind(action, step, branch, start=clock))
        self.feed([exec_atom(a, step, branch) for a in actions] if actions
                  else [idle_atom(step, branch)])
        outcome, extra = self.execute(step, branch, actions)
        refused = [a for a in outcome.failed if a in self.requestable]
        if refused:  # not done: out of the narrative, and not requested again
            self.refuse(step, branch, refused)
        self.feed([sensed_atom(lit, step) for lit in outcome.sensed])
        for lit in outcome.sensed:
            self.emit(events.Sensed(lit, step))
        return outcome, extra, refused

    def execute(self, step: int, branch: int, actions: list[str]) -> tuple[Outcome, Any]:
        """The world's answer to the actions of one step; a strategy that plans while
        the world acts overrides this."""
        return self.world.execute(step, actions), None

    def monitor(self, step: int, reports: list[str] | None = None) -> None:
        """Feed the monitoring reports of ``step`` (asked for now, unless given: a worker
        of hapx.control.acting asked already); an event for each one that changed."""
        if reports is None:
            reports = self.world.monitor(step)
        self.feed([sensed_atom(lit, step) for lit in reports])
        for lit in reports:
            if lit not in self.last_report:
                self.emit(events.Sensed(lit, step))
        self.last_report = set(reports)

    def refuse(self, step: int, branch: int, refused: list[str]) -> None:
        """Requests the world did not carry out (it lists them in ``failed``): their
        exec/3 leaves the narrative (idle/2 takes its place if nothing else was done at
        the node), and a ``refused/1`` fact each keeps the plans of the rest of the run
        from requesting them again (encodings/request.lp); from now on they are
        exogenous actions like any other."""
        left = self.forget({exec_atom(a, step, branch) for a in refused})
        here = (clingo.Number(step), clingo.Number(branch))
        for action in refused:
            self.emit(events.Refused(action, step))
            self.requestable.discard(action)
            self.exogenous.add(action)
            self.refused.append(action)
        self.facts = self.facts + refused_facts(refused)
        if not any(a.match("exec", 3) and tuple(a.arguments[1:]) == here for a in left):
            self.feed([idle_atom(step, branch)])

    # -- what the run learnt ------------------------------------------------------------
    def report_postdicted(self, known: Iterable[tuple[str, int]], at: int) -> None:
        """``postdicted`` events for what ``known`` (``(literal, step)`` known at step
        ``at``) postdicts for the first time (hapx.model.postdiction); at step 0 what
        is known is the initial state, never postdicted later."""
        if at == 0:
            self.postdictions.initially(known)
            return
        for lit, earliest in self.postdictions.learnt(known, at):
            self.emit(events.Postdicted(lit, earliest))

    def report_explained(self, key: Hashable, action: str, step: int) -> None:
        """An ``explained`` event for an abduced exogenous action, once per ``key``."""
        if key not in self._explained:
            self._explained.add(key)
            self.emit(events.Explained(action, step))
