"""Section 8 of bench/RESULTS.md: every CLG family at growing sizes, online against
hidden states (issue 33 item 3).

Per family the sizes of bench/families.py's generators in increasing order; at each size
``hapx online D P --world hidden.pddl --state N --json`` with hapx's default options for
the first ``STATES`` states of the generated hidden.pddl (a seeded sample), one process
per state and one state at a time, each capped at ``STATE_CAP`` seconds.  A family stops
at its first size where a state misses the goal, or once it has spent ``FAMILY_BUDGET``
seconds, so that the section ends.  ``run_state`` is the one place that runs a state:
``hapx sweep`` can replace it.

    .venv/bin/python bench/run.py --only clg
    .venv/bin/python bench/sections_clg.py doors unix   # some families, tables on stdout
"""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from typing import TYPE_CHECKING

import families
from instances import GENERATED, ROOT
from tables import fmt, table

if TYPE_CHECKING:
    import argparse

STATES = 3  # hidden states per size
STATE_CAP = 60.0  # seconds per state (hapx's --budget, and the process is killed after)
FAMILY_BUDGET = 100.0  # seconds a family may spend before no larger size is started
RUN = ROOT / "tools" / "run.py"  # the hapx command of this checkout

#: K-replanner's median wall seconds per hidden state (issue 33), by family and size;
#: clog's 3 cities are CLG's clog5 (families.clg_clog).
KREPLANNER: dict[str, dict[str, float]] = {
    "doors": {"5": 0.25, "7": 1.07, "9": 4.8, "11": 4.5, "15": 34},
    "wumpus": {"5": 0.14, "7": 0.91, "10": 0.39},
    "colorballs": {"2-2": 0.07},
    "unix": {"1": 0.14, "2": 0.26, "3": 0.92},
    "ebtcs": {"10": 0.33, "30": 2.1},
    "clog": {"3": 0.27},
}

Size = tuple[int, ...]

#: family -> (generator, sizes in increasing order)
FAMILIES: dict[str, tuple[Callable[..., dict[str, str]], list[Size]]] = {
    "doors": (families.clg_doors, [(n,) for n in (5, 7, 9, 11, 13, 15)]),
    "wumpus": (families.clg_wumpus, [(n,) for n in (4, 5, 6, 7, 8, 10)]),
    "medpks": (families.clg_medpks, [(n,) for n in (10, 30, 50, 70, 100)]),
    "localize": (families.clg_localize, [(n,) for n in (3, 5, 7, 9, 11)]),
    "colorballs": (families.clg_colorballs, [(2, 1), (2, 2), (3, 2), (4, 2), (5, 2), (7, 2)]),
    "unix": (families.clg_unix, [(n,) for n in (1, 2, 3, 4)]),
    "ebtcs": (families.clg_ebtcs, [(n,) for n in (10, 20, 30, 50, 70, 100)]),
    "clog": (families.clg_clog, [(n,) for n in (3, 4, 5, 6, 8)]),
    "elog": (families.clg_elog, [(n,) for n in (3, 4, 5, 6, 8)]),
}


def run_state(paths: dict[str, str], state: int, cap: float) -> dict:
    """One hidden state online with the default options, in a fresh process (its start
    included in ``seconds``): goal reached or not, why not, actions executed, the step
    the goal was reached at."""
    cmd = [sys.executable, str(RUN), "online", paths["domain"], paths["problem"],
           "--world", paths["hidden"], "--state", str(state), "--json", "--budget", str(cap)]
    start = time.perf_counter()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=cap + 30)
    except subprocess.TimeoutExpired:
        return {"goal": False, "seconds": time.perf_counter() - start,
                "reason": f"killed after {cap + 30:.0f} s"}
    seconds = time.perf_counter() - start
    events = [json.loads(line) for line in proc.stdout.splitlines() if line.startswith("{")]
    last = events[-1] if events else {}
    reason = last.get("reason") or (proc.stderr.strip().splitlines() or [""])[-1]
    return {"goal": last.get("event") == "goal", "seconds": seconds,
            "actions": sum(e.get("event") == "exec" for e in events),
            "steps": last.get("step") if last.get("event") == "goal" else None,
            "reason": "" if last.get("event") == "goal" else (reason or last.get("event"))}


def size_name(size: Size) -> str:
    return "-".join(map(str, size))


def run_family(name: str, quick: bool = False) -> list[dict]:
    """The rows of a family: per size tried, its states' results."""
    make, sizes = FAMILIES[name]
    rows, spent = [], 0.0
    for size in sizes[:2] if quick else sizes:
        if spent > FAMILY_BUDGET:
            break
        paths = make(*size, GENERATED / f"clg-{name}-{size_name(size)}")
        results = []
        for state in range(1, STATES + 1):
            r = run_state(paths, state, STATE_CAP)
            spent += r["seconds"]
            results.append(r)
            if not r["goal"]:  # the size already misses the goal in a state
                break
        rows.append({"size": size_name(size), "results": results})
        if not all(r["goal"] for r in results):
            break
    return rows


def _median(values: list) -> float | None:
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def family_table(name: str, rows: list[dict]) -> tuple[str, list[object]]:
    """The family's markdown table and its summary row (the largest size with the goal
    in every state tried, its medians, K-replanner's seconds at that size)."""
    kr = KREPLANNER.get(name, {})
    lines, best = [], None
    for row in rows:
        res = row["results"]
        reached = sum(r["goal"] for r in res)
        done = reached == len(res) == STATES
        if done:
            best = row
        why = "; ".join(dict.fromkeys(r["reason"] for r in res if not r["goal"]))
        lines.append([row["size"], f"{reached}/{len(res)}", _median([r["seconds"] for r in res]),
                      _median([r.get("actions") for r in res if r["goal"]]),
                      _median([r.get("steps") for r in res if r["goal"]]),
                      kr.get(row["size"]), why or None])
    head = ["size", "goal", "median s / state", "median actions", "median steps",
            "K-replanner s / state", "why not"]
    summary: list[object] = [name, None, None, None, None, None]
    if best is not None:
        res = best["results"]
        summary = [name, best["size"], _median([r["seconds"] for r in res]),
                   _median([r["actions"] for r in res]), _median([r["steps"] for r in res]),
                   kr.get(best["size"])]
    return table(head, lines), summary


def section_clg(args: argparse.Namespace) -> str:
    names = list(FAMILIES)
    parts, summaries = [], []
    for name in names:
        text, summary = family_table(name, run_family(name, args.quick))
        parts.append(f"### {name}\n\n{text}")
        summaries.append(summary)
    head = ["family", "largest size, goal in every state", "median s / state",
            "median actions", "median steps", "K-replanner s / state (that size)"]
    return (
        "## 8. CLG families at growing sizes, online against hidden states\n\n"
        "bench/families.py's generators at increasing sizes; per size `hapx online D P "
        f"--world hidden.pddl --state N --json --budget {STATE_CAP:.0f}` (otherwise hapx's "
        f"defaults) for the first {STATES} states of the generated hidden.pddl (a seeded "
        "sample of the family's hidden states), one process per state, one at a time; "
        "seconds are wall time with the process start. A family stops at its first size "
        "where a state misses the goal (its other states are not run) or after "
        f"{FAMILY_BUDGET:.0f} s. "
        "*actions* = actions executed, *steps* = the step at which the goal is known "
        "(several actions may share a step). K-replanner's column is issue 33's (median "
        "of 3 states, process start included) where that size is in its table; clog at 3 "
        "cities is CLG's clog5; sizes: doors/wumpus/localize N (grid), medpks N "
        "(illnesses), colorballs N-M (grid, balls), unix N (tree depth N+1), ebtcs N "
        "(packages), clog/elog N (cities).\n\n"
        + table(head, summaries) + "\n\n" + "\n\n".join(parts)
    )


def main(argv: list[str]) -> int:
    for name in argv or list(FAMILIES):
        text, summary = family_table(name, run_family(name))
        print(f"### {name}\n\n{text}\n\nsummary: {' | '.join(fmt(v) for v in summary)}\n",
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
