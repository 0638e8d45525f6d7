"""The union and the intersection of all answer sets of a multi-shot program at one
horizon (clingo's brave and cautious consequences: each one final model, whatever
order the search takes), for tests that compare two ways of building a program."""

from __future__ import annotations

import clingo

from hapx.solver.multishot import Planner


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
