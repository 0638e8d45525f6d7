"""Tasks run here or in a pool of processes: the expansion's node plans and the pieces
of its tree check (hapx.planning.expand, hapx.planning.check).

A task is a module-level function and picklable arguments; its answer comes back as a
``Future`` either way, so the caller waits on futures alone and does not know where the
task ran.  The pool starts only at the first task submitted once ``workers`` is more
than one: a small problem never pays for it.

``Tasks`` is what the expansion and the check ask of a runner; another runner (Ray's
actors: hapx.raylayer.RayRunner, made by the interfaces) may stand in for the pool.
The first argument of every task is the problem's facts text, which such a runner may
send once and keep on its workers.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable
from concurrent.futures import Future, ProcessPoolExecutor
from typing import Protocol


def default_workers() -> int:
    """The processes of a pool when the caller names none: up to 2."""
    return min(2, os.cpu_count() or 1)


class Tasks(Protocol):
    """Runs ``fn(facts, *args)`` somewhere; the answer (or the exception) comes as a
    future.  ``close`` stops whatever it started."""

    def submit(self, fn: Callable, facts: str, *args: object) -> Future: ...

    def close(self) -> None: ...


class Runner:
    """Runs tasks here, or in a process pool once ``workers`` is more than one (the
    caller may raise it while tasks run)."""

    def __init__(self, workers: int) -> None:
        self.workers = workers
        self.pool: ProcessPoolExecutor | None = None

    def submit(self, fn: Callable, *args: object) -> Future:
        if self.pool is None and self.workers > 1:
            # fork: no re-import of the caller's main module, workers start at once (the
            # parent runs no solver while it forks: the tasks run in the workers)
            methods = multiprocessing.get_all_start_methods()
            ctx = multiprocessing.get_context("fork" if "fork" in methods else "spawn")
            self.pool = ProcessPoolExecutor(max_workers=self.workers, mp_context=ctx)
        if self.pool is not None:
            return self.pool.submit(fn, *args)
        done: Future = Future()
        done.set_result(fn(*args))
        return done

    def close(self) -> None:
        """Stop the pool's workers (a task still running is not waited for)."""
        if self.pool is not None:
            workers = list(getattr(self.pool, "_processes", {}).values())
            self.pool.shutdown(wait=False, cancel_futures=True)
            for proc in workers:  # the processes this runner started, by their handle
                if proc.is_alive():
                    proc.terminate()
            for proc in workers:
                proc.join(5)
