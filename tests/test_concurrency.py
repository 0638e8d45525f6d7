"""SPEC §4's concurrency rule: several EPs of one action with one effect literal, and
complementary EPs applied at one node where a mutex group keeps them apart.

* ``encodings/invariants.lp`` finds the mutex groups by invariant synthesis; every group
  it claims is checked here by brute force, over every state reachable from every
  possible world (single actions and pairs of actions at one step, as the plans may
  have them).
* The planner on problems in localize's pattern (``tests.strategies.grid_problems``) is
  judged by the possible-worlds reference, every knows/4 atom included, and the literal
  form (hpx.lp) has the same answer sets as the optimised one (hapx_base.lp).
* localize5 itself: online, the goal in sampled true cells.
"""

from __future__ import annotations

import json
import subprocess
import sys
from collections import Counter
from itertools import combinations
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hapx.api import translate
from hapx.planning.oneshot import solve_models
from hapx.solver.invariants import groups_of as invariant_groups
from tests.conftest import contingent_dir
from tests.reference import Literal, Problem, check_plan, failure_message
from tests.strategies import GenProblem, GridProblem, grid_problems, problems
from tests.test_literal import _with_finish, compare

ROOT = Path(__file__).resolve().parents[1]
RUN = ROOT / "tools" / "run.py"


def groups_of(facts: str) -> tuple[set[str], set[str]]:
    groups = invariant_groups(facts)
    return set(groups.mutex), set(groups.one)


def _holds(state: int, lit: Literal) -> bool:
    return bool(state >> lit[0] & 1) == lit[1]


def successors(problem: Problem, state: int) -> set[int]:
    """The states after one step: one action, or two without a common effect literal
    (the rule allows no more at one node), executable where their executability
    conditions hold; a step where complementary effects fire has no successor."""
    acts = sorted(a for a in problem.actions
                  if all(_holds(state, lt) for lt in problem.pre.get(a, [])))
    out = set()
    for group in [(a,) for a in acts] + list(combinations(acts, 2)):
        effects = [{eff for _, _, eff in problem.eps.get(a, [])} for a in group]
        if len(group) == 2 and effects[0] & effects[1]:
            continue
        fired = {eff for a in group for _, conds, eff in problem.eps.get(a, [])
                 if all(_holds(state, c) for c in conds)}
        if any((f, not v) in fired for f, v in fired):
            continue
        nxt = state
        for f, v in fired:
            nxt = nxt | (1 << f) if v else nxt & ~(1 << f)
        out.add(nxt)
    return out


def reachable(problem: Problem) -> set[int]:
    seen = set(problem.worlds())
    todo = list(seen)
    while todo:
        for nxt in successors(problem, todo.pop()):
            if nxt not in seen:
                seen.add(nxt)
                todo.append(nxt)
    return seen


def check_groups(gp: GenProblem, counts: Counter) -> None:
    problem = Problem.from_facts(gp.facts)
    mutex, one = groups_of(gp.facts)
    assert one <= mutex
    states = reachable(problem)
    for g in mutex:
        members = problem.oneof[g]
        for s in states:
            true = sum(_holds(s, m) for m in members)
            assert true <= 1, (gp.facts, g, problem.state_str(s))
            assert true == 1 or g not in one, (gp.facts, g, problem.state_str(s))
        counts["mutex"] += 1
        counts["exactly one"] += g in one
        counts["states"] += len(states)
    counts["groups"] += len(problem.oneof)


def test_the_mutex_groups_hold_in_every_reachable_state() -> None:
    counts: Counter[str] = Counter()

    @settings(max_examples=250, deadline=None, database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(grid_problems())
    def grids(gp: GridProblem) -> None:
        check_groups(gp, counts)
        mutex, _ = groups_of(gp.facts)
        # a group the generator kept is found (the synthesis is not vacuous)
        if gp.group_kept:
            counts["kept"] += 1
            counts["kept and found"] += "0" in mutex

    @settings(max_examples=150, deadline=None, database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(problems())
    def random(gp: GenProblem) -> None:
        check_groups(gp, counts)

    grids()
    random()
    print(f"\ninvariant synthesis: {dict(counts)}")
    assert counts["kept and found"] == counts["kept"] >= 150, counts
    assert counts["mutex"] >= 200 and counts["exactly one"] >= 150, counts
    assert counts["groups"] - counts["mutex"] >= 10, counts  # groups that are not


def test_the_planner_is_sound_on_problems_with_the_concurrency_rule() -> None:
    counts: Counter[str] = Counter()

    @settings(max_examples=160, deadline=None, database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(grid_problems())
    def sound(gp: GridProblem) -> None:
        problem = Problem.from_facts(gp.facts)
        for h in (1, 2, 3):
            for plan in solve_models(gp.facts, h, limit=4):
                report = check_plan(problem, plan)
                assert not report.violations, (
                    f"horizon {h}:\n"
                    + failure_message(problem, plan, report, report.violations))
                counts["plans"] += 1
                _count(problem, plan, counts)

    sound()
    print(f"\nconcurrency rule, judged: {dict(counts)}")
    assert counts["plans"] >= 200, counts
    # an action with several EPs on one literal, and complementary EPs at one node
    assert counts["several EPs on a literal"] >= 50, counts
    assert counts["complementary EPs at a node"] >= 50, counts
    # the cell learnt at a later step than 0, and by postdiction about a past step
    assert counts["cell known later"] >= 30, counts
    assert counts["cell postdicted"] >= 20, counts
    assert counts["split"] >= 20, counts


def _count(problem: Problem, plan: dict, counts: Counter) -> None:
    by_node: dict[tuple[int, int], list[str]] = {}
    for o in plan["occurrences"]:
        by_node.setdefault((o["step"], o["branch"]), []).append(o["action"])
    multi = compl = False
    for acts in by_node.values():
        effects = [eff for a in acts for _, _, eff in problem.eps.get(a, [])]
        multi |= len(effects) != len(set(effects))
        compl |= any((f, not v) in effects for f, v in effects)
    counts["several EPs on a literal"] += multi
    counts["complementary EPs at a node"] += compl
    cells = [k for k in plan["knowledge"] if k["literal"].startswith("at(")]
    now = {(k["literal"], k["step"], k["branch"]) for k in cells if k["at"] == k["step"]}
    counts["cell known later"] += any(k["step"] > 0 for k in cells)
    # known about a step only at a later step: postdiction (or the oneof rule about it)
    counts["cell postdicted"] += any(
        k["at"] > k["step"] and (k["literal"], k["step"], k["branch"]) not in now
        for k in cells)
    counts["split"] += bool(plan.get("branches"))


def test_literal_and_optimised_forms_agree_on_the_concurrency_rule() -> None:
    counts: Counter[str] = Counter()

    @settings(max_examples=120, deadline=None, database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(grid_problems(), st.integers(1, 3), st.booleans())
    def same(gp: GridProblem, horizon: int, finish: bool) -> None:
        # with finish, every prefix of actions before it is a plan (more answer sets)
        facts = _with_finish(gp.facts) if finish else gp.facts
        compare(facts, {"horizon": horizon, "max_branch": 2}, counts, seeds=3, cap=40)

    same()
    print(f"\nliteral against optimised, concurrency rule: {dict(counts)}")
    assert counts["listed"] >= 60, counts
    assert counts["answer sets"] >= 300, counts
    assert counts["plans imposed"] >= 150, counts


def test_localize5_is_a_mutex_group() -> None:
    d = contingent_dir() / "localize5"
    facts = translate(str(d / "domain.pddl"), str(d / "problem.pddl"))
    mutex, one = groups_of(facts)
    assert mutex == one == {"0"}


@pytest.mark.parametrize("cell", ["p5_3", "p1_4", "p3_5"])
def test_localize5_reaches_the_goal_online(cell: str, tmp_path: Path) -> None:
    """Online with hapx's defaults from a true cell: the robot learns where it is only
    from the walls around the cells it moves through (postdiction over checking's EPs,
    which share effect literals; the moves' complementary EPs apart by the mutex)."""
    d = contingent_dir() / "localize5"
    world = tmp_path / "world.lp"
    world.write_text(f"true(at({cell})).\n")
    proc = subprocess.run(
        [sys.executable, str(RUN), "online", str(d / "domain.pddl"), str(d / "problem.pddl"),
         "--world", str(world), "--json"], capture_output=True, text=True, timeout=300)
    events = [json.loads(line) for line in proc.stdout.splitlines()]
    assert proc.returncode == 0 and events[-1]["event"] == "goal", proc.stdout[-2000:]
