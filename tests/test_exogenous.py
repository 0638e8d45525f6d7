"""Exogenous actions online: the path controller against the tree controller.

The seed's central scenario is a change nobody in the model made ("someone
closed the door"), which the controller explains by abducing an exogenous action
and plans around.  The path controller (hapx.control.path_control) is the fast one; the tree
controller (hapx.control.tree_control, one multi-shot program over the whole narrative) is
the reference it must match.  Here both run in random problems whose exogenous
actions really happen in the true world, at random steps, on fluents that are
sensed or monitored, known from the initial state or unknown:

- every run is sound in the true world: no executed action had a false
  executability condition, a claimed goal holds there, and the lived states of a
  run without contradictions are accepted by the possible-worlds reference with
  the abduced exogenous actions as part of the narrative;
- the path controller reaches the goal whenever the tree controller does (the same
  horizon bound per plan, more steps in all: a path re-plans where a tree follows
  a branch), unless the two picked different actions among equally good plans and
  the path controller's choice led where it proves that no plan exists (rare, and
  counted);
- it explains a change whenever the tree controller does: no contradiction where
  the tree controller had none, and a contradiction only where the true world's
  exogenous actions exceed the bound or the tree controller had one too.

The counts of what happened are asserted inside each test, so that none of them
passes vacuously.  The case study's variants (a door known open from the start,
closed by Mary) are tests of their own.
"""

from __future__ import annotations

import dataclasses
import functools
import os
import time
from collections import Counter
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hapx.api import translate
from hapx.control.path_control import OnlineController
from hapx.control.tree_control import Controller, Settings
from hapx.solver.solve import facts_of
from hapx.worlds.simulated import SimulatedWorld
from tests.recorder import Recorder
from tests.reference import Problem
from tests.strategies import GenProblem, fluent, neg, problems
from tests.test_online_paths import LyingDoorSensor

BAALL = ("domains/baall/domain.pddl", "domains/baall/problem.pddl")
#: the number of generated runs (HAPX_EXAMPLES raises it for a longer exploration)
RUNS = int(os.environ.get("HAPX_EXO_EXAMPLES", "200"))


# -- the problems ------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class ExoCase:
    """A generated problem with exogenous actions, a true world in which some of them
    happen, and the bound the controllers apply."""

    facts: str
    world: str
    happens: tuple[tuple[str, int], ...]
    kinds: frozenset[str]  # what the exogenous effects are on: sensed, monitored, ...
    exo_mod: int
    max_exo: int

    def __repr__(self) -> str:  # hypothesis prints this for a falsifying example
        return (f"ExoCase(exo_mod={self.exo_mod}, max_exo={self.max_exo}, kinds="
                f"{sorted(self.kinds)}, happens={self.happens}, facts=\n{self.facts}"
                f"world=\n{self.world})")


def _kinds(facts: str, target: str) -> set[str]:
    kinds = set()
    if f",{target})." in facts and any(
        line.startswith("hasKP(") and line.endswith(f",{target}).")
        for line in facts.splitlines()
    ):
        kinds.add("sensed")
    if f"init({target})." in facts or f"init(neg({target}))." in facts:
        kinds.add("known")
    else:
        kinds.add("unknown")
    return kinds


@st.composite
def exo_cases(draw) -> ExoCase | None:
    gp: GenProblem = draw(problems())
    facts = gp.facts.replace("sGoal(", "goal(")
    normal = [f for f in gp.fluents if not f.startswith("ab_")]
    kinds: set[str] = set()
    # the seed's monitoring, sometimes: watch makes mon_F true, and the world reports
    # F at every step from then on
    if draw(st.integers(0, 2)) == 0:
        watched = draw(st.sampled_from(normal))
        mon = f"mon_{watched}"
        facts += (f"fl({mon}). init(neg({mon})). monitors({mon},{watched}).\n"
                  f"a(watch). hasKP(watch,{watched}).\n"
                  f"hasEP(watch,ep(watch,0)). hasEff(ep(watch,0),{mon}).\n")
    effects: list[str] = []
    if draw(st.booleans()):
        # the case study's pattern beside the problem's own actions: passing needs the
        # gate open and monitored; it may be known open, known closed or unknown, and
        # an exogenous action may shut it (which the robot then sees)
        facts = "\n".join(line for line in facts.splitlines()
                          if not line.startswith("goal(")) + "\n"
        start = draw(st.sampled_from(["init(gate).", "init(gate).", "init(neg(gate)).", ""]))
        cond = f"hasCond(ep(push,0),neg({ab[0]}))." if (
            ab := [f for f in gp.fluents if f.startswith("ab_")]) else ""
        facts += (f"fl(gate). fl(mon_gate). fl(through). {start} init(neg(mon_gate)).\n"
                  "monitors(mon_gate,gate).\n"
                  "init(neg(through)). goal(through).\n"
                  "a(look). hasKP(look,gate). hasEP(look,ep(look,0)). "
                  "hasEff(ep(look,0),mon_gate).\n"
                  f"a(push). hasEP(push,ep(push,0)). hasEff(ep(push,0),gate). {cond}\n"
                  "a(pass). hasPre(pass,gate). hasPre(pass,mon_gate). "
                  "hasEP(pass,ep(pass,0)). hasEff(ep(pass,0),through).\n"
                  "a(exo0). ea(exo0). hasEP(exo0,ep(exo0,0)). hasEff(ep(exo0,0),neg(gate)).\n")
        effects.append("neg(gate)")
        kinds |= {"monitored", "sensed", "known" if start else "unknown"}
        normal = [f for f in normal if draw(st.booleans())]
    # one or two exogenous actions, with disjoint effect literals (the seed's restriction)
    for i in range(len(effects), len(effects) + draw(st.integers(0 if effects else 1, 2))):
        if not normal:
            break
        target = draw(st.sampled_from(normal))
        # mostly against what is known initially: the change is a surprise
        if f"init({target})." in facts and draw(st.integers(0, 3)):
            effect = neg(target)
        elif f"init(neg({target}))." in facts and draw(st.integers(0, 3)):
            effect = target
        else:
            effect = draw(st.sampled_from([target, neg(target)]))
        if effect in effects:
            continue
        effects.append(effect)
        kinds |= _kinds(facts, fluent(effect))
        if f"mon_{fluent(effect)}" in facts:
            kinds.add("monitored")
        facts += (f"a(exo{i}). ea(exo{i}). hasEP(exo{i},ep(exo{i},0)). "
                  f"hasEff(ep(exo{i},0),{effect}).\n")
    problem = Problem.from_facts(facts)
    worlds = problem.worlds()
    if not worlds:
        return None
    state = worlds[draw(st.integers(0, len(worlds) - 1))]
    true = "".join(f"true({f})." for i, f in enumerate(problem.fluents) if state >> i & 1)
    happens = tuple(sorted({(f"exo{draw(st.integers(0, len(effects) - 1))}",
                             draw(st.sampled_from([0, 0, 1, 1, 2, 3, 4])))
                            for _ in range(draw(st.integers(1, 2)))}))
    world = true + "".join(f"happens({a},{t})." for a, t in happens)
    exo_mod, max_exo = draw(st.sampled_from([(10, -1), (10, -1), (3, -1), (10, 1)]))
    return ExoCase(facts, world, happens, frozenset(kinds), exo_mod, max_exo)


# -- the runs ------------------------------------------------------------------------

HORIZON = 5  # per plan: the tree controller's horizon, the path controller's lookahead


def _settings(case: ExoCase, **kw) -> Settings:
    return Settings(max_horizon=HORIZON, budget=60, exo_mod=case.exo_mod,
                    max_exo=case.max_exo, **kw)


def _events(ctl) -> dict[str, list[dict]]:
    out: dict[str, list[dict]] = {}
    for e in ctl.events:
        out.setdefault(e["event"], []).append(e)
    return out


def _changed(case: ExoCase, ctl, before: int) -> set[str]:
    """The fluents that exogenous actions of the true world changed before step
    ``before`` and that the controller did not abduce there: the h-approximation
    assumes that nothing happens that it has not abduced, so what holds of them in
    the true world is beyond what a run can be judged by."""
    explained = {(e["action"], e["step"]) for e in ctl.events if e["event"] == "explained"}
    effects = _effects(case.facts)
    return {f for action, at in case.happens if at < before and (action, at) not in explained
            for f in effects.get(action, set())}


def _pre(case: ExoCase, action: str) -> set[str]:
    return {fluent(str(lit)) for a, lit in facts_of(case.facts).args("hasPre", 2)
            if str(a) == action}


def _goal(case: ExoCase) -> list[str]:
    return facts_of(case.facts).strings("goal")


@functools.lru_cache(maxsize=64)
def _effects(facts: str) -> dict[str, set[str]]:
    """Action -> the fluents its effect propositions change."""
    read = facts_of(facts)
    eff = {str(e): fluent(str(lit)) for e, lit in read.args("hasEff", 2)}
    out: dict[str, set[str]] = {}
    for action, ep in read.args("hasEP", 2):
        out.setdefault(str(action), set()).add(eff[str(ep)])
    return out


def _conflict(case: ExoCase, world: Recorder) -> bool:
    """Whether an exogenous action of the true world happened at a step at which the
    robot did an action with an effect on the same fluent.  The seed excludes that
    (no two actions with one effect literal, or complementary ones, at one step): a
    world that does it lies outside the semantics, and the h-approximation may
    postdict from it what is false (the door opened and closed at once)."""
    effects = _effects(case.facts)
    done = [(a, t) for t, actions in getattr(world, "actions", {}).items() for a in actions]
    return any(effects.get(exo, set()) & effects.get(a, set())
               for exo, at in case.happens for a, t in done if t == at)


def _sound(case: ExoCase, world: Recorder, ctl, final: dict, counts: Counter) -> bool:
    """Sound in the true world, where nothing that the run did not notice changed;
    False when the true world left the seed's semantics (``_conflict``): then no more
    is asked of the run than that it ends."""
    assert final["event"] in ("goal", "failed"), final
    if _conflict(case, world):
        counts["outside the semantics"] += 1
        return False
    for step, action in world.failed:
        if _pre(case, action) & _changed(case, ctl, step + 1):
            counts["unnoticed precondition"] += 1
        else:
            raise AssertionError(f"executed {action} at {step} with a false precondition\n"
                                 f"{case}\n{ctl.events}")
    if final["event"] == "goal":
        for lit in _goal(case):
            if world.world.holds(lit, final["step"]):
                counts["goal judged"] += 1
            else:
                assert fluent(lit) in _changed(case, ctl, final["step"]), (lit, final, case,
                                                                          ctl.events)
                counts["unnoticed goal"] += 1
    return True


class Log(Recorder):
    """The simulated world, with what the controller did and observed: the actions of
    every step and every observation, with the step it is about and the step at which
    the controller knows it (a sensing action's result one step later, a monitoring
    report at once)."""

    def __init__(self, world: SimulatedWorld) -> None:
        super().__init__(world)
        self.actions: dict[int, list[str]] = {}
        self.observed: list[tuple[str, int, int]] = []  # literal, about, known at

    def monitor(self, step: int) -> list[str]:
        out = super().monitor(step)
        self.observed += [(lit, step, step) for lit in out]
        return out

    def execute(self, step: int, actions: list[str]):
        out = super().execute(step, actions)
        self.actions[step] = list(actions)
        self.observed += [(lit, step, step + 1) for lit in out.sensed]
        return out


def judge_lived_states(case: ExoCase, ctl: OnlineController, log: Log) -> int:
    """The possible-worlds reference for the lived path: every initial state that the
    problem admits, with the exogenous actions the controller abduced (the
    h-approximation assumes that nothing else happened), runs the executed actions in
    the world simulator; a state at step N is judged by the worlds that agree with
    every observation known at N.  Every literal it knows must hold there, at the step
    it is about.  Returns the number of literals judged."""
    problem = Problem.from_facts(case.facts)
    # each explanation with the step of the update that found it: a state is judged
    # with the exogenous actions abduced by then, not with those found later
    found: list[tuple[int, str, int]] = []  # (known at, action, step)
    now = 0
    for e in ctl.events:
        if e["event"] == "exec":
            now = e["step"] + 1
        elif e["event"] == "explained":
            found.append((now, e["action"], e["step"]))
    last = max(ctl.states)
    runs: dict[int, list[SimulatedWorld]] = {}  # known at -> the worlds' runs
    for known in sorted({at for at, _, _ in found} | {0}):
        abduced = "".join(f"happens({a},{t})." for at, a, t in found if at <= known)
        for world in problem.worlds():
            true = "".join(f"true({f})." for i, f in enumerate(problem.fluents)
                           if world >> i & 1)
            sim = SimulatedWorld(case.facts, true + abduced)
            for step in range(last):
                sim.execute(step, log.actions.get(step, []))
            runs.setdefault(known, []).append(sim)
    judged = 0
    for n, state in ctl.states.items():
        known = max(at for at in runs if at <= n)
        agree = [sim for sim in runs[known]
                 if all(sim.holds(lit, about) for lit, about, at in log.observed if at <= n)]
        assert agree, f"no world agrees with the observations known at {n}\n{case}"
        for lit, t in state.knows:
            bad = [sim.state(0) for sim in agree if not sim.holds(lit, t)]
            assert not bad, (f"unsound: at step {n} known {lit} about step {t}, false in "
                             f"the world starting {sorted(bad[0])}\n{case}\n{ctl.events}")
        for lit in state.initial:
            bad = [sim.state(0) for sim in agree if not sim.holds(lit, 0)]
            assert not bad, (f"unsound: at step {n} known {lit} of the initial state\n"
                             f"{case}\n{ctl.events}")
        judged += len(state.knows) + len(state.initial)
    return judged


def run_path(case: ExoCase, counts: Counter, **kw) -> tuple[OnlineController, dict]:
    world = Log(SimulatedWorld(case.facts, case.world))
    ctl = OnlineController(case.facts, world, _settings(case, max_steps=4 * HORIZON),
                           keep_history=True, **kw)
    final = ctl.run()
    ctl.in_semantics = _sound(case, world, ctl, final, counts)
    if ctl.in_semantics and ctl.states and not any(
            e["event"] == "contradiction" for e in ctl.events):
        counts["literals judged"] += judge_lived_states(case, ctl, world)
    return ctl, final


def run_tree(case: ExoCase, counts: Counter, **kw) -> tuple[Controller, dict]:
    world = Log(SimulatedWorld(case.facts, case.world))
    ctl = Controller(case.facts, world, _settings(case, paths=False, **kw))
    final = ctl.run()
    ctl.in_semantics = _sound(case, world, ctl, final, counts)
    return ctl, final


def _actions(ctl) -> list[tuple[int, str]]:
    """The executed actions of a run, by step."""
    return [(e["step"], e["action"]) for e in ctl.events if e["event"] == "exec"]


def _bound(case: ExoCase) -> int:
    return case.max_exo if case.max_exo >= 0 else case.exo_mod - 1


def test_the_path_controller_explains_and_reaches_what_the_tree_controller_does() -> None:
    counts: Counter[str] = Counter()

    @settings(max_examples=RUNS, deadline=None, database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(exo_cases())
    def differential(case: ExoCase | None) -> None:
        if case is None:
            return
        began = time.perf_counter()
        path, path_final = run_path(case, counts)
        middle = time.perf_counter()
        tree, tree_final = run_tree(case, counts)
        counts["path ms"] += int((middle - began) * 1000)
        counts["tree ms"] += int((time.perf_counter() - middle) * 1000)
        p, t = _events(path), _events(tree)
        counts["runs"] += 1
        for kind in case.kinds:
            counts[f"on {kind}"] += 1
        # the change really mattered: some exogenous action happened before the run
        # ended (its effect holds from the step after it)
        last = path_final.get("step", max(path.states, default=0))
        if any(at < last for _, at in case.happens):
            counts["happened"] += 1
        if "explained" in p:
            counts["explained by path"] += 1
        if "explained" in t:
            counts["explained by tree"] += 1
        counts["goal by path"] += path_final["event"] == "goal"
        counts["goal by tree"] += tree_final["event"] == "goal"
        if not (path.in_semantics and tree.in_semantics):
            return
        counts["compared"] += 1
        if tree_final["event"] == "goal" and path_final["event"] != "goal":
            # the one way the path controller may miss a goal the tree controller
            # reaches: the two picked different actions among equally good plans (which
            # clingo's first model picks follows the ground program's order), the path
            # controller's choice showed the world in a state from which no plan
            # exists, and it proved that (not a contradiction, nor the budget)
            assert _actions(path) != _actions(tree)[:len(_actions(path))], (
                case, path.events, tree.events)
            assert path_final["reason"].startswith("no plan"), (case, path.events)
            counts["goal by tree only, other choices"] += 1
        if "contradiction" in p:
            counts["contradiction by path"] += 1
            # the world changed more often than the bound lets the controller explain,
            # or the tree controller could not explain it either
            assert len(case.happens) > _bound(case) or "contradiction" in t or (
                tree_final["event"] == "failed"), (case, path.events, tree.events)

    differential()
    print(f"\nexogenous differential runs: {dict(counts)}")
    # such diverging choices are rare: the goals are otherwise the same
    assert counts["goal by tree only, other choices"] <= RUNS // 40, counts
    assert counts["runs"] >= RUNS * 3 // 4, counts
    assert counts["compared"] >= RUNS * 2 // 3, counts
    assert counts["happened"] >= RUNS // 3, counts
    assert counts["explained by path"] >= RUNS // 10, counts
    assert counts["explained by tree"] >= RUNS // 20, counts
    assert counts["goal by tree"] >= RUNS // 5, counts
    for kind in ("sensed", "known", "unknown", "monitored"):
        assert counts[f"on {kind}"] >= RUNS // 20, (kind, counts)


def _strip(events: list[dict]) -> list[dict]:
    return [{k: v for k, v in e.items() if k != "ms"} for e in events]


def test_the_incremental_tree_controller_matches_from_scratch() -> None:
    """The multi-shot tree controller against --from-scratch (the whole program ground
    and solved anew after every event), where exogenous actions really happen: the
    same events, plans included."""
    counts: Counter[str] = Counter()

    @settings(max_examples=RUNS // 5, deadline=None, database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(exo_cases())
    def same(case: ExoCase | None) -> None:
        if case is None:
            return
        incremental, _ = run_tree(case, counts)
        scratch, _ = run_tree(case, counts, from_scratch=True)
        a, b = _strip(incremental.events), _strip(scratch.events)
        counts["runs"] += 1
        if a == b:
            counts["identical"] += 1
        else:
            # equally good plans may differ in which action they pick (clingo's first
            # model follows the ground program's order, which differs): the first plan
            # is as long (not optimised, its strength and size are the first model's),
            # and the run ends the same way
            def first(events: list[dict]) -> tuple:
                plan = next((e for e in events if e["event"] == "plan"), None)
                return plan and plan["horizon"]
            assert first(a) == first(b), (case, a, b)
            assert a[-1]["event"] == b[-1]["event"], (case, a, b)
        counts["explained"] += any(e["event"] == "explained" for e in scratch.events)
        counts["plans"] += sum(e["event"] == "plan" for e in scratch.events)

    same()
    print(f"\nfrom-scratch runs: {dict(counts)}")
    assert counts["runs"] >= RUNS // 8, counts
    assert counts["explained"] >= RUNS // 100, counts
    assert counts["plans"] >= counts["runs"] // 2, counts
    assert counts["identical"] >= counts["runs"] // 2, counts


# -- the case study, with a door known open from the start -------------------------


def _variant(tmp_path, opened: str, closes: str, at: int) -> tuple[str, str]:
    """The case study's flat with door ``opened`` open from the start, closed by Mary
    (``closes``) at step ``at``; d1 is broken, as in the seed."""
    problem = Path(BAALL[1]).read_text().replace(f"(not (open {opened}))", f"(open {opened})")
    path = tmp_path / "problem.pddl"
    path.write_text(problem)
    facts = translate(BAALL[0], str(path))
    world = (f"true(at(bedroom)). true(ab_doopen(d1)). true(open({opened})).\n"
             f"happens(exoclosed({closes}),{at}).\n")
    return facts, world


def _case_run(facts: str, world: str, tree: bool) -> list[dict]:
    settings = Settings(max_actions=1, budget=600, paths=not tree)
    sim = SimulatedWorld(facts, world)
    ctl = Controller(facts, sim, settings) if tree else OnlineController(facts, sim, settings)
    ctl.run()
    return ctl.events


def _told(events: list[dict]) -> list[tuple]:
    return [(e["event"], e.get("action") or e.get("literal"), e.get("step")) for e in events
            if e["event"] in ("explained", "postdicted", "contradiction", "goal", "failed")]


@pytest.mark.parametrize("at", [0, 2, 5])
def test_a_door_known_open_closed_by_mary_is_explained(tmp_path, at: int) -> None:
    """d4 is open from the start and nobody but Mary touches it: the chair, in the
    hallway, starts monitoring d4 at step 9 and sees it closed.  The default path
    controller explains exoclosed(d4) at step 8 (the latest step it can have happened
    at), opens d4 itself and reaches the bathroom, as the tree controller does, with
    the same explained and postdicted events."""
    facts, world = _variant(tmp_path, "d4", "d4", at)
    paths = _case_run(facts, world, tree=False)
    tree = _case_run(facts, world, tree=True)
    assert ("explained", "exoclosed(d4)", 8) in _told(paths)
    assert not [e for e in paths if e["event"] == "contradiction"]
    assert paths[-1] == {"event": "goal", "step": 13}
    assert sorted(_told(paths)) == sorted(_told(tree))
    reopened = [e["step"] for e in paths if e.get("action") == "doopen(d4,hallway)"]
    assert reopened and reopened[0] > 8


def test_a_door_on_the_long_route_known_open_closed_before_the_chair_gets_there(
        tmp_path) -> None:
    """d3 (on the long route that the broken d1 forces) is open from the start and
    Mary closes it at step 1; the chair finds it closed in the study, explains it,
    opens it and goes on, as the tree controller does."""
    facts, world = _variant(tmp_path, "d3", "d3", 1)
    paths = _case_run(facts, world, tree=False)
    tree = _case_run(facts, world, tree=True)
    told = _told(paths)
    assert [x for x in told if x[0] == "explained"] == [
        x for x in _told(tree) if x[0] == "explained"]
    assert [x for x in told if x[0] == "explained"][0][1] == "exoclosed(d3)"
    assert paths[-1]["event"] == "goal" and tree[-1]["event"] == "goal"
    assert paths[-1] == tree[-1]


def test_without_exogenous_actions_the_change_is_a_contradiction_and_the_run_goes_on(
        tmp_path) -> None:
    """With --max-exo 0 nothing may explain the closed d4: a contradiction (SPEC §5),
    the observation is believed, and the chair opens d4 and reaches the bathroom."""
    facts, world = _variant(tmp_path, "d4", "d4", 2)
    settings = Settings(max_actions=1, budget=600, max_exo=0)
    ctl = OnlineController(facts, SimulatedWorld(facts, world), settings)
    final = ctl.run()
    assert {"event": "contradiction", "step": 9, "literal": "neg(open(d4))",
            "known": "open(d4)"} in ctl.events
    assert not [e for e in ctl.events if e["event"] == "explained"]
    assert final == {"event": "goal", "step": 13}


@pytest.mark.parametrize("rolling", [True, False])
def test_a_second_contradiction_follows_the_first(rolling: bool) -> None:
    """d1's sensor lies at steps 3 and 4 (closed) and tells the truth again at 5
    (open): with no exogenous action allowed, each change is a contradiction, each
    observation is believed in turn, and the chair reaches the bathroom."""
    facts = translate(*BAALL)
    world = LyingDoorSensor(SimulatedWorld.from_file(facts, "domains/baall/world_ok.lp"),
                            {3, 4})
    ctl = OnlineController(facts, world, Settings(max_actions=1, budget=600, max_exo=0),
                           rolling=rolling, keep_history=True)
    final = ctl.run()
    contradictions = [e for e in ctl.events if e["event"] == "contradiction"]
    assert contradictions == [
        {"event": "contradiction", "step": 3, "literal": "neg(open(d1))", "known": "open(d1)"},
        {"event": "contradiction", "step": 5, "literal": "open(d1)", "known": "neg(open(d1))"},
    ]
    assert final == {"event": "goal", "step": 7}
    assert ("neg(open(d1))", 4) in ctl.states[4].knows
    assert ("open(d1)", 6) in ctl.states[6].knows
