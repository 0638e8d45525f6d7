"""Tests of the simulated world (hapx.worlds.world) the online controller acts in."""

from __future__ import annotations

import pytest

from hapx.worlds.simulated import SimulatedWorld
from hapx.worlds.world import Outcome, World, WorldError
from tests.door import DOOR
from translator import InputError

EXO = (
    DOOR
    + """
a(exoclose(d1)). ea(exoclose(d1)).
hasEP(exoclose(d1),ep(exoclose(d1),0)).
hasEff(ep(exoclose(d1),0),neg(open(d1))).
a(monopen(d1)).
hasEP(monopen(d1),ep(monopen(d1),0)).
hasEff(ep(monopen(d1),0),mon_open(d1)).
fl(mon_open(d1)).
hasKP(monopen(d1),open(d1)).
hasMon(monopen(d1),open(d1)).
monitors(mon_open(d1),open(d1)).
"""
).replace("init(neg(open(d1))).", "")


def test_simulated_world_is_a_world() -> None:
    world: World = SimulatedWorld(DOOR, "")
    assert isinstance(world.execute(0, []), Outcome)


def test_broken_door() -> None:
    w = SimulatedWorld(DOOR, "true(ab_doopen(d1)).\n", "broken.lp")
    assert w.state(0) == frozenset({"ab_doopen(d1)"})
    assert w.monitor(0) == []
    out = w.execute(0, ["doopen(d1)"])
    assert out == Outcome(sensed=[], took={"doopen(d1)": 1}, failed=[])
    assert w.state(1) == frozenset({"ab_doopen(d1)"})
    out = w.execute(1, ["senseopen(d1)"])
    assert out.sensed == ["neg(open(d1))"]
    assert out.failed == []
    assert w.holds("neg(open(d1))", 2)


def test_working_door() -> None:
    w = SimulatedWorld(DOOR, "")
    assert w.state(0) == frozenset()
    w.execute(0, ["doopen(d1)"])
    assert w.state(1) == frozenset({"open(d1)"})
    out = w.execute(1, ["senseopen(d1)"])
    assert out.sensed == ["open(d1)"]
    # sensing at T returns the value at T, also when effects change it at T
    w2 = SimulatedWorld(DOOR, "")
    out = w2.execute(0, ["doopen(d1)", "senseopen(d1)"])
    assert out.sensed == ["neg(open(d1))"]
    assert w2.state(1) == frozenset({"open(d1)"})


def test_exogenous_close_and_monitoring() -> None:
    w = SimulatedWorld(EXO, "true(open(d1)). happens(exoclose(d1),2).", "exo.lp")
    assert w.monitor(0) == []
    out = w.execute(0, ["monopen(d1)"])
    assert out.sensed == ["open(d1)"]
    assert w.monitor(1) == ["open(d1)"]
    w.execute(1, [])
    assert w.monitor(2) == ["open(d1)"]
    assert w.exogenous(2) == ["exoclose(d1)"]
    w.execute(2, [])
    assert w.monitor(3) == ["neg(open(d1))"]
    assert w.state(3) == frozenset({"mon_open(d1)"})
    w.execute(3, [])
    assert w.monitor(4) == ["neg(open(d1))"]


def test_failed_precondition() -> None:
    facts = DOOR + "a(enter(d1)). hasPre(enter(d1),open(d1)). fl(inside).\n"
    facts += "hasEP(enter(d1),ep(enter(d1),0)). hasEff(ep(enter(d1),0),inside).\n"
    facts += "hasKP(enter(d1),inside).\n"
    w = SimulatedWorld(facts, "")
    out = w.execute(0, ["enter(d1)"])
    assert out.failed == ["enter(d1)"]
    assert out.sensed == []
    assert w.state(1) == frozenset()
    w.execute(1, ["doopen(d1)"])
    out = w.execute(2, ["enter(d1)"])
    assert out.failed == []
    assert out.sensed == ["neg(inside)"]
    assert w.state(3) == frozenset({"open(d1)", "inside"})


def test_took() -> None:
    w = SimulatedWorld(
        DOOR, "took(doopen(d1),0,7).", durations={"doopen(d1)": 3, "senseopen(d1)": 2}
    )
    assert w.execute(0, ["doopen(d1)", "senseopen(d1)"]).took == {
        "doopen(d1)": 7,
        "senseopen(d1)": 2,
    }
    assert w.execute(1, ["doopen(d1)"]).took == {"doopen(d1)": 3}
    assert SimulatedWorld(DOOR, "").execute(0, ["senseopen(d1)"]).took == {"senseopen(d1)": 1}


def test_exogenous_action_undoes_the_agent_at_the_same_step() -> None:
    facts = EXO + "a(slam(d1)). hasEP(slam(d1),ep(slam(d1),0)).\n"
    facts += "hasEff(ep(slam(d1),0),open(d1)).\n"
    w = SimulatedWorld(facts, "happens(exoclose(d1),0).")
    w.execute(0, ["slam(d1)"])
    assert not w.holds("open(d1)", 1)


def test_complementary_effects_of_the_agent() -> None:
    facts = EXO + "a(slam(d1)). hasEP(slam(d1),ep(slam(d1),0)).\n"
    facts += "hasEff(ep(slam(d1),0),open(d1)).\n"
    facts += "a(shut(d1)). hasEP(shut(d1),ep(shut(d1),0)). hasEff(ep(shut(d1),0),neg(open(d1))).\n"
    w = SimulatedWorld(facts, "")
    with pytest.raises(WorldError, match="complementary"):
        w.execute(0, ["slam(d1)", "shut(d1)"])


def test_call_order() -> None:
    w = SimulatedWorld(DOOR, "")
    with pytest.raises(WorldError):
        w.monitor(1)
    with pytest.raises(WorldError):
        w.execute(1, [])
    w.execute(0, [])
    with pytest.raises(WorldError):
        w.execute(0, [])
    with pytest.raises(WorldError, match="unknown action"):
        w.execute(1, ["fly(d1)"])
    with pytest.raises(WorldError, match="exogenous"):
        SimulatedWorld(EXO, "").execute(0, ["exoclose(d1)"])


def test_from_file(tmp_path) -> None:
    path = tmp_path / "world.lp"
    path.write_text("% the door is broken\ntrue(ab_doopen(d1)).\n")
    w = SimulatedWorld.from_file(DOOR, path)
    assert w.state(0) == frozenset({"ab_doopen(d1)"})
    with pytest.raises(InputError) as exc:
        SimulatedWorld.from_file(DOOR, tmp_path / "missing.lp")
    assert "missing.lp" in str(exc.value)


@pytest.mark.parametrize(
    "facts, world, line, column, message",
    [
        (DOOR, "\n\ntrue(shut(d1)).\n", 3, 1, "unknown fluent"),
        (DOOR, "true(ab_doopen(d1)).  happens(doopen(d1),1).", 1, 23, "not an exogenous"),
        (EXO, "happens(exoclose(d2),1).", 1, 1, "unknown action"),
        (EXO, "happens(exoclose(d1),x).", 1, 1, "non-negative"),
        (DOOR, "% x\nopen(d1).", 2, 1, "unknown predicate"),
        (DOOR, "true(open(d1),2).", 1, 1, "unknown predicate"),
        (DOOR, "true(X).", 1, 1, "ground"),
        (DOOR, "true(open(d1)) :- foo.", 1, 1, "expected a fact"),
        (DOOR, "#const n = 2.", 1, 1, "expected a fact"),
        (DOOR, "\ntrue(open(d1).", 2, 14, "syntax error"),
        (DOOR, "true(open(d1)).", 1, 1, "initial knowledge"),
        (DOOR + "oneof(0,open(d1)). oneof(0,ab_doopen(d1)).", "", 1, 1, "oneof"),
        (DOOR + "orClause(0,ab_doopen(d1)).", "", 1, 1, "or group"),
        (DOOR + "took_x.", "took(fly,0,1).", 1, 1, "unknown action"),
    ],
)
def test_bad_world(facts: str, world: str, line: int, column: int, message: str) -> None:
    with pytest.raises(InputError) as exc:
        SimulatedWorld(facts, world, "bad.lp")
    e = exc.value
    assert e.file == "bad.lp"
    assert message in e.message
    assert (e.line, e.column) == (line, column)
    assert str(e).startswith(f"bad.lp:{line}:{column}: error:")


def test_contradiction_points_at_true_fact() -> None:
    with pytest.raises(InputError) as exc:
        SimulatedWorld(DOOR, "true(ab_doopen(d1)).\n  true(open(d1)).", "w.lp")
    assert (exc.value.line, exc.value.column) == (2, 3)
    assert "world contradicts the problem's initial knowledge" in exc.value.message


def test_oneof_satisfied() -> None:
    facts = DOOR.replace("init(neg(open(d1))).", "oneof(0,open(d1)). oneof(0,ab_doopen(d1)).")
    assert SimulatedWorld(facts, "true(open(d1)).").state(0) == frozenset({"open(d1)"})
    with pytest.raises(InputError, match="oneof"):
        SimulatedWorld(facts, "true(open(d1)). true(ab_doopen(d1)).")
