"""The command line (tools/run.py, SPEC §3) run as a user runs it: a subprocess.

Exit status: 0 plan / goal, 1 no plan / failed, 2 bad input or usage, 3 time-out.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.eventschema import check_events, check_plan

REPO = Path(__file__).resolve().parents[1]
DOOR = ["domains/door/domain.pddl", "domains/door/problem.pddl"]
DOOR_DOMAIN = REPO / DOOR[0]

PLAN_KEYS = {
    "status",
    "horizon",
    "strength",
    "m_value",
    "exogenous",
    "actions",
    "occurrences",
    "branches",
    "leaves",
    "knowledge",
    "graph",  # SPEC §6: beside the tree keys
}
EVENTS = {"plan", "exec", "sensed", "postdicted", "explained", "goal", "failed"}


def run(*args: str, timeout: float = 60) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "tools/run.py", *args],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def assert_clean_error(proc: subprocess.CompletedProcess[str], status: int = 2) -> None:
    """Exit ``status``, a short message on stderr, no Python traceback."""
    assert proc.returncode == status, (proc.returncode, proc.stdout, proc.stderr)
    assert "Traceback" not in proc.stderr, proc.stderr
    assert "error" in proc.stderr, proc.stderr
    assert len(proc.stderr.strip().splitlines()) <= 3, proc.stderr


@pytest.fixture(scope="module")
def door_plan() -> tuple[subprocess.CompletedProcess[str], dict]:
    proc = run("plan", *DOOR, "--json")
    lines = proc.stdout.strip().splitlines()
    assert len(lines) == 1, proc.stdout  # one JSON object
    check_plan(json.loads(lines[0]))
    return proc, json.loads(lines[0])


# -- translate ----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def door_facts() -> subprocess.CompletedProcess[str]:
    return run("translate", *DOOR)


def test_translate_prints_facts(door_facts: subprocess.CompletedProcess[str]) -> None:
    proc = door_facts
    assert proc.returncode == 0, proc.stderr
    assert "a(doopen(d1))." in proc.stdout.split()
    assert "init(neg(open(d1)))." in proc.stdout.split()


def test_translate_output_file(
    tmp_path: Path, door_facts: subprocess.CompletedProcess[str]
) -> None:
    out = tmp_path / "facts.lp"
    proc = run("translate", *DOOR, "-o", str(out))
    assert proc.returncode == 0, proc.stderr
    assert "a(doopen(d1))." not in proc.stdout
    assert out.read_text() == door_facts.stdout
    assert "a(doopen(d1))." in out.read_text().split()


# -- plan ---------------------------------------------------------------------------------


def test_plan_json_door(door_plan: tuple[subprocess.CompletedProcess[str], dict]) -> None:
    proc, plan = door_plan
    assert proc.returncode == 0, proc.stderr
    assert set(plan) == PLAN_KEYS
    assert plan["status"] == "plan"
    assert plan["horizon"] == 2
    assert plan["exogenous"] == 0
    assert plan["actions"] == len(plan["occurrences"])
    assert {"action": "doopen(d1)", "step": 0, "branch": 0} in plan["occurrences"]
    assert {"step": 1, "parent": 0, "child": 1, "literal": "neg(open(d1))"} in plan["branches"]
    goals = sorted(leaf["goal"] for leaf in plan["leaves"])
    assert goals == [False, True]
    assert plan["strength"] == 50
    knowledge = plan["knowledge"]
    assert {"literal": "neg(ab_doopen(d1))", "step": 0, "at": 2, "branch": 0} in knowledge
    assert {"literal": "ab_doopen(d1)", "step": 0, "at": 2, "branch": 1} in knowledge
    for entry in knowledge:
        assert set(entry) == {"literal", "step", "at", "branch"}
        assert entry["step"] <= entry["at"]


def test_plan_text_tree_and_progress() -> None:
    proc = run("plan", *DOOR)
    assert proc.returncode == 0, proc.stderr
    assert "GOAL" in proc.stdout
    assert "doopen(d1)" in proc.stdout
    assert "horizon" in proc.stderr  # progress of the iterative deepening
    with pytest.raises(json.JSONDecodeError):
        json.loads(proc.stdout)


def test_plan_dot_file(tmp_path: Path) -> None:
    out = tmp_path / "plan.dot"
    proc = run("plan", *DOOR, "-q", "--dot", str(out))
    assert proc.returncode == 0, proc.stderr
    text = out.read_text()
    assert "digraph" in text
    assert "doopen(d1)" in text


@pytest.mark.skipif(shutil.which("dot") is None, reason="Graphviz 'dot' not installed")
def test_plan_svg_file(tmp_path: Path) -> None:
    out = tmp_path / "plan.svg"
    proc = run("plan", *DOOR, "-q", "--dot", str(out))
    assert proc.returncode == 0, proc.stderr
    text = out.read_text()
    assert "<svg" in text
    assert "doopen(d1)" in text


def test_plan_horizon_too_short_is_no_plan() -> None:
    proc = run("plan", *DOOR, "--horizon", "1", "--json")
    assert proc.returncode == 1, proc.stderr
    result = json.loads(proc.stdout)
    check_plan(result)
    assert result["status"] == "no-plan"
    assert "Traceback" not in proc.stderr


def test_plan_optimize() -> None:
    proc = run("plan", *DOOR, "--optimize", "--json", "-q")
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr.strip() == ""  # -q: no progress
    plan = json.loads(proc.stdout)
    check_plan(plan)
    assert set(plan) == PLAN_KEYS
    assert plan["status"] == "plan"
    assert plan["actions"] == 2
    assert plan["strength"] == 50


def test_clingo_options_pass_through() -> None:
    proc = run("plan", *DOOR, "--json", "-q", "--", "--parallel-mode=2")
    assert proc.returncode == 0, proc.stderr
    plan = json.loads(proc.stdout)
    assert plan["status"] == "plan"
    assert plan["horizon"] == 2


def test_tiny_time_limit_is_timeout() -> None:
    proc = run("plan", *DOOR, "--json", "-q", "--", "--time-limit=0.000001")
    assert proc.returncode == 3, (proc.stdout, proc.stderr)
    assert json.loads(proc.stdout)["status"] == "timeout"
    assert "Traceback" not in proc.stderr


def test_time_limit_during_search_is_timeout(contingent: Path) -> None:
    """doors5 has no plan below horizon 7 and horizon 6 alone takes seconds."""
    doors5 = contingent / "doors5"
    proc = run(
        "plan",
        str(doors5 / "domain.pddl"),
        str(doors5 / "problem.pddl"),
        "--max-horizon",
        "20",
        "--json",
        "-q",
        "--",
        "--time-limit=0.5",
    )
    assert proc.returncode == 3, (proc.stdout, proc.stderr)
    assert json.loads(proc.stdout)["status"] == "timeout"


def test_a_timed_out_search_prints_progress_then_its_answer(contingent: Path) -> None:
    """Without -q a search cut by the time limit writes only progress lines to stderr
    and one JSON answer, the time-out, to stdout."""
    doors5 = contingent / "doors5"
    proc = run(
        "plan",
        str(doors5 / "domain.pddl"),
        str(doors5 / "problem.pddl"),
        "--max-horizon",
        "20",
        "--json",
        "--",
        "--time-limit=1",
    )
    assert proc.returncode == 3, (proc.stdout, proc.stderr)
    (line,) = proc.stdout.splitlines()
    assert json.loads(line)["status"] == "timeout"
    assert all(x.startswith("hapx: ") for x in proc.stderr.splitlines()), proc.stderr


# -- bad input ----------------------------------------------------------------------------


def _bad_domain(kind: str, tmp_path: Path) -> Path:
    path = tmp_path / f"{kind}.pddl"
    if kind == "empty":
        path.write_text("")
    elif kind == "binary":
        path.write_bytes(bytes(range(256)) * 4)
    elif kind == "unknown-predicate":
        text = DOOR_DOMAIN.read_text()
        assert "(open ?d))" in text
        path.write_text(text.replace("(open ?d))", "(opn ?d))", 1))
    # "missing": not created
    return path


@pytest.mark.parametrize("command", ["translate", "plan"])
@pytest.mark.parametrize("kind", ["missing", "empty", "binary", "unknown-predicate"])
def test_bad_domain_file(kind: str, command: str, tmp_path: Path) -> None:
    domain = _bad_domain(kind, tmp_path)
    proc = run(command, str(domain), DOOR[1])
    assert_clean_error(proc)
    first = proc.stderr.strip().splitlines()[0]
    assert re.match(rf"{re.escape(str(domain))}:\d+:\d+: error: ", first), first
    if kind == "unknown-predicate":
        assert "opn" in first


def test_bad_problem_file(tmp_path: Path) -> None:
    problem = tmp_path / "problem.pddl"
    problem.write_text("(define (problem p) (:domain door)\n  (:objects d1 - door)\n  (:init (")
    proc = run("plan", DOOR[0], str(problem))
    assert_clean_error(proc)
    assert re.match(rf"{re.escape(str(problem))}:\d+:\d+: error: ", proc.stderr), proc.stderr


@pytest.mark.parametrize(
    "args",
    [
        ["plan", *DOOR, "--no-such-flag"],
        ["plan", DOOR[0]],  # missing problem
        ["plan", *DOOR, "--horizon"],  # missing value
        ["plan", *DOOR, "--horizon", "two"],
        ["plan", *DOOR, "--horizon", "2", "--max-horizon", "3"],  # exclusive
        ["online", *DOOR],  # missing --world
        ["frobnicate"],
        [],
    ],
    ids=[
        "unknown-option",
        "missing-argument",
        "missing-value",
        "not-an-int",
        "exclusive",
        "missing-world",
        "unknown-command",
        "no-command",
    ],
)
def test_bad_usage(args: list[str]) -> None:
    assert_clean_error(run(*args))


def test_bad_clingo_option() -> None:
    proc = run("plan", *DOOR, "-q", "--", "--no-such-option")
    assert_clean_error(proc)
    assert "no-such-option" in proc.stderr


def test_bad_time_limit_value() -> None:
    proc = run("plan", *DOOR, "-q", "--", "--time-limit=abc")
    assert_clean_error(proc)


def test_negative_horizon_is_bad_usage() -> None:
    proc = run("plan", *DOOR, "-q", "--json", "--horizon", "-1")
    assert_clean_error(proc)


def test_negative_branches_is_bad_usage() -> None:
    proc = run("plan", *DOOR, "-q", "--json", "--branches", "-1")
    assert_clean_error(proc)


def test_unwritable_translate_output(tmp_path: Path) -> None:
    proc = run("translate", *DOOR, "-o", str(tmp_path / "no" / "such" / "dir" / "facts.lp"))
    assert_clean_error(proc)


def test_unwritable_dot_output(tmp_path: Path) -> None:
    proc = run("plan", *DOOR, "-q", "--dot", str(tmp_path / "no" / "such" / "dir" / "p.dot"))
    assert_clean_error(proc)


# -- online -------------------------------------------------------------------------------


def online_events(world: Path, *extra: str) -> tuple[subprocess.CompletedProcess[str], list]:
    proc = run("online", *DOOR, "--world", str(world), "--json", *extra)
    events = [json.loads(line) for line in proc.stdout.strip().splitlines()]
    for event in events:
        assert isinstance(event, dict), event
        assert event.get("event") in EVENTS, event
    check_events(events)
    return proc, events


def test_online_door_works(tmp_path: Path) -> None:
    world = tmp_path / "world.lp"
    world.write_text("")  # the door is not broken: doOpen works
    proc, events = online_events(world)
    assert proc.returncode == 0, proc.stderr
    assert events[0]["event"] == "plan"
    assert events[0]["horizon"] == 2
    assert {"event": "exec", "action": "doopen(d1)", "step": 0, "branch": 0} in events
    assert {"event": "sensed", "literal": "open(d1)", "step": 1} in events
    assert {"event": "postdicted", "literal": "neg(ab_doopen(d1))", "step": 0} in events
    assert events[-1]["event"] == "goal"
    assert sum(e["event"] in ("goal", "failed") for e in events) == 1


def test_online_door_broken(tmp_path: Path) -> None:
    world = tmp_path / "world.lp"
    world.write_text("true(ab_doopen(d1)).\n")  # a broken door can never be opened
    proc, events = online_events(world, "--max-horizon", "5")
    assert proc.returncode == 1, proc.stderr
    assert {"event": "exec", "action": "doopen(d1)", "step": 0, "branch": 0} in events
    assert {"event": "sensed", "literal": "neg(open(d1))", "step": 1} in events
    assert events[-1]["event"] == "failed"
    assert isinstance(events[-1].get("reason"), str)
    assert not any(e["event"] == "goal" for e in events)


def test_online_text_output(tmp_path: Path) -> None:
    world = tmp_path / "world.lp"
    world.write_text("")
    proc = run("online", *DOOR, "--world", str(world))
    assert proc.returncode == 0, proc.stderr
    assert "doopen(d1)" in proc.stdout
    assert "GOAL" in proc.stdout.upper()


def test_online_missing_world(tmp_path: Path) -> None:
    world = tmp_path / "nope.lp"
    proc = run("online", *DOOR, "--world", str(world))
    assert_clean_error(proc)
    assert str(world) in proc.stderr


def test_online_bad_world(tmp_path: Path) -> None:
    world = tmp_path / "world.lp"
    world.write_text("true(\n")
    proc = run("online", *DOOR, "--world", str(world))
    assert_clean_error(proc)
    assert re.match(rf"{re.escape(str(world))}:\d+:\d+: error: ", proc.stderr), proc.stderr


# -- incremental --------------------------------------------------------------------------


def test_incremental_program() -> None:
    proc = run("incremental")
    assert proc.returncode == 0, proc.stderr
    assert "#include <incmode>." in proc.stdout
    assert "#program step(t)." in proc.stdout
    assert "#program check(t)." in proc.stdout
    assert "#script" not in proc.stdout


def test_incremental_missing_file(tmp_path: Path) -> None:
    missing = tmp_path / "missing.lp"
    proc = run("incremental", str(missing))
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr
    assert str(missing) in proc.stderr


def test_a_reader_that_goes_away_ends_the_command_quietly() -> None:
    """``hapx translate ... | head``: the pipe closes before the command writes; the
    command ends with the shell's SIGPIPE status and no traceback."""
    proc = subprocess.Popen(
        [sys.executable, "tools/run.py", "translate", "domains/door/domain.pddl",
         "domains/door/problem.pddl"],
        cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert proc.stdout is not None and proc.stderr is not None
    proc.stdout.close()  # the reader is gone before anything is written
    err = proc.stderr.read()
    assert proc.wait(timeout=60) == 141, err
    assert "Traceback" not in err and "BrokenPipe" not in err
