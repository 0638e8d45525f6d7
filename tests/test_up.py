"""hapx as a Unified Planning engine (hapx/up.py, docs/UP.md).

1. The shared contingent benchmarks, read by UP's PDDLReader, solved by
   ``OneshotPlanner(name="hapx")``; the ContingentPlan, turned back into a SPEC §3 plan
   object, and the plan object hapx returned are judged by the possible-worlds
   reference (tests/reference.py).
2. The facts made from UP's objects are the translator's facts for the same files.
3. A problem kind hapx does not support gives UP's error, naming the features.
4. ``HapxController``: the door example online, the door working or broken, and two
   doors, the first broken.

UP 1.3's PDDLReader cannot read medpks010 and colorballs2-2 as they are (actions
without ``:parameters``, types used but never declared, an action named as a
predicate): ``up_problem`` reads the text that tests/up_cases.py fixes and lets UP's
environment accept the shared name.  The door example (weak goal, open world) is built
with UP's API (``door_problem``).  colorballs2-2 and wumpus05 take too long for this
file; bench/up_bench.py runs them through the engine and judges their plans.
"""

from __future__ import annotations

from pathlib import Path

import clingo
import pytest
import unified_planning
from unified_planning.engines import PlanGenerationResultStatus as Status
from unified_planning.exceptions import UPNoSuitableEngineAvailableException, UPUsageError
from unified_planning.io import PDDLReader
from unified_planning.model import ContingentProblem, DurativeAction, SensingAction
from unified_planning.plans import ContingentPlan
from unified_planning.shortcuts import (
    BoolType,
    EndTiming,
    Fluent,
    InstantaneousAction,
    Not,
    Object,
    OneshotPlanner,
    Problem,
    RealType,
    UserType,
    get_environment,
)

import hapx.up as hapx_up
from hapx.api import translate
from tests import reference
from tests.reference import check_plan, failure_message
from tests.up_cases import ROOT, SHARED_NAMES, bench, judge_problem, pddl_text, to_spec

DOOR = (str(ROOT / "domains/door/domain.pddl"), str(ROOT / "domains/door/problem.pddl"))
#: the shared benchmarks that ``hapx plan`` solves within a few seconds
BENCHMARKS = ("blocks2", "blocks3", "unix1", "medpks010", "doors5")
#: every shared benchmark UP 1.3's reader reads (wumpus10 puts :constants after
#: :predicates, which its grammar does not allow)
READABLE = (*BENCHMARKS, "colorballs2-2", "wumpus05", "localize5", "doors15")
REFERENCE_MAX = reference.MAX_FLUENTS  # the reference enumerates 2**fluents worlds
#: fixes of the text for UP's reader: medpks010 10 ``:parameters ()`` and its types,
#: colorballs2-2 the type gar
FIXES = {"medpks010": 11, "colorballs2-2": 1}


@pytest.fixture(autouse=True)
def quiet_credits(monkeypatch: pytest.MonkeyPatch) -> None:
    """UP prints each engine's credits when it is created; not here."""
    monkeypatch.setattr(get_environment(), "credits_stream", None)


def up_problem(name: str, monkeypatch: pytest.MonkeyPatch) -> tuple[ContingentProblem, int]:
    """The benchmark read by UP's PDDLReader, and how many fixes its text needed."""
    domain, problem_text, fixed = pddl_text(name)
    if name in SHARED_NAMES:  # an action named as a predicate
        monkeypatch.setattr(get_environment(), "error_used_name", False)
        with pytest.warns(UserWarning, match="Name stain already defined"):
            problem = PDDLReader().parse_problem_string(domain, problem_text)
    else:
        problem = PDDLReader().parse_problem_string(domain, problem_text)
    assert isinstance(problem, ContingentProblem)
    return problem, fixed


def door_problem(doors: int = 1) -> tuple[ContingentProblem, dict]:
    """domains/door built with UP's API (one door: the same facts as the translator's);
    with two doors, a way through either door (``through``) and the goal ``inside``."""
    door = UserType("door")
    is_open = Fluent("open", BoolType(), d=door)
    ab = Fluent("ab_doopen", BoolType(), d=door)
    do_open = InstantaneousAction("doOpen", d=door)
    do_open.add_effect(is_open(do_open.parameter("d")), True,
                       condition=Not(ab(do_open.parameter("d"))))
    sense = SensingAction("senseOpen", d=door)
    sense.add_observed_fluent(is_open(sense.parameter("d")))
    p = ContingentProblem("door1" if doors == 1 else "doors2")
    p.add_fluent(is_open)
    p.add_fluent(ab)
    p.add_action(do_open)
    p.add_action(sense)
    objs = [Object(f"d{i + 1}", door) for i in range(doors)]
    p.add_objects(objs)
    for d in objs:
        p.set_initial_value(is_open(d), False)
        p.add_unknown_initial_constraint(ab(d))  # the abnormality: unknown
    names = {"open": is_open, "ab": ab, "doors": objs}
    if doors == 1:
        p.add_goal(is_open(objs[0]))
        return p, names
    inside = Fluent("inside", BoolType())
    through = InstantaneousAction("through", d=door)
    through.add_precondition(is_open(through.parameter("d")))
    through.add_effect(inside(), True)
    p.add_fluent(inside)
    p.add_action(through)
    p.set_initial_value(inside(), False)
    p.add_goal(inside())
    return p, names | {"inside": inside}


# -- judging: the reference, with the worlds of tests/up_cases.py -------------------------


def judge(problem: reference.Problem, plan: dict) -> None:
    report = check_plan(problem, plan)
    assert report.ok, failure_message(problem, plan, report, report.violations)


# -- 1. the benchmarks through OneshotPlanner ------------------------------------------


@pytest.mark.parametrize("name", BENCHMARKS)
def test_benchmark_plans_from_the_engine_are_sound(
    name: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    problem, fixed = up_problem(name, monkeypatch)
    assert fixed == FIXES.get(name, 0)
    with OneshotPlanner(name="hapx") as planner:
        assert isinstance(planner, hapx_up.HapxPlanner)
        result = planner.solve(problem)
        internal, mapping = planner.last_plan, planner.last_facts
    assert result.status == Status.SOLVED_SATISFICING, result
    assert isinstance(result.plan, ContingentPlan) and result.engine_name == "hapx"
    assert internal is not None and mapping is not None and internal["status"] == "plan"
    assert all(leaf["goal"] for leaf in internal["leaves"])  # strong: every leaf
    spec = to_spec(result.plan, mapping)
    # the tree has a node per occurrence and a split per split of hapx's plan
    assert len(spec["occurrences"]) == len(internal["occurrences"]) == internal["actions"]
    assert len(spec["branches"]) == len(internal["branches"])
    assert len(spec["leaves"]) == len(internal["leaves"]) == int(result.metrics["leaves"])
    judged = judge_problem(mapping.facts)
    if len(judged.fluents) <= REFERENCE_MAX:  # the reference's own worlds
        assert judged._worlds == reference.Problem.from_facts(mapping.facts).worlds()
    assert len(judged.worlds()) >= 2
    judge(judged, spec)  # the UP plan, as UP gives it
    judge(judged, internal)  # and hapx's plan object, its knowledge included
    assert len(internal["knowledge"]) > 0
    # a leaf per class of worlds the sensing tells apart (bench/RESULTS.md, section 6)
    leaves = {"blocks2": 2, "blocks3": 2, "unix1": 4, "medpks010": 11, "doors5": 25}
    assert len(spec["leaves"]) == leaves[name]
    assert spec["horizon"] <= internal["horizon"] == int(result.metrics["horizon"]) <= 40


@pytest.mark.parametrize("name", [*BENCHMARKS, "colorballs2-2", "wumpus05"])
def test_the_judges_worlds_are_the_initial_states(name: str) -> None:
    """up_cases.worlds finds the initial states the reference's own enumeration finds
    (where it can run: at most MAX_FLUENTS fluents), and as many as clingo finds for
    the same init, oneof and orClause facts (bench/run.py's STATE_PROGRAM, all models)."""
    facts = translate(*bench(name))
    judged = judge_problem(facts)
    if len(judged.fluents) <= REFERENCE_MAX:
        assert judged.worlds() == reference.Problem.from_facts(facts).worlds()
    counts = {"blocks2": 2, "blocks3": 2, "unix1": 4, "medpks010": 11, "doors5": 25,
              "colorballs2-2": 256, "wumpus05": 216}
    assert len(judged.worlds()) == counts[name]
    assert all(judged.groups_hold(w) and all(judged.holds(w, lt) for lt in judged.init)
               for w in judged.worlds())


def test_the_engine_is_found_by_kind_and_takes_options(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """UP's own choice for a contingent kind is hapx (the only contingent engine of the
    pinned environment); options: weak goals, a horizon bound, a time-out."""
    problem, _ = door_problem()
    assert hapx_up.HapxPlanner.supports(problem.kind)
    with OneshotPlanner(problem_kind=problem.kind) as planner:
        assert planner.name == "hapx"
        strong = planner.solve(problem)
    # the goal cannot be known in every leaf (the door may be broken): no strong plan
    assert strong.status == Status.UNSOLVABLE_INCOMPLETELY and strong.plan is None
    with OneshotPlanner(name="hapx", params={"weak": True, "max_horizon": 4}) as planner:
        weak = planner.solve(problem)
        internal, mapping = planner.last_plan, planner.last_facts
    assert weak.status == Status.SOLVED_SATISFICING
    assert weak.metrics["leaves"] == "2" and weak.metrics["goal_leaves"] == "1"
    judge(reference.Problem.from_facts(mapping.facts), internal)
    root = weak.plan.root_node
    assert str(root.action_instance) == "doOpen(d1)"
    (obs, sense), = root.children
    assert obs == {} and str(sense.action_instance) == "senseOpen(d1)"
    assert sense.children == []  # both results end the plan (the open one at the goal)
    d5 = up_problem("doors5", monkeypatch)[0]
    with OneshotPlanner(name="hapx") as planner:
        assert planner.solve(d5, timeout=0.01).status == Status.TIMEOUT
    with OneshotPlanner(name="hapx", params={"max_horizon": 3}) as planner:
        assert planner.solve(d5).status == Status.UNSOLVABLE_INCOMPLETELY
    with pytest.raises(UPUsageError, match="unknown option"):
        OneshotPlanner(name="hapx", params={"depth": 3})


def test_a_split_gives_one_child_per_result() -> None:
    """blocks2: hapx senses clear(b1) first; the result true stays in branch 0, false
    goes to the split's child branch: the children are labelled with both values."""
    d, p = bench("blocks2")
    problem = PDDLReader().parse_problem(d, p)
    with OneshotPlanner(name="hapx") as planner:
        result = planner.solve(problem)
        internal = planner.last_plan
    root = result.plan.root_node
    split = internal["branches"][0]
    assert split["step"] == 0 and split["literal"] == "neg(clear(b1))"
    assert str(root.action_instance) == "senseclear(b1)"
    labels = [{str(f): v.bool_constant_value() for f, v in obs.items()}
              for obs, _ in root.children]
    assert labels == [{"clear(b1)": True}, {"clear(b1)": False}]
    true_child, false_child = (child for _, child in root.children)
    on_path = {(o["step"], o["branch"]): o["action"] for o in internal["occurrences"]}
    assert str(true_child.action_instance).replace("-", "_").replace(" ", "") == \
        on_path[(1, 0)]
    assert str(false_child.action_instance).replace("-", "_").replace(" ", "") == \
        on_path[(1, split["child"])]


def chain(node) -> list:
    """The actions and labels of a ContingentPlan from node on, as text."""
    out = [str(node.action_instance)]
    for obs, child in node.children:
        label = {str(f): v.bool_constant_value() for f, v in obs.items()}
        out.append((label, chain(child)))
    return out


def test_actions_of_one_step_are_serialised_sensing_first() -> None:
    """With max_actions other than 1 a step may hold several actions: they become
    consecutive nodes, the one sensing the split's fluent first, and what the step
    does besides is in both branches (a plan object written here, two doors)."""
    problem, _ = door_problem(doors=2)
    mapping = hapx_up.UPFacts(problem)
    plan = {
        "status": "plan", "horizon": 3,
        "occurrences": [
            {"action": "doopen(d1)", "step": 0, "branch": 0},
            {"action": "doopen(d2)", "step": 0, "branch": 0},
            {"action": "senseopen(d2)", "step": 1, "branch": 0},
            {"action": "senseopen(d1)", "step": 1, "branch": 0},
            {"action": "through(d1)", "step": 2, "branch": 0},
            {"action": "through(d2)", "step": 2, "branch": 1},
        ],
        "branches": [{"step": 1, "parent": 0, "child": 1, "literal": "neg(open(d2))"}],
        "leaves": [{"branch": 0, "goal": True}, {"branch": 1, "goal": True}],
    }
    root = hapx_up.plan_to_contingent(plan, mapping).root_node
    assert chain(root) == [
        "doOpen(d1)", ({}, [
            "doOpen(d2)", ({}, [
                "senseOpen(d2)",  # the split's sensing first, the other after it
                ({"open(d2)": True}, ["senseOpen(d1)", ({}, ["through(d1)"])]),
                ({"open(d2)": False}, ["senseOpen(d1)", ({}, ["through(d2)"])]),
            ]),
        ]),
    ]


def shelf_problem() -> ContingentProblem:
    """An open shelf: ``take`` needs it open and fills the hand, ``close`` needs the hand
    empty and closes it.  Both at once reach the goal (held, closed); one after the
    other, the second cannot run: each changes what the other needs."""
    is_open, held = Fluent("open", BoolType()), Fluent("held", BoolType())
    take = InstantaneousAction("take")
    take.add_precondition(is_open())
    take.add_effect(held(), True)
    close = InstantaneousAction("close")
    close.add_precondition(Not(held()))
    close.add_effect(is_open(), False)
    p = ContingentProblem("shelf")
    p.add_fluent(is_open, default_initial_value=False)
    p.add_fluent(held, default_initial_value=False)
    p.add_action(take)
    p.add_action(close)
    p.set_initial_value(is_open(), True)
    p.add_goal(held())
    p.add_goal(Not(is_open()))
    return p


def test_a_step_that_no_sequence_means_is_refused() -> None:
    """With max_actions 0 hapx's only plan is take and close in one step: sound in
    hapx's parallel semantics, while either sequence of the two is not (the reference
    says so).  The engine raises UPUsageError naming the step instead of returning a
    ContingentPlan that means something else; hapx's plan stays in last_plan.  With
    one action a step (the default) there is no plan."""
    problem = shelf_problem()
    with OneshotPlanner(name="hapx", params={"max_actions": 0, "max_horizon": 4}) as planner:
        with pytest.raises(UPUsageError, match=r"the actions close, take of step 0 change "
                                               r"what each other reads.*max_actions 1"):
            planner.solve(problem)
        internal, mapping = planner.last_plan, planner.last_facts
    assert internal["status"] == "plan" and internal["horizon"] == 1
    assert sorted((o["action"], o["step"]) for o in internal["occurrences"]) == [
        ("close", 0), ("take", 0)]
    judged = reference.Problem.from_facts(mapping.facts)
    judge(judged, internal)
    for first, second in (("close", "take"), ("take", "close")):
        sequence = {**internal, "horizon": 2, "knowledge": [], "occurrences": [
            {"action": first, "step": 0, "branch": 0},
            {"action": second, "step": 1, "branch": 0}]}
        report = check_plan(judged, sequence)
        assert [v.kind for v in report.violations] == ["pre"], report.format()
    with OneshotPlanner(name="hapx", params={"max_horizon": 4}) as planner:
        assert planner.solve(problem).status == Status.UNSOLVABLE_INCOMPLETELY


def test_a_split_whose_sensing_must_come_second() -> None:
    """A step with ``look`` (senses light, and marks looked) and ``note`` (needs not
    looked), split on light: ``note`` goes first, then the plan branches at ``look``;
    judged sound by the reference as UP gives it."""
    light, looked = Fluent("light", BoolType()), Fluent("looked", BoolType())
    noted, reported = Fluent("noted", BoolType()), Fluent("reported", BoolType())
    look = SensingAction("look")
    look.add_observed_fluent(light())
    look.add_effect(looked(), True)
    note = InstantaneousAction("note")
    note.add_precondition(Not(looked()))
    note.add_effect(noted(), True)
    on, off = InstantaneousAction("report_on"), InstantaneousAction("report_off")
    on.add_precondition(light())
    off.add_precondition(Not(light()))
    for a in (on, off):
        a.add_effect(reported(), True)
    p = ContingentProblem("look")
    for f in (light, looked, noted, reported):
        p.add_fluent(f, default_initial_value=False)
    p.add_actions([look, note, on, off])
    p.add_unknown_initial_constraint(light())
    p.add_goal(noted())
    p.add_goal(reported())
    mapping = hapx_up.UPFacts(p)
    plan = {
        "status": "plan", "horizon": 2,
        "occurrences": [
            {"action": "look", "step": 0, "branch": 0},
            {"action": "note", "step": 0, "branch": 0},
            {"action": "report_on", "step": 1, "branch": 0},
            {"action": "report_off", "step": 1, "branch": 1},
        ],
        "branches": [{"step": 0, "parent": 0, "child": 1, "literal": "neg(light)"}],
        "leaves": [{"branch": 0, "goal": True}, {"branch": 1, "goal": True}],
    }
    judged = reference.Problem.from_facts(mapping.facts)
    judge(judged, plan)
    result = hapx_up.plan_to_contingent(plan, mapping)
    assert chain(result.root_node) == [
        "note", ({}, [
            "look",
            ({"light": True}, ["report_on"]),
            ({"light": False}, ["report_off"]),
        ]),
    ]
    judge(judged, to_spec(result, mapping))
    unsplit = {**plan, "occurrences": plan["occurrences"][1:]}  # no look at step 0
    with pytest.raises(UPUsageError, match="split at step 0 of branch 0 on light has no "
                                           "action that senses it"):
        hapx_up.plan_to_contingent(unsplit, mapping)


# -- 2. the facts from UP's objects are the translator's ----------------------------------


def canonical(facts: str) -> set[str]:
    """The facts with each ep(A,I) named by its conditions and effect instead of I."""
    syms = [clingo.parse_term(line.rstrip(".")) for line in facts.splitlines() if line]
    conds: dict[str, list[str]] = {}
    effs: dict[str, list[str]] = {}
    for s in syms:
        if s.name == "hasCond":
            conds.setdefault(str(s.arguments[0]), []).append(str(s.arguments[1]))
        elif s.name == "hasEff":
            effs.setdefault(str(s.arguments[0]), []).append(str(s.arguments[1]))

    def name(e: clingo.Symbol) -> str:
        if e.name != "ep":
            return str(e)
        key = str(e)
        return f"ep({e.arguments[0]},{sorted(conds.get(key, []))},{effs.get(key)})"

    out = set()
    for s in syms:
        args = [name(a) if a.type == clingo.SymbolType.Function else str(a)
                for a in s.arguments]
        out.add(f"{s.name}({','.join(args)})")
    return out


@pytest.mark.parametrize("name", [*READABLE, "door"])
def test_facts_from_up_objects_are_the_translators(
    name: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    if name == "door":
        problem, _ = door_problem()
        mine = hapx_up.UPFacts(problem, weak=True).facts  # the file's goal is weak
        theirs = translate(*DOOR)
    else:
        problem, fixed = up_problem(name, monkeypatch)
        assert fixed == FIXES.get(name, 0)
        mine = hapx_up.UPFacts(problem).facts
        theirs = translate(*bench(name))
    assert canonical(mine) == canonical(theirs)
    assert set(mine.splitlines()) == set(theirs.splitlines())  # the same EP numbers too
    counts = {"door": 11, "blocks2": 138, "blocks3": 429, "unix1": 465, "medpks010": 163,
              "doors5": 901, "colorballs2-2": 490, "wumpus05": 1324, "localize5": 624,
              "doors15": 9301}
    assert len(set(mine.splitlines())) == counts[name]


# -- 3. what hapx does not support ------------------------------------------------------


def test_unsupported_kinds_give_ups_error() -> None:
    battery = Fluent("battery", RealType())
    charge = InstantaneousAction("charge")
    charge.add_increase_effect(battery(), 1)
    numeric = ContingentProblem("numeric")
    numeric.add_fluent(battery, default_initial_value=0)
    numeric.add_action(charge)
    numeric.add_goal(battery() >= 3)
    moved = Fluent("moved", BoolType())
    move = DurativeAction("move")
    move.set_fixed_duration(5)
    move.add_effect(EndTiming(), moved(), True)
    durative = Problem("durative")
    durative.add_fluent(moved, default_initial_value=False)
    durative.add_action(move)
    durative.add_goal(moved())
    checked = 0
    for problem, feature in ((numeric, "REAL_FLUENTS"), (durative, "CONTINUOUS_TIME")):
        assert not hapx_up.HapxPlanner.supports(problem.kind)
        assert feature in hapx_up.unsupported_features(problem.kind)
        with pytest.raises(UPNoSuitableEngineAvailableException):  # UP's choice by kind
            OneshotPlanner(problem_kind=problem.kind)
        with OneshotPlanner(name="hapx") as planner:  # chosen by name: a warning
            with pytest.warns(UserWarning, match=f"hapx cannot solve.*{feature}"):
                result = planner.solve(problem)
            assert result.status == Status.UNSUPPORTED_PROBLEM and result.plan is None
            assert feature in result.log_messages[0].message
            planner.error_on_failed_checks = True  # as UP's choice by kind: the error
            with pytest.raises(UPUsageError, match=f"hapx cannot solve.*{feature}"):
                planner.solve(problem)
            planner.skip_checks = True  # no check: UP's answer alone
            result = planner.solve(problem)
        assert result.status == Status.UNSUPPORTED_PROBLEM and result.plan is None
        with pytest.raises(UPUsageError, match=feature):
            hapx_up.HapxController(problem)
        checked += 1
    assert checked == 2


# -- 4. online: HapxController ----------------------------------------------------------


def drive(ctl: hapx_up.HapxController, broken: set[str], names: dict) -> list[str]:
    """Act as the world: doOpen opens a door that is not broken, through gets inside,
    senseOpen tells the door's state (as a literal, a value, or a dict)."""
    opened: set[str] = set()
    done: list[str] = []
    forms = 0
    while (ai := ctl.next_action()) is not None:
        done.append(str(ai))
        door = ai.actual_parameters[0].object().name if ai.actual_parameters else None
        if ai.action.name == "doOpen" and door not in broken:
            opened.add(door)
        if ai.action.name == "senseOpen":
            assert ctl.pending == [f"open({door})"]
            fluent = names["open"](ai.actual_parameters[0])
            form = forms % 3
            if form == 0:
                ctl.observe(fluent if door in opened else Not(fluent))
            elif form == 1:
                ctl.observe(door in opened)
            else:
                ctl.observe({fluent: door in opened})
            forms += 1
        else:
            assert ctl.pending == []
    return done


@pytest.mark.parametrize("broken", [False, True])
def test_online_door(broken: bool) -> None:
    problem, names = door_problem()
    ctl = hapx_up.HapxController(problem, max_horizon=5)
    done = drive(ctl, {"d1"} if broken else set(), names)
    assert done == ["doOpen(d1)", "senseOpen(d1)"]
    events = ctl.events
    if broken:  # a broken door can never be opened: the goal cannot become known
        assert not ctl.goal_reached and ctl.failure and "no plan" in ctl.failure
        assert {"event": "sensed", "literal": "neg(open(d1))", "step": 1} in events
        assert {"event": "postdicted", "literal": "ab_doopen(d1)", "step": 0} in events
    else:
        assert ctl.goal_reached and ctl.failure is None
        assert events[-1] == {"event": "goal", "step": 2}
        assert {"event": "postdicted", "literal": "neg(ab_doopen(d1))", "step": 0} in events
    assert ctl.next_action() is None  # over
    assert sum(e["event"] == "exec" for e in events) == 2


def test_online_two_doors_the_first_broken() -> None:
    """The broken door is found out by sensing and postdicted; the controller
    re-plans through the other door and gets inside."""
    problem, names = door_problem(doors=2)
    with hapx_up.HapxController(problem, max_horizon=6) as ctl:
        done = drive(ctl, {"d1"}, names)
        assert ctl.goal_reached, ctl.events
    assert done[-1] == "through(d2)" and "through(d1)" not in done
    assert "doOpen(d2)" in done
    if "doOpen(d1)" in done:  # tried first: found broken
        assert {"event": "postdicted", "literal": "ab_doopen(d1)", "step": 0} in ctl.events
    assert sum(e["event"] == "plan" for e in ctl.events) >= 1
    assert len(done) == sum(e["event"] == "exec" for e in ctl.events)


def test_online_usage_errors() -> None:
    problem, _ = door_problem()
    ctl = hapx_up.HapxController(problem, max_horizon=5)
    with pytest.raises(UPUsageError, match="nothing to observe"):
        ctl.observe(True)
    assert str(ctl.next_action()) == "doOpen(d1)"
    assert str(ctl.next_action()) == "senseOpen(d1)"
    with pytest.raises(UPUsageError, match="observe open"):
        ctl.next_action()
    with pytest.raises(UPUsageError, match="is not sensed now"):
        ctl.observe("ab_doopen(d1)")
    ctl.close()  # the run ends: the controller fails
    assert ctl.done and not ctl.goal_reached
    assert ctl.failure and "closed" in ctl.failure


# -- 5. UP's own contingent test problems ---------------------------------------------

#: The contingent problems that the unified-planning package ships for its own tests.
UP_CASES = Path(unified_planning.__file__).parent / "test" / "contingent_pddl"


def test_ups_own_logistic_conf_solves(monkeypatch: pytest.MonkeyPatch) -> None:
    """UP's test/contingent_pddl/logistic_conf, read by UP's reader as it is: a strong
    plan through OneshotPlanner, sound by the possible-worlds reference.  Its trucks
    and plane move in parallel: with one action a step (the engine's default) the tree
    is far deeper and takes minutes, so the plan has several actions a step, which the
    ContingentPlan lists one after the other (sound here: the reference judges the
    sequence as UP gives it)."""
    d = UP_CASES / "logistic_conf"
    problem = PDDLReader().parse_problem(str(d / "domain.pddl"), str(d / "problem.pddl"))
    assert isinstance(problem, ContingentProblem)
    with OneshotPlanner(name="hapx", params={"max_actions": 0}) as planner:
        result = planner.solve(problem)
        internal, mapping = planner.last_plan, planner.last_facts
    assert result.status == Status.SOLVED_SATISFICING, result
    assert internal is not None and mapping is not None
    assert all(leaf["goal"] for leaf in internal["leaves"])
    spec = to_spec(result.plan, mapping)
    judged = judge_problem(mapping.facts)
    assert len(judged.worlds()) == 8  # three packages, each in one of two places
    judge(judged, spec)
    judge(judged, internal)
    assert len(spec["leaves"]) == len(internal["leaves"]) >= 2


def test_the_readme_example_runs_as_written() -> None:
    """README.md's Unified Planning example, run in a fresh interpreter with BLOCKS2 at
    the shared benchmark: it prints the status it says."""
    import re
    import subprocess
    import sys

    readme = (ROOT / "README.md").read_text()
    section = readme[readme.index("## Unified Planning"):]
    code = re.search(r"```python\n(.*?)```", section, re.S)
    assert code is not None
    program = f"BLOCKS2 = {str(Path(bench('blocks2')[0]).parent)!r}\n" + code.group(1)
    proc = subprocess.run([sys.executable, "-c", program], cwd=ROOT, capture_output=True,
                          text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip().endswith("SOLVED_SATISFICING"), proc.stdout
