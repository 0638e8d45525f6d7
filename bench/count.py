#!/usr/bin/env python3
"""Count the instructions of one path-controller run, as ``make bench`` runs it.

This VM's speed drifts by half within minutes, so a change to hapx is measured by
the instructions a run executes, which the drift does not touch.  This runs one child
of section 0 (``bench/run.py``'s ``path_online`` job: the case study, or one sampled
true state of a contingent instance) under ``valgrind --tool=callgrind`` and prints
the instructions counted:

    bench/count.py baall                     # the case study (domains/baall, world.lp)
    bench/count.py medpks010 --state 3       # the 3rd sampled state (section 0b's)
    bench/count.py wumpus05 --only clingo_control_ground   # the grounder's calls only
    bench/count.py wumpus05 --keep cg.out    # keep the profile (callgrind_annotate)

``--only FUNCTION`` counts only inside calls of that function (callgrind's
``--toggle-collect``; ``clingo_control_ground``, ``clingo_control_solve`` and
``clingo_control_add`` are the grounder, clasp's preparation and the parser).  The
search threads are counted with the rest.  Needs valgrind (Debian: ``apt-get install
valgrind``); a run takes 30-50 times as long as without it.  To compare two commits,
run this in a worktree of each (``git worktree add``), whose ``hapx`` a child imports
from its working directory.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent


def job(instance: str, state: int) -> dict:
    """Section 0's path_online job for the case study or a sampled state
    (bench/sections_paths.py's case_job and state_job, the same sampling)."""
    sys.path.insert(0, str(HERE))
    import instances
    import sections_paths

    from hapx import api

    if instance == "baall":
        return sections_paths.case_job()
    d = instances.CONTINGENT / instance
    if not d.is_dir():
        raise SystemExit(f"count.py: no instance {d}")
    states = instances.sample_states(api.translate(str(d / "domain.pddl"),
                                                   str(d / "problem.pddl")), state)
    if len(states) < state:
        raise SystemExit(f"count.py: {instance} has {len(states)} sampled states")
    return sections_paths.state_job(d, states[state - 1])


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("instance", help="baall, or an instance of the contingent benchmarks")
    p.add_argument("--state", type=int, default=1, help="the sampled state (from 1)")
    p.add_argument("--only", metavar="FUNCTION", help="count inside this function only")
    p.add_argument("--keep", metavar="FILE", help="keep callgrind's profile there")
    args = p.parse_args(argv)
    if shutil.which("valgrind") is None:
        print("count.py: valgrind not found (Debian: apt-get install valgrind)",
              file=sys.stderr)
        return 2
    spec = job(args.instance, args.state)
    import pool  # bench/pool.py: job() put bench/ on sys.path
    with tempfile.TemporaryDirectory() as tmp:
        out = args.keep or os.path.join(tmp, "callgrind.out")
        cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}"]
        if args.only:
            cmd.append(f"--toggle-collect={args.only}")
        cmd += pool.child_command(spec)  # the child as bench/run.py starts it
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=os.getcwd())
    counted = re.search(r"Collected\s*:\s*(\d+)", proc.stderr)
    result = {}
    for line in proc.stdout.splitlines():
        if line.startswith("{"):
            result.update(json.loads(line))
    if counted is None or proc.returncode != 0:
        print(proc.stderr[-2000:], file=sys.stderr)
        return 1
    print(f"{int(counted.group(1)):,} instructions"
          + (f" in {args.only}" if args.only else "")
          + f" ({args.instance}, state {args.state}: goal {result.get('goal')}, "
          f"{len(result.get('actions', []))} actions)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
