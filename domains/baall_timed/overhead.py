"""Overhead of the timed encoding on baall_timed, at one horizon (README.md here).

    .venv/bin/python domains/baall_timed/overhead.py [HORIZON [RUNS]]

Prints median CPU seconds (user + system; wall clock too for the command line):
``run.py plan`` vs ``run.py plan --timed``, and in one process the same one-shot
program on plain clingo vs clingo-dl with encodings/time.lp (ground and solve),
and the incremental planner that ``run.py plan`` uses.
"""

from __future__ import annotations

import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

from hapx.api import plan_facts, translate
from hapx.planning.timed import TimedSolver
from hapx.solver.encodings import encoding_files
from hapx.solver.solve import Solver

ROOT = Path(__file__).resolve().parents[2]

DOMAIN = ROOT / "domains" / "baall_timed" / "domain.pddl"
PROBLEM = ROOT / "domains" / "baall_timed" / "problem.pddl"
CONSTS = {"max_branch": 7, "strong_goals": 1}


def cli(horizon: int, extra: list[str]) -> tuple[float, float]:
    """(wall, cpu) of one ``run.py plan`` process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run([sys.executable, str(ROOT / "tools" / "run.py"), "plan", str(DOMAIN),
                    str(PROBLEM), "--horizon", str(horizon), "-q", *extra],
                   check=True, capture_output=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime


def one_shot_plain(facts: str, horizon: int) -> tuple[float, float, int]:
    """(ground, solve, rules) of the one-shot program on plain clingo."""
    t0 = time.process_time()
    solver = Solver({"horizon": horizon, **CONSTS}, models=1)
    solver.load(encoding_files(["hapx_base"]))
    solver.add(facts)
    solver.ground()
    t1 = time.process_time()
    solver.solve(read=None)
    t2 = time.process_time()
    return t1 - t0, t2 - t1, int(solver.ctl.statistics["problem"]["lp"]["rules"])


def one_shot_timed(facts: str, horizon: int) -> tuple[float, float, int]:
    """(ground, solve, rules) of the one-shot program with time.lp on clingo-dl."""
    t0 = time.process_time()
    solver = TimedSolver(facts, horizon, encoding_files(["hapx_base", "time"]),
                         {**CONSTS, "time_bound": "max"})
    t1 = time.process_time()
    solver.solve(minimize_makespan=False)
    t2 = time.process_time()
    return t1 - t0, t2 - t1, int(solver.ctl.statistics["problem"]["lp"]["rules"])


def main() -> None:
    horizon = int(sys.argv[1]) if len(sys.argv) > 1 else 7
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    facts = translate(str(DOMAIN), str(PROBLEM))
    rows: dict[str, list[tuple[float, ...]]] = {
        "run.py plan": [], "run.py plan --timed": [],
        "incremental planner (plan)": [],
        "one-shot, plain clingo": [], "one-shot, clingo-dl + time.lp": [],
    }
    for _ in range(runs):
        rows["run.py plan"].append(cli(horizon, []))
        rows["run.py plan --timed"].append(cli(horizon, ["--timed"]))
        t0 = time.process_time()
        plan_facts(facts, horizon=horizon)
        rows["incremental planner (plan)"].append((time.process_time() - t0,))
        rows["one-shot, plain clingo"].append(one_shot_plain(facts, horizon))
        rows["one-shot, clingo-dl + time.lp"].append(one_shot_timed(facts, horizon))
    print(f"baall_timed, horizon {horizon}, median of {runs} runs, "
          f"load average {os.getloadavg()[0]:.1f}")
    for name, values in rows.items():
        med = [statistics.median(column) for column in zip(*values, strict=True)]
        if name.startswith("run.py"):
            text = f"cpu {med[1]:5.2f} s   wall {med[0]:5.2f} s"
        elif len(med) == 1:
            text = f"cpu {med[0]:5.2f} s"
        else:
            text = (f"cpu {med[0] + med[1]:5.2f} s   (ground {med[0]:.2f}, solve {med[1]:.2f}; "
                    f"{int(med[2])} ground rules)")
        print(f"  {name:32s} {text}")


if __name__ == "__main__":
    main()
