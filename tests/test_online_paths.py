"""The path controller (hapx.control.path_control): the case study, the door, goals that arrive,
the rolling programs against fresh ones, and soundness on random problems.

Soundness here is judged against the simulated world itself: every literal of
every knowledge state of the lived path (knowledge about the window, and about the
initial state) is true in the real trajectory, the world never saw an action whose
executability condition was false, and a goal is only claimed where it holds.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from collections import Counter
from collections.abc import Container
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hapx.api import translate
from hapx.control.path_control import OnlineController, make_controller
from hapx.control.tree_control import Controller, Settings
from hapx.model.problem import problem_of
from hapx.worlds.simulated import SimulatedWorld
from tests.conftest import contingent_dir
from tests.recorder import Recorder
from tests.reference import Problem, check_plan, failure_message
from tests.strategies import GenProblem, problems

ROOT = Path(__file__).resolve().parents[1]

BAALL = ("domains/baall/domain.pddl", "domains/baall/problem.pddl")
DOOR = ("domains/door/domain.pddl", "domains/door/problem.pddl")


def run(files, world: str, keep: bool = False, **kw) -> OnlineController:
    facts = translate(*files)
    settings = Settings(**{"budget": 3600, **{k: v for k, v in kw.items() if k != "rolling"}})
    ctl = OnlineController(facts, SimulatedWorld.from_file(facts, world) if world.endswith(".lp")
                           else SimulatedWorld(facts, world), settings, keep_history=keep,
                           rolling=kw.get("rolling"))
    ctl.run()
    return ctl


def strip(events: list[dict]) -> list[dict]:
    return [{k: v for k, v in e.items() if k != "ms"} for e in events]


@pytest.fixture(scope="module")
def story() -> OnlineController:
    return run(BAALL, "domains/baall/world.lp", keep=True, max_actions=1)


def test_the_case_study_on_paths(story: OnlineController) -> None:
    events = story.events
    assert [e["horizon"] for e in events if e["event"] == "plan"] == [7, 12, 13]
    assert [e for e in events if e["event"] == "explained"] == [
        {"event": "explained", "action": "exoclosed(d3)", "step": 7}]
    assert {"event": "postdicted", "literal": "ab_doopen(d1)", "step": 0} in events
    assert events[-1] == {"event": "goal", "step": 13}
    # the chair never tries the broken door again, and drives through d2, d3, d4
    execs = [e["action"] for e in events if e["event"] == "exec"]
    assert not [a for a in execs[2:] if "d1" in a]
    assert {"drive(d2,bedroom,office)", "drive(d3,study,hallway)",
            "drive(d4,hallway,bathroom)"} <= set(execs)
    # a path plan assumes results; the first one assumed the door d1 would open
    first = next(e for e in events if e["event"] == "plan")
    assert {"literal": "open(d1)", "step": 1} in first["assumed"]


def test_the_lived_states_of_the_case_study_are_true(story: OnlineController) -> None:
    world = story.world
    for step, state in story.states.items():
        for lit, t in state.knows:
            assert world.holds(lit, t), (step, lit, t)
        for lit in state.initial:
            assert world.holds(lit, 0), (step, lit)
    # postdiction inside the window: at step 2 the abnormality of d1 is known
    assert ("ab_doopen(d1)", 0) in story.states[2].knows


def test_a_world_where_nothing_goes_wrong_keeps_the_first_path() -> None:
    ctl = run(BAALL, "domains/baall/world_ok.lp", max_actions=1)
    assert [e["horizon"] for e in ctl.events if e["event"] == "plan"] == [7]
    assert ctl.events[-1] == {"event": "goal", "step": 7}


@pytest.mark.parametrize("world", ["domains/baall/world.lp", "domains/baall/world_ok.lp"])
def test_rolling_programs_give_the_same_run_as_fresh_ones(world: str) -> None:
    """rolling.lp shifts the steps and switches the state as externals; a program per
    decision with the state as facts must give the same events."""
    rolling = run(BAALL, world, max_actions=1, rolling=True)
    fresh = run(BAALL, world, max_actions=1, rolling=False)
    assert strip(rolling.events) == strip(fresh.events)


def test_the_door() -> None:
    ok = run(DOOR, "")
    assert ok.events[-1] == {"event": "goal", "step": 2}
    assert {"event": "postdicted", "literal": "neg(ab_doopen(d1))", "step": 0} in ok.events
    broken = run(DOOR, "true(ab_doopen(d1)).")
    assert broken.events[-1]["event"] == "failed"
    assert "no plan from step 2" in broken.events[-1]["reason"]
    assert {"event": "postdicted", "literal": "ab_doopen(d1)", "step": 0} in broken.events


def test_goals_that_arrive_while_running(monkeypatch) -> None:
    from hapx.planning.rolling import RollingPlanner

    facts = translate(*BAALL)
    world = SimulatedWorld.from_file(facts, "domains/baall/world_ok.lp")
    goals = ["goal(at(bedroom)).\n", "goal(at(bathroom)).\n"]
    ctl = OnlineController(facts, world, Settings(max_actions=1, budget=3600), goals=goals)
    # the actions not hinted again (encodings/hint.lp) are those executed for the
    # present goal: none when a goal is set
    plan = RollingPlanner.plan
    asked: list[tuple[tuple[str, ...], frozenset[str]]] = []

    def spy(self, state, **kw):
        asked.append((tuple(kw["goal"]), frozenset(kw["done"])))
        return plan(self, state, **kw)

    monkeypatch.setattr(RollingPlanner, "plan", spy)
    final = ctl.run()
    firsts = [done for i, (goal, done) in enumerate(asked) if i == 0 or asked[i - 1][0] != goal]
    assert len(firsts) == 3 and not any(firsts), asked
    reached = [e for e in ctl.events if e["event"] == "goal"]
    assert [e["index"] for e in reached] == [0, 1, 2]
    assert final == reached[-1]
    for e, lit in zip(reached, ["at(bathroom)", "at(bedroom)", "at(bathroom)"], strict=True):
        assert world.holds(lit, e["step"]), e
    assert reached[0]["step"] < reached[1]["step"] < reached[2]["step"]


def test_a_re_plan_is_not_hinted_what_was_executed(monkeypatch) -> None:
    """The case study's re-plans (d1 broken, d3 closed by Mary): each is told the
    actions executed so far for the goal, which hint.lp then does not hint."""
    from hapx.planning.rolling import RollingPlanner

    facts = translate(*BAALL)
    world = SimulatedWorld.from_file(facts, "domains/baall/world.lp")
    ctl = OnlineController(facts, world, Settings(max_actions=1, budget=3600))
    plan = RollingPlanner.plan
    asked: list[tuple[int, frozenset[str]]] = []

    def spy(self, state, **kw):
        asked.append((state.step, frozenset(kw["done"])))
        return plan(self, state, **kw)

    monkeypatch.setattr(RollingPlanner, "plan", spy)
    assert ctl.run()["event"] == "goal"
    executed = [(e["step"], e["action"]) for e in ctl.events if e["event"] == "exec"]
    assert len(asked) >= 3
    for step, done in asked:
        assert done == {a for t, a in executed if t < step}, (step, done, executed)


def test_make_controller_chooses() -> None:
    facts = translate(*DOOR)
    world = SimulatedWorld(facts, "")
    assert isinstance(make_controller(facts, world, Settings()), OnlineController)
    assert isinstance(make_controller(facts, world, Settings(optimize=True)), Controller)
    assert isinstance(make_controller(facts, world, Settings(paths=False)), Controller)
    timed = translate("domains/commute/domain.pddl", "domains/commute/problem.pddl")
    world = SimulatedWorld.from_file(timed, "domains/commute/world.lp")
    assert isinstance(make_controller(timed, world, Settings()), Controller)


def test_a_budget_that_is_too_small_ends_the_run_with_a_reason() -> None:
    ctl = run(BAALL, "domains/baall/world.lp", max_actions=1, budget=0.0)
    assert ctl.events[-1]["event"] == "failed"
    assert "budget" in ctl.events[-1]["reason"]


def test_cli_online_goals(tmp_path) -> None:
    goals = tmp_path / "goals.txt"
    goals.write_text("; back to bed, then the bathroom again\nweak (at bedroom)\n\n(at bathroom)\n")
    cmd = [sys.executable, "tools/run.py", "online", *BAALL, "--world",
           "domains/baall/world_ok.lp", "--concurrency", "1", "--json", "--goals", str(goals)]
    out = subprocess.run(cmd, capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stderr
    events = [json.loads(line) for line in out.stdout.splitlines()]
    assert [e["index"] for e in events if e["event"] == "goal"] == [0, 1, 2]


def test_cli_online_bad_goals_file(tmp_path) -> None:
    goals = tmp_path / "goals.txt"
    goals.write_text("weak (at bedroom)\n(at kitchen)\n")
    cmd = [sys.executable, "tools/run.py", "online", *BAALL, "--world",
           "domains/baall/world_ok.lp", "--goals", str(goals)]
    out = subprocess.run(cmd, capture_output=True, text=True, check=False)
    assert out.returncode == 2
    assert out.stderr.startswith(f"{goals}:2:5: error:"), out.stderr
    assert "Traceback" not in out.stderr


# -- soundness on random problems and worlds ------------------------------------------

def lived_plan(ctl: OnlineController) -> dict:
    """The lived path as a SPEC §3 plan dict for the possible-worlds reference: the
    executed and the abduced exogenous actions, every sensing result a split that the
    path follows, and the knowledge of every state at its step."""
    occ = [(e["step"], e["action"]) for e in ctl.events if e["event"] in ("exec", "explained")]
    last = max(ctl.states)
    # the results that split: of a fluent not known-whether before (the encoding allows
    # one a node; a result about a known fluent agrees with what is known)
    sensed = {}
    for e in ctl.events:
        if e["event"] == "sensed" and e["step"] in ctl.states:
            lit = e["literal"]
            fluent = lit[4:-1] if lit.startswith("neg(") else lit
            known = ctl.states[e["step"]].knows
            if (fluent, e["step"]) not in known and (f"neg({fluent})", e["step"]) not in known:
                assert e["step"] not in sensed, f"two splits at step {e['step']}"
                sensed[e["step"]] = lit
    branch_at, branches, current = {}, [], 0
    for t in range(last + 1):
        branch_at[t] = current
        if t in sensed:
            lit = sensed[t]
            fluent = lit[4:-1] if lit.startswith("neg(") else lit
            child = len(branches) + 1
            branches.append({"step": t, "parent": current, "child": child,
                             "literal": f"neg({fluent})"})
            if lit.startswith("neg("):
                current = child
    knowledge = [{"literal": lit, "step": t, "at": n, "branch": branch_at[n]}
                 for n, state in ctl.states.items() for lit, t in state.knows]
    knowledge += [{"literal": lit, "step": 0, "at": n, "branch": branch_at[n]}
                  for n, state in ctl.states.items() for lit in state.initial]
    return {"status": "plan", "horizon": last,
            "occurrences": [{"action": a, "step": t, "branch": branch_at[t]} for t, a in occ],
            "branches": branches,
            "leaves": [{"branch": b, "goal": False} for b in range(len(branches) + 1)],
            "knowledge": knowledge}


def judge_run(facts: str, true: str, window: int, rolling: bool, exogenous: bool = False,
              max_steps: int = 12, reference: bool = True,
              seen: Counter | None = None) -> OnlineController:
    """The lived states against the possible-worlds reference (every world that agrees
    with the sensing results, with the abduced exogenous actions) and, unless
    exogenous actions really happen (``exogenous``: the h-approximation assumes
    that nothing happens that is not abduced), against the real world.  ``seen``
    counts what the run did and what was judged."""
    seen = Counter() if seen is None else seen
    world = Recorder(SimulatedWorld(facts, true))
    settings = Settings(max_horizon=5, budget=30, past_window=window, max_steps=max_steps)
    ctl = OnlineController(facts, world, settings, keep_history=True, rolling=rolling)
    final = ctl.run()
    assert final["event"] in ("goal", "failed"), final
    assert not world.failed, (
        f"executed with a false precondition: {world.failed}\n{facts}\n{true}\n{ctl.events}")
    if ctl.states and reference:
        problem = Problem.from_facts(facts.replace("sGoal(", "goal("))
        plan = lived_plan(ctl)
        report = check_plan(problem, plan)
        bad = [v for v in report.violations if v.kind == "knows"]
        assert not bad, failure_message(problem, plan, report, bad)
    seen["runs"] += 1
    seen["postdicted"] += sum(1 for e in ctl.events if e["event"] == "postdicted")
    seen["explained"] += sum(1 for e in ctl.events if e["event"] == "explained")
    seen["replans"] += max(0, sum(1 for e in ctl.events if e["event"] == "plan") - 1)
    if exogenous:
        return ctl
    judge = world.world
    for e in ctl.events:  # a postdiction holds at the earliest step it names
        if e["event"] == "postdicted":
            assert judge.holds(e["literal"], e["step"]), (e, facts, true)
            seen["postdicted_judged"] += 1
    for step, state in ctl.states.items():
        for lit, t in state.knows:
            assert judge.holds(lit, t), (
                f"unsound: at step {step} known {lit} about step {t}\n{facts}\n{true}")
        for lit in state.initial:
            assert judge.holds(lit, 0), f"unsound initial {lit} at {step}\n{facts}\n{true}"
        seen["states"] += 1
        seen["literals"] += len(state.knows)
        # merged still steps: knowledge about real steps the window alone would not keep
        seen["still"] += bool(state.still)
        seen["beyond_window"] += sum(1 for _, t in state.knows if t < step - ctl.window)
    if ctl.rolling is not None and ctl.rolling.knowable is not None:
        # rolling.lp's knowable/1 (hapx.planning.reach.Reachability.knowable): no state of a
        # truthful world knows more, so the program never had to be built again
        knowable = ctl.rolling.knowable
        for step, state in ctl.states.items():
            known = {lit for lit, _ in state.knows} | set(state.initial)
            assert known <= knowable, (step, sorted(known - knowable), facts, true)
        assert ctl.rolling.rebuilt == 0
        seen["knowable_runs"] += 1
        literals = {lit for line in facts.splitlines() if line.startswith("fl(")
                    for lit in (line[3:-2], f"neg({line[3:-2]})")}
        seen["unknowable"] += len(literals - knowable)
    if final["event"] == "goal":
        seen["goal"] += 1
        for lit in problem_of(facts).goal_literals:
            assert judge.holds(lit, final["step"]), (lit, final, facts, true)
    return ctl


def true_state(gp: GenProblem, pick: int) -> tuple[Problem, str] | None:
    problem = Problem.from_facts(gp.facts)
    worlds = problem.worlds()
    if not worlds:
        return None
    state = worlds[pick % len(worlds)]
    return problem, "".join(
        f"true({f})." for i, f in enumerate(problem.fluents) if state >> i & 1)


def test_path_controller_acts_soundly() -> None:
    """Derandomized, so that the counts are the same in every run (HAPX_EXAMPLES=1000
    explores further): the runs reached goals, re-planned and postdicted."""
    seen: Counter[str] = Counter()

    @settings(max_examples=int(os.environ.get("HAPX_EXAMPLES", "80")), deadline=None,
              database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(problems(), st.integers(0, 1 << 20), st.sampled_from([1, 2, 4]), st.booleans())
    def prop(gp: GenProblem, pick: int, window: int, rolling: bool) -> None:
        picked = true_state(gp, pick)
        if picked is not None:
            judge_run(gp.facts, picked[1], window, rolling, seen=seen)

    prop()
    print(f"\nrandom runs: {dict(seen)}")
    assert seen["runs"] >= 60, seen
    assert seen["goal"] >= 20, seen
    assert seen["literals"] >= 150, seen
    assert seen["replans"] >= 10, seen
    assert seen["postdicted"] >= 2, seen  # explanation: the case study tests it
    # postdicted events judged against the real world at the step they name
    # (tests/test_baall.py: the case study's against the tree controller's)
    assert seen["postdicted_judged"] >= 1, seen
    # states with steps over which the world stood still, merged with the next
    # (KnowledgeState.still), and what they knew about steps before the window
    assert seen["still"] >= 20, seen
    assert seen["beyond_window"] >= 10, seen
    # rolling programs with knowable/1, and literals it left out
    assert seen["knowable_runs"] >= 20, seen
    assert seen["unknowable"] >= 15, seen


def test_path_controller_explains_soundly() -> None:
    """An exogenous action really happens: whatever is abduced, the lived states stay
    true in the real world.  Many such runs were judged."""
    seen: Counter[str] = Counter()

    @settings(max_examples=int(os.environ.get("HAPX_EXAMPLES", "60")), deadline=None,
              database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(problems(), st.integers(0, 1 << 20), st.integers(0, 3), st.booleans(), st.data())
    def prop(gp: GenProblem, pick: int, when: int, sign: bool, data) -> None:
        normal = [f for f in gp.fluents if not f.startswith("ab_")]
        target = data.draw(st.sampled_from(normal))
        effect = target if sign else f"neg({target})"
        facts = gp.facts + (f"a(exo). ea(exo). hasEP(exo,ep(exo,0)). "
                            f"hasEff(ep(exo,0),{effect}).\n")
        picked = true_state(GenProblem(facts, gp.fluents, gp.actions), pick)
        if picked is not None:
            judge_run(facts, picked[1] + f"happens(exo,{when}).", 2, data.draw(st.booleans()),
                      exogenous=True, seen=seen)

    prop()
    print(f"\nrandom runs with an exogenous action: {dict(seen)}")
    assert seen["runs"] >= 30, seen


@pytest.mark.parametrize("name", ["medpks5", "medpks010"])
def test_still_steps_keep_postdiction_over_many_inspections(name: str) -> None:
    """medpks: one staining, then up to one inspection per stain (no effects: the world
    stands still over them), each postdicting about the staining's step.  With the
    still steps merged the default window is 2, yet every true state reaches the goal,
    and what is known about steps before the window (the illnesses excluded at the
    staining) is true in the real world and, for tests/data/medpks5 (13 fluents), in
    the possible-worlds reference (medpks010 of ../shared/benchmarks has 23, more than
    the reference enumerates)."""
    d = ROOT / "tests" / "data" / name if name == "medpks5" else contingent_dir() / name
    facts = translate(str(d / "domain.pddl"), str(d / "problem.pddl"))
    size = 5 if name == "medpks5" else 10
    from hapx.planning.window import postdiction_window
    assert postdiction_window(facts, merged=True) == 2
    assert postdiction_window(facts) == size + 2  # every step counted
    beyond = 0
    for ill in range(size + 1):
        true = f"true(stain(s0)). true(ill(i{ill})).\n"
        ctl = judge_run(facts, true, -1, True, max_steps=size + 4,
                        reference=name == "medpks5")
        assert ctl.window == 2
        assert ctl.events[-1]["event"] == "goal", ctl.events[-1]
        last = ctl.states[max(ctl.states)]
        beyond += sum(1 for _, t in last.knows if t < last.step - ctl.window)
        excluded = {lit for lit, t in last.knows if t == 0 and lit.startswith("neg(ill(")}
        # every stain seen clean excludes its illness, at the staining's step 0
        for e in ctl.events:
            lit = e.get("literal", "")
            if e["event"] == "sensed" and lit.startswith("neg(stain(s"):
                number = lit[len("neg(stain(s"):-2]
                assert f"neg(ill(i{number}))" in excluded, (lit, excluded)
    assert beyond >= size


# -- contradictions (SPEC §5): a sensor that lies ---------------------------------------


class LyingDoorSensor:
    """The simulated world, but at the steps ``lies`` door d1 is reported closed."""

    def __init__(self, world: SimulatedWorld, lies: Container[int]) -> None:
        self.world, self.lies = world, lies

    def _flip(self, lits: list[str], step: int) -> list[str]:
        return ["neg(open(d1))" if lit == "open(d1)" and step in self.lies else lit
                for lit in lits]

    def monitor(self, step: int) -> list[str]:
        return self._flip(self.world.monitor(step), step)

    def execute(self, step: int, actions: list[str]):
        import dataclasses

        out = self.world.execute(step, actions)
        return dataclasses.replace(out, sensed=self._flip(out.sensed, step))


def lying_run(**kw) -> OnlineController:
    facts = translate(*BAALL)
    world = LyingDoorSensor(SimulatedWorld.from_file(facts, "domains/baall/world_ok.lp"),
                            range(3, 1 << 30))  # from step 3 on
    ctl = OnlineController(facts, world, Settings(max_actions=1, budget=3600, **kw))
    ctl.run()
    return ctl


def test_a_lying_sensor_is_a_contradiction_and_the_chair_goes_on() -> None:
    """d1 is seen open, the chair drives through, then the sensor says closed and no
    exogenous action may explain it: a contradiction event in one update, the
    observation is believed, and the chair reaches the bathroom from the corridor."""
    ctl = lying_run(max_exo=0)
    events = ctl.events
    assert {"event": "contradiction", "step": 3, "literal": "neg(open(d1))",
            "known": "open(d1)"} in events
    assert events[-1] == {"event": "goal", "step": 7}
    assert not [e for e in events if e["event"] == "explained"]
    # the believed observation is knowledge now, the old one is gone from the state
    assert ("neg(open(d1))", 7) in ctl.states[7].knows
    assert not [k for k in ctl.states[7].knows if k[0] == "open(d1)"]


class LyingMonitor:
    """The simulated world, but at step 1 its monitor reports ``lie``."""

    def __init__(self, world: SimulatedWorld, lie: str) -> None:
        self.world, self.lie = world, lie

    def monitor(self, step: int) -> list[str]:
        return [*self.world.monitor(step), *([self.lie] if step == 1 else [])]

    def execute(self, step: int, actions: list[str]):
        return self.world.execute(step, actions)


#: lit holds and is known, and no action changes it (look could sense it, so a report
#: about it is read); next (pre lit) and other (pre neg(lit)) both reach the goal
#: after prep.
FIXED = """fl(lit). fl(ready). fl(done). a(look). hasKP(look,lit).
a(prep). hasEP(prep,ep(prep,0)). hasEff(ep(prep,0),ready).
a(next). hasPre(next,lit). hasPre(next,ready). hasEP(next,ep(next,0)).
hasEff(ep(next,0),done).
a(other). hasPre(other,neg(lit)). hasPre(other,ready). hasEP(other,ep(other,0)).
hasEff(ep(other,0),done).
init(lit). init(neg(ready)). init(neg(done)). goal(done).
"""


def test_a_believed_report_outside_knowable_gets_a_program_of_its_own() -> None:
    """rolling.lp's knowable/1 leaves out neg(lit): lit is known and nothing changes
    it.  A monitor that reports neg(lit) is a contradiction, the report is believed,
    and the rolling program is built again without knowable/1: the plan goes on with
    the action for neg(lit)."""
    world = LyingMonitor(SimulatedWorld(FIXED, "true(lit)."), "neg(lit)")
    ctl = OnlineController(FIXED, world, Settings(budget=3600), rolling=True)
    final = ctl.run()
    assert {"event": "contradiction", "step": 1, "literal": "neg(lit)", "known": "lit"} in (
        ctl.events)
    assert ctl.rolling.rebuilt == 1 and ctl.rolling.knowable is None
    assert final == {"event": "goal", "step": 2}
    assert [e["action"] for e in ctl.events if e["event"] == "exec"] == ["prep", "other"]


def test_with_exogenous_actions_allowed_the_same_report_is_explained() -> None:
    ctl = lying_run()
    assert not [e for e in ctl.events if e["event"] == "contradiction"]
    assert {"event": "explained", "action": "exoclosed(d1)", "step": 2} in ctl.events
    assert ctl.events[-1] == {"event": "goal", "step": 7}


def test_a_path_whose_assumption_is_now_known_false_is_given_up() -> None:
    """A path that assumed open(d1) at step 1 (and projected it there) is not kept at
    step 3 once the state knows neg(open(d1)) at step 1 (an explanation or a
    postdiction said so), even though all it projected about step 3 holds."""
    from hapx.planning.paths import PathPlan
    from hapx.planning.state import KnowledgeState

    plan = PathPlan(start=0, horizon=5, goal_at=5, actions={},
                    assumed={1: "open(d1)"},
                    projected={2: frozenset({("open(d1)", 1)}), 3: frozenset({("at(c)", 3)})})
    holds = KnowledgeState(3, frozenset({("at(c)", 3), ("open(d1)", 1)}))
    assert OnlineController._agrees(None, plan, holds)  # type: ignore[arg-type]
    contradicted = KnowledgeState(3, frozenset({("at(c)", 3), ("neg(open(d1))", 1)}))
    assert not OnlineController._agrees(None, plan, contradicted)  # type: ignore[arg-type]
    forgotten = KnowledgeState(3, frozenset({("at(c)", 3)}))  # not known false: kept
    assert OnlineController._agrees(None, plan, forgotten)  # type: ignore[arg-type]
