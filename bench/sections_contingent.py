"""Sections 1a, 1b and 6 of bench/RESULTS.md: the contingent benchmarks.

Strong plans offline (1a), weak planning and re-planning online (1b), and strong plans
by expansion (6), each instance in its own child process.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from instances import (
    BRANCHES,
    CONTINGENT,
    MAX_HORIZON,
    ONLINE_K,
    SEEDS,
    TIME_LIMIT,
    WINDOWS,
    instances,
    sample_states,
)
from pool import parallel, run_child
from tables import outcome, table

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
