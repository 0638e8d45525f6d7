"""Section 8 of bench/RESULTS.md: ``hapx sweep`` over many hidden states of one
instance (hapx.sweep, SPEC §6).

doors5 against 100 hidden states (bench/families.py's ``clg_doors_hidden(5)``: its 25
door combinations, four times round), each state a run of the online controller
with ``hapx online``'s defaults and the benchmark's budget, on a local Ray with one
worker per core.  The sweep runs in this process through ``hapx.sweep.sweep``, the
function behind the command: its workers are Ray's processes, each kept for many
states, so peak RSS is a worker's, not a state's.  ``python bench/run.py --only sweep``
runs this section alone (RESULTS-partial.md).  Sections 0b and 1b keep their child
processes (bench/pool.py): their rows carry a run's latencies (first plan, re-plans,
grounding), which a sweep's record does not.
"""

from __future__ import annotations

import sys
import time
from typing import TYPE_CHECKING

import families
from instances import CONTINGENT, GENERATED, TIME_LIMIT
from sections_paths import KREPLANNER
from tables import table

if TYPE_CHECKING:
    import argparse

SWEEP_INSTANCE = "doors5"
SWEEP_STATES = 100
QUICK_STATES = 10


def section_sweep(args: argparse.Namespace) -> str:
    from hapx.api import translate
    from hapx.control.settings import Settings
    from hapx.sweep import hidden_worlds, sweep

    count = QUICK_STATES if args.quick else SWEEP_STATES
    d = CONTINGENT / SWEEP_INSTANCE
    domain, problem = str(d / "domain.pddl"), str(d / "problem.pddl")
    GENERATED.mkdir(parents=True, exist_ok=True)
    hidden = GENERATED / f"{SWEEP_INSTANCE}_hidden{count}.pddl"
    doors = families.clg_doors_hidden(5)
    every = list(doors.all())  # the door combinations in turn, again and again
    hidden.write_text(doors.text([every[i % len(every)] for i in range(count)]),
                      encoding="utf-8")
    results = GENERATED / f"sweep-{SWEEP_INSTANCE}.jsonl"
    results.unlink(missing_ok=True)  # this run's records only
    began = time.perf_counter()
    facts = translate(domain, problem)
    worlds = hidden_worlds(domain, problem, str(hidden), (1, count))
    summary = sweep(facts, worlds, Settings(grow_horizon=True, budget=TIME_LIMIT),
                    output=str(results), progress=sys.stderr)
    wall = time.perf_counter() - began
    s, counts = summary.to_json(), summary.counts()
    steps = [r["steps"] for r in summary.records if r.get("steps") is not None]
    peaks = [r["peak_mb"] for r in summary.records if r.get("peak_mb") is not None]
    header = ["instance", "states", "goal", "failed", "timeout", "crashed", "median (s)",
              "mean (s)", "max (s)", "K-replanner median (s)", "steps (median)",
              "sweep wall time (s)", "worker peak RSS (MB)"]
    def two(x: float | None) -> str | None:
        return None if x is None else f"{x:.2f}"

    row = [SWEEP_INSTANCE, s["states"], s["goal"], counts["failed"], counts["timeout"],
           counts["crashed"], two(s["median_s"]), two(s["mean_s"]), two(s["max_s"]),
           two(KREPLANNER.get(SWEEP_INSTANCE)),
           sorted(steps)[len(steps) // 2] if steps else None, wall, max(peaks, default=None)]
    return (
        "## 8. Sweeps: many hidden states of one instance (hapx.sweep)\n\n"
        f"`hapx.sweep.sweep` (what `hapx sweep {SWEEP_INSTANCE}/{{domain,problem}}.pddl "
        f"--world HIDDEN.pddl --states 1-{count} --budget {TIME_LIMIT:.0f}` runs): "
        f"{SWEEP_INSTANCE} against {count} hidden states, bench/families.py's "
        "`clg_doors_hidden(5)` (the 25 door combinations in turn), `hapx online`'s "
        f"defaults, a budget of {TIME_LIMIT:.0f} s a state, on a local Ray with one worker "
        "per core, each worker kept for many states. *median*, *mean*, *max*: the wall "
        "time of a state's run in its worker; *sweep wall time*: the whole sweep, the "
        "translation, Ray's start and stop and the workers' start included; *worker peak "
        "RSS*: the largest of the workers' peaks. K-replanner's median per hidden state "
        "is section 0b's reference.\n\n" + table(header, [row])
    )
