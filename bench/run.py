#!/usr/bin/env python3
"""The hapx benchmark (``make bench``): writes bench/RESULTS.md and the plots next to it.

Sections (``--only`` picks some, ``--quick`` runs a small subset as a smoke test):

* ``offline``:  every instance of the contingent benchmarks, strong plan by iterative
  deepening (``api.plan_problem``, 60 s), ground size and peak memory;
* ``online``:   the same instances, weak planning and re-planning by the controller
  against 3 sampled true initial states;
* ``families``: wheelchair flats and doors grids of growing size (bench/families.py),
  and the horizon at a fixed size;
* ``case``:     the baall case study, incremental controller against ``from_scratch``;
* ``time``:     the timed case study (baall_timed), with and without encodings/time.lp;
* ``configs``:  clingo's configurations and parallel mode on the case study's re-plan;
* ``expand``:   strong plans by expansion (hapx.planning.expand) and their one-shot check;
* ``ground``:   where a first path plan's time goes: the multi-shot slices of
  rolling.lp against one-shot grounding of the same encodings (CPU time);
* ``sweep``:    ``hapx sweep`` (hapx.sweep, on Ray) over 100 hidden states of doors5.
* ``clg``:      every CLG family (bench/families.py) at growing sizes, online against
  3 or more of its hidden states with hapx's defaults, in a sweep (hapx.sweep), beside
  K-replanner (sections_clg.py).

Every measurement but the sweeps' (sections sweep and clg) runs in a child process (a
job of bench/jobs.py; ``run.py --one JSON`` runs one here, one JSON object a line on
stdout) with a hard time limit, so that peak memory is per instance and a crash or a
runaway grounding costs one row, not the run; the sweeps' states run in Ray's worker
processes, which hapx.sweep restarts when one dies or hangs.
A partial run (``--quick``/``--only``) writes RESULTS-partial.md instead, so it never
overwrites the full results.

The modules: instances.py (paths, limits, the instances, sampled states), jobs.py (the
measurements in the child), pool.py (the child processes), tables.py (tables and
plots), sections_*.py (one function per section, ``section_NAME(args) -> str``, the
section's markdown); this file runs the chosen sections and writes the results.  A new
section is a function in a sections module and an entry in ``SECTIONS``.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

import sections_case
import sections_clg
import sections_contingent
import sections_families
import sections_paths
import sections_sweep
from instances import BENCH, ROOT
from tables import table

if TYPE_CHECKING:
    import argparse

#: The sections in the order of RESULTS.md: name (``--only NAME``) and function.
SECTIONS: dict[str, Callable[[argparse.Namespace], str]] = {
    "paths": sections_paths.section_paths,
    "offline": sections_contingent.section_offline,
    "online": sections_contingent.section_online,
    "families": sections_families.section_families,
    "case": sections_case.section_case,
    "time": sections_case.section_time,
    "configs": sections_case.section_configs,
    "expand": sections_contingent.section_expand,
    "ground": sections_paths.section_ground,
    "sweep": sections_sweep.section_sweep,
    "clg": sections_clg.section_clg,
}


def load_average() -> str:
    return " / ".join(f"{x:.2f}" for x in os.getloadavg())


def machine() -> str:
    import platform
    import subprocess
    def sh(*cmd: str) -> str:
        try:
            return subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT).stdout.strip()
        except OSError:
            return "?"

    import clingo

    cpu = next(
        (
            ln.split(":", 1)[1].strip()
            for ln in Path("/proc/cpuinfo").read_text().splitlines()
            if ln.startswith("model name")
        ),
        platform.processor(),
    )
    return "\n".join(
        [
            f"- date: {time.strftime('%Y-%m-%d %H:%M:%S %Z')}",
            f"- commit: `{sh('git', 'rev-parse', '--short', 'HEAD')}`",
            f"- `uname -a`: `{sh('uname', '-a')}`",
            f"- CPU: {cpu}, {os.cpu_count()} cores",
            f"- Python {platform.python_version()}, clingo {clingo.__version__}",
            f"- load average at the start (1/5/15 min): {load_average()}",
        ]
    )


def main(argv: list[str] | None = None) -> int:
    import argparse
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--quick", action="store_true", help="a small subset (smoke test)")
    p.add_argument("--only", action="append", choices=tuple(SECTIONS), help="run only this section")
    p.add_argument("--jobs", type=int, default=2, help="child processes at a time (sections 1-2)")
    p.add_argument("--one", metavar="JSON", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.one:
        from jobs import child_main

        return child_main(args.one)
    chosen = [s for s in SECTIONS if s in (args.only or SECTIONS)]
    partial = args.quick or len(chosen) < len(SECTIONS)
    suffix = "-partial" if partial else ""
    args.suffix = suffix  # the plots' file names (section families)
    header = f"# hapx benchmark results{' (partial run)' if partial else ''}\n\n{machine()}"
    parts, spent = [header], []
    for name in chosen:
        start = time.perf_counter()
        text = SECTIONS[name](args)
        spent.append((name, time.perf_counter() - start))
        print(text + "\n", flush=True)
        parts.append(text)
    total = sum(s for _, s in spent)
    timing = table(["section", "wall time (s)"], [*spent, ("total", total)])
    parts.append(
        f"## Where the time went\n\n{args.jobs} child process(es) at a time in sections 1-2, "
        f"sections 3-5 alone; load average at the end: {load_average()}.\n\n{timing}"
    )
    print(timing)
    out = BENCH / f"RESULTS{suffix}.md"
    out.write_text("\n\n".join(parts) + "\n", encoding="utf-8")
    print(f"\nwrote {out.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
