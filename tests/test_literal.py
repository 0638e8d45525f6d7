"""The literal h-approximation (encodings/hpx.lp) and the optimised one
(encodings/hapx_base.lp) have the same answer sets, projected on the shown atoms.

Two ways of comparing, both one-shot clingo with the same facts and constants:

- *every answer set*, where there are few enough: the two sets of shown-atom sets
  are equal (random problems at horizons 1-3, the door);
- *plan by plan*, where there are too many to list (the wheelchair's flat, the
  shared benchmarks): a plan of one program (its occ/3 atoms, the first model of a
  solve with a random seed) is imposed on the other, which must have exactly one
  answer set with it, and the same shown atoms.  Each benchmark gets an extra action
  ``finish`` (no precondition) that makes the goal true, so that every prefix of
  actions before it is a plan and the knowledge of the benchmark's own fluents is
  compared at small horizons, where its own goal is out of reach.
"""

from __future__ import annotations

import os
from collections import Counter
from pathlib import Path

import clingo
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hapx.api import translate
from tests.strategies import GenProblem, problems

REPO = Path(__file__).resolve().parents[1]
LITERAL = str(REPO / "encodings" / "hpx.lp")
OPTIMISED = str(REPO / "encodings" / "hapx_base.lp")
#: at most this many answer sets are listed; beyond, the programs are compared plan by plan
CAP = 400


def _control(files: list[str], facts: str, consts: dict[str, int], args=()) -> clingo.Control:
    ctl = clingo.Control(["--warn=none", *args,
                          *[f"-c{k}={v}" for k, v in consts.items()]])
    for f in files:
        ctl.load(f)
    ctl.add("base", [], facts)
    ctl.ground([("base", [])])
    return ctl


def answer_sets(files: list[str], facts: str, consts: dict[str, int],
                cap: int = CAP) -> set[frozenset[str]] | None:
    """Every answer set's shown atoms; None when there are more than ``cap``."""
    ctl = _control(files, facts, consts, [f"--models={cap + 1}", "--project=show"])
    out: set[frozenset[str]] = set()
    ctl.solve(on_model=lambda m: out.add(frozenset(str(s) for s in m.symbols(shown=True))))
    return None if len(out) > cap else out


def sample(files: list[str], facts: str, consts: dict[str, int],
           seeds: int) -> list[frozenset[str]]:
    """The first answer set of solves with random decisions, one a seed."""
    out = []
    for seed in range(seeds):
        ctl = _control(files, facts, consts, [f"--seed={seed}", "--rand-freq=0.5"])
        with ctl.solve(yield_=True) as models:
            for model in models:
                out.append(frozenset(str(s) for s in model.symbols(shown=True)))
                break
    return out


def imposed(files: list[str], facts: str, consts: dict[str, int],
            shown: frozenset[str]) -> list[frozenset[str]]:
    """The answer sets of ``files`` with exactly the occurrences of ``shown``."""
    occ = sorted(a for a in shown if a.startswith("occ("))
    plan = "".join(f"planned({a[4:-1]}).\n" for a in occ)
    plan += ":- occ(A,T,B), not planned(A,T,B).\n:- planned(A,T,B), not occ(A,T,B).\n"
    ctl = _control(files, facts + plan, consts, ["--models=0"])
    out: list[frozenset[str]] = []
    ctl.solve(on_model=lambda m: out.append(frozenset(str(s) for s in m.symbols(shown=True))))
    return out


def compare(facts: str, consts: dict[str, int], counts: Counter, seeds: int = 6,
            cap: int = CAP) -> None:
    lit = answer_sets([LITERAL], facts, consts, cap)
    opt = answer_sets([OPTIMISED], facts, consts, cap)
    if lit is not None and opt is not None:
        assert lit == opt, (facts, consts, sorted(lit ^ opt, key=len)[:2])
        counts["listed"] += 1
        counts["answer sets"] += len(lit)
        counts["no plan"] += not lit
        return
    assert lit is None and opt is None, (facts, consts, "one program has more answer sets")
    counts["by plan"] += 1
    for mine, other in ((LITERAL, OPTIMISED), (OPTIMISED, LITERAL)):
        for model in sample([mine], facts, consts, seeds):
            there = imposed([other], facts, consts, model)
            assert there == [model], (facts, consts, sorted(model), there and sorted(there[0]))
            counts["plans imposed"] += 1


def test_random_problems_have_the_same_answer_sets() -> None:
    counts: Counter[str] = Counter()

    @settings(max_examples=int(os.environ.get("HAPX_EXAMPLES", "150")), deadline=None,
              database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(problems(), st.integers(1, 3), st.integers(0, 2), st.booleans())
    def same(gp: GenProblem, horizon: int, branches: int, finish: bool) -> None:
        # with finish (below), every prefix of actions before it is a plan
        facts = _with_finish(gp.facts) if finish else gp.facts
        compare(facts, {"horizon": horizon, "max_branch": branches}, counts, cap=40)

    same()
    print(f"\nliteral against optimised: {dict(counts)}")
    assert counts["listed"] >= 100, counts
    assert counts["answer sets"] >= 300, counts
    assert counts["listed"] - counts["no plan"] >= 20, counts
    assert counts["plans imposed"] >= 150, counts


def test_the_door_has_the_same_answer_sets() -> None:
    facts = translate("domains/door/domain.pddl", "domains/door/problem.pddl")
    counts: Counter[str] = Counter()
    for horizon in range(1, 5):
        compare(facts, {"horizon": horizon, "max_branch": 2}, counts)
    assert counts["answer sets"] >= 10, counts


FINISH = "fl(hapxdone). a(finish). hasEP(finish,ep(finish,0)). " \
         "hasEff(ep(finish,0),hapxdone). init(neg(hapxdone)). goal(hapxdone).\n"


def _with_finish(facts: str) -> str:
    kept = [line for line in facts.splitlines()
            if not line.startswith(("goal(", "sGoal("))]
    return "\n".join(kept) + "\n" + FINISH


@pytest.mark.parametrize("name", ["baall", "door-strong"])
def test_the_case_study_agrees_plan_by_plan(name: str) -> None:
    files = {"baall": ("domains/baall/domain.pddl", "domains/baall/problem.pddl"),
             "door-strong": ("domains/door/domain.pddl", "domains/door/problem.pddl")}[name]
    facts = _with_finish(translate(*files))
    counts: Counter[str] = Counter()
    for horizon in (2, 3):
        compare(facts, {"horizon": horizon, "max_branch": 2, "max_actions": 1}, counts)
    assert counts["plans imposed"] + counts["answer sets"] >= 10, counts


BENCHMARKS = ["blocks2", "colorballs2-2", "doors5", "localize5", "medpks010", "unix1",
              "wumpus05"]


@pytest.mark.parametrize("name", BENCHMARKS)
def test_the_shared_benchmarks_agree_plan_by_plan(name: str, contingent: Path) -> None:
    d = contingent / name
    facts = _with_finish(translate(str(d / "domain.pddl"), str(d / "problem.pddl")))
    counts: Counter[str] = Counter()
    compare(facts, {"horizon": 2, "max_branch": 1, "max_actions": 1}, counts, seeds=4)
    # medpks010 has few plans of two steps: its actions need what only sensing tells
    assert counts["plans imposed"] + counts["answer sets"] >= 3, counts
