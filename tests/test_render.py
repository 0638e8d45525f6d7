"""hapx.render: the text tree and the Graphviz picture of hand-written plans."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from hapx import render
from hapx.model.literal import complement
from hapx.render import plan_dot, plan_tree, plan_tree_text, write_dot


def occ(action: str, step: int, branch: int = 0) -> dict:
    return {"action": action, "step": step, "branch": branch}


def split(step: int, parent: int, child: int, literal: str) -> dict:
    return {"step": step, "parent": parent, "child": child, "literal": literal}


def knows(literal: str, step: int, at: int, branch: int) -> dict:
    return {"literal": literal, "step": step, "at": at, "branch": branch}


#: The seed's door example: open the door, look; the failure branch postdicts ab_doopen.
DOOR = {
    "status": "plan",
    "horizon": 2,
    "strength": 100,
    "m_value": 0,
    "exogenous": 0,
    "actions": 2,
    "occurrences": [occ("doopen(d1)", 0), occ("senseopen(d1)", 1)],
    "branches": [split(1, 0, 1, "neg(open(d1))")],
    "leaves": [{"branch": 0, "goal": True}, {"branch": 1, "goal": False}],
    "knowledge": [
        knows("neg(open(d1))", 0, 0, 0),
        knows("open(d1)", 2, 2, 0),
        knows("neg(ab_doopen(d1))", 0, 2, 0),
        knows("neg(ab_doopen(d1))", 0, 3, 0),
        knows("ab_doopen(d1)", 0, 2, 1),
        knows("neg(ab_doopen(d1))", 1, 1, 0),  # known when it held: no postdiction
    ],
}

#: Sense f at 0; the f branch senses g at 2, the neg(f) branch senses h at 2.
NESTED = {
    "status": "plan",
    "horizon": 4,
    "strength": 100,
    "actions": 8,
    "occurrences": [
        occ("sensef", 0),
        occ("a", 1),
        occ("senseg", 2),
        occ("c", 3),
        occ("e", 1, 1),
        occ("senseh", 2, 1),
        occ("x", 2, 1),
        occ("d", 3, 2),
    ],
    "branches": [
        split(0, 0, 1, "neg(f)"),
        split(2, 0, 2, "neg(g)"),
        split(2, 1, 3, "neg(h)"),
    ],
    "leaves": [
        {"branch": 0, "goal": True},
        {"branch": 1, "goal": True},
        {"branch": 2, "goal": True},
        {"branch": 3, "goal": False},
    ],
    "knowledge": [],
}

NO_PLAN = {
    "status": "no-plan",
    "horizon": 5,
    "occurrences": [],
    "branches": [],
    "leaves": [],
    "knowledge": [],
}


# -- text ---------------------------------------------------------------------


def test_door_text() -> None:
    assert plan_tree_text(DOOR, {"ab_doopen(d1)"}) == (
        "plan: horizon 2, 2 actions, 2 branches, strength 100\n"
        "step 0 [b0]  doopen(d1)\n"
        "step 1 [b0]  senseopen(d1)\n"
        "  if open(d1):\n"
        "    step 2 [b0]  GOAL  postdicted: neg(ab_doopen(d1))@0\n"
        "  if neg(open(d1)):\n"
        "    step 2 [b1]  no goal  postdicted: ab_doopen(d1)@0\n"
    )


def test_nested_text() -> None:
    assert plan_tree_text(NESTED) == (
        "plan: horizon 4, 8 actions, 4 branches, strength 100\n"
        "step 0 [b0]  sensef\n"
        "  if f:\n"
        "    step 1 [b0]  a\n"
        "    step 2 [b0]  senseg\n"
        "      if g:\n"
        "        step 3 [b0]  c\n"
        "        step 4 [b0]  GOAL\n"
        "      if neg(g):\n"
        "        step 3 [b2]  d\n"
        "        step 4 [b2]  GOAL\n"
        "  if neg(f):\n"
        "    step 1 [b1]  e\n"
        "    step 2 [b1]  senseh, x\n"
        "      if h:\n"
        "        step 4 [b1]  GOAL\n"
        "      if neg(h):\n"
        "        step 4 [b3]  no goal\n"
    )


def test_no_plan_text() -> None:
    assert plan_tree_text(NO_PLAN) == "no plan (no-plan, horizon 5)"
    assert plan_tree_text({"status": "timeout"}) == "no plan (timeout)"
    assert plan_tree(NO_PLAN) is None


def test_empty_plan_is_one_leaf() -> None:
    plan = {
        "status": "plan",
        "horizon": 0,
        "occurrences": [],
        "branches": [],
        "leaves": [{"branch": 0, "goal": True}],
        "knowledge": [],
    }
    assert plan_tree_text(plan).splitlines()[1:] == ["step 0 [b0]  GOAL"]


def test_idle_steps_inside_a_branch_are_shown() -> None:
    plan = {
        "status": "plan",
        "horizon": 4,
        "occurrences": [occ("a", 0), occ("b", 2)],
        "branches": [],
        "leaves": [{"branch": 0, "goal": True}],
        "knowledge": [],
    }
    assert plan_tree_text(plan).splitlines()[1:] == [
        "step 0 [b0]  a",
        "step 1 [b0]  (no action)",
        "step 2 [b0]  b",
        "step 4 [b0]  GOAL",
    ]


def test_an_unreachable_branch_is_reported_not_lost() -> None:
    plan = dict(DOOR, occurrences=[*DOOR["occurrences"], occ("stray", 1, 7)])
    assert plan_tree_text(plan).endswith("not reached from branch 0: b7\n")


def test_complement() -> None:
    assert complement("neg(open(d1))") == "open(d1)"
    assert complement("open(d1)") == "neg(open(d1))"


# -- DOT ----------------------------------------------------------------------


def test_door_dot() -> None:
    dot = plan_dot(DOOR)
    assert dot.startswith("digraph plan {")
    assert "s0b0 -> s1b0\n" in dot  # plain succession: no label
    assert 's1b0 -> s2b0_leaf [label="open(d1)"]' in dot
    assert 's1b0 -> s2b1_leaf [label="neg(open(d1))"]' in dot
    goal = next(
        line for line in dot.splitlines() if line.strip().startswith("s2b0_leaf [")
    )
    assert "doublecircle" in goal and "palegreen" in goal and "GOAL" in goal
    failed = next(
        line for line in dot.splitlines() if line.strip().startswith("s2b1_leaf [")
    )
    assert "doublecircle" not in failed and "no goal" in failed
    assert 's0b0 [label="step 0, b0\\ndoopen(d1)"]' in dot


def test_nested_dot_has_every_node_and_split_edge() -> None:
    dot = plan_dot(NESTED)
    for edge in [
        "s0b0 -> s1b0 [label=f]",
        's0b0 -> s1b1 [label="neg(f)"]',
        "s2b0 -> s3b0 [label=g]",
        's2b0 -> s3b2 [label="neg(g)"]',
        "s2b1 -> s4b1_leaf [label=h]",
        's2b1 -> s4b3_leaf [label="neg(h)"]',
        "s3b0 -> s4b0_leaf\n",
        "s3b2 -> s4b2_leaf\n",
    ]:
        assert edge in dot
    assert dot.count("doublecircle") == 3
    assert 'label="step 2, b1\\nsenseh\\nx"' in dot


def test_no_plan_dot() -> None:
    dot = plan_dot(NO_PLAN)
    assert "no plan (no-plan, horizon 5)" in dot
    assert "->" not in dot


def test_write_dot_writes_dot_text(tmp_path: Path) -> None:
    written = write_dot(DOOR, tmp_path / "door.dot")
    assert written.path == tmp_path / "door.dot" and written.format == "dot"
    assert written.path.read_text(encoding="utf-8") == plan_dot(DOOR)


def test_write_dot_without_graphviz_falls_back_to_dot_text(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(render.shutil, "which", lambda _name: None)
    written = write_dot(DOOR, tmp_path / "door.png")
    assert written.path == tmp_path / "door.dot"
    assert "not installed" in written.message and "door.png" in written.message
    assert not (tmp_path / "door.png").exists()
    assert written.path.read_text(encoding="utf-8") == plan_dot(DOOR)


@pytest.mark.skipif(
    shutil.which("dot") is None, reason="Graphviz 'dot' is not installed"
)
def test_write_dot_renders_svg_with_graphviz(tmp_path: Path) -> None:
    written = write_dot(DOOR, tmp_path / "door.svg")
    assert written.format == "svg"
    assert "<svg" in written.path.read_text(encoding="utf-8")
