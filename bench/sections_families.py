"""Section 2 of bench/RESULTS.md: the scaling families (bench/families.py).

Time to the first plan and ground size against the size N of a family, against the
horizon at a fixed N, and the one-shot ground size against N at a fixed horizon; the
plots scaling.png and horizon.png (``-partial`` on a partial run, ``args.suffix``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import families
from instances import BENCH, GENERATED, TIME_LIMIT, WINDOWS
from pool import parallel
from tables import outcome, plot, table

if TYPE_CHECKING:
    import argparse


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


def section_families(args: argparse.Namespace) -> str:
    suffix = args.suffix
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
