"""The small Python API that a robot program calls (``tools/run.py`` is a shell over it).

    from hapx.api import translate, plan_problem
    facts = translate("domains/door/domain.pddl", "domains/door/problem.pddl")
    plan = plan_problem("domains/door/domain.pddl", "domains/door/problem.pddl", max_horizon=6)
    plan["status"], plan["occurrences"], plan["knowledge"]

Errors in the input raise ``translator.InputError`` (file, line, column, message); a
malformed fact set given to ``plan_facts`` raises ``hapx.model.errors.FactError``, one.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence
from typing import Any

from hapx.model.errors import check_facts
from hapx.model.plan import with_graph
from hapx.model.problem import problem_of
from hapx.planning import oneshot
from hapx.solver.encodings import program
from translator import translate_files


def translate(domain: str, problem: str, closed_init: bool | None = None) -> str:
    """The ASP facts (SPEC §2) of a domain and problem file; warnings go to stderr."""


    translation = translate_files(domain, problem, closed_init=closed_init)
    for warning in translation.warnings:  # e.g. a problem for a misspelt domain name
        print(warning, file=sys.stderr)
    return translation.program


def plan_problem(
    domain: str, problem: str, *, closed_init: bool | None = None, **options: Any
) -> dict:
    """Translate and plan (``options`` as for ``plan_facts``); the SPEC §3 plan object."""
    return plan_facts(translate(domain, problem, closed_init), **options)


def plan_facts(
    facts: str,
    *,
    horizon: int | None = None,
    max_horizon: int = 12,
    max_branch: int = 7,
    max_actions: int = 0,
    weak: bool = False,
    optimize: bool = False,
    options: Sequence[str] = (),
    time_limit: float | None = None,
    progress: Callable[[str], None] | None = None,
    one_shot: bool | None = None,
    past_window: int = -1,
    workers: int | None = None,
    ray: bool = False,
    address: str | None = None,
) -> dict:
    """Plan for facts that are already translated.

    Strong goals (sGoal/1 facts, not ``weak``) are planned by expansion (hapx.planning.expand:
    path plans from the open nodes, the tree checked by the one-shot encodings);
    ``one_shot=True`` grounds the whole tree at once instead (hapx.planning.oneshot), as does
    a weak goal.  ``optimize`` needs the one-shot planner: it is used when the
    problem is small enough (``one_shot_fits``); otherwise the plan comes from
    expansion, not optimised, and ``progress`` says so.  ``past_window``: -1 lets
    the one-shot planner keep the whole past and expansion choose its window
    (hapx.planning.window.postdiction_window).  ``workers``: the expansion's processes
    (None: up to 2); ``ray`` (or an ``address``): Ray actors instead, of a local Ray or
    of the cluster at ``address`` (hapx.raylayer.RayRunner).  The plan is the same
    either way."""
    # malformed facts: their messages (FactError, an InputError), not an empty answer
    check_facts(facts, {"max_branch": max_branch, **({"horizon": horizon} if horizon else {})})
    if one_shot is None:
        one_shot = weak or not has_strong_goals(facts)
        if optimize and not one_shot:
            fits, why = one_shot_fits(facts)
            one_shot = fits
            if not fits and progress:
                progress(f"--optimize: {why}; planning by expansion, not optimised")
    if not one_shot:
        # imported here: the expansion brings its process pool (multiprocessing), which
        # a program that only plans weak plans or controls online never needs
        from hapx.planning import expand
        from hapx.planning.pool import default_workers

        pool = None
        if ray or address is not None:
            from hapx.raylayer import RayRunner

            pool = RayRunner(default_workers() if workers is None else workers, address)
        try:
            return expand.plan_strong(
                facts,
                horizon=horizon,
                max_horizon=max_horizon,
                past_window=past_window if past_window > 0 else None,
                consts={"max_actions": max_actions},
                time_limit=time_limit,
                workers=workers,
                progress=progress,
                pool=pool,
            )
        finally:
            if pool is not None:
                pool.close()
    if past_window > 0:
        options = [*options, "-c", f"past_window={past_window}"]
    # exogenous actions a plan may request, with their bound
    mode = "plan-requests" if problem_of(facts).requestable else "plan"
    consts = {
        "max_branch": max_branch,
        "max_actions": max_actions,
        "strong_goals": 0 if weak else 1,
    }
    return with_graph(oneshot.plan(
        facts,
        horizon=horizon,
        max_horizon=max_horizon,
        encodings=program(mode, optimize=optimize),
        consts=consts,
        options=options,
        time_limit=time_limit,
        progress=progress,
    ), facts)


#: The one-shot optimiser grounds every action at every step in every branch: up to
#: this many ground actions it is used for ``--optimize``.  Small domains fit under
#: it; in a larger one the one-shot planner may not find a strong plan with many
#: leaves in reasonable time (bench/run.py section "expand" compares it with
#: expansion).
ONE_SHOT_MAX_ACTIONS = 60


def has_strong_goals(facts: str) -> bool:
    return bool(problem_of(facts).strong_goals)


def one_shot_fits(facts: str) -> tuple[bool, str]:
    """Whether the one-shot planner is worth trying (for ``--optimize``), and why not."""
    actions = len(problem_of(facts).all_actions)
    if actions <= ONE_SHOT_MAX_ACTIONS:
        return True, ""
    return False, (
        f"{actions} ground actions are too many for the one-shot optimiser "
        f"(at most {ONE_SHOT_MAX_ACTIONS})"
    )
