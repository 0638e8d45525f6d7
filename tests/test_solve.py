"""The solver layer (hapx/solver/solve.py) and the typed plan (hapx/model/plan.py)."""

from __future__ import annotations

import threading

import clingo
import pytest

from hapx.model.plan import Plan
from hapx.solver.solve import (
    NO_PLAN,
    PLAN,
    TIMEOUT,
    Solver,
    facts_of,
    options,
    split_dl_options,
)

#: A pigeon-hole problem: 14 pigeons, 13 holes.  No model, and clasp needs far longer than
#: the tests wait to prove it (minutes), so a short time-out always ends the search.
PIGEONS = """
p(1..14). h(1..13).
1 { in(P,H) : h(H) } 1 :- p(P).
:- in(P,H), in(Q,H), P < Q.
"""


def solver_for(program: str, **kw) -> Solver:
    solver = Solver(**kw)
    solver.add(program)
    solver.ground()
    return solver


def test_plan_no_plan_and_constants() -> None:
    res = solver_for("a(n). b :- a(3).", consts={"n": 3}).solve()
    assert res.status == PLAN and res.found
    assert clingo.Function("b") in res.atoms
    assert solver_for(":- not c. {c} :- d.").solve().status == NO_PLAN


def test_timeout_and_interrupt_end_as_timeout() -> None:
    res = solver_for(PIGEONS).solve(timeout=0.2)
    assert res.status == TIMEOUT and not res.atoms
    solver = solver_for(PIGEONS)
    threading.Timer(0.2, solver.interrupt).start()
    res = solver.solve()  # no time-out of its own: only the interrupt ends it
    assert res.status == TIMEOUT


def test_on_model_may_stop_and_all_models_are_kept() -> None:
    solver = Solver(models=0)
    solver.add("{a; b; c}.")
    solver.ground()
    res = solver.solve(keep="all")
    assert res.status == PLAN and len(res.models) == 8
    seen: list[int] = []
    res = solver.solve(on_model=lambda m: seen.append(1) or False)
    assert res.status == PLAN and seen == [1]  # stopped after the first: not a time-out


def test_settle_keeps_the_best_model_so_far() -> None:
    """Optimisation with a budget: the search stops ``settle`` seconds after the first
    model, the best model found by then is the result (a plan, not a time-out)."""
    program = PIGEONS.replace("p(1..14)", "p(1..13)") + "#minimize { H,P : in(P,H) }."
    res = solver_for(program).solve(settle=0.3, timeout=30)
    assert res.status == PLAN and res.cost


def test_good_enough_ends_the_optimisation_at_that_cost() -> None:
    """``good_enough`` (clasp's --opt-stop): the search ends at the first model whose
    cost is at most the bound, without looking for cheaper ones; the next solve of the
    same Control, without it, optimises to the end."""
    # the domain heuristic makes the first model the dearest: a, b and c all true
    program = """{a; b; c}. :- not a, not b, not c.
    #minimize { 1,X : chosen(X) }. chosen(a) :- a. chosen(b) :- b. chosen(c) :- c.
    #heuristic a. [1,true] #heuristic b. [1,true] #heuristic c. [1,true]"""
    costs: list[list[int]] = []
    solver = solver_for(program)
    res = solver.solve(on_model=lambda m: costs.append(list(m.cost)), read=None,
                       good_enough=(2,))
    assert res.status == PLAN and costs == [[3], [2]]
    costs.clear()
    assert solver.solve(on_model=lambda m: costs.append(list(m.cost)), read=None).found
    assert costs[-1] == [1]


def test_options_the_callers_win() -> None:
    assert options(()) == ["--heuristic=Domain"]
    assert options(["--heuristic=Vsids", "-t", "2"]) == ["--heuristic=Vsids", "-t", "2"]
    assert split_dl_options(["--propagate=full", "--no-rdl", "-t", "2"]) == (
        [("propagate", "full"), ("rdl", "no")], ["-t", "2"])


def test_difference_logic_values() -> None:
    solver = solver_for("&diff { x - 0 } >= 5. &diff { x - y } <= -2.", theory=True)
    res = solver.solve()
    assert res.status == PLAN
    assert res.values["x"] >= 5 and res.values["x"] - res.values["y"] <= -2


def test_parts_with_arguments() -> None:
    solver = Solver()
    solver.add("q(k).", part="step", params=["k"])
    solver.ground([("step", [1]), ("step", [clingo.Number(2)])])
    assert {clingo.Function("q", [clingo.Number(k)]) for k in (1, 2)} <= set(solver.solve().atoms)


def test_facts_of_reads_once_per_text() -> None:
    text = "goal(open(d1)). goal(neg(ab(d1))). a(doopen(d1)). hasPre(doopen(d1),at(x)).\n"
    read = facts_of(text)
    assert read is facts_of(text)  # ground once per process
    assert read.strings("goal") == ["neg(ab(d1))", "open(d1)"]
    assert [(str(a), str(p)) for a, p in read.args("hasPre", 2)] == [("doopen(d1)", "at(x)")]
    assert read.atoms("nothing", 3) == []


def test_bad_program_raises() -> None:
    with pytest.raises(RuntimeError):
        Solver().add("a :- b(.")


#: The door plan of tests/test_render.py's shape: a split at step 1 into branch 1.
DOOR = {
    "status": "plan", "horizon": 3, "strength": 50,
    "occurrences": [
        {"action": "doopen(d1)", "step": 0, "branch": 0},
        {"action": "senseopen(d1)", "step": 1, "branch": 0},
        {"action": "drive(d1)", "step": 2, "branch": 0},
        {"action": "doopen(d1)", "step": 2, "branch": 1},
    ],
    "branches": [{"step": 1, "parent": 0, "child": 1, "literal": "neg(open(d1))"}],
    "leaves": [{"branch": 0, "goal": True}, {"branch": 1, "goal": False}],
    "knowledge": [
        {"literal": "ab_doopen(d1)", "step": 0, "at": 2, "branch": 1},
        {"literal": "neg(ab_doopen(d1))", "step": 0, "at": 2, "branch": 0},
        {"literal": "open(d1)", "step": 2, "at": 2, "branch": 0},
    ],
}


def test_plan_tree_operations() -> None:
    plan = Plan(DOOR)
    assert plan.found and plan.horizon == 3
    assert plan.actions_at(2, 0) == ["drive(d1)"] and plan.actions_at(2, 1) == ["doopen(d1)"]
    assert plan.children(1, 0) == [(1, "neg(open(d1))")] and plan.children(0, 0) == []
    assert plan.actions_from(1, 0) == [(1, "senseopen(d1)"), (2, "drive(d1)")]
    assert plan.actions_from(0, 1) == [(2, "doopen(d1)")]
    assert plan.splits == [(1, 0, 1)]
    assert plan.path_to(3, 1) == [(0, 0), (1, 0), (2, 1), (3, 1)]
    assert plan.path_to(3, 0) == [(0, 0), (1, 0), (2, 0), (3, 0)]
    assert plan.below(0, 0) == {0, 1} and plan.below(2, 1) == {1}
    assert plan.reaches_goal_below(1, 0) and not plan.reaches_goal_below(2, 1)
    assert plan.goal_leaves == [0]
    assert plan.postdictions(1, {"ab_doopen(d1)"}) == [("ab_doopen(d1)", 0, 2)]
    assert plan.postdictions(1, set()) == []  # abnormal/1 says what a postdiction is about
    root = plan.tree()
    assert root is not None and (root.step, root.branch) == (0, 0)
    split = root.next
    assert split is not None and [lit for lit, _ in split.outcomes] == [
        "open(d1)", "neg(open(d1))"]
    assert Plan({"status": "no-plan", "horizon": 4}).tree() is None
