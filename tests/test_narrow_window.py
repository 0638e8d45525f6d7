"""hapx.planning.window.NARROW_WINDOW: the past window 1 of a problem without conditional
effects (hasCond/2) and without exogenous actions.

Such a problem has nothing to postdict and nothing to explain; a wider window only
keeps knowledge about steps that no rule carries back to the present again, except
one case: a fluent sensed at a step at which an effect proposition changes it, whose
value there inertia carries back to the initial state while the window still reaches
it (and the oneof/or groups then tell about other fluents).  So:

* on random problems without conditions, every path plan of the window 2, its
  actions and assumed results forced on the window 1, knows no more there about
  the present (the narrow window never knows more) and its knowledge holds in every
  possible world (the reference);
* the case above, written down: the window 2 knows the oneof partner, the window 1
  does not (a loss the default accepts for a fifth of the program).
"""

from __future__ import annotations

from collections import Counter

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hapx.planning.window import NARROW_WINDOW, postdiction_window
from hapx.solver.encodings import encoding_files
from hapx.solver.multishot import solve_raw
from tests.reference import Problem, check_plan, failure_message
from tests.strategies import GenProblem, problems
from tests.test_fixed_past import _forced, _parts
from tests.test_paths import path_as_tree

PATH = encoding_files(["hapx_base", "path"])
CONSTS = {"max_branch": 0, "strong_goals": 0}


def _unconditional(gp: GenProblem) -> str:
    return "\n".join(line for line in gp.facts.splitlines()
                     if not line.startswith("hasCond(")) + "\n"


def test_the_narrow_window_knows_no_more_and_stays_sound() -> None:
    """Every path plan of the window 2 forced on the window 1: no more knowledge about
    the present there, and sound.  It compared many plans, most of them knowing the
    same."""
    seen: Counter[str] = Counter()

    @settings(max_examples=120, deadline=None, database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(problems(), st.integers(1, 3))
    def prop(gp: GenProblem, horizon: int) -> None:
        facts = _unconditional(gp)
        assert postdiction_window(facts) == NARROW_WINDOW
        problem = Problem.from_facts(facts.replace("sGoal(", "goal("))
        for atoms, _ in solve_raw(facts, horizon, PATH, {**CONSTS, "past_window": 2},
                                  limit=6):
            chosen, knows, _ = _parts(atoms)
            narrow = solve_raw(facts + _forced(chosen), horizon, PATH,
                               {**CONSTS, "past_window": NARROW_WINDOW}, limit=2)
            seen["models"] += 1
            if not narrow:  # the narrow window does not reach the goal with these actions
                seen["less"] += 1
                continue
            assert len(narrow) == 1
            _, knows1, _ = _parts(narrow[0][0])
            now2 = {k for k in knows if k[1] == k[2]}
            now1 = {k for k in knows1 if k[1] == k[2]}
            assert now1 <= now2, ("the narrow window knows more", facts, sorted(chosen),
                                  sorted(now1 - now2))
            seen["same" if now1 == now2 else "less"] += 1
            plan = path_as_tree(narrow[0][0], horizon)
            report = check_plan(problem, plan)
            assert not report.violations, failure_message(problem, plan, report,
                                                           report.violations)

    prop()
    assert seen["models"] >= 150, seen
    assert seen["same"] >= 100, seen


#: g and h: exactly one holds initially.  flip changes g (to false) and look senses g,
#: both at step 1, after a wait at step 0; fin reaches the goal beside them.  look's
#: result g (about step 1, before the change) is carried back to step 0, the initial
#: state, only while the window reaches step 0 from step 2: only a sensing result at
#: steps 1 to W-1 of a run is lost so.
CORNER = """
fl(g). fl(h). fl(w). fl(v).
oneof(1,g). oneof(1,h).
a(wait). hasEP(wait,ep(wait,0)). hasEff(ep(wait,0),w).
a(flip). hasEP(flip,ep(flip,0)). hasEff(ep(flip,0),neg(g)).
a(look). hasKP(look,g).
a(fin). hasEP(fin,ep(fin,0)). hasEff(ep(fin,0),v).
init(neg(w)). init(neg(v)).
goal(v).
"""


def test_the_case_a_wider_window_knows_more() -> None:
    chosen = {"occ(wait,0,0)", "occ(flip,1,0)", "occ(look,1,0)", "occ(fin,1,0)",
              "assumed(g,1,0)"}
    known = {}
    for window in (2, NARROW_WINDOW):
        found = solve_raw(CORNER + _forced(chosen), 2, PATH,
                          {**CONSTS, "past_window": window})
        assert len(found) == 1
        known[window] = {k[0] for k in _parts(found[0][0])[1] if k[1] == k[2] == 2}
    assert "neg(h)" in known[2]  # g held initially, so h did not
    assert "neg(h)" not in known[NARROW_WINDOW]
    assert known[NARROW_WINDOW] <= known[2]
