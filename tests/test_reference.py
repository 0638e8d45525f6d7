"""Unit tests of the possible-worlds reference (tests/reference.py)."""

from __future__ import annotations

import pytest

from tests.door import DOOR
from tests.reference import Problem, assert_sound, check_plan, worlds_of


def k(lit: str, t: int, t1: int, b: int) -> dict:
    return {"literal": lit, "step": t, "at": t1, "branch": b}


def door_plan(
    knowledge: list[dict], leaves: list[dict] | None = None, extra_occ: list[dict] | None = None
) -> dict:
    return {
        "status": "plan",
        "horizon": 2,
        "occurrences": [
            {"action": "doopen(d1)", "step": 0, "branch": 0},
            {"action": "senseopen(d1)", "step": 1, "branch": 0},
        ]
        + (extra_occ or []),
        "branches": [{"step": 1, "parent": 0, "child": 1, "literal": "neg(open(d1))"}],
        "leaves": leaves
        if leaves is not None
        else [{"branch": 0, "goal": True}, {"branch": 1, "goal": False}],
        "knowledge": knowledge,
    }


def atoms(report, kind: str) -> set[str]:
    return {v.atom for v in report.by_kind(kind)}


# -- the door example ---------------------------------------------------------


def test_door_worlds():
    assert sorted(map(sorted, worlds_of(DOOR))) == [[], ["ab_doopen(d1)"]]


SOUND_DOOR = [
    k("neg(open(d1))", 0, 0, 0),
    k("neg(open(d1))", 0, 2, 1),
    k("open(d1)", 1, 2, 0),
    k("open(d1)", 2, 2, 0),
    k("neg(open(d1))", 1, 2, 1),
    k("neg(open(d1))", 2, 2, 1),
    k("neg(ab_doopen(d1))", 0, 2, 0),  # positive postdiction
    k("ab_doopen(d1)", 0, 2, 1),  # negative postdiction in the child, about step 0 of the parent
    k("ab_doopen(d1)", 2, 2, 1),
]


def test_door_sound_knowledge():
    report = assert_sound(DOOR, door_plan(SOUND_DOOR))
    assert report.ok and report.worlds == 2 and report.vacuous == 0


@pytest.mark.parametrize(
    "bad",
    [
        k("open(d1)", 2, 2, 1),  # the failure branch does not have the door open
        k("neg(ab_doopen(d1))", 0, 1, 0),  # postdiction before the sensing result is in
        k("open(d1)", 1, 1, 0),  # the effect is not known before sensing
        k("ab_doopen(d1)", 0, 1, 1),  # the child at step 1 knows no more than the parent
        k("neg(open(d1))", 2, 2, 0),
    ],
)
def test_door_unsound_knowledge_reported(bad):
    report = check_plan(DOOR, door_plan(SOUND_DOOR + [bad]))
    name = f"knows({bad['literal']},{bad['step']},{bad['at']},{bad['branch']})"
    assert atoms(report, "knows") == {name}
    (v,) = report.violations
    assert v.world is not None and v.trajectory is not None
    with pytest.raises(AssertionError) as e:
        assert_sound(DOOR, door_plan(SOUND_DOOR + [bad]))
    msg = str(e.value)
    assert name in msg and "hasKP(senseopen(d1),open(d1))" in msg and "counterexample world" in msg


def test_literals_compared_as_symbols():
    report = check_plan(
        DOOR, door_plan([k("neg( ab_doopen(d1) )", 0, 2, 0), k("neg(open(d1) )", 0, 0, 0)])
    )
    assert report.ok


def test_door_goal_leaves():
    assert check_plan(DOOR, door_plan([])).ok
    wrong = door_plan([], leaves=[{"branch": 0, "goal": True}, {"branch": 1, "goal": True}])
    assert atoms(check_plan(DOOR, wrong), "goal") == {"leaf(1)"}
    none = door_plan([], leaves=[{"branch": 0, "goal": False}, {"branch": 1, "goal": False}])
    assert atoms(check_plan(DOOR, none), "goal") == {"leaves"}


def test_strong_goal_needs_every_leaf():
    strong = DOOR.replace("goal(open(d1)).", "sGoal(open(d1)).")
    report = check_plan(strong, door_plan([]))
    assert [v.kind for v in report.violations] == ["goal"]
    assert "strong" in report.violations[0].message


def test_goal_without_sensing_is_not_reached():
    plan = {
        "status": "plan",
        "horizon": 1,
        "occurrences": [{"action": "doopen(d1)", "step": 0, "branch": 0}],
        "branches": [],
        "leaves": [{"branch": 0, "goal": True}],
        "knowledge": [k("open(d1)", 1, 1, 0)],
    }
    report = check_plan(DOOR, plan)
    assert atoms(report, "knows") == {"knows(open(d1),1,1,0)"}
    assert atoms(report, "goal") == {"leaf(0)"}


# -- preconditions --------------------------------------------------------------

DOOR_WALK = DOOR + "a(walk). hasPre(walk,open(d1)).\n"


def test_executable_occurrence():
    plan = door_plan([], extra_occ=[{"action": "walk", "step": 2, "branch": 0}])
    plan["horizon"] = 3
    assert check_plan(DOOR_WALK, plan).ok


@pytest.mark.parametrize("step,branch", [(2, 1), (1, 0), (0, 0)])
def test_non_executable_occurrence_reported(step, branch):
    plan = door_plan([], extra_occ=[{"action": "walk", "step": step, "branch": branch}])
    plan["horizon"] = 3
    report = check_plan(DOOR_WALK, plan)
    assert atoms(report, "pre") == {f"occ(walk,{step},{branch})"}


# -- oneof and or ------------------------------------------------------------------

ONEOF = """
fl(at(1)). fl(at(2)). fl(at(3)). fl(x).
oneof(0,at(1)). oneof(0,at(2)). oneof(0,at(3)).
init(neg(at(1))).
"""


def test_oneof_worlds():
    ws = worlds_of(ONEOF)
    assert len(ws) == 4  # at(2) xor at(3), x free
    assert all(len(w & {"at(1)", "at(2)", "at(3)"}) == 1 for w in ws)


def plan0(knowledge: list[dict]) -> dict:
    return {
        "status": "plan",
        "horizon": 0,
        "occurrences": [],
        "branches": [],
        "leaves": [],
        "knowledge": knowledge,
    }


def test_oneof_knowledge():
    facts = ONEOF + "init(neg(at(2))).\n"
    assert check_plan(facts, plan0([k("at(3)", 0, 0, 0), k("neg(at(2))", 0, 0, 0)])).ok
    assert atoms(check_plan(ONEOF, plan0([k("at(3)", 0, 0, 0)])), "knows") == {"knows(at(3),0,0,0)"}
    assert atoms(check_plan(ONEOF, plan0([k("neg(at(3))", 0, 0, 0)])), "knows") == {
        "knows(neg(at(3)),0,0,0)"
    }
    assert atoms(check_plan(ONEOF, plan0([k("x", 0, 0, 0)])), "knows") == {"knows(x,0,0,0)"}


def test_oneof_with_negative_literals():
    facts = "fl(p). fl(q). oneof(0,neg(p)). oneof(0,q).\n"
    assert sorted(map(sorted, worlds_of(facts))) == [[], ["p", "q"]]


ORC = """
fl(a). fl(b). fl(c).
orClause(0,a). orClause(0,neg(b)).
"""


def test_or_worlds_and_knowledge():
    ws = worlds_of(ORC)
    assert len(ws) == 6 and all("a" in w or "b" not in w for w in ws)
    facts = ORC + "init(b).\n"
    assert check_plan(facts, plan0([k("a", 0, 0, 0), k("b", 0, 0, 0)])).ok
    assert atoms(check_plan(ORC, plan0([k("a", 0, 0, 0)])), "knows") == {"knows(a,0,0,0)"}


def test_inconsistent_init_has_no_worlds_and_everything_is_vacuous():
    facts = "fl(p). init(p). init(neg(p)).\n"
    report = check_plan(facts, plan0([k("p", 0, 0, 0), k("neg(p)", 0, 0, 0)]))
    assert report.ok and report.worlds == 0 and report.vacuous == 2


# -- nested branches ----------------------------------------------------------------

TWO = """
fl(p). fl(q). a(sp). a(sq). hasKP(sp,p). hasKP(sq,q).
"""


def two_plan(knowledge: list[dict]) -> dict:
    return {
        "status": "plan",
        "horizon": 2,
        "occurrences": [
            {"action": "sp", "step": 0, "branch": 0},
            {"action": "sq", "step": 1, "branch": 0},
            {"action": "sq", "step": 1, "branch": 1},
        ],
        "branches": [
            {"step": 0, "parent": 0, "child": 1, "literal": "neg(p)"},
            {"step": 1, "parent": 0, "child": 2, "literal": "neg(q)"},
            {"step": 1, "parent": 1, "child": 3, "literal": "neg(q)"},
        ],
        "leaves": [],
        "knowledge": knowledge,
    }


def test_nested_branch_paths_sound():
    good = [
        k("p", 0, 1, 0),
        k("neg(p)", 0, 1, 1),
        k("p", 0, 1, 2),  # branch 2 comes from branch 0 after p was seen
        k("p", 1, 2, 2),
        k("neg(q)", 1, 2, 2),
        k("q", 1, 2, 0),
        k("neg(p)", 0, 2, 3),
        k("neg(q)", 1, 2, 3),
        k("q", 1, 2, 1),
        k("neg(p)", 2, 2, 1),
    ]
    assert assert_sound(TWO, two_plan(good)).ok


@pytest.mark.parametrize(
    "bad",
    [
        k("q", 1, 2, 2),
        k("p", 0, 2, 3),
        k("neg(q)", 1, 1, 2),
        k("q", 1, 1, 1),
        k("p", 0, 0, 0),
        k("neg(q)", 1, 2, 1),
    ],
)
def test_nested_branch_paths_unsound(bad):
    report = check_plan(TWO, two_plan([bad]))
    assert len(report.by_kind("knows")) == 1


def test_concurrent_sensing_child_learns_only_its_own_outcome():
    facts = TWO + "a(sboth). hasKP(sboth,p). hasKP(sboth,q).\n"
    plan = {
        "status": "plan",
        "horizon": 1,
        "occurrences": [{"action": "sboth", "step": 0, "branch": 0}],
        "branches": [
            {"step": 0, "parent": 0, "child": 1, "literal": "neg(p)"},
            {"step": 0, "parent": 0, "child": 2, "literal": "neg(q)"},
        ],
        "leaves": [],
        "knowledge": [k("p", 0, 1, 0), k("q", 0, 1, 0), k("neg(p)", 0, 1, 1), k("neg(q)", 0, 1, 2)],
    }
    assert check_plan(facts, plan).ok
    plan["knowledge"].append(k("q", 0, 1, 1))
    assert atoms(check_plan(facts, plan), "knows") == {"knows(q,0,1,1)"}


def test_vacuous_branch_counted():
    facts = DOOR.replace("init(neg(open(d1))).", "init(open(d1)).")
    plan = {
        "status": "plan",
        "horizon": 1,
        "occurrences": [{"action": "senseopen(d1)", "step": 0, "branch": 0}],
        "branches": [{"step": 0, "parent": 0, "child": 1, "literal": "neg(open(d1))"}],
        "leaves": [{"branch": 0, "goal": False}, {"branch": 1, "goal": True}],
        "knowledge": [k("neg(open(d1))", 0, 1, 1), k("open(d1)", 0, 0, 1)],
    }
    report = check_plan(facts, plan)
    # knows(open,0,0,1) is checked against all worlds (no outcome before step 0) and holds
    assert report.ok and report.vacuous == 2  # the knows at 1 in branch 1 and the goal leaf
    assert report.vacuous_goal_only


# -- transitions --------------------------------------------------------------------


def test_conditional_effects_and_inertia():
    facts = """
    fl(on). fl(lit). fl(ab_t). a(toggle). a(look). hasKP(look,lit).
    hasEP(toggle,ep(toggle,0)). hasCond(ep(toggle,0),on). hasCond(ep(toggle,0),neg(ab_t)).
    hasEff(ep(toggle,0),lit).
    init(on). init(neg(lit)).
    """
    plan = {
        "status": "plan",
        "horizon": 3,
        "occurrences": [
            {"action": "toggle", "step": 0, "branch": 0},
            {"action": "look", "step": 2, "branch": 0},
        ],
        "branches": [{"step": 2, "parent": 0, "child": 1, "literal": "neg(lit)"}],
        "leaves": [],
        "knowledge": [
            k("on", 2, 2, 0),
            k("neg(ab_t)", 0, 3, 0),
            k("ab_t", 0, 3, 1),
            k("neg(lit)", 1, 3, 1),
            k("lit", 1, 3, 0),
        ],
    }
    assert check_plan(facts, plan).ok
    plan["knowledge"].append(k("lit", 1, 2, 0))
    assert atoms(check_plan(facts, plan), "knows") == {"knows(lit,1,2,0)"}


def test_complementary_effects_reported():
    facts = """
    fl(p). fl(q). a(x). a(y).
    hasEP(x,ep(x,0)). hasEff(ep(x,0),p).
    hasEP(y,ep(y,0)). hasCond(ep(y,0),q). hasEff(ep(y,0),neg(p)).
    init(q).
    """
    plan = {
        "status": "plan",
        "horizon": 1,
        "occurrences": [
            {"action": "x", "step": 0, "branch": 0},
            {"action": "y", "step": 0, "branch": 0},
        ],
        "branches": [],
        "leaves": [],
        "knowledge": [],
    }
    report = check_plan(facts, plan)
    assert [v.kind for v in report.violations] == ["conflict"]
    assert check_plan(facts.replace("init(q).", "init(neg(q))."), plan).ok


# -- structure ----------------------------------------------------------------------


def test_split_without_sensing_is_structural_error():
    plan = door_plan([])
    plan["occurrences"] = plan["occurrences"][:1]
    assert atoms(check_plan(DOOR, plan), "structure") == {"nextBr(1,0,1)"}


def test_child_acting_in_parents_past_is_structural_error():
    plan = door_plan([], extra_occ=[{"action": "doopen(d1)", "step": 1, "branch": 1}])
    assert atoms(check_plan(DOOR, plan), "structure") == {"occ(doopen(d1),1,1)"}
    # a copy of the parent's own history in the child is tolerated
    plan = door_plan([], extra_occ=[{"action": "doopen(d1)", "step": 0, "branch": 1}])
    assert check_plan(DOOR, plan).ok


def test_action_at_horizon_and_future_knowledge_are_structural_errors():
    plan = door_plan(
        [k("open(d1)", 2, 1, 0)], extra_occ=[{"action": "doopen(d1)", "step": 2, "branch": 0}]
    )
    assert atoms(check_plan(DOOR, plan), "structure") == {
        "occ(doopen(d1),2,0)",
        "knows(open(d1),2,1,0)",
    }


def test_problem_parse():
    p = Problem.from_facts(DOOR)
    assert [str(f) for f in p.fluents] == ["ab_doopen(d1)", "open(d1)"]
    assert p.kp == {"senseopen(d1)": {p.index["open(d1)"]}}
    assert p.eps["doopen(d1)"] == [
        ("ep(doopen(d1),0)", [(p.index["ab_doopen(d1)"], False)], (p.index["open(d1)"], True))
    ]
    with pytest.raises(ValueError):
        Problem.from_facts("fl(p). init(q).")


def test_postdictive_knowledge_detected():
    from tests.reference import owner, postdictive

    plan = door_plan(SOUND_DOOR)
    assert owner(plan, 1, 1) == 0 and owner(plan, 1, 2) == 1 and owner(plan, 0, 2) == 0
    got = {(x["literal"], x["step"], x["at"], x["branch"]) for x in postdictive(plan)}
    assert ("neg(ab_doopen(d1))", 0, 2, 0) in got and ("ab_doopen(d1)", 0, 2, 1) in got
    assert ("neg(open(d1))", 0, 2, 1) not in got  # known at 0 already
    assert ("open(d1)", 1, 2, 0) not in got  # the sensing result itself


def test_cyclic_branches_reported_not_looped():
    plan = {
        "status": "plan",
        "horizon": 2,
        "occurrences": [
            {"action": "sp", "step": 0, "branch": 1},
            {"action": "sq", "step": 1, "branch": 2},
        ],
        "branches": [
            {"step": 1, "parent": 2, "child": 1, "literal": "neg(q)"},
            {"step": 0, "parent": 1, "child": 2, "literal": "neg(p)"},
        ],
        "leaves": [],
        "knowledge": [k("p", 0, 1, 1)],
    }
    report = check_plan(TWO, plan)
    assert any("cyclic" in v.message for v in report.by_kind("structure"))
