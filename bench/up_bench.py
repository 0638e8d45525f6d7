#!/usr/bin/env python3
"""hapx through Unified Planning (``make bench`` runs it after bench/run.py): the shared
contingent benchmarks that ``hapx plan`` solves, each planned by ``hapx plan`` and, read
by UP's PDDLReader, by ``OneshotPlanner(name="hapx")``; then UP's own colorballs-10-1
(unified_planning/test/contingent_pddl), with the default horizon bound and a larger one.

Prints a Markdown table: wall seconds of ``hapx plan D P --max-horizon 40`` (the command,
process start included) and of the UP run (a process that imports UP and hapx.up, reads
the files and solves: process start to the returned ContingentPlan), with the engine's
default ``max_actions`` 1 (one action a node) and with ``max_actions`` 0 (hapx plan's
default: no bound on the actions of a step, serialised into the ContingentPlan when that
is sound); each ContingentPlan, turned back into a SPEC §3 plan object, judged by the
possible-worlds reference (tests/reference.py, worlds from tests/up_cases.py).
*of it solve*: the ``solve`` call alone (UPFacts and hapx's planning); *UP import*:
process start to UP and hapx.up imported; *nodes*: the ContingentPlan's nodes;
*worlds*: the initial states the reference judges the plan in.

Every run is a child process (``up_bench.py --one JSON``) with a hard time limit;
the median of ``--runs`` runs (default 3) where every run solves.
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

BENCH = Path(__file__).resolve().parent
ROOT = BENCH.parent
if str(ROOT) not in sys.path:  # tests/up_cases.py and tests/reference.py
    sys.path.insert(0, str(ROOT))

#: the shared instances that ``hapx plan --max-horizon 40`` solves (doors15 and
#: wumpus10 time out, localize5 has no plan under SPEC §4)
INSTANCES = ("blocks2", "blocks3", "unix1", "medpks010", "doors5", "colorballs2-2",
             "wumpus05")
MAX_HORIZON = 40
TIME_LIMIT = 120.0  # seconds per run
UPS_OWN = "colorballs-10-1"  # UP's test/contingent_pddl/colorballs
UPS_OWN_HORIZON = 250  # above the depth of colorballs-10-1's deepest branch


def up_case(name: str) -> tuple[str, str]:
    import unified_planning

    d = Path(unified_planning.__file__).parent / "test" / "contingent_pddl" / name
    return str(d / "domain.pddl"), str(d / "problem.pddl")


# -- a run, in a child process ----------------------------------------------------------


def emit(**fields: object) -> None:
    print(json.dumps(fields), flush=True)


def job_up(name: str, max_actions: int, judge: bool, ups_own: bool = False,
           max_horizon: int = MAX_HORIZON) -> None:
    """Read the instance with UP's PDDLReader and solve it through OneshotPlanner; emit
    the time the plan was returned and hapx's last progress message, then the
    reference's verdict."""
    import io
    import warnings

    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import OneshotPlanner, get_environment

    import hapx.up  # noqa: F401 (registers the engine)
    from tests import up_cases

    imported = time.time()
    env = get_environment()
    env.credits_stream = None
    if ups_own:
        problem = PDDLReader().parse_problem(*up_case(name))
    else:
        domain, problem_text, _ = up_cases.pddl_text(name)
        if name in up_cases.SHARED_NAMES:
            env.error_used_name = False
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # "Name stain already defined"
            problem = PDDLReader().parse_problem_string(domain, problem_text)
    params = {"max_horizon": max_horizon, "max_actions": max_actions}
    progress = io.StringIO()
    read = time.time()
    with OneshotPlanner(name="hapx", params=params) as planner:
        try:
            result = planner.solve(problem, timeout=TIME_LIMIT, output_stream=progress)
        except Exception as exc:  # the engine's refusal, recorded as the row's status
            emit(done=time.time(), status=f"{type(exc).__name__}: {exc}")
            return
        internal, mapping = planner.last_plan, planner.last_facts
    done = time.time()
    emit(done=done, imported=imported, solve_s=done - read, status=result.status.name,
         horizon=internal.get("horizon"), actions=internal.get("actions"),
         leaves=len(internal.get("leaves", [])),
         progress=(progress.getvalue().strip().splitlines() or [""])[-1])
    if judge and result.plan is not None:
        from tests import reference

        judged = up_cases.judge_problem(mapping.facts)
        spec = up_cases.to_spec(result.plan, mapping)
        report = reference.check_plan(judged, spec)
        emit(worlds=len(judged.worlds()), nodes=len(spec["occurrences"]),
             sound="yes" if report.ok else f"NO: {report.violations[0].format()}")


def child_main(spec: str) -> int:
    job = json.loads(spec)
    try:
        {"up": job_up}[job.pop("job")](**job)
    except Exception as exc:  # recorded per run, the bench goes on
        emit(error=f"{type(exc).__name__}: {exc}")
    return 0


# -- the parent -----------------------------------------------------------------------


def run(cmd: list[str], timeout: float) -> tuple[float, dict]:
    """Run ``cmd``; its wall time and its JSON lines merged (the UP child's ``done``
    time stamp, taken when the plan is returned, ends its wall time)."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])]))
    start = time.time()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        return time.time() - start, {"killed": f"killed after {timeout:.0f} s"}
    wall = time.time() - start
    out: dict = {}
    for line in proc.stdout.splitlines():
        if line.startswith("{"):
            try:
                out.update(json.loads(line))
            except json.JSONDecodeError:
                pass
    if "done" in out:
        wall = out.pop("done") - start
    if "imported" in out:
        out["import_s"] = out.pop("imported") - start
    if proc.returncode not in (0, 1) and not out:
        tail = proc.stderr.strip().splitlines()[-1:] or [""]
        out["error"] = f"exit {proc.returncode}: {tail[0]}"
    return wall, out


def hapx_plan(name: str) -> tuple[float, dict]:
    from tests import up_cases

    d, p = up_cases.bench(name)
    cmd = [sys.executable, str(ROOT / "tools" / "run.py"), "plan", d, p,
           "--max-horizon", str(MAX_HORIZON), "--json", "-q"]
    wall, out = run(cmd, TIME_LIMIT + 30)
    return wall, out


def up_run(name: str, max_actions: int, judge: bool, ups_own: bool = False,
           max_horizon: int = MAX_HORIZON) -> tuple[float, dict]:
    job = {"job": "up", "name": name, "max_actions": max_actions, "judge": judge,
           "ups_own": ups_own, "max_horizon": max_horizon}
    return run([sys.executable, str(Path(__file__).resolve()), "--one", json.dumps(job)],
               TIME_LIMIT + 60)


def median(runs: list[tuple[float, dict]], solved: str, key: str | None = None) -> str:
    """The median wall time (or the median of ``key``) of runs that all solve, or
    what the first run that did not solve ended with."""
    if not runs or any(r.get("status") != solved for _, r in runs):
        bad = next((r for _, r in runs if r.get("status") != solved), {})
        return bad.get("error") or bad.get("killed") or str(bad.get("status"))
    return f"{statistics.median(r[key] if key else w for w, r in runs):.2f}"


def main(argv: list[str] | None = None) -> int:
    import argparse

    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--runs", type=int, default=3, help="runs of each measurement")
    p.add_argument("--only", action="append", choices=[*INSTANCES, UPS_OWN],
                   help="only this instance (repeatable)")
    p.add_argument("--one", metavar="JSON", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.one:
        return child_main(args.one)
    header = ["instance", "hapx plan (s)"]
    for k in (1, 0):
        header += [f"UP, max_actions {k} (s)", "of it solve (s)", "sound", "nodes"]
    header += ["UP import (s)", "worlds"]
    print("| " + " | ".join(header) + " |\n|" + "---|" * len(header), flush=True)
    for name in [n for n in INSTANCES if n in (args.only or INSTANCES)]:
        plans: list = []
        ups: dict[int, list] = {1: [], 0: []}
        for i in range(args.runs):  # interleaved: a slow spell of the machine hits all
            plans.append(hapx_plan(name))
            for max_actions in ups:  # the first run is judged, after its time stamp
                ups[max_actions].append(up_run(name, max_actions, judge=i == 0))
        cells = [name, median(plans, "plan")]
        imports, worlds = [], None
        for runs in ups.values():
            first = runs[0][1]
            worlds = first.get("worlds", worlds)
            imports += [r["import_s"] for _, r in runs if "import_s" in r]
            cells += [median(runs, "SOLVED_SATISFICING"),
                      median(runs, "SOLVED_SATISFICING", "solve_s"),
                      first.get("sound", "–"), first.get("nodes", "–")]
        cells.append(f"{statistics.median(imports):.2f}" if imports else "–")
        cells.append(worlds if worlds is not None else "–")
        print("| " + " | ".join(str(c) for c in cells) + " |", flush=True)
    if UPS_OWN in (args.only or [UPS_OWN]):
        # its deepest branch needs far more than the default horizon bound: both
        print()
        for max_horizon in (MAX_HORIZON, UPS_OWN_HORIZON):
            wall, out = up_run("colorballs", 1, judge=False, ups_own=True,
                               max_horizon=max_horizon)
            status = out.get("error") or out.get("killed") or out.get("status")
            print(f"UP's colorballs-10-1, max_actions 1, max_horizon {max_horizon}, time "
                  f"limit {TIME_LIMIT:.0f} s: {status} after {wall:.1f} s (the UP process; "
                  f"hapx's last progress: {out.get('progress') or '–'})", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
