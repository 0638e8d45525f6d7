"""The small Python API that a robot program calls (``tools/run.py`` is a shell over it).

    from hapx.api import translate, plan_problem
    facts = translate("domains/door/domain.pddl", "domains/door/problem.pddl")
    plan = plan_problem("domains/door/domain.pddl", "domains/door/problem.pddl", max_horizon=6)
    plan["status"], plan["occurrences"], plan["knowledge"]

Errors in the input raise ``translator.InputError`` (file, line, column, message).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from hapx import planner


def translate(domain: str, problem: str, closed_init: bool | None = None) -> str:
    """The ASP facts (SPEC §2) of a domain and problem file; warnings go to stderr."""
    import sys

    from translator import translate_files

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
) -> dict:
    """Plan for facts that are already translated."""
    names = ["hapx_base"]
    if "requestable(" in facts:  # exogenous actions a plan may request, with their bound
        names += ["explain", "request"]
    if optimize:
        names.append("quality")
    consts = {
        "max_branch": max_branch,
        "max_actions": max_actions,
        "strong_goals": 0 if weak else 1,
    }
    return planner.plan(
        facts,
        horizon=horizon,
        max_horizon=max_horizon,
        encodings=planner.encoding_files(names),
        consts=consts,
        options=options,
        time_limit=time_limit,
        progress=progress,
    )
