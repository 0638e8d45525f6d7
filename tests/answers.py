"""The union and the intersection of all answer sets of a multi-shot program at one
horizon, for tests that compare two ways of building a program.

``consequences`` asks clasp (its brave and cautious enumeration modes: each one final
model, whatever order the search takes); ``enumerated`` takes every answer set.
clasp's modes may leave out an atom that is true in every answer set, and which atoms
depends on how the program was ground: two programs with the same single answer set
can report different consequences.  Where the programs have few answer sets,
``enumerated`` is the exact comparison."""

from __future__ import annotations

import clingo

from hapx.planner import Planner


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
