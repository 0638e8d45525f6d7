"""The union and the intersection of all answer sets of a multi-shot program at one
horizon, for tests that compare two ways of building a program.

``consequences`` asks clasp (its brave and cautious enumeration modes: each one final
model, whatever order the search takes); ``enumerated`` takes every answer set.
clasp's modes may leave out an atom that is true in every answer set, and which atoms
depends on how the program was ground: two programs with the same single answer set
can report different consequences.  Where the programs have few answer sets,
``enumerated`` is the exact comparison.  ``case_study_first_path`` is a program both
tests/test_incremental.py and tests/test_spans.py build."""

from __future__ import annotations

from pathlib import Path

import clingo

from hapx import api
from hapx.planning.explain import without_goals
from hapx.planning.state import update
from hapx.solver.multishot import Planner

ROOT = Path(__file__).resolve().parents[1]


def case_study_first_path() -> tuple[str, dict, str]:
    """The case study's path program from the initial state, as the path controller
    builds it first: (facts, constants, the state's facts); its first plans have 7
    steps."""
    facts = api.translate(str(ROOT / "domains/baall/domain.pddl"),
                          str(ROOT / "domains/baall/problem.pddl"))
    consts = {"past_window": 2, "max_actions": 1, "exo_mod": 10, "max_exo": -1}
    state = update(without_goals(facts), None, [], 0, consts).state
    path = {**consts, "start": 0, "max_branch": 0, "strong_goals": 0, "weak_path": 0,
            "show_past": 0}
    return facts, path, state.facts()


def consequences(planner: Planner, horizon: int) -> list[frozenset[str] | None]:
    """[brave, cautious] at ``horizon``; None for both when there is no answer set."""
    out: list[frozenset[str] | None] = []
    conf = planner.ctl.configuration.solve
    for mode in ("brave", "cautious"):
        conf.enum_mode = mode
        conf.models = 0
        last: list[frozenset[str] | None] = [None]

        def keep(m: clingo.Model, last: list = last) -> None:
            last[0] = frozenset(str(s) for s in m.symbols(atoms=True))

        planner.solve(horizon, on_model=keep)
        out.append(last[0])
    return out


def enumerated(planner: Planner, horizon: int) -> list[frozenset[str] | None]:
    """[brave, cautious] at ``horizon`` over every answer set (any cost, when the
    program optimises); None for both when there is none."""
    conf = planner.ctl.configuration.solve
    conf.models = 0
    conf.opt_mode = "enum"
    union: set[str] = set()
    common: list[frozenset[str]] = []

    def keep(m: clingo.Model) -> None:
        atoms = frozenset(str(s) for s in m.symbols(atoms=True))
        union.update(atoms)
        common[:] = [common[0] & atoms] if common else [atoms]

    planner.solve(horizon, on_model=keep)
    if not common:
        return [None, None]
    return [frozenset(union), common[0]]
