"""The measurements of the benchmark: what one child process of bench/run.py runs.

A job is a JSON object, ``{"job": NAME, ...}``; ``child_main`` runs ``JOBS[NAME]`` with the
other keys as arguments under an address-space limit, and each job prints its results
as JSON objects, one a line (``emit``), which ``pool.run_child`` merges.  A new job is
one function here and one entry in ``JOBS``.
"""

from __future__ import annotations

import json
import resource
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager

from instances import TIME_LIMIT

# A child process imports this module, and what it imports counts in the wall time of
# every measurement (about 10 ms of a child's start): hapx is imported in the jobs.

MEMORY_LIMIT = 8 << 30  # address space of a child: a runaway grounding fails, not the box


def emit(**fields: object) -> None:
    print(json.dumps(fields), flush=True)


def lp_size(ctl: object) -> dict[str, int]:
    """Atoms and rules grounded so far: clingo's ``statistics['problem']['lp']`` (accumulated
    over all steps of a multi-shot solver; filled once solving has started)."""
    lp = ctl.statistics["problem"]["lp"]
    return {"atoms": int(lp["atoms"]), "rules": int(lp["rules"])}


class GroundCount:
    """A clingo observer: the rules and distinct atoms the grounder outputs, and whether
    it output a contradiction (an empty integrity constraint: no plan, found by grounding)."""

    def __init__(self) -> None:
        self.rules = 0
        self.atoms: set[int] = set()
        self.contradiction = False

    def rule(self, choice: bool, head: list[int], body: list[int]) -> None:
        self.rules += 1
        self.atoms.update(head)
        self.atoms.update(abs(lit) for lit in body)
        self.contradiction |= not (choice or head or body)

    def weight_rule(self, choice: bool, head: list[int], lower: int, body: list) -> None:
        self.rules += 1
        self.atoms.update(head)
        self.atoms.update(abs(lit) for lit, _ in body)


def one_shot_size(facts: str, horizon: int, consts: dict[str, int]) -> dict:
    """The ground size of the one-shot program at ``horizon`` (a separate Control).

    Counted by an observer: clasp's lp statistics are not reliable here (0 atoms once the
    program is found inconsistent while it is read in, and inflated near that point)."""
    from hapx.solver import encodings
    from hapx.solver.solve import Solver

    start = time.perf_counter()
    ctl = Solver({"horizon": horizon, **consts}, defaults=False).ctl
    count = GroundCount()
    ctl.register_observer(count)
    ctl.load(str(encodings.BASE))
    ctl.add("base", [], facts)
    ctl.ground([("base", [])])
    return {
        "atoms": len(count.atoms),
        "rules": count.rules,
        "ground_s": time.perf_counter() - start,
        "grounder_unsat": count.contradiction,
    }


@contextmanager
def planners_made() -> Iterator[list]:
    """Record the ``hapx.solver.multishot.Planner`` objects that the one-shot planner's
    ``plan()`` (hapx.planning.oneshot, which looks the class up in its own module)
    creates meanwhile."""
    from hapx.planning import oneshot as multishot

    made: list = []
    original = multishot.Planner

    class Recording(original):
        def __init__(self, *args: object, **kwargs: object) -> None:
            super().__init__(*args, **kwargs)
            made.append(self)

    multishot.Planner = Recording
    try:
        yield made
    finally:
        multishot.Planner = original


def plan_consts(k: int, weak: bool) -> dict[str, int]:
    return {"max_branch": k, "strong_goals": 0 if weak else 1}


def window_options(window: int) -> list[str]:
    return [] if window == -1 else ["-c", f"past_window={window}"]


def job_plan(
    domain: str, problem: str, k: int, max_horizon: int, weak: bool = False, window: int = -1
) -> None:
    """Iterative deepening to the first plan; the ground size is the planner's own."""
    from hapx import api

    start = time.perf_counter()
    with planners_made() as made:
        plan = api.plan_problem(
            domain,
            problem,
            max_horizon=max_horizon,
            max_branch=k,
            weak=weak,
            time_limit=TIME_LIMIT,
            options=window_options(window),
        )
    size = lp_size(made[-1].ctl) if made and made[-1].query is not None else {}
    emit(
        status=plan["status"],
        horizon=plan["horizon"],
        leaves=len(plan.get("leaves", [])),
        actions=plan.get("actions"),
        time_s=time.perf_counter() - start,
        **size,
    )


def job_size(domain: str, problem: str, k: int, horizon: int, weak: bool, window: int) -> None:
    """Only the one-shot ground size at a fixed horizon."""
    from hapx import api

    facts = api.translate(domain, problem)
    emit(**one_shot_size(facts, horizon, plan_consts(k, weak) | {"past_window": window}))


def job_config(domain: str, problem: str, narrative: str, horizon: int, options: list) -> None:
    """One shot with a narrative (what a re-plan solves), first model, given clingo options."""
    from hapx import api
    from hapx.solver import encodings, multishot

    facts = api.translate(domain, problem) + narrative
    consts = {"max_branch": 7, "strong_goals": 0, "max_actions": 1}
    start = time.perf_counter()
    found = multishot.solve_raw(
        facts,
        horizon,
        encodings.encoding_files(["hapx_base", "online", "explain"]),
        consts,
        options,
        limit=1,
    )
    emit(status="plan" if found else "no-plan", time_s=time.perf_counter() - start)


def job_horizon(domain: str, problem: str, k: int, horizon: int, weak: bool) -> None:
    """The one-shot ground size at a fixed horizon, then ``oneshot.solve_models`` there."""
    from hapx import api
    from hapx.planning import oneshot

    facts = api.translate(domain, problem)
    consts = plan_consts(k, weak)
    emit(**one_shot_size(facts, horizon, consts))
    start = time.perf_counter()
    models = oneshot.solve_models(facts, horizon, limit=1, consts=consts)
    emit(status="plan" if models else "no-plan", time_s=time.perf_counter() - start)


def job_online(
    domain: str,
    problem: str,
    world: str,
    k: int,
    max_horizon: int,
    budget: float,
    max_actions: int = 0,
    from_scratch: bool = False,
    timed: bool | None = None,
    window: int = -1,
) -> None:
    """One run of the online controller against a simulated world."""
    from hapx import api
    from hapx.control.settings import Settings
    from hapx.control.tree_control import Controller
    from hapx.worlds.simulated import SimulatedWorld

    facts = api.translate(domain, problem)
    settings = Settings(
        max_horizon=max_horizon,
        max_branch=k,
        max_actions=max_actions,
        budget=budget,
        from_scratch=from_scratch,
        timed=timed,
        past_window=window,
    )
    start = time.perf_counter()
    ctl = Controller(facts, SimulatedWorld(facts, world), settings)
    final = ctl.run()
    plans = [e for e in ctl.events if e["event"] == "plan"]
    emit(
        goal=final["event"] == "goal",
        reason=final.get("reason", ""),
        actions=[e["action"] for e in ctl.events if e["event"] == "exec"],
        replan_ms=ctl.replan_ms,
        decision_ms=ctl.decision_ms,
        first_plan_ms=plans[0]["ms"] if plans else None,
        horizons=[e["horizon"] for e in plans],
        time_s=time.perf_counter() - start,
        arrived=final.get("start"),
        timed=ctl.timed,
    )


def job_path_online(
    domain: str,
    problem: str,
    world: str,
    max_horizon: int,
    budget: float,
    max_actions: int = 0,
    window: int = -1,
    goals: list[str] | None = None,
    max_steps: int = 0,
    schedule: str = "shortest",
    options: list[str] | None = None,
    rolling: bool | None = None,
    act_seconds: float = 0.0,
    spans: bool = True,
    ahead: int | None = None,
    merge_still: bool = True,
    hints: bool = True,
) -> None:
    """One run of the path controller (hapx.control.path_control) against a simulated world
    (``act_seconds``: each step takes that long; the controller plans while acting;
    ``spans``, ``ahead`` (None: the default), ``merge_still``, ``hints``: Settings')."""
    from hapx import api
    from hapx.control.path_control import OnlineController
    from hapx.control.settings import Settings
    from hapx.solver.solve import TOTALS
    from hapx.worlds.simulated import SimulatedWorld

    facts = api.translate(domain, problem)
    settings = Settings(
        max_horizon=max_horizon,
        max_actions=max_actions,
        budget=budget,
        past_window=window,
        max_steps=max_steps,
        options=options or (),
        merge_still=merge_still,
        hints=hints,
        spans=spans,
        **({} if ahead is None else {"ahead": ahead}),
    )
    TOTALS.reset()
    start = time.perf_counter()
    ctl = OnlineController(facts, SimulatedWorld(facts, world, act_seconds=act_seconds),
                           settings, goals=goals or (),
                           schedule=schedule, rolling=rolling)
    final = ctl.run()
    plans = [e for e in ctl.events if e["event"] == "plan"]
    emit(
        goal=final["event"] == "goal",
        reason=final.get("reason", ""),
        actions=[e["action"] for e in ctl.events if e["event"] == "exec"],
        events=[
            e for e in ctl.events if e["event"] in ("postdicted", "explained", "goal", "failed")
        ],
        replan_ms=ctl.replan_ms,
        decision_ms=ctl.decision_ms,
        step_ms=ctl.step_ms,
        first_plan_ms=plans[0]["ms"] if plans else None,
        horizons=[e["horizon"] for e in plans],
        goals_reached=sum(1 for e in ctl.events if e["event"] == "goal"),
        time_s=time.perf_counter() - start,
        window=ctl.window,
        rolling=ctl.rolling_ok,
        ground_s=TOTALS.ground_ms / 1000,  # every grounder call of the run
        solve_s=TOTALS.solve_ms / 1000,  # every solve of the run
        update_s=sum(ctl.update_ms) / 1000,  # the state updates, grounding and solving
    )


def job_expand(domain: str, problem: str, max_horizon: int) -> None:
    """A strong plan by expansion (hapx.planning.expand), then its one-shot check, timed apart."""
    from hapx import api
    from hapx.planning import expand

    start = time.perf_counter()
    facts = api.translate(domain, problem)
    found = expand.expand(facts, max_horizon=max_horizon, time_limit=TIME_LIMIT)
    expanded = time.perf_counter() - start
    s = found.stats
    fields = dict(status=found.status, time_s=expanded, paths=s.paths, failed=s.failed,
                  memo=s.memo_hits, parallel=s.parallel, window=found.window)
    if found.tree is None:
        emit(**fields)
        return
    occ, splits = expand.assemble(found.tree)
    depth = found.tree.depth
    emit(**fields, leaves=found.tree.leaves, depth=depth, actions=len(occ),
         pieces=len(expand._pieces(found.tree, depth, expand.PIECE_LEAVES)))
    began = time.perf_counter()
    try:  # as plan_strong checks it: in pieces, in the pool
        plan = expand.check_split(facts, found.tree, depth, found.window)
        checked = "passed" if plan["status"] == "plan" else plan["status"]
    except expand.ExpansionError as err:
        checked = f"FAILED: {err}"
    emit(checked=checked, check_s=time.perf_counter() - began,
         total_s=time.perf_counter() - start)


def job_ground(domain: str, problem: str, max_actions: int) -> None:
    """The first path plan's program (rolling.lp, window 2) at the plan's horizon: its
    slices ground one call each, all in one call (a step(t) instance each, and one
    upto(hi) instance: Planner.extend's first call), and the same encodings ground
    one-shot (``-c horizon``); CPU milliseconds of the grounder, and the slice times."""
    from hapx import api
    from hapx.planning.explain import without_goals
    from hapx.planning.paths import ROLLING_ENCODINGS, reachability
    from hapx.planning.rolling import RollingPlanner
    from hapx.planning.state import rolling_consts, update
    from hapx.solver.encodings import encoding_files
    from hapx.solver.multishot import Planner
    from hapx.solver.solve import Solver

    facts = api.translate(domain, problem)
    goalless = without_goals(facts)
    consts = {"past_window": 2, "max_actions": max_actions, "exo_mod": 10, "max_exo": -1}
    state = update(goalless, None, [], 0, consts).state
    found = RollingPlanner(goalless, 2, consts, ()).plan(
        state, max_horizon=60, goal=reachability(facts).goal)
    horizon = found.plan.horizon + 2  # the rolling program's steps: the present is 2
    all_consts = {**rolling_consts(consts, 2), "show_past": 0}

    def cpu() -> float:
        return time.process_time() * 1000

    one_by_one = Planner(goalless, encoding_files(ROLLING_ENCODINGS), all_consts, (),
                         spans=False)
    slices = []
    for t in range(2, horizon + 1):  # the first slice is the present, step 2
        began = cpu()
        one_by_one.extend(t)
        slices.append(cpu() - began)
    # the first slice and a step(t) instance each, in one call
    together = Planner(goalless, encoding_files(ROLLING_ENCODINGS), all_consts, (),
                       spans=False)
    began = cpu()
    together.extend(horizon)
    one_call = cpu() - began
    spanned = Planner(goalless, encoding_files(ROLLING_ENCODINGS), all_consts, ())
    began = cpu()
    spanned.extend(horizon)  # one upto(horizon) instance (the default)
    span = cpu() - began
    oneshot = Solver({**all_consts, "horizon": horizon})
    oneshot.load(encoding_files(ROLLING_ENCODINGS))
    oneshot.add(goalless)
    began = cpu()
    oneshot.ground()
    emit(horizon=horizon, slices=[round(x, 1) for x in slices], one_call=one_call,
         span=span, oneshot=cpu() - began)


JOBS: dict[str, Callable[..., None]] = {
    "ground": job_ground,
    "expand": job_expand,
    "path_online": job_path_online,
    "plan": job_plan,
    "horizon": job_horizon,
    "size": job_size,
    "config": job_config,
    "online": job_online,
}


def child_main(spec: str) -> int:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
    job = json.loads(spec)
    try:
        JOBS[job.pop("job")](**job)
    except Exception as exc:  # recorded per instance, the run goes on
        emit(error=f"{type(exc).__name__}: {exc}".strip())
    return 0
