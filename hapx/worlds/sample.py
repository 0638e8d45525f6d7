"""True initial states drawn from a problem's own uncertainty (``sweep --sample N``).

A state is a set of fluents true at step 0 that the problem allows: every ``init``
literal holds, exactly one literal of each ``oneof`` group, at least one of each
``orClause``; the fluents the problem leaves unknown otherwise are free.  The states
are random models of ``STATE_PROGRAM`` (clasp with random decisions and signs, seeds
1, 2, ...), distinct ones kept in the order found: the same facts give the same
states, so a sweep's state N is the same state on every run.
"""

from __future__ import annotations

from hapx.solver.solve import Solver

__all__ = ["STATE_PROGRAM", "sample_states", "world_text"]

STATE_PROGRAM = """
{ bench_true(F) } :- fl(F).
bench_holds(F) :- bench_true(F).
bench_holds(neg(F)) :- fl(F), not bench_true(F).
:- init(L), not bench_holds(L).
:- oneof(G,_), #count { L : oneof(G,L), bench_holds(L) } != 1.
:- orClause(G,_), not bench_holds(L) : orClause(G,L).
#show bench_true/1.
"""

#: Seeds tried per state asked for: a problem with fewer distinct states than asked
#: gives the ones found within ``count * TRIES`` seeds.
TRIES = 10


def sample_states(facts: str, count: int) -> list[list[str]]:
    """Up to ``count`` distinct true initial states (each its true fluents, sorted)."""
    states: list[list[str]] = []
    for seed in range(1, TRIES * count + 1):
        opts = [f"--seed={seed}", "--rand-freq=1", "--sign-def=rnd"]
        solver = Solver(given_options=opts, models=1, defaults=False)
        solver.add(facts + STATE_PROGRAM)
        solver.ground()
        res = solver.solve()
        if not res.found:
            break
        state = sorted(str(s.arguments[0]) for s in res.atoms)
        if state not in states:
            states.append(state)
        if len(states) == count:
            break
    return states


def world_text(state: list[str]) -> str:
    """The world file (SPEC §3) of a state: ``true(F).`` for each of its fluents."""
    return "".join(f"true({f}).\n" for f in state)
