"""Property tests: the planner is sound under the possible-worlds semantics.

For random small problems (tests/strategies.py), every answer set that
``hapx.planning.oneshot.solve_models`` returns at horizons 1..3 is judged by the
reference (tests/reference.py): every ``knows(L,T,T1,B)`` holds at T in every
world that agrees with B's sensing results before T1, every occurrence is
executable in every world reaching it, and every goal leaf has the goal in
every world reaching it.
"""

from __future__ import annotations

import time

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hapx.planning.oneshot import solve_models  # never skipped: soundness is the release blocker
from tests.door import DOOR
from tests.reference import Problem, check_plan, failure_message, postdictive
from tests.strategies import GenProblem, problems

HORIZONS = (1, 2, 3)
MODELS = 5  # answer sets judged per horizon


def judge_all(gp: GenProblem, stats: dict | None = None, consts: dict | None = None) -> None:
    problem = Problem.from_facts(gp.facts)
    assert problem.worlds(), "generator made an inconsistent initial state"
    for h in HORIZONS:
        for plan in solve_models(gp.facts, h, limit=MODELS, consts=consts):
            report = check_plan(problem, plan)
            if report.violations:
                raise AssertionError(
                    f"horizon {h}:\n" + failure_message(problem, plan, report, report.violations)
                )
            if stats is not None:
                stats["plans"] += 1
                stats["vacuous"] += report.vacuous
                stats["knows"] += len(plan.get("knowledge", []))
                if plan.get("branches"):
                    stats["split"] += 1
                if any("ab_" in k["literal"] for k in plan["knowledge"]):
                    # abnormalities are only ever learnt by postdiction
                    stats["postdiction_ab"] += 1
                if plan.get("branches") and postdictive(plan):
                    stats["postdiction"] += 1


@settings(
    max_examples=220,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
@given(problems())
def test_planner_is_sound(gp: GenProblem) -> None:
    judge_all(gp)


@settings(
    max_examples=100,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
@given(problems(), st.sampled_from([1, 2]))
def test_planner_is_sound_with_a_past_window(gp: GenProblem, window: int) -> None:
    """-c past_window=W drops knowledge about steps more than W back: still sound."""
    judge_all(gp, consts={"past_window": window})


def test_generated_problems_have_branching_postdictive_plans() -> None:
    """The generator is not vacuous: plans with splits and postdiction occur."""
    stats = {
        "problems": 0,
        "plans": 0,
        "split": 0,
        "postdiction": 0,
        "postdiction_ab": 0,
        "vacuous": 0,
        "knows": 0,
    }

    @settings(max_examples=80, deadline=None, database=None, derandomize=True)
    @given(problems())
    def run(gp: GenProblem) -> None:
        stats["problems"] += 1
        judge_all(gp, stats)

    start = time.perf_counter()
    run()
    print(f"\nnon-vacuity sample: {stats} in {time.perf_counter() - start:.1f}s")
    assert stats["plans"] >= 20
    assert stats["split"] >= 10
    assert stats["postdiction"] >= 10
    assert stats["postdiction_ab"] >= 3


# -- robustness of the judge on arbitrary plan dicts --------------------------


@st.composite
def problem_and_plan(draw):
    gp = draw(problems())
    problem = Problem.from_facts(gp.facts)
    h = draw(st.integers(0, 3))
    lits = [str(f) for f in problem.fluents] + [f"neg({f})" for f in problem.fluents]
    nb = draw(st.integers(0, 3))
    branches = []
    for c in range(1, nb + 1):
        branches.append(
            {
                "step": draw(st.integers(0, max(h - 1, 0))),
                "parent": draw(st.integers(0, c - 1)),
                "child": c,
                "literal": draw(st.sampled_from(lits)),
            }
        )
    occ = [
        {
            "action": draw(st.sampled_from(gp.actions)),
            "step": draw(st.integers(0, h)),
            "branch": draw(st.integers(0, nb)),
        }
        for _ in range(draw(st.integers(0, 4)))
    ]
    knowledge = []
    for _ in range(draw(st.integers(0, 6))):
        t1 = draw(st.integers(0, h))
        knowledge.append(
            {
                "literal": draw(st.sampled_from(lits)),
                "step": draw(st.integers(0, t1)),
                "at": t1,
                "branch": draw(st.integers(0, nb)),
            }
        )
    leaves = [{"branch": b, "goal": draw(st.booleans())} for b in range(nb + 1)]
    plan = {
        "status": "plan",
        "horizon": h,
        "occurrences": occ,
        "branches": branches,
        "leaves": leaves,
        "knowledge": knowledge,
    }
    return problem, plan


@settings(max_examples=150, deadline=None, database=None)
@given(problem_and_plan())
def test_reference_judges_any_plan_dict(pp) -> None:
    problem, plan = pp
    report = check_plan(problem, plan)
    assert report.checked >= len(plan["knowledge"])
    assert all(
        v.kind in {"knows", "pre", "goal", "conflict", "structure"} for v in report.violations
    )
    report.format()


# -- the door example, every answer set ---------------------------------------



def test_door_every_answer_set_is_sound_and_postdiction_happens() -> None:
    problem = Problem.from_facts(DOOR)
    postdicted = set()
    for h in (1, 2, 3):
        for plan in solve_models(DOOR, h):
            report = check_plan(problem, plan)
            assert report.ok, failure_message(problem, plan, report, report.violations)
            postdicted |= {
                (k["literal"], k["step"], k["at"], k["branch"])
                for k in plan["knowledge"]
                if "ab_" in k["literal"]
            }
    # the seed's door: the failure branch learns the abnormality, the success
    # branch its absence, both about step 0 and known at step 2
    assert ("ab_doopen(d1)", 0, 2, 1) in postdicted
    assert ("neg(ab_doopen(d1))", 0, 2, 0) in postdicted
