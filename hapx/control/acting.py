"""Planning while acting: the world acts in a worker thread, the solver meanwhile.

The seed's controller goes on extending the planning horizon while the robot
executes ("while these first actions were executed, the solver already incremented
the planning horizon up to 10"), and a new sensing result interrupts that extension
("it interrupts horizon extension to 14").  ``Acting`` is one step of the world in a
worker thread: ``execute(step, actions)``, then ``monitor(step + 1)``, the two calls
the controller makes anyway, in the same order.  While it runs the controller's
main thread searches (clingo's asynchronous solve, waited on in slices of 10 ms,
``hapx.solver.solve.Solver.solve``); when the world answers, ``done`` is set and the
search is cancelled.  Only the worker calls the world, only the main thread calls
clingo.

Who thinks (``Settings.think``): True, False, or None (the default) = whenever the
world takes time (``takes_time``): a simulated world with ``act_seconds`` > 0, or a
world process that has reported a ``took`` of more than 0 seconds.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable

from hapx.worlds.world import Outcome, World


def takes_time(world: World) -> bool:
    """Whether the world's steps take (real) time, so that planning ahead pays."""
    return bool(getattr(world, "takes_time", False))


def thinks(setting: bool | None, world: World) -> bool:
    """Settings.think resolved: None = when the world takes time."""
    return takes_time(world) if setting is None else setting


class Acting:
    """One step of the world in a worker thread: ``execute(step, actions)`` and then,
    with ``monitor``, ``monitor(step + 1)``.  ``on_answer(outcome, reports)`` runs in
    the worker as soon as both are in (the path controller cancels a plan made for
    another outcome there); ``result()`` waits for them in the main thread and raises
    what the world raised (a WorldError)."""

    def __init__(
        self,
        world: World,
        step: int,
        actions: list[str],
        monitor: bool = False,
        on_answer: Callable[[Outcome, list[str] | None], None] | None = None,
    ) -> None:
        self.done = threading.Event()
        self._answer: tuple[Outcome, list[str] | None] | None = None
        self._error: BaseException | None = None
        self.began = time.perf_counter()
        self.answered: float | None = None  # time.perf_counter() of the answer

        def work() -> None:
            try:
                outcome = world.execute(step, actions)
                reports = world.monitor(step + 1) if monitor else None
                self._answer = (outcome, reports)
                self.answered = time.perf_counter()
                if on_answer is not None:
                    on_answer(outcome, reports)
            except BaseException as err:  # noqa: BLE001 - re-raised in the main thread
                self._error = err
            finally:
                self.done.set()

        self.thread = threading.Thread(target=work, daemon=True, name=f"world-step-{step}")
        self.thread.start()

    def result(self) -> tuple[Outcome, list[str] | None]:
        """The world's answer: the outcome and the monitoring reports of step + 1
        (None without ``monitor``).  Waits in slices, so that Ctrl-C still works."""
        while not self.done.wait(0.1):
            pass
        if self._error is not None:
            raise self._error
        assert self._answer is not None
        return self._answer
