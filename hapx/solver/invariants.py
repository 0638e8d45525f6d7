"""The mutex groups of a problem, as encodings/invariants.lp proves them.

The Python side asks the program rather than repeating its induction: the one
definition of which oneof groups every action keeps at most one (``mutex``) and
exactly one (``one``) is the logic program's.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import clingo

from hapx.solver.encodings import ENCODINGS
from hapx.solver.solve import quiet

#: compl/2, which invariants.lp reads from the file that includes it
_COMPL = "compl(F,neg(F)) :- fl(F).\ncompl(neg(F),F) :- fl(F).\n"


@dataclass(frozen=True)
class Groups:
    """The oneof groups (their ids as printed) that are mutex, and exactly-one."""

    mutex: frozenset[str]
    one: frozenset[str]


@lru_cache(maxsize=8)
def groups_of(facts: str) -> Groups:
    ctl = clingo.Control(["--warn=none"], logger=quiet)
    ctl.load(str(ENCODINGS / "invariants.lp"))
    ctl.add("base", [], facts + _COMPL)
    ctl.ground([("base", [])])
    mutex: set[str] = set()
    one: set[str] = set()
    with ctl.solve(yield_=True) as models:
        for model in models:
            for sym in model.symbols(atoms=True):
                if sym.name == "mutexGroup":
                    mutex.add(str(sym.arguments[0]))
                elif sym.name == "oneGroup":
                    one.add(str(sym.arguments[0]))
    return Groups(frozenset(mutex), frozenset(one))
