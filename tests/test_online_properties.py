"""Hypothesis: the online controller on random problems and random true worlds.

For every generated problem (tests/strategies.py) and a random initial state the
problem allows, the controller runs against the simulated world until goal or
failure.  Then:

* it ended (goal or failed), within its budget;
* the world never saw an action whose executability condition was false in the
  true state (the controller only executes what it knows to be executable, and
  what it knows is true);
* every knows/4 atom of the real branch in the plan it acted on last, about a step
  already lived through, is true in the real trajectory;
* re-solving the narrative one-shot: every executed action occurs in every answer
  set, and after sensed(L,T) no valid node knows the complement of L at T.
"""

from __future__ import annotations

import clingo
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hapx.control.tree_control import Controller, Settings
from hapx.solver.encodings import encoding_files
from hapx.solver.multishot import solve_raw
from hapx.worlds.simulated import SimulatedWorld
from tests.recorder import Recorder
from tests.reference import Problem, check_plan
from tests.strategies import GenProblem, problems
from tests.test_online_paths import true_state


def compl(lit: clingo.Symbol) -> clingo.Symbol:
    return lit.arguments[0] if lit.match("neg", 1) else clingo.Function("neg", [lit])


@settings(max_examples=60, deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(problems(), st.integers(0, 1 << 20))
def test_controller_acts_soundly(gp: GenProblem, pick: int) -> None:
    picked = true_state(gp, pick)
    if picked is None:
        return
    true = picked[1]
    world = Recorder(SimulatedWorld(gp.facts, true))
    ctl = Controller(gp.facts, world, Settings(max_horizon=4, max_branch=3, budget=30))
    final = ctl.run()
    assert final["event"] in ("goal", "failed"), final
    assert not world.failed, f"executed with a false precondition: {world.failed}\n{gp.facts}"
    model = ctl.model
    if model is None:
        return
    # knowledge in the nodes really lived through is true in the real world
    lived = set(ctl.path)
    for atom in model.atoms:
        if atom.match("knows", 4):
            lit, t, t1, b = atom.arguments[0], *(x.number for x in atom.arguments[1:])
            if (t1, b) in lived:
                assert world.world.holds(str(lit), t), (
                    f"unsound: {atom}, false in the real world at step {t}\n{gp.facts}\n{true}")
    # one-shot re-solve of the narrative
    narrative = "".join(f"{a}." for a in ctl.narrative)
    found = solve_raw(gp.facts + narrative, model.horizon,
                      encoding_files(["hapx_base", "online", "explain"]),
                      {"max_branch": 3, "strong_goals": 0}, limit=20)
    for atoms, _ in found:
        s = set(atoms)
        for a in ctl.narrative:
            if a.match("exec", 3):
                assert clingo.Function("occ", a.arguments) in s, f"{a} not committed"
        valid = {(x.arguments[0].number, x.arguments[1].number) for x in atoms if x.match("uBr", 2)}
        for a in ctl.narrative:
            if not a.match("sensed", 2):
                continue
            lit, t = a.arguments[0], a.arguments[1].number
            for x in atoms:
                if x.match("knows", 4) and x.arguments[0] == compl(lit) \
                        and x.arguments[1].number == t and x.arguments[2].number > t \
                        and (x.arguments[2].number, x.arguments[3].number) in valid:
                    raise AssertionError(f"after {a}, valid node knows {x}\n{gp.facts}")


@settings(max_examples=60, deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(problems(), st.integers(0, 1 << 20), st.integers(0, 3), st.booleans(), st.data())
def test_unexpected_changes_are_explained_soundly(gp: GenProblem, pick: int, when: int,
                                                  sign: bool, data) -> None:
    """An exogenous action really happens; whatever the controller abduces, its plan
    is sound once the abduced occurrences are taken as having happened, and never
    has more exogenous actions than the bound allows."""
    normal = [f for f in gp.fluents if not f.startswith("ab_")]
    target = data.draw(st.sampled_from(normal))
    effect = target if sign else f"neg({target})"
    facts = gp.facts + (f"a(exo). ea(exo). hasEP(exo,ep(exo,0)). hasEff(ep(exo,0),{effect}).\n")
    picked = true_state(GenProblem(facts, gp.fluents, gp.actions), pick)
    if picked is None:
        return
    true = picked[1]
    world = Recorder(SimulatedWorld(facts, true + f"happens(exo,{when})."))
    ctl = Controller(facts, world, Settings(max_horizon=5, max_branch=3, budget=30))
    final = ctl.run()
    assert final["event"] in ("goal", "failed"), final
    if ctl.model is None:
        return
    plan = ctl.model.plan
    assert plan["exogenous"] <= plan["horizon"] % 10, plan
    # online planning is weak planning: strong goals are planned for weakly
    weak = Problem.from_facts(facts.replace("sGoal(", "goal("))
    report = check_plan(weak, plan)
    assert report.ok, f"{report.format()}\nfacts:\n{facts}\nworld: {true} happens(exo,{when})"
