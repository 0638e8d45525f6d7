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
  rolling.lp against one-shot grounding of the same encodings (CPU time).

Every measurement runs in a child process (a job of bench/jobs.py; ``run.py --one JSON``
runs one here, one JSON object a line on stdout) with a hard time limit, so that peak
memory is per instance and a crash or a runaway grounding costs one row, not the run.
A partial run (``--quick``/``--only``) writes RESULTS-partial.md instead, so it never
overwrites the full results.

The modules: instances.py (paths, limits, the instances, sampled states), jobs.py (the
measurements in the child), pool.py (the child processes), tables.py (tables and
plots); this file has the sections and runs the chosen ones.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import families
from instances import (
    BAALL,
    BENCH,
    BRANCHES,
    CONTINGENT,
    GENERATED,
    MAX_HORIZON,
    ONLINE_K,
    ROOT,
    SEEDS,
    TIME_LIMIT,
    WINDOWS,
    instances,
    sample_states,
)
from pool import parallel, run_child
from tables import fmt, latency, outcome, plot, table

if TYPE_CHECKING:
    import argparse


def section_offline(args: argparse.Namespace) -> str:
    dirs = instances(args.quick)
    jobs, keys = [], []
    for d in dirs:
        k = BRANCHES[d.name][0]
        spec = {"job": "plan", "domain": str(d / "domain.pddl"), "problem": str(d / "problem.pddl")}
        for w in WINDOWS:
            job = {**spec, "k": k, "max_horizon": MAX_HORIZON, "window": w}
            jobs.append((job, TIME_LIMIT + 120))
            keys.append((d, w))
    rows = []
    for (d, w), r in zip(keys, parallel(jobs, args.jobs), strict=True):
        k, note = BRANCHES[d.name]
        solved = r.get("status") == "plan" and r.get("time_s", 1e9) <= TIME_LIMIT
        rows.append(
            [
                d.name,
                k,
                w,
                outcome(r),
                "yes" if solved else "no",
                r.get("horizon"),
                r.get("leaves") if r.get("status") == "plan" else None,
                r.get("time_s"),
                r.get("atoms"),
                r.get("rules"),
                r.get("rss_mb"),
                note,
            ]
        )
    header = ["instance", "K", "W", "status", "solved ≤ 60 s", "horizon", "branches"]
    header += ["time (s)"]
    header += ["atoms", "rules", "peak RSS (MB)", "K chosen because"]
    return (
        "## 1a. Contingent benchmarks offline: strong plans\n\n"
        f"`api.plan_problem(max_horizon={MAX_HORIZON}, max_branch=K, time_limit=60)`, "
        "iterative deepening from horizon 0 in one multi-shot solver, once with knowledge about "
        "the whole past (W = -1, the seed's) and once with `-c past_window=3` (W = 3). "
        "*horizon* is the plan's, "
        "or the last one tried (time-out) or the bound (no-plan); *branches* = leaves of the "
        "plan; *time* is the wall time of `plan_problem` (translation included; the time "
        "limit bounds solving, not grounding, so it can be overrun). Ground size: atoms and "
        "rules of the planner's own multi-shot `Control` (`Planner.ctl.statistics['problem']"
        "['lp']`, accumulated over the slices 0..horizon) at the end of planning. Peak RSS: "
        "`ru_maxrss` of the instance's child process (`os.wait4`).\n\n" + table(header, rows)
    )


def section_online(args: argparse.Namespace) -> str:
    from hapx import api

    dirs = instances(args.quick)
    jobs, keys = [], []
    for d in dirs:
        domain, problem = str(d / "domain.pddl"), str(d / "problem.pddl")
        facts = api.translate(domain, problem)
        for i, state in enumerate(sample_states(facts, 1 if args.quick else SEEDS)):
            world = "".join(f"true({f}).\n" for f in state)
            for w in WINDOWS:
                job = {"job": "online", "domain": domain, "problem": problem, "world": world}
                job |= {"k": ONLINE_K, "max_horizon": MAX_HORIZON, "budget": TIME_LIMIT}
                jobs.append((job | {"window": w}, TIME_LIMIT + 120))
                keys.append((d.name, i + 1, len(state), w))
    rows = []
    goals: dict[tuple[str, int], list[bool]] = {}
    for (name, i, ntrue, w), r in zip(keys, parallel(jobs, args.jobs), strict=True):
        status = r.get("error") or r.get("killed") or ("goal" if r.get("goal") else "failed")
        goals.setdefault((name, w), []).append(status == "goal")
        rows.append(
            [
                name,
                i,
                w,
                ntrue,
                status,
                r.get("reason") or None,
                len(r["actions"]) if "actions" in r else None,
                len(r["replan_ms"]) if "replan_ms" in r else None,
                r.get("first_plan_ms", 0) / 1000 if r.get("first_plan_ms") is not None else None,
                r.get("time_s"),
            ]
        )
    summary = [
        [name, *(f"{sum(goals[(name, w)])}/{len(goals[(name, w)])}" for w in WINDOWS)]
        for name in dict.fromkeys(n for n, _ in goals)
    ]
    header = ["instance", "state", "W", "true fluents", "result", "reason", "actions executed"]
    header += ["re-plans", "first plan (s)", "total (s)"]
    return (
        "## 1b. Contingent benchmarks online: weak planning and re-planning\n\n"
        f"`Controller` with `Settings(max_horizon={MAX_HORIZON}, max_branch={ONLINE_K}, "
        "budget=60, past_window=W)` (the controller's own branch ids: it keeps 2 spare ones "
        "and doubles them when no plan is found) against a `SimulatedWorld` per sampled true "
        "initial state, W = -1 and W = 3. States: "
        "random models (clasp `--rand-freq=1 --sign-def=rnd`, seeds 1, 2, ...; distinct "
        "ones kept) of a program that picks exactly one literal of every `oneof`, at least "
        "one of every `orClause`, respects `init`, and leaves the other fluents free. "
        "*re-plans* = `len(controller.replan_ms)`.\n\n"
        + table(["instance", *(f"goal reached, W = {w}" for w in WINDOWS)], summary)
        + "\n\n"
        + table(header, rows)
    )


def family_jobs(quick: bool) -> list[tuple[str, int, dict]]:
    """(family, N, job) for the growth in N."""
    flats = [2] if quick else [2, 4, 8, 16, 32]
    grids = [2, 3] if quick else [2, 3, 4, 5]
    out = []
    for w in WINDOWS:
        for n in flats:
            paths = families.flat(n, GENERATED / f"flat-{n}")
            job = {"job": "plan", "domain": paths["domain"], "problem": paths["problem"]}
            job |= {"k": n, "max_horizon": 3 * n + 2, "weak": True, "window": w}
            out.append(("flat" if w == -1 else f"flat W={w}", n, job))
    for n in grids:
        paths = families.doors(n, GENERATED / f"doors-{n}")
        job = {"job": "plan", "domain": paths["domain"], "problem": paths["problem"]}
        out.append(("doors", n, job | {"k": max(n - 1, 1), "max_horizon": 2 * n + 4}))
    return out


SIZE_HORIZON = 12


def size_jobs(quick: bool) -> list[tuple[str, int, dict]]:
    """(series, N, job): the one-shot ground size of flat-N at horizon 12, K = 4."""
    out = []
    for w in WINDOWS:
        for n in [2, 4] if quick else [2, 4, 8, 16, 32]:
            paths = families.flat(n, GENERATED / f"flat-{n}")
            job = {"job": "size", "domain": paths["domain"], "problem": paths["problem"]}
            job |= {"k": 4, "horizon": SIZE_HORIZON, "weak": True, "window": w}
            out.append((f"flat W={w}", n, job))
    return out


def fixed_n(quick: bool) -> int:
    return 2 if quick else 4


def horizon_jobs(quick: bool) -> list[tuple[str, int, dict]]:
    n = fixed_n(quick)
    horizons = range(4, 7) if quick else range(4, 13)
    out = []
    for family, k, weak in (("flat", n, True), ("doors", n - 1, False)):
        paths = getattr(families, family)(n, GENERATED / f"{family}-{n}")
        base = {"job": "horizon", "domain": paths["domain"], "problem": paths["problem"]}
        out += [(family, h, base | {"k": k, "horizon": h, "weak": weak}) for h in horizons]
    return out


def section_families(args: argparse.Namespace, suffix: str) -> str:
    fam = family_jobs(args.quick)
    res = parallel([(job, TIME_LIMIT + 240) for _, _, job in fam], args.jobs)
    rows, series = [], {}
    for (family, n, job), r in zip(fam, res, strict=True):
        series.setdefault(family, []).append({"n": n, **r})
        rows.append(
            [
                family,
                n,
                job["k"],
                job.get("window", -1),
                outcome(r),
                r.get("horizon"),
                r.get("actions"),
                r.get("time_s"),
                r.get("atoms"),
                r.get("rules"),
                r.get("rss_mb"),
            ]
        )
    sz = size_jobs(args.quick)
    res_s = parallel([(job, 600) for _, _, job in sz], args.jobs)
    by_n: dict[int, dict[str, dict]] = {}
    for (series_name, n, _job), r in zip(sz, res_s, strict=True):
        by_n.setdefault(n, {})[series_name] = r
    names_s = list(dict.fromkeys(name for name, _, _ in sz))
    rows_s = []
    for n, got in sorted(by_n.items()):
        row: list[object] = [n]
        for name in names_s:
            row += [got.get(name, {}).get("rules"), got.get(name, {}).get("ground_s")]
        rows_s.append(row)
    first = {name: by_n[min(by_n)][name].get("rules") for name in names_s}
    ratio_row: list[object] = ["rules per N, last / first"]
    n0, n1 = min(by_n), max(by_n)
    for name in names_s:
        a, b = first[name], by_n[n1][name].get("rules")
        ratio_row += [f"{(b / n1) / (a / n0):.2f}" if a and b else None, None]
    rows_s.append(ratio_row)
    head_s = ["N"]
    for name in names_s:
        head_s += [f"{name}: rules", f"{name}: ground (s)"]
    hz = horizon_jobs(args.quick)
    res_h = parallel([(job, TIME_LIMIT + 120) for _, _, job in hz], args.jobs)
    rows_h, series_h = [], {}
    for (family, h, _job), r in zip(hz, res_h, strict=True):
        series_h.setdefault(family, []).append({"h": h, **r})
        rows_h.append(
            [
                family,
                h,
                outcome(r) + (" (grounder)" if r.get("grounder_unsat") else ""),
                r.get("time_s"),
                r.get("atoms"),
                r.get("rules"),
                r.get("ground_s"),
                r.get("rss_mb"),
            ]
        )
    n_fixed = fixed_n(args.quick)
    plot_n, plot_h = BENCH / f"scaling{suffix}.png", BENCH / f"horizon{suffix}.png"
    plot(plot_n, "time to the first plan and ground size against N", "N", series, "n")
    plot(plot_h, f"one shot at a fixed horizon, N = {n_fixed}", "horizon", series_h, "h")
    head = ["family", "N", "K", "W", "status", "horizon", "actions", "time to first plan (s)"]
    head += ["atoms", "rules", "peak RSS (MB)"]
    head_h = ["family", "horizon", "status", "solve_models (s)", "atoms", "rules"]
    head_h += ["one-shot ground (s)", "peak RSS (MB)"]
    return (
        "## 2. Scaling families (bench/families.py)\n\n"
        "*flat-N*: the baall wheelchair domain, rooms r0..rN in a row, door di between "
        "r(i-1) and ri, a detour room x around d1 (door e1, then a passage); first weak plan "
        "(`plan_problem(weak=True)`, K = N: every door is one sensing split). "
        "A plan needs horizon 3N (open, sense, drive per door). "
        "*doors-N*: the benchmark doors domain on N columns x 3 rows, one wall with one open "
        "door (`oneof`); first strong plan, K = N-1 (N leaves). Same measurements as 1a "
        "(60 s limit; ground size of the planner's multi-shot solver at the plan's or the last "
        "tried horizon).\n\n" + table(head, rows) + f"\n\n![growth in N]({plot_n.name})\n\n"
        f"### Horizon at fixed N = {n_fixed}\n\n"
        "`oneshot.solve_models(facts, horizon, limit=1, consts={max_branch, strong_goals})` "
        "one shot per horizon (no time limit inside; the child is killed after 180 s); "
        "before it, the ground size of the same one-shot program (what `clingo hapx_base.lp "
        "FACTS -c horizon=H` grounds) in a separate `Control`, counted by an observer "
        "(rules, distinct atoms) since clasp's lp statistics are unreliable for programs "
        "that are inconsistent already when read in: *(grounder)* marks horizons where the "
        "grounder itself outputs a contradiction (the goal is not even reachable in its "
        "over-approximation).\n\n"
        + table(head_h, rows_h)
        + f"\n\n![growth in the horizon]({plot_h.name})\n\n"
        f"### Ground size against N at a fixed horizon ({SIZE_HORIZON})\n\n"
        f"flat-N one shot at horizon {SIZE_HORIZON}, K = 4, weak, counted as above; the last "
        "row divides rules per N at the largest N by rules per N at the smallest (1.00: "
        "linear in N).\n\n" + table(head_s, rows_s)
    )


def section_case(args: argparse.Namespace) -> str:
    world = BAALL / ("world_ok.lp" if args.quick else "world.lp")
    base = {"job": "online", "domain": str(BAALL / "domain.pddl")}
    base |= {"problem": str(BAALL / "problem.pddl"), "world": world.read_text()}
    base |= {"k": 7, "max_horizon": 20, "max_actions": 1, "budget": 300.0}
    runs = {
        mode: run_child(base | {"from_scratch": mode == "from scratch"}, 420)
        for mode in ("incremental", "from scratch")
    }  # one after the other, nothing else running: these are latencies
    runs["incremental, W = 3"] = run_child(base | {"window": 3}, 420)
    runs["from scratch, W = 3"] = run_child(base | {"window": 3, "from_scratch": True}, 420)
    stats: dict[str, dict[str, float | None]] = {}
    rows = []
    for mode, r in runs.items():
        dec, rep = latency(r.get("decision_ms", [])), latency(r.get("replan_ms", []))
        stats[mode] = {"dm": dec[0], "dw": dec[1], "rm": rep[0], "rw": rep[1]}
        stats[mode] |= {"first": r.get("first_plan_ms"), "total": r.get("time_s")}
        status = r.get("error") or r.get("killed") or ("goal" if r.get("goal") else "failed")
        rows.append(
            [
                mode,
                status,
                len(r.get("actions", [])),
                len(r.get("decision_ms", [])),
                len(r.get("replan_ms", [])),
                r.get("first_plan_ms"),
                dec[0],
                dec[1],
                rep[0],
                rep[1],
                r.get("time_s"),
                r.get("rss_mb"),
            ]
        )
    for inc, scr in (
        ("incremental", "from scratch"),
        ("incremental, W = 3", "from scratch, W = 3"),
    ):
        ratio = [f"ratio {scr} / {inc}", None, None, None, None]
        for key in ("first", "dm", "dw", "rm", "rw", "total"):
            a, b = stats[inc][key], stats[scr][key]
            ratio.append(f"{b / a:.1f}x" if a and b else None)
        rows.append([*ratio, None])
    same = len({str(r.get("actions")) for r in runs.values()}) == 1
    head = ["controller", "result", "actions", "events", "re-plans", "first plan (ms)"]
    head += ["decision median (ms)", "decision worst (ms)", "re-plan median (ms)"]
    head += ["re-plan worst (ms)", "total (s)", "peak RSS (MB)"]
    return (
        "## 3. Online case study: baall\n\n"
        f"domains/baall with {world.relative_to(ROOT)}, `Settings(max_actions=1, "
        "budget=300)`, the incremental controller (one multi-shot solver) against "
        "`from_scratch=True` (re-ground and re-solve after every event), then both again with "
        "`past_window=3`, one after the other. *decision* = "
        "`controller.decision_ms` (every event to the next decision, "
        "kept plans included); *re-plan* = `controller.replan_ms` (real re-solves only). "
        f"All runs executed the same actions: {'yes' if same else 'NO'}.\n\n" + table(head, rows)
    )


def section_time(args: argparse.Namespace) -> str:
    """The timed case study: the same problem and world with and without time.lp."""
    timed_dir = ROOT / "domains" / "baall_timed"
    base = {"job": "online", "domain": str(timed_dir / "domain.pddl")}
    base |= {"problem": str(timed_dir / "story.pddl"), "world": (BAALL / "world.lp").read_text()}
    base |= {"k": 7, "max_horizon": 20, "max_actions": 1, "budget": 300.0}
    runs = {
        mode: run_child(base | {"timed": mode == "timed"}, 420) for mode in ("untimed", "timed")
    }  # one after the other
    rows, stats = [], {}
    for mode, r in runs.items():
        rep = latency(r.get("replan_ms", []))
        stats[mode] = {"first": r.get("first_plan_ms"), "rm": rep[0], "rw": rep[1]}
        stats[mode] |= {"total": r.get("time_s")}
        status = r.get("error") or r.get("killed") or ("goal" if r.get("goal") else "failed")
        rows.append(
            [
                mode,
                status,
                len(r.get("actions", [])),
                r.get("horizons"),
                r.get("arrived"),
                r.get("first_plan_ms"),
                rep[0],
                rep[1],
                r.get("time_s"),
            ]
        )
    ratio = ["ratio timed / untimed", None, None, None, None]
    for key in ("first", "rm", "rw", "total"):
        a, b = stats["untimed"][key], stats["timed"][key]
        ratio.append(f"{b / a:.2f}x" if a and b else None)
    rows.append(ratio)
    head = [
        "controller",
        "result",
        "actions",
        "plan horizons",
        "arrived (s)",
        "first plan (ms)",
        "re-plan median (ms)",
        "re-plan worst (ms)",
        "total (s)",
    ]
    return (
        "## 4. Online case study with time: baall_timed\n\n"
        "domains/baall_timed/story.pddl (durations; deadline: in the bathroom within 100 s) "
        "with domains/baall/world.lp (d1 broken, d3 closed by Mary), "
        "`Settings(max_actions=1, budget=300)`: `timed=False` (plain clingo, durations "
        "ignored) against `timed=True` (encodings/time.lp in the same multi-shot solver, "
        "clingo-dl), one after the other.  *arrived* is the robot's clock at the goal "
        "(the sum of the real durations).\n\n" + table(head, rows)
    )


CONFIGS = [
    ("tweety (default)", []),
    ("trendy", ["--configuration=trendy"]),
    ("jumpy", ["--configuration=jumpy"]),
    ("handy", ["--configuration=handy"]),
    ("crafty", ["--configuration=crafty"]),
    ("parallel portfolio, 2 threads", ["--parallel-mode=2"]),
    ("parallel, 2 threads, split", ["--parallel-mode=2,split"]),
]


def section_configs(args: argparse.Namespace) -> str:
    """clingo's configurations and parallel mode on the case study's hardest re-plan."""
    base = {"job": "config", "domain": str(BAALL / "domain.pddl")}
    base |= {"problem": str(BAALL / "problem.pddl")}
    base |= {"narrative": (BAALL / "narrative.lp").read_text(), "horizon": 13}
    configs = CONFIGS[:2] if args.quick else CONFIGS
    rows = []
    results = {}
    for name, options in configs:  # one after the other: the parallel ones use both cores
        r = run_child(base | {"options": options}, 200)
        results[name] = r
        rows.append([name, " ".join(options) or "–", outcome(r), r.get("time_s"), r.get("rss_mb")])
    ref = results[configs[0][0]].get("time_s")
    for row in rows:
        row.append(f"{ref / row[3]:.2f}x" if ref and row[3] else None)
    head = ["configuration", "clingo options", "status", "time to first model (s)"]
    head += ["peak RSS (MB)", "speed-up vs default"]
    return (
        "## 5. clingo configurations and parallel mode\n\n"
        "The case study's last re-plan (d1 failed, d3 closed by Mary), one shot: domains/baall "
        "with domains/baall/narrative.lp, hapx_base + online + explain, horizon 13, K = 7, "
        "`max_actions=1`, `--heuristic=Domain` (the runner's default) plus the options "
        "below; time to the first model, translation included, one after the other "
        "(killed after 200 s).\n\n" + table(head, rows)
    )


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


# K-replanner's median wall time per hidden state (issue "Planning at robot speed").
KREPLANNER = {"doors5": 0.96, "unix1": 0.71, "medpks010": 0.22, "colorballs2-2": 0.96,
              "wumpus05": 0.93}
PATH_STATES = 10  # sampled true states per instance for the path controller
HEAVY = {"doors15", "wumpus10"}  # 1680 / 660 ground actions: one state, a longer budget
HEAVY_BUDGET = 600.0
HEAVY_STATES = 1
#: also run without merging still steps (Settings.merge_still=False: the window counts
#: every step, postdiction_window gives medpks010 12, as before merging)
UNMERGED = {"medpks010"}


CASE_REPEATS = 5  # runs of the case study's default row
LIFE_REPEATS = 3  # runs of the 1,000-step lifelong run


def _median_run(runs: list[dict]) -> dict:
    """One row's figures from repeated runs of one job: the first run's events and
    plans, the median of each latency (the re-plan and decision lists: the median run's
    by median re-plan)."""
    import statistics
    out = dict(runs[0])
    for key in ("first_plan_ms", "time_s", "wall_s", "rss_mb", "cpu_s"):
        values = [r[key] for r in runs if r.get(key) is not None]
        out[key] = statistics.median(values) if values else None
    ranked = sorted((r for r in runs if r.get("replan_ms")),
                    key=lambda r: statistics.median(r["replan_ms"]))
    if ranked:
        middle = ranked[len(ranked) // 2]
        out["replan_ms"], out["decision_ms"] = middle["replan_ms"], middle["decision_ms"]
    return out


def case_job(**more: object) -> dict:
    """Section 0a's path_online job: the case study (domains/baall, world.lp,
    ``Settings(max_actions=1)``), its default row; ``more`` for the other rows."""
    return {"job": "path_online", "domain": str(BAALL / "domain.pddl"),
            "problem": str(BAALL / "problem.pddl"), "world": (BAALL / "world.lp").read_text(),
            "max_actions": 1, "max_horizon": 20, "budget": 300.0, **more}


def state_job(d: Path, state: Sequence[str]) -> dict:
    """Section 0b's path_online job: the instance in directory ``d`` against the true
    initial state ``state`` (its true fluents)."""
    return {"job": "path_online", "domain": str(d / "domain.pddl"),
            "problem": str(d / "problem.pddl"),
            "world": "".join(f"true({f}).\n" for f in state), "max_horizon": 60,
            "budget": HEAVY_BUDGET if d.name in HEAVY else TIME_LIMIT}


def section_paths(args: argparse.Namespace) -> str:
    """The path controller: the case study beside the tree controller, the contingent
    instances with 10 sampled states, and a lifelong run."""
    import statistics

    from hapx import api

    parts = ["## 0. Path plans from the knowledge state (hapx.control.path_control, the default "
             "controller)"]
    # -- the case study, path and tree controller, one after the other --------------
    base = {"domain": str(BAALL / "domain.pddl"), "problem": str(BAALL / "problem.pddl")}
    base |= {"world": (BAALL / "world.lp").read_text(), "max_actions": 1}
    # the default, CASE_REPEATS times: its row gives the median of each figure (one run
    # of the case study lasts half a second, and this VM's runs vary by tens of ms)
    repeats = [run_child(case_job(), 420) for _ in range(CASE_REPEATS)]
    runs = {
        f"paths (default), median of {CASE_REPEATS} runs": _median_run(repeats),
        "paths, 0.5 s a step (planning while acting)": run_child(
            case_job(act_seconds=0.5), 420),
        "paths, a step instance per slice (Settings(spans=False))": run_child(
            case_job(spans=False), 420),
        "paths, no slices ground ahead (Settings(ahead=0))": run_child(case_job(ahead=0), 420),
        "paths, a solve per length, the hint first (hinted, the schedule before)": run_child(
            case_job(schedule="hinted"), 420),
        "paths, linear horizons (no hint)": run_child(
            case_job(schedule="linear"), 420),
        "paths, geometric horizons": run_child(
            case_job(schedule="geometric"), 420),
        "paths, no relaxed-plan hint (Settings(hints=False))": run_child(
            case_job(hints=False), 420),
        "paths, no domain heuristic": run_child(
            case_job(options=["--heuristic=Vsids"]), 420),
        "paths, a program per decision": run_child(
            case_job(rolling=False), 420),
        "paths, W = 4": run_child(
            case_job(window=4), 420),
        "paths, W = 8": run_child(
            case_job(window=8), 420),
        "tree (Settings(paths=False))": run_child(
            {"job": "online", **base, "k": 7, "max_horizon": 20, "budget": 300.0}, 420),
        "tree, W = 3": run_child(
            {"job": "online", **base, "k": 7, "max_horizon": 20, "budget": 300.0, "window": 3},
            420),
    }
    rows, stats = [], {}
    for mode, r in runs.items():
        dec, rep = latency(r.get("decision_ms", [])), latency(r.get("replan_ms", []))
        stats[mode] = (r.get("first_plan_ms"), rep[0], rep[1], r.get("time_s"))
        rows.append([mode, r.get("error") or ("goal" if r.get("goal") else "failed"),
                     r.get("horizons"), len(r.get("actions", [])), r.get("first_plan_ms"),
                     rep[0], rep[1], dec[0], r.get("time_s"), r.get("wall_s"), r.get("rss_mb")])
    default = f"paths (default), median of {CASE_REPEATS} runs"
    p, t = stats[default], stats["tree (Settings(paths=False))"]
    rows.append(["ratio tree / paths", None, None, None,
                 *(f"{b / a:.0f}x" if a and b else None
                   for a, b in list(zip(p, t, strict=True))[:3]),
                 None, f"{t[3] / p[3]:.0f}x" if p[3] and t[3] else None, None, None])
    events = runs[default].get("events", [])
    firsts = sorted(r["first_plan_ms"] for r in repeats if r.get("first_plan_ms") is not None)
    same = all(r.get("events") == events and r.get("horizons") == repeats[0].get("horizons")
               for r in repeats)
    head = ["controller", "result", "plan horizons", "actions", "first plan (ms)",
            "re-plan median (ms)", "re-plan worst (ms)", "decision median (ms)",
            "run (s)", "process (s)", "peak RSS (MB)"]
    parts.append(
        "### 0a. The case study: domains/baall, world.lp, `Settings(max_actions=1)`\n\n"
        "The runs one after the other, nothing else running; the first row is the default "
        "(window 2, the schedule `shortest`: one solve that minimises the goal step "
        "(encodings/goalstep.lp) at 2 steps (AHEAD) beyond the relaxed-reachability bound "
        "or, for a re-plan, beyond the length the last path had left when that is longer; "
        "a longer length only when it has no plan; `--heuristic=Domain` with "
        "hapx_base.lp's `#heuristic`, one rolling program). *first plan* = the first "
        "`plan` event's `ms` (from the start of `run()`, the initial state update included); "
        "*re-plan* = `replan_ms`: from the world's answer to the next decision, for every "
        "step at which the controller made a new plan (state update, bound and solve); "
        f"*decision* = every step (kept plans included). The default row: the median of "
        f"{CASE_REPEATS} runs (first plan, run, process: the median of each; re-plans and "
        "decisions: those of the run with the median re-plan median); their first plans "
        f"took {', '.join(f'{x:.0f}' for x in firsts)} ms; the {CASE_REPEATS} runs had "
        + ("the same" if same else "NOT the same") + " events and plan horizons. "
        "Events of the path run: "
        + ", ".join(f"`{e['event']} {e.get('literal') or e.get('action') or ''}@{e.get('step')}`"
                    for e in events)
        + "\n\n" + table(head, rows)
    )
    # -- the contingent instances, 10 states each --------------------------------------
    dirs = instances(args.quick)
    jobs, keys = [], []
    for d in dirs:
        domain, problem = str(d / "domain.pddl"), str(d / "problem.pddl")
        facts = api.translate(domain, problem)
        count = 1 if args.quick else (HEAVY_STATES if d.name in HEAVY else PATH_STATES)
        budget = HEAVY_BUDGET if d.name in HEAVY else TIME_LIMIT
        for i, state in enumerate(sample_states(facts, count)):
            job = state_job(d, state)
            jobs.append((job, budget + 60))
            keys.append((d.name, i + 1))
            if d.name in UNMERGED:  # the same states, every step counted in the window
                jobs.append(({**job, "merge_still": False}, budget + 60))
                keys.append((f"{d.name}, still steps not merged", i + 1))
            if d.name in KREPLANNER:  # the same states, a solve per length (the schedule before)
                jobs.append(({**job, "schedule": "hinted"}, budget + 60))
                keys.append((f"{d.name}, hinted", i + 1))
                # the same states without encodings/hint.lp's relaxed plan
                jobs.append(({**job, "hints": False}, budget + 60))
                keys.append((f"{d.name}, no relaxed-plan hint", i + 1))
    results: dict[str, list[dict]] = {}
    for (name, _), r in zip(keys, parallel(jobs, args.jobs), strict=True):
        results.setdefault(name, []).append(r)
    rows = []
    for name, rs in results.items():
        ok = [r for r in rs if r.get("goal")]
        walls = [r["wall_s"] for r in rs]
        reasons = sorted({(r.get("reason") or r.get("error") or r.get("killed") or "")[:60]
                          for r in rs if not r.get("goal")} - {""})
        def med(key: str, rs: list[dict] = rs) -> float | None:
            values = [r[key] for r in rs if r.get(key) is not None]
            return statistics.median(values) if values else None

        outside = [r["wall_s"] - r["time_s"] for r in rs if r.get("time_s") is not None]
        seconds = [  # to the hundredth
            statistics.median(walls),
            statistics.median([r["wall_s"] for r in ok]) if ok else None,
            max(walls), KREPLANNER.get(name.split(",")[0]), med("cpu_s"),
            statistics.median(outside) if outside else None,
            med("ground_s"), med("solve_s"), med("update_s"),
        ]
        rows.append([name, f"{len(ok)}/{len(rs)}", *(fmt(v, 2) for v in seconds),
                     statistics.median([len(r.get("actions", [])) for r in rs]),
                     statistics.median([len(r.get("replan_ms", [])) for r in rs]),
                     max((r.get("rss_mb") or 0) for r in rs), "; ".join(reasons) or None])
    head = ["instance", "goal", "median wall per state (s)", "median wall, goal runs (s)",
            "worst wall (s)", "K-replanner median (s)", "median CPU (s)",
            "outside run() (s)", "grounding (s)", "solving (s)", "state updates (s)",
            "median actions", "median re-plans", "peak RSS (MB)", "why not"]
    parts.append(
        "### 0b. Contingent benchmarks online, path controller\n\n"
        f"{PATH_STATES} sampled true states per instance ({HEAVY_STATES} for doors15 and "
        f"wumpus10, with a budget of {HEAVY_BUDGET:.0f} s: a run there takes minutes), the "
        "same sampling as section 1b; `Settings(max_horizon=60, budget=60)`, the default "
        "window (`postdiction_window`: 2 for localize5 and medpks010, 1 for "
        "the others, which have neither conditional effects nor exogenous actions, "
        "`NARROW_WINDOW`; the steps over which the world stood "
        "still, sensing and idle steps of a problem without exogenous actions, are merged "
        "with the next, so the window counts only steps at which something may change; "
        "the row *still steps not merged* counts every step, and medpks010 needs 12 then, "
        "as before merging); the rows *hinted* have the schedule "
        "before `shortest`: a solve per length from the bound, a re-plan first trying the "
        "length the last path had left); the rows *no relaxed-plan hint* have "
        "`Settings(hints=False)` (encodings/hint.lp's actions not hinted). *wall* is "
        "the child process from "
        "start to exit (Python start, imports and translation included; it exits as the "
        "`hapx` command does, hapx.cli.exit_now, without tearing the solvers down), "
        f"{args.jobs} at a time. *CPU*: the child's user + system time. *outside run()*: "
        "wall less `run()`'s own time (start, imports, translation, exit). *grounding*, "
        "*solving*: every grounder call and every solve of the run (hapx.solver.solve.TOTALS); "
        "*state updates*: the updates of the lived path, their grounding and solving "
        "included (so they overlap the two columns before).\n\n" + table(head, rows)
    )
    # -- a lifelong run: goals alternating between the ends of a flat -----------------
    n = 4
    flat = families.flat(n, GENERATED / f"lifelong-{n}")
    goals = [f"goal(at(r{n})).\n" if i % 2 == 0 else "goal(at(r0)).\n" for i in range(2000)]
    world = "true(at(r0)).\n"  # every door works
    runs: list[tuple[int, dict]] = []
    for steps in (100, *([1000] * LIFE_REPEATS)):
        job = {"job": "path_online", "domain": flat["domain"], "problem": flat["problem"],
               "world": world, "max_horizon": 20, "budget": 3000.0, "goals": goals,
               "max_steps": steps, "max_actions": 1}
        runs.append((steps, run_child(job, 3600)))
    rows, ratios = [], []
    for steps, r in runs:
        ms = r.get("step_ms", [])
        early = ms[10:110]
        late = ms[-100:]
        ratio = statistics.median(late) / statistics.median(early) if early and late else None
        if steps == 1000 and ratio is not None:
            ratios.append(ratio)
        rows.append([steps, len(ms), r.get("goals_reached"), r.get("time_s"),
                     statistics.median(early) if early else None,
                     statistics.median(late) if late else None,
                     f"{ratio:.2f}x" if ratio is not None else None,
                     " ".join(f"{statistics.median(ms[i:i + 100]):.1f}"
                              for i in range(0, len(ms), 100)),
                     max(ms) if ms else None, r.get("rss_mb")])
    rss_long = statistics.median(r.get("rss_mb") or 0 for steps, r in runs if steps == 1000)
    memory = rss_long / (runs[0][1].get("rss_mb") or 1)
    head = ["steps", "decisions", "goals reached", "run (s)", "median decision, steps 10-110 (ms)",
            "median decision, last 100 (ms)", "last / early", "median decision per 100 steps (ms)",
            "worst (ms)", "peak RSS (MB)"]
    spread = ", ".join(f"{x:.2f}x" for x in ratios)
    parts.append(
        f"### 0c. A lifelong run: flat-{n} (bench/families.py), goals alternating between "
        f"r{n} and r0 (`--goals`), every door working, `Settings(max_actions=1)`, "
        "stopped by `max_steps`\n\n*decision* = `step_ms`: from the world's answer to the "
        f"next action, every step. The 1,000-step run {LIFE_REPEATS} times: a decision takes "
        "2-4 ms, and this VM's speed drifts by half within seconds (the medians per 100 "
        "steps show it), so one run's last / early says more about the VM than about the "
        f"controller; last / early of the {LIFE_REPEATS} runs: {spread}, median "
        f"{statistics.median(ratios) if ratios else float('nan'):.2f}x. Peak memory, "
        f"1000 steps (median of the runs) / 100 steps: {memory:.2f}x.\n\n"
        + table(head, rows)
    )
    return "\n\n".join(parts)


EXPAND_INSTANCES = ("blocks2", "blocks3", "doors5", "unix1", "medpks010", "colorballs2-2",
                    "wumpus05", "doors15", "wumpus10")
EXPAND_HORIZON = 40  # the tree's horizon bound: doors5's tree needs 26 steps


def section_expand(args: argparse.Namespace) -> str:
    from hapx.planning.expand import PIECE_LEAVES

    names = EXPAND_INSTANCES[:2] if args.quick else EXPAND_INSTANCES
    rows = []
    for name in names:  # one at a time: an expansion uses both cores itself
        d = CONTINGENT / name
        job = {"job": "expand", "domain": str(d / "domain.pddl"),
               "problem": str(d / "problem.pddl"), "max_horizon": EXPAND_HORIZON}
        r = run_child(job, TIME_LIMIT + 120)
        total = r.get("total_s")
        solved = r.get("checked") == "passed" and total is not None and total <= TIME_LIMIT
        rows.append([name, outcome(r), "yes" if solved else "no", r.get("leaves"),
                     r.get("depth"), r.get("time_s"), r.get("check_s"), total,
                     r.get("checked"), r.get("pieces"), r.get("paths"), r.get("failed"),
                     r.get("memo"),
                     "yes" if r.get("parallel") else "no", r.get("window"), r.get("rss_mb")])
    header = ["instance", "status", "strong plan ≤ 60 s", "leaves", "depth", "expand (s)",
              "check (s)", "total (s)", "check", "pieces", "paths", "failed", "reused", "pool",
              "W",
              "peak RSS (MB)"]
    return (
        "## 6. Strong plans by expansion (hapx.planning.expand)\n\n"
        f"`expand.expand(max_horizon={EXPAND_HORIZON}, time_limit=60)`: path plans from "
        "the root and from every open node (the other outcome of each sensing), failed "
        "prefixes forbidden, solved states reused, a pool of 2 processes once a path has "
        "several open outcomes; then `expand.check_split`: hapx_base.lp one-shot (strong "
        "goals) with exactly the tree's occurrences, the tree cut at its first sensing "
        f"nodes into *pieces* of at most {PIECE_LEAVES} leaves (each with the "
        "shared prefix; the same model as the whole check), 2 at a time. *depth* = the "
        "tree's horizon (the step its last leaf knows the goal); *paths* = path plans found, "
        "*failed* = open nodes without a path, *reused* = memo hits; *W* = the past window "
        "(`postdiction_window`). *expand* excludes the check; *total* is both, "
        "translation included. One instance at a time, each in its own child process.\n\n"
        + table(header, rows)
    )


GROUND_INSTANCES = ("doors5", "medpks010", "wumpus05")


def section_ground(args: argparse.Namespace) -> str:
    cases = [("baall (case study)", BAALL / "domain.pddl", BAALL / "problem.pddl", 1)]
    names = GROUND_INSTANCES[:1] if args.quick else GROUND_INSTANCES
    cases += [(n, CONTINGENT / n / "domain.pddl", CONTINGENT / n / "problem.pddl", 0)
              for n in names]
    rows = []
    for name, domain, problem, max_actions in cases:
        r = run_child({"job": "ground", "domain": str(domain), "problem": str(problem),
                       "max_actions": max_actions}, 600)
        steps = r.get("slices") or []  # the first (step 2, with the base) to the last
        rows.append([name, r.get("error") or r.get("horizon"),
                     sum(steps) if steps else None, r.get("one_call"), r.get("span"),
                     r.get("oneshot"),
                     f"{r['one_call'] / r['span']:.1f}x" if r.get("span") else None,
                     f"{steps[0]:.0f} / {steps[-1]:.0f}" if steps else None])
    head = ["problem", "horizon (rolling steps)", "one call each (ms)",
            "one call, a step(t) each (ms)", "one call, one upto(H) (ms)",
            "one-shot (ms)", "step(t) each / upto(H)", "first / last call (ms)"]
    return (
        "## 7. Where a first path plan goes: grounding rolling.lp in slices and one-shot\n\n"
        "CPU time of the grounder (`time.process_time`) for the program of the first path "
        "plan (encodings/rolling.lp, window 2: the present is step 2, the first slice; "
        "the base part has the state externals of steps 0-2) up to that plan's horizon "
        "H: slice by slice (the base and `upto(2)` in the first call, then a `step(t)` "
        "instance and a `ground` call each), the same instances in one call, the base "
        "and one `upto(H)` instance in one call (hapx/solver/incremental.py, what "
        "`Planner.extend` does now), and the same encodings one-shot with "
        "`-c horizon=H`. Each instance of a step rule indexes the whole domain of the "
        "predicates it reads (every step so far), so a slice costs more the later it "
        "is; one `upto(H)` instance builds its indices once, as the one-shot grounder "
        "does.\n\n"
        + table(head, rows)
    )


SECTIONS = ("paths", "offline", "online", "families", "case", "time", "configs", "expand",
            "ground")


def main(argv: list[str] | None = None) -> int:
    import argparse
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--quick", action="store_true", help="a small subset (smoke test)")
    p.add_argument("--only", action="append", choices=SECTIONS, help="run only this section")
    p.add_argument("--jobs", type=int, default=2, help="child processes at a time (sections 1-2)")
    p.add_argument("--one", metavar="JSON", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.one:
        from jobs import child_main

        return child_main(args.one)
    chosen = [s for s in SECTIONS if s in (args.only or SECTIONS)]
    partial = args.quick or len(chosen) < len(SECTIONS)
    suffix = "-partial" if partial else ""
    header = f"# hapx benchmark results{' (partial run)' if partial else ''}\n\n{machine()}"
    parts, spent = [header], []
    for name in chosen:
        start = time.perf_counter()
        if name == "families":
            text = section_families(args, suffix)
        else:
            text = globals()[f"section_{name}"](args)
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
