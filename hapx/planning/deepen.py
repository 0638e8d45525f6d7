"""Iterative deepening: the first horizon with a plan, as the seed's planner searches.

Every planner of hapx that searches horizons one by one (the one-shot planner of
``hapx.planning.oneshot``, the timed planner, the tree controller's solver) does it
through ``deepen``: solve at each horizon in turn until one has a plan or the time
runs out; the horizons without a plan are the proof that no shorter plan exists.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Generic, TypeVar

R = TypeVar("R")


@dataclass
class Deepened(Generic[R]):
    """How a search over horizons ended."""

    status: str  # "plan" | "no-plan" | "timeout"
    horizon: int | None  # the horizon of the plan or the time-out; the last one searched
    result: R | None = None  # the solve's result at that horizon
    before: bool = False  # the time ran out before the horizon was solved
    searched: int = 0  # how many horizons were solved


def deepen(
    horizons: Iterable[int],
    solve_at: Callable[[int, float | None], R],
    status_of: Callable[[R], str],
    time_limit: float | None = None,
    progress: Callable[[int, R, float], None] | None = None,
) -> Deepened[R]:
    """Solve at each of ``horizons`` in turn (``solve_at(horizon, seconds left)``) until
    ``status_of`` the result is not ``"no-plan"``.  ``time_limit``: seconds for the whole
    search (a time-out before a horizon is ``before``).  ``progress(horizon, result,
    seconds)`` after each solve."""
    start = time.perf_counter()
    last: int | None = None
    searched = 0
    for h in horizons:
        remaining = None
        if time_limit is not None:
            remaining = time_limit - (time.perf_counter() - start)
            if remaining <= 0:
                return Deepened("timeout", h, None, before=True, searched=searched)
        began = time.perf_counter()
        res = solve_at(h, remaining)
        searched += 1
        if progress:
            progress(h, res, time.perf_counter() - began)
        status = status_of(res)
        if status != "no-plan":
            return Deepened(status, h, res, searched=searched)
        last = h
    return Deepened("no-plan", last, None, searched=searched)
