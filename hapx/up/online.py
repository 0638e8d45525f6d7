"""``HapxController``: the path controller for a UP problem, driven by the caller
(``next_action()``, ``observe(...)``)."""

from __future__ import annotations

import queue
import threading
from collections.abc import Callable, Mapping
from typing import Any

from unified_planning.exceptions import (
    UPUsageError,
)
from unified_planning.model import FNode
from unified_planning.plans import ActionInstance

from hapx.control.path_control import OnlineController
from hapx.control.settings import Settings
from hapx.model.literal import fluent_of
from hapx.up.engine import HapxPlanner
from hapx.up.facts import UPFacts, unsupported_message
from hapx.worlds.world import Outcome, WorldError

# ---------------------------------------------------------------------------
# online control


class _CallerWorld:
    """hapx.worlds.world.World fed by the caller of ``HapxController``: ``execute`` hands the
    actions over and, for a sensing action, waits until the caller observed it."""

    takes_time = False

    def __init__(self, mapping: UPFacts) -> None:
        self.mapping = mapping
        self.to_caller: queue.Queue = queue.Queue()
        self.from_caller: queue.Queue = queue.Queue()
        self.closed = False

    def monitor(self, step: int) -> list[str]:
        return []  # no monitoring: UP has no monitoring actions

    def execute(self, step: int, actions: list[str]) -> Any:
        if self.closed:
            raise WorldError("the controller was closed")
        if not actions:
            return Outcome()
        sensed: list[str] = []
        for action in actions:
            kps = sorted(self.mapping.kps.get(action, ()))  # its hasKP facts
            self.to_caller.put(("act", step, action, kps))
            if kps:
                got = self.from_caller.get()
                if got is None:
                    raise WorldError("the controller was closed")
                sensed += got
        return Outcome(sensed=sensed)

    def state(self, step: int) -> frozenset[str]:
        raise NotImplementedError("the caller's world has no ground truth here")


class HapxController:
    """Online control of a UP problem: hapx.control.path_control.OnlineController (path plans from
    the knowledge state, postdiction, re-planning) in a thread, with a world that the
    caller feeds.

        ctl = HapxController(problem)
        while (action := ctl.next_action()) is not None:
            ...execute action...
            if ctl.pending:               # a sensing action: tell what it sensed
                ctl.observe(fluent_exp)   # or Not(fluent_exp), or {fluent_exp: False}
        ctl.goal_reached, ctl.events

    ``next_action()`` returns the next ``ActionInstance`` (one a step), or None when the
    run is over (``goal_reached``; otherwise ``failure`` says why).  After a sensing
    action, ``observe`` must tell the value of every fluent it senses before the next
    ``next_action()``.  ``events`` are the controller's events (SPEC §3, ``online
    --json``: plan, exec, sensed, postdicted, goal / failed).  Options: ``max_horizon``
    (steps ahead of each path, default 20), ``time_limit`` (seconds for the whole run,
    the caller's time included; default one day), ``max_actions`` (default 1)."""

    def __init__(self, problem: Any, *, max_horizon: int = 20, time_limit: float = 86400.0,
                 max_actions: int = 1,
                 on_event: Callable[[dict], None] | None = None) -> None:
        kind = problem.kind
        if not HapxPlanner.supports(kind):
            raise UPUsageError(unsupported_message(kind))
        self.mapping = UPFacts(problem)
        self.events: list[dict] = []
        self._on_event = on_event
        self.world = _CallerWorld(self.mapping)
        settings = Settings(max_horizon=max_horizon, max_actions=max_actions, think=False,
                            budget=time_limit)
        self.controller = OnlineController(self.mapping.facts, self.world, settings,
                                           self._event)
        self.final: dict | None = None
        self.pending: list[str] = []  # fluents (hapx terms) still to observe
        self._observed: list[str] = []
        self._error: BaseException | None = None
        self._thread: threading.Thread | None = None

    def _event(self, event: dict) -> None:
        self.events.append(event)
        if self._on_event is not None:
            self._on_event(event)

    def _run(self) -> None:
        try:
            self.world.to_caller.put(("end", self.controller.run()))
        except BaseException as exc:  # handed to the caller's thread
            self.world.to_caller.put(("error", exc))

    def next_action(self) -> ActionInstance | None:
        """The next action to execute, or None when the run is over."""
        if self.pending:
            raise UPUsageError(f"hapx: observe {', '.join(self.pending)} first")
        if self.final is not None:
            return None
        if self._thread is None:
            self._thread = threading.Thread(target=self._run, daemon=True, name="hapx-online")
            self._thread.start()
        got = self.world.to_caller.get()
        if got[0] == "error":
            self.final = {"event": "failed", "reason": repr(got[1])}
            raise got[1]
        if got[0] == "end":
            self.final = got[1]
            self._thread.join()
            return None
        _, _step, action, kps = got
        self.pending = list(kps)
        self._observed = []
        return self.mapping.action_instance(action)

    def observe(self, observation: Any, value: bool | None = None) -> None:
        """What the last sensing action sensed: a fluent expression (true), its ``Not``
        (false), a fluent expression and ``value``, a dict {fluent expression: value},
        a bool (the value of the one fluent it senses), or a hapx literal
        (``"open(d1)"``, ``"neg(open(d1))"``)."""
        if not self.pending:
            raise UPUsageError("hapx: nothing to observe (the last action senses nothing)")
        lits: list[str] = []
        if isinstance(observation, bool):
            if len(self.pending) != 1:
                raise UPUsageError(f"hapx: which fluent? {', '.join(self.pending)}")
            f = self.pending[0]
            lits.append(f if observation else f"neg({f})")
        elif isinstance(observation, str):
            lits.append(observation)
        elif isinstance(observation, Mapping):
            for fexp, v in observation.items():
                v = v.bool_constant_value() if isinstance(v, FNode) else bool(v)
                lits.append(self.mapping.hapx_literal(fexp, v))
        else:
            lits.append(self.mapping.hapx_literal(observation,
                                                  True if value is None else bool(value)))
        for lit in lits:
            f = fluent_of(lit)
            if f not in self.pending:
                raise UPUsageError(f"hapx: {f} is not sensed now (expected "
                                   f"{', '.join(self.pending)})")
            self.pending.remove(f)
            self._observed.append(lit)
        if not self.pending:
            self.world.from_caller.put(list(self._observed))

    @property
    def done(self) -> bool:
        return self.final is not None

    @property
    def goal_reached(self) -> bool:
        return self.final is not None and self.final.get("event") == "goal"

    @property
    def failure(self) -> str | None:
        if self.final is None or self.final.get("event") == "goal":
            return None
        return str(self.final.get("reason"))

    def close(self) -> None:
        """End a run that is not over (the controller fails: "the controller was closed")."""
        self.world.closed = True
        self.world.from_caller.put(None)
        if self._thread is not None and self.final is None:
            while True:
                got = self.world.to_caller.get()
                if got[0] in ("end", "error"):
                    self.final = got[1] if got[0] == "end" else {"event": "failed",
                                                                   "reason": repr(got[1])}
                    break
            self._thread.join()

    def __enter__(self) -> HapxController:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
