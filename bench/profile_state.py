"""Where one hidden state's online run spends its time: grounding and solving.

Runs the state as a sweep worker does (hapx.sweep.run_state, hapx online's defaults),
in this process, with hapx.solver.solve.Solver.ground and
hapx.solver.multishot.Planner.solve (and Planner's set-up) timed from outside, and
prints the record, the totals per kind and the longest calls.

    cd bench && PYTHONPATH=.. ../.venv/bin/python profile_state.py \
        generated/clg-unix-3 1 [--budget 60] [--past-window W]

The directory holds domain.pddl, problem.pddl and hidden.pddl (bench/families.py's
generators write them under bench/generated/ in section clg).
"""

from __future__ import annotations

import argparse
import collections
import json
import sys
import time
from collections.abc import Callable
from typing import Any


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("instance", help="a directory with domain, problem and hidden.pddl")
    p.add_argument("state", type=int, help="the hidden state (1-based)")
    p.add_argument("--budget", type=float, default=60.0)
    p.add_argument("--past-window", type=int, default=-1)
    args = p.parse_args(argv)

    import hapx.solver.multishot as multishot
    import hapx.solver.solve as solve
    from hapx.api import translate
    from hapx.control.settings import Settings
    from hapx.sweep import hidden_worlds, run_state

    total: dict[str, float] = collections.defaultdict(float)
    count: collections.Counter[str] = collections.Counter()
    calls: list[tuple[str, int, str]] = []

    def timed(cls: type, name: str, key: str) -> None:
        original: Callable[..., Any] = getattr(cls, name)

        def wrapper(self: object, *a: Any, **k: Any) -> Any:
            began = time.perf_counter()
            try:
                return original(self, *a, **k)
            finally:
                took = time.perf_counter() - began
                total[key] += took
                count[key] += 1
                calls.append((key, round(took * 1000), str(a[0])[:60] if a else ""))

        setattr(cls, name, wrapper)

    timed(solve.Solver, "ground", "ground")
    timed(multishot.Planner, "solve", "solve")
    timed(multishot.Planner, "__init__", "planner set-up")
    d = args.instance.rstrip("/")
    domain, problem, hidden = (f"{d}/{k}.pddl" for k in ("domain", "problem", "hidden"))
    facts = translate(domain, problem)
    world = hidden_worlds(domain, problem, hidden, (args.state, args.state))[0]
    settings = Settings(grow_horizon=True, budget=args.budget, past_window=args.past_window)
    print(json.dumps(run_state(facts, settings, world)))
    for key in total:
        print(f"{key}: {count[key]} calls, {total[key]:.2f} s")
    print("longest calls (kind, ms, first argument):")
    for call in sorted(calls, key=lambda c: -c[1])[:10]:
        print(f"  {call}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
