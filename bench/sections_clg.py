"""Section 8 of bench/RESULTS.md: every CLG family at growing sizes, online against
hidden states in a sweep (issue 33 item 3).

Per family the sizes of bench/families.py's generators in increasing order; at each size
the states of the generated hidden.pddl (a seeded sample) run through ``hapx sweep``'s
function (hapx.sweep.sweep, in this process) on a local Ray that the section starts
once, so that its worker stays warm from one state to the next: a state's seconds are
its run in the worker, as ``hapx sweep`` records them, without a process start.  One
worker (``WORKERS``), so that states run one at a time as K-replanner's column was
measured, and a state is handed to the sweep on its own (the same results file each
time: a sweep over many states, cut where the section stops) so that a size stops at
its first state that misses the goal.  Each state has hapx online's defaults and a
budget of ``STATE_CAP`` seconds; a size runs ``STATES`` states, and up to
``CHEAP_STATES`` while they stay cheap (``CHEAP`` seconds in all).  A family stops at
its first size where a state misses the goal, or once it has spent ``FAMILY_BUDGET``
seconds, so that the section ends.

    .venv/bin/python bench/run.py --only clg
    .venv/bin/python bench/sections_clg.py doors unix   # some families, tables on stdout
"""

from __future__ import annotations

import statistics
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any

import families
from instances import GENERATED
from tables import fmt, table

if TYPE_CHECKING:
    import argparse

STATES = 3  # hidden states per size
CHEAP_STATES = 10  # ... and up to this many while they stay cheap
CHEAP = 5.0  # seconds a size's states may take in all and still be cheap
STATE_CAP = 40.0  # seconds per state (the sweep's per-state budget)
FAMILY_BUDGET = 80.0  # seconds a family may spend before no larger size is started
WORKERS = 1  # Ray workers of the sweep: one state at a time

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

#: K-replanner's plan length (actions executed) where issue 33 gives it.
KREPLANNER_STEPS: dict[str, dict[str, int]] = {"doors": {"9": 102}, "ebtcs": {"30": 30}}

Size = tuple[int, ...]

#: family -> (generator, sizes in increasing order)
FAMILIES: dict[str, tuple[Callable[..., dict[str, str]], list[Size]]] = {
    "doors": (families.clg_doors, [(n,) for n in (5, 7, 9, 11, 13, 15)]),
    "wumpus": (families.clg_wumpus, [(n,) for n in (4, 5, 6, 7, 8, 10)]),
    "medpks": (families.clg_medpks, [(n,) for n in (10, 30, 50, 70, 100)]),
    "localize": (families.clg_localize, [(n,) for n in (3, 5, 7, 9, 11, 13, 15, 17)]),
    "colorballs": (families.clg_colorballs, [(2, 1), (2, 2), (3, 2), (4, 2), (5, 2), (7, 2)]),
    "unix": (families.clg_unix, [(n,) for n in (1, 2, 3, 4)]),
    "ebtcs": (families.clg_ebtcs, [(n,) for n in (10, 20, 30, 50, 70, 100)]),
    "clog": (families.clg_clog, [(n,) for n in (3, 4, 5, 6, 8)]),
    "elog": (families.clg_elog, [(n,) for n in (3, 4, 5, 6, 8)]),
}


@contextmanager
def local_ray() -> Iterator[None]:
    """A local Ray for the section's sweeps: started once, so that hapx.sweep keeps
    its workers from one sweep to the next (a sweep stops only a Ray it started)."""
    import ray

    from hapx.sweep import start_ray

    started = start_ray()
    try:
        yield
    finally:
        if started:
            ray.shutdown()


class SizeRun:
    """The states of one instance (``paths``), handed to the sweep one at a time; the
    records go to ``results`` (a sweep's JSON lines file)."""

    def __init__(self, paths: dict[str, str], results: str) -> None:
        from hapx.api import translate
        from hapx.sweep import hidden_worlds
        from translator import hidden_count

        self.facts = translate(paths["domain"], paths["problem"])  # online's reading
        self.worlds = hidden_worlds(paths["domain"], paths["problem"], paths["hidden"],
                                    (1, hidden_count(paths["hidden"])))
        self.results = results

    def run(self, state: int, cap: float) -> dict[str, Any]:
        """State ``state`` (1-based) with hapx online's defaults and a budget of ``cap``."""
        from hapx.control.settings import Settings
        from hapx.sweep import sweep

        settings = Settings(grow_horizon=True, budget=cap)  # online without --max-horizon
        summary = sweep(self.facts, [self.worlds[state - 1]], settings, output=self.results,
                        workers=WORKERS)
        return summary.records[0]


def size_name(size: Size) -> str:
    return "-".join(map(str, size))


def run_family(name: str, quick: bool = False) -> list[dict]:
    """The rows of a family: per size tried, its states' sweep records."""
    make, sizes = FAMILIES[name]
    rows, spent = [], 0.0
    for size in sizes[:2] if quick else sizes:
        if spent > FAMILY_BUDGET:
            break
        out = GENERATED / f"clg-{name}-{size_name(size)}"
        results = GENERATED / f"sweep-clg-{name}-{size_name(size)}.jsonl"
        results.unlink(missing_ok=True)  # this run's records only
        size_run = SizeRun(make(*size, out), str(results))
        records: list[dict] = []
        while len(records) < min(CHEAP_STATES, len(size_run.worlds)):
            if len(records) >= STATES and sum(r["seconds"] for r in records) > CHEAP:
                break
            r = size_run.run(len(records) + 1, STATE_CAP)
            spent += r["seconds"]
            records.append(r)
            print(f"clg: {name} {size_name(size)} state {r['state']}: {r['result']} "
                  f"{r['seconds']:.2f} s", file=sys.stderr, flush=True)
            if r["result"] != "goal":  # the size already misses the goal in a state
                break
        rows.append({"size": size_name(size), "results": records})
        if not all(r["result"] == "goal" for r in records):
            break
    return rows


def _median(values: list) -> float | None:
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def _range(values: list) -> str | None:
    """min-max of the values (one value: itself)."""
    values = [v for v in values if v is not None]
    if not values:
        return None
    lo, hi = min(values), max(values)
    return f"{lo}" if lo == hi else f"{lo}-{hi}"


def family_table(name: str, rows: list[dict]) -> tuple[str, list[object]]:
    """The family's markdown table and its summary row (the largest size with the goal
    in every state tried, its medians, K-replanner's seconds and plan length there)."""
    kr, kr_len = KREPLANNER.get(name, {}), KREPLANNER_STEPS.get(name, {})
    lines, best = [], None
    for row in rows:
        res = row["results"]
        goals = [r for r in res if r["result"] == "goal"]
        reached = len(goals)
        if reached == len(res) >= STATES:
            best = row
        why = "; ".join(dict.fromkeys(f"{r['result']}: {r.get('reason', '')}"
                                      for r in res if r["result"] != "goal"))
        lines.append([row["size"], f"{reached}/{len(res)}", _median([r["seconds"] for r in res]),
                      _median([r.get("cpu_s") for r in res]),
                      _median([r.get("actions") for r in goals]),
                      _median([r.get("steps") for r in goals]),
                      _median([r.get("plans") for r in goals]),
                      kr.get(row["size"]), kr_len.get(row["size"]), why or None])
    head = ["size", "goal", "median s / state", "median CPU s / state", "median actions",
            "median steps",
            "median plans", "K-replanner s / state", "K-replanner actions", "why not"]
    summary: list[object] = [name, None, None, None, None, None, None, None, None]
    if best is not None:
        res = best["results"]
        summary = [name, best["size"], _median([r["seconds"] for r in res]),
                   _median([r.get("cpu_s") for r in res]),
                   _median([r["actions"] for r in res]), _range([r["actions"] for r in res]),
                   _median([r["steps"] for r in res]), kr.get(best["size"]),
                   kr_len.get(best["size"])]
    return table(head, lines), summary


def _two(x: float | None) -> str | None:
    """Seconds with two decimals (K-replanner's column has them)."""
    return None if x is None else f"{x:.2f}"


def kreplanner_table(families_rows: list[tuple[str, list[dict]]]) -> str:
    """A row per instance of K-replanner's column that the section ran: its seconds and
    plan length beside hapx's, and whether hapx is slower or its plan longer."""
    lines = []
    for name, rows in families_rows:
        by_size = {row["size"]: row["results"] for row in rows}
        for size, kr_s in KREPLANNER.get(name, {}).items():
            res = by_size.get(size)
            kr_len = KREPLANNER_STEPS.get(name, {}).get(size)
            if res is None:
                lines.append([f"{name} {size}", _two(kr_s), None, None, kr_len, None, "not run"])
                continue
            goals = [r for r in res if r["result"] == "goal"]
            s, cpu = _median([r["seconds"] for r in res]), _median([r.get("cpu_s") for r in res])
            acts = _median([r.get("actions") for r in goals])
            notes = []
            if len(goals) < len(res):
                notes.append(f"goal in {len(goals)}/{len(res)}")
            if s is not None and s > kr_s:
                notes.append(f"slower ({s / kr_s:.1f}x)")
            if kr_len is not None and acts is not None and acts > kr_len:
                notes.append("plan longer")
            lines.append([f"{name} {size}", _two(kr_s), _two(s), _two(cpu), kr_len, acts,
                          "; ".join(notes) or "as fast or faster"])
    head = ["instance", "K-replanner s / state", "hapx median s / state",
            "hapx median CPU s / state", "K-replanner actions", "hapx median actions",
            "hapx against K-replanner"]
    return table(head, lines)


def run_families(names: list[str], quick: bool = False) -> Iterator[tuple[str, list[dict]]]:
    """Each family's rows, on one local Ray for them all."""
    with local_ray():
        for name in names:
            yield name, run_family(name, quick)


def section_clg(args: argparse.Namespace) -> str:
    parts, summaries, ran = [], [], []
    for name, rows in run_families(list(FAMILIES), args.quick):
        text, summary = family_table(name, rows)
        parts.append(f"#### {name}\n\n{text}")
        summaries.append(summary)
        ran.append((name, rows))
    head = ["family", "largest size, goal in every state", "median s / state",
            "median CPU s / state", "median actions", "actions (min-max)", "median steps",
            "K-replanner s / state (that size)", "K-replanner actions (that size)"]
    return (
        "## 8. CLG families at growing sizes, online against hidden states in a sweep\n\n"
        "bench/families.py's generators at increasing sizes; per size the states of the "
        "generated hidden.pddl (a seeded sample of the family's hidden states) through "
        "`hapx.sweep.sweep` (what `hapx sweep D P --world hidden.pddl --workers "
        f"{WORKERS} --budget {STATE_CAP:.0f}` runs) in this process, on a local Ray "
        "started once for the section, so that the worker stays warm from state to state "
        "and from size to size; one worker, so one state at a time. A size runs "
        f"{STATES} states, and more (up to {CHEAP_STATES}) while they have taken under "
        f"{CHEAP:.0f} s in all; it stops at its first state that misses the goal, and a "
        "family stops at its first such size or once its states have taken "
        f"{FAMILY_BUDGET:.0f} s. *s / state*: the record's `seconds`, the run of the "
        "state in its worker (no process start, no translation); *CPU s*: the record's "
        "`cpu_s`, the CPU time of the worker's process meanwhile, which the host's other "
        "load does not inflate; *actions*: actions "
        "executed; *steps*: the step at which the goal is known (several actions may "
        "share a step); *plans*: plans adopted. K-replanner's columns are issue 33's "
        "(median of 3 states, process start included) where that size is in its table; "
        "clog at 3 cities is CLG's clog5; sizes: doors/wumpus/localize N (grid), medpks "
        "N (illnesses), colorballs N-M (grid, balls), unix N (tree depth N+1), ebtcs N "
        "(packages), clog/elog N (cities).\n\n"
        + table(head, summaries) + "\n\nAgainst K-replanner, at the sizes of its column:"
        "\n\n" + kreplanner_table(ran) + "\n\n" + "\n\n".join(parts)
    )


def main(argv: list[str]) -> int:
    for name, rows in run_families(argv or list(FAMILIES)):
        text, summary = family_table(name, rows)
        print(f"### {name}\n\n{text}\n\nsummary: {' | '.join(fmt(v) for v in summary)}\n",
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
