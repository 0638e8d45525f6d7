"""Sections 3-5 of bench/RESULTS.md: the baall case study and its controllers.

The tree controller incremental and from scratch (3), with and without time.lp (4),
and clingo's configurations on its hardest re-plan (5); the runs one after the other,
nothing else running, since these are latencies.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from instances import BAALL, ROOT
from pool import run_child
from tables import latency, outcome, table

if TYPE_CHECKING:
    import argparse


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
