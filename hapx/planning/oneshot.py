"""Offline planning: conditional plans of the encodings, one-shot or by deepening.

Two ways to solve, giving the same plans:

* ``solve_models(facts, horizon)``: the encodings one-shot at a fixed horizon,
  exactly what ``clingo encodings/hapx_base.lp FACTS -c horizon=N`` does;
* ``plan(facts, max_horizon=N)``: one multi-shot solver (``hapx.solver.multishot``)
  that grounds one time slice per step and searches horizons 0, 1, 2, ...
  (iterative deepening), as the seed's online planner does.

A plan is returned as the dictionary of SPEC §3 (``plan --json``).
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Sequence

from hapx.model.plan import no_plan, plan_from_atoms
from hapx.planning.deepen import deepen
from hapx.solver.encodings import encoding_files
from hapx.solver.multishot import Planner, SolveResult, solve_raw
from hapx.solver.solve import Consts


def solve_models(
    facts: str,
    horizon: int,
    limit: int = 0,
    encodings: Sequence[str] | None = None,
    consts: Consts | None = None,
    options: Sequence[str] = (),
) -> list[dict]:
    """Every answer set (up to ``limit``; 0 = all) of the one-shot program, as plans."""
    found = solve_raw(facts, horizon, encodings or encoding_files(), consts, options, limit)
    return [plan_from_atoms(atoms, horizon) for atoms, _ in found]


def plan(
    facts: str,
    horizon: int | None = None,
    max_horizon: int = 12,
    min_horizon: int = 0,
    encodings: Sequence[str] | None = None,
    consts: Consts | None = None,
    options: Sequence[str] = (),
    time_limit: float | None = None,
    progress: Callable[[str], None] | None = None,
) -> dict:
    """Iterative deepening: the plan of the shortest horizon (or of ``horizon``)."""
    start = time.perf_counter()
    planner = Planner(facts, encodings, consts, options)
    horizons = [horizon] if horizon is not None else range(min_horizon, max_horizon + 1)

    def told(h: int, res: SolveResult, _seconds: float) -> None:
        if progress:
            progress(f"horizon {h}: {res.status} ({time.perf_counter() - start:.2f} s)")

    left = None if time_limit is None else time_limit - (time.perf_counter() - start)
    found = deepen(horizons, lambda h, remaining: planner.solve(h, timeout=remaining),
                   lambda res: res.status, left, told)
    if found.status == "plan" and found.result is not None:
        return found.result.plan
    return no_plan("timeout" if found.status == "timeout" else "no-plan", found.horizon)


def stderr_progress(message: str) -> None:
    print(f"hapx: {message}", file=sys.stderr, flush=True)
