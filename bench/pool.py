"""Child processes for the benchmark's jobs (bench/jobs.py), one or a few at a time.

``run_child`` runs one job in a fresh process with a hard time limit, so that peak memory
is per instance and a crash or a runaway grounding costs one row, not the run;
``parallel`` runs a list of them, ``workers`` at a time.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

#: the bench directory: the child imports ``jobs`` from it
HERE = str(Path(__file__).resolve().parent)


def child_command(job: dict) -> list[str]:
    """The command line of a child process that runs ``job`` (``jobs.child_main``).

    bench/jobs.py is imported as a module, not run as a script: a script is compiled
    anew at every start, a module is read from its byte code.  The child ends as the
    hapx command does (hapx.cli.exit_now: no teardown of the solvers)."""
    return [sys.executable, "-c",
            f"import sys; sys.path.insert(0, {HERE!r}); import jobs; "
            "from hapx.cli import exit_now; exit_now(jobs.child_main(sys.argv[1]))",
            json.dumps(job)]


def run_child(job: dict, timeout: float) -> dict:
    """Run one job in a child process; its JSON lines merged, plus peak RSS and wall time."""
    cmd = child_command(job)
    start = time.perf_counter()
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        proc = subprocess.Popen(cmd, stdout=out, stderr=err, text=True)
        # a blocking wait (a poll every 50 ms would add 25 ms to the wall time on
        # average); a timer kills the child at its time-out
        timed_out = threading.Event()

        def kill() -> None:
            timed_out.set()
            proc.kill()

        timer = threading.Timer(timeout, kill)
        timer.start()
        try:
            _, status, usage = os.wait4(proc.pid, 0)
        finally:
            timer.cancel()
        killed = timed_out.is_set()
        proc.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        err.seek(0)
        result: dict = {}
        for line in out:
            if line.startswith("{"):
                result.update(json.loads(line))
        stderr = err.read().strip()
    result["rss_mb"] = usage.ru_maxrss / 1024  # this child's peak (wait4)
    result["cpu_s"] = usage.ru_utime + usage.ru_stime  # this child's CPU time (wait4)
    result["wall_s"] = time.perf_counter() - start
    if killed:
        result["killed"] = f"killed after {timeout:.0f} s"
    elif proc.returncode != 0 and "error" not in result:
        result["error"] = f"exit {proc.returncode}: {stderr.splitlines()[-1] if stderr else ''}"
    return result


def parallel(jobs: list[tuple[dict, float]], workers: int) -> list[dict]:
    """``run_child`` on every (job, timeout), ``workers`` at a time; the results in order."""
    with ThreadPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(lambda jt: run_child(*jt), jobs))
