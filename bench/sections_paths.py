"""Sections 0 and 7 of bench/RESULTS.md: the path controller, the default one.

Section 0: the case study beside the tree controller (0a), the contingent instances
against sampled true states (0b) and a lifelong run (0c); section 7: where a first
path plan's grounding time goes.  bench/count.py runs the jobs of section 0
(``case_job``, ``state_job``) under callgrind.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import families
from instances import BAALL, CONTINGENT, GENERATED, TIME_LIMIT, instances, sample_states
from pool import parallel, run_child
from tables import fmt, latency, table

if TYPE_CHECKING:
    import argparse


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
