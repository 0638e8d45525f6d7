"""hapx_base.lp's constant fixed_past = 0 (what the path planner runs with).

With fixed_past = 0 no knowledge about past steps is kept about *fixed* fluents (no
effect proposition has an effect on them); knowsInit/3 carries what is known of them,
and the conditions of applied EPs are brought back from the present.  The claim of
hapx_base.lp is that this changes nothing a planner that reads the present sees:

* the same plans: every model of one setting, its actions and assumed sensing
  results forced on the other, is a model there too;
* the same knowledge about the present at every node (knows(L,T,T,B));
* no knowledge the seed's setting does not have (fixed_past = 0 derives a subset of
  knows/4), and what it derives holds in every possible world (the reference).

Random problems (tests/strategies.py) have abnormalities: fixed fluents that are the
conditions of effect propositions, so that the rule bringing a fixed condition back
from the present, and postdiction about it, are exercised (counted below).
"""

from __future__ import annotations

from collections import Counter

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hapx.solver.atoms import split_atom
from hapx.solver.encodings import encoding_files
from hapx.solver.multishot import solve_raw
from tests.reference import Problem, check_plan, failure_message
from tests.strategies import GenProblem, problems
from tests.test_paths import path_as_tree

PATH = encoding_files(["hapx_base", "path"])
TREE = encoding_files(["hapx_base"])
PATH_CONSTS = {"max_branch": 0, "strong_goals": 0}
TREE_CONSTS = {"max_branch": 3, "strong_goals": 0}

def _parts(atoms: list) -> tuple[set[str], set[tuple[str, int, int, int]], set[str]]:
    """The forced choices (occ/3, assumed/3), knows/4, and every other atom, printed."""
    chosen, knows, rest = set(), set(), set()
    for atom in atoms:
        text = str(atom)
        name, args = split_atom(text)
        if name in ("occ", "assumed"):
            chosen.add(text)
        elif name == "knows":
            knows.add((args[0], int(args[1]), int(args[2]), int(args[3])))
        else:
            rest.add(text)
    return chosen, knows, rest


def _forced(chosen: set[str]) -> str:
    """Constraints that make ``chosen`` exactly the occ/3 and assumed/3 atoms."""
    lines = [f"forced({atom})." for atom in sorted(chosen)]
    lines += [f":- not {atom}." for atom in sorted(chosen)]
    lines += [":- occ(A,T,B), not forced(occ(A,T,B)).",
              ":- assumed(L,T,B), not forced(assumed(L,T,B))."]
    return "\n".join(lines) + "\n"


def _fluent(lit: str) -> str:
    return lit[4:-1] if lit.startswith("neg(") else lit


def _facts(facts: str, name: str) -> list[list[str]]:
    """The arguments of the ``name`` facts (one fact a line)."""
    out = []
    for line in facts.splitlines():
        if line.strip():
            fact, args = split_atom(line.strip().rstrip("."))
            if fact == name:
                out.append(args)
    return out


def _initial(facts: str) -> set[str]:
    return {args[0] for args in _facts(facts, "init")}


def _fixed_condition_applied(atoms: list, facts: str, fixed: set[str]) -> bool:
    """Some EP of an action that occurs in the model (its shown occ/3) has a condition
    on a fixed fluent (the facts' hasEP/2 and hasCond/2)."""
    with_fixed = {args[0] for args in _facts(facts, "hasCond") if _fluent(args[1]) in fixed}
    actions = {args[0] for args in _facts(facts, "hasEP") if args[1] in with_fixed}
    return any(str(a.arguments[0]) in actions for a in atoms if a.match("occ", 3))


def _fixed_fluents(facts: str) -> set[str]:
    affected, fluents = set(), set()
    for line in facts.splitlines():
        name, args = split_atom(line.strip().rstrip("."))
        if name == "fl":
            fluents.add(args[0])
        elif name == "hasEff":
            lit = args[1]
            affected.add(_fluent(lit))
    return fluents - affected


def _compare(gp: GenProblem, files: list[str], consts: dict, horizon: int, seed: int,
             seen: Counter) -> None:
    """Every model of each setting, forced on the other: one model there, the same
    knowledge about the present, and knowledge of fixed_past = 0 within the seed's.
    ``seen`` counts the models compared, those in which an EP with a fixed condition
    was applied, and those in which a fixed fluent was learnt."""
    fixed = _fixed_fluents(gp.facts)
    problem = Problem.from_facts(gp.facts.replace("sGoal(", "goal("))
    for this, other in ((1, 0), (0, 1)):
        found = solve_raw(gp.facts, horizon, files, {**consts, "fixed_past": this},
                          [f"--seed={seed}"], limit=6)
        for atoms, _ in found:
            chosen, knows, _ = _parts(atoms)
            again = solve_raw(gp.facts + _forced(chosen), horizon, files,
                              {**consts, "fixed_past": other}, limit=2)
            assert len(again) == 1, (f"fixed_past={this} has a plan that fixed_past={other} "
                                     f"has {len(again)} times", gp.facts, sorted(chosen))
            _, knows2, _ = _parts(again[0][0])
            now = {k for k in knows if k[1] == k[2]}
            now2 = {k for k in knows2 if k[1] == k[2]}
            assert now == now2, ("knowledge about the present differs", gp.facts,
                                 sorted(chosen), sorted(now ^ now2))
            reduced, seeds = (knows, knows2) if this == 0 else (knows2, knows)
            assert reduced <= seeds, ("fixed_past=0 knows more than the seed's setting",
                                      gp.facts, sorted(reduced - seeds))
            seen["models"] += 1
            if _fixed_condition_applied(atoms, gp.facts, fixed):
                seen["fixed_conditions"] += 1
            if any(_fluent(k[0]) in fixed and k[1] > 0 and k[0] not in _initial(gp.facts)
                   for k in now):
                seen["fixed_learnt"] += 1  # a fixed fluent learnt on the way
            if files == PATH and this == 0:  # the reference judges the reduced setting
                plan = path_as_tree(atoms, horizon)
                report = check_plan(problem, plan)
                assert not report.violations, failure_message(problem, plan, report,
                                                               report.violations)


def test_fixed_past_changes_no_path_plan_and_no_present_knowledge() -> None:
    """The path encoding.  It compared models in which an EP with a fixed condition was
    applied, and some in which a fixed fluent was learnt (sensed or postdicted)."""
    seen: Counter[str] = Counter()

    @settings(max_examples=100, deadline=None, database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(problems(), st.integers(1, 3), st.integers(0, 1000))
    def prop(gp: GenProblem, horizon: int, seed: int) -> None:
        _compare(gp, PATH, {**PATH_CONSTS, "past_window": 2}, horizon, seed, seen)

    prop()
    assert seen["models"] >= 150, seen
    assert seen["fixed_conditions"] >= 30, seen
    assert seen["fixed_learnt"] >= 5, seen


def test_fixed_past_changes_no_tree_plan_and_no_present_knowledge() -> None:
    """The tree encoding (branches up to 3).  It compared models, some in which an EP
    with a fixed condition was applied."""
    seen: Counter[str] = Counter()

    @settings(max_examples=40, deadline=None, database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(problems(), st.integers(1, 3), st.integers(0, 1000))
    def prop(gp: GenProblem, horizon: int, seed: int) -> None:
        _compare(gp, TREE, TREE_CONSTS, horizon, seed, seen)

    prop()
    assert seen["models"] >= 30, seen


#: An EP whose fixed condition is learnt two steps after it was applied: prep readies,
#: act0 opens when ``lit`` holds, look senses ``lit``.  The plan prep, act0, look knows
#: the door open at step 3 only if ``lit``, sensed at 2, is known about step 1 as well:
#: backward inertia with fixed_past = 1, the rule that brings a fixed condition back
#: from the present with fixed_past = 0.  (The initial step is out of the window by
#: then, so knowsInit/3 does not give it either.)
LATE_CONDITION = """
fl(lit). fl(open). fl(ready).
a(prep). hasEP(prep,ep(prep,0)). hasEff(ep(prep,0),ready).
a(act0). hasPre(act0,ready). hasEP(act0,ep(act0,0)). hasCond(ep(act0,0),lit).
hasEff(ep(act0,0),open).
a(look). hasKP(look,lit).
init(neg(open)). init(neg(ready)).
goal(open).
"""


def _plans(fixed_past: int) -> set[frozenset[str]]:
    found = solve_raw(LATE_CONDITION, 3, PATH,
                      {**PATH_CONSTS, "past_window": 2, "fixed_past": fixed_past})
    return {frozenset(_parts(atoms)[0]) for atoms, _ in found}


def test_a_fixed_condition_learnt_later_is_brought_back() -> None:
    late = frozenset({"occ(prep,0,0)", "occ(act0,1,0)", "occ(look,2,0)", "assumed(lit,2,0)"})
    seeds = _plans(1)
    assert late in seeds
    assert _plans(0) == seeds
