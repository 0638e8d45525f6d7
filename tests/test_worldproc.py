"""A world in another process (SPEC §5): the protocol, its faults, no orphans.

The faulty worlds are tests/worlds/faulty_world.py (standard library only, so they
start in milliseconds); the honest one is examples/world_server.py.
"""

from __future__ import annotations

import json
import os
import re
import shlex
import signal
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hapx.api import translate
from hapx.control.path_control import OnlineController
from hapx.control.tree_control import Controller, Settings
from hapx.worlds.process import ProcessWorld, WorldFault, fluents_of
from hapx.worlds.simulated import SimulatedWorld

ROOT = Path(__file__).resolve().parents[1]
FAULTY = ROOT / "tests" / "worlds" / "faulty_world.py"
LYING = ROOT / "tests" / "worlds" / "lying_world.py"
SERVER = ROOT / "examples" / "world_server.py"
RUN = ROOT / "tools" / "run.py"
DOOR = ("domains/door/domain.pddl", "domains/door/problem.pddl")
BAALL = ("domains/baall/domain.pddl", "domains/baall/problem.pddl")


def faulty(mode: str, k: int, pidfile: Path | None = None) -> list[str]:
    return [sys.executable, str(FAULTY), mode, str(k), *([str(pidfile)] if pidfile else [])]


def alive(pid: int) -> bool:
    """The process exists and is not a zombie (a zombie runs nothing)."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except (FileNotFoundError, ProcessLookupError):
        return False
    return stat.rsplit(")", 1)[1].split()[0] not in ("Z", "X")


def gone(pid: int, seconds: float = 3.0) -> bool:
    end = time.perf_counter() + seconds
    while alive(pid):
        if time.perf_counter() > end:
            return False
        time.sleep(0.02)
    return True


def pids(pidfile: Path, count: int, seconds: float = 10.0) -> list[int]:
    end = time.perf_counter() + seconds
    while time.perf_counter() < end:
        if pidfile.exists():
            lines = pidfile.read_text().split()
            if len(lines) >= count:
                return [int(x) for x in lines]
        time.sleep(0.02)
    raise AssertionError(f"{pidfile} did not get {count} pids")


# -- the protocol, in process ---------------------------------------------------------


DOOR_FLUENTS = {"open(d1)", "ab_doopen(d1)"}


@pytest.mark.parametrize("mode, k, message", [
    ("garbage", 1, r"answer to monitor at step 0 is not JSON: '<<< all systems nominal >>>'"),
    ("nonobject", 1, r"answer to monitor at step 0 is not a JSON object: '\[1, 2\]'"),
    ("error", 2, r"reported an error at execute at step 0: motor stalled"),
    ("exit", 2, r"world exited with status 3 before answering execute at step 0"),
    ("kill", 2, r"world was killed by SIGKILL before answering execute at step 0"),
    ("hang", 2, r"did not answer execute at step 0 within 0.5 s \(--world-timeout\)"),
    ("repeat", 4, r"answered execute at step 1 for step 0 \(repeated step number\)"),
    ("alien", 2, r"'flying\(pig\)' is not a literal of a fluent of the problem"),
    ("badterm", 1, r"'open\(d1' is not a literal \(a clingo term\)"),
])
def test_a_world_fault_names_its_cause(mode: str, k: int, message: str) -> None:
    world = ProcessWorld(faulty(mode, k), timeout=0.5, fluents=DOOR_FLUENTS)
    with pytest.raises(WorldFault, match=message):
        for step in range(3):
            assert world.monitor(step) == []
            assert world.execute(step, ["doopen(d1)"]).took == {"doopen(d1)": 1}
    world.close()
    assert gone(world.pid)


def test_a_world_that_babbles_is_caught_before_its_line_is_taken_for_an_answer() -> None:
    world = ProcessWorld(faulty("babble", 1), timeout=2)
    assert world.monitor(0) == []
    # the second line is either still waiting (answers no request) or taken as the
    # answer to execute, which has no "sensed": a fault either way, never believed
    with pytest.raises(WorldFault, match=r"answers no request|'sensed' is missing"):
        world.execute(0, [])
    world.close()
    assert gone(world.pid)


def test_the_controller_must_ask_in_order() -> None:
    with ProcessWorld(faulty("ok", 0)) as world:
        world.monitor(0)
        with pytest.raises(WorldFault, match="execute at step 1 out of order"):
            world.execute(1, [])
        world.execute(0, [])
        with pytest.raises(WorldFault, match="monitor at step 0 out of order"):
            world.monitor(0)
    assert gone(world.pid)


def test_answers_are_read_as_clingo_terms() -> None:
    script = ("import sys, json\n"
              "for line in sys.stdin:\n"
              "    r = json.loads(line)\n"
              "    if r['op'] == 'end': break\n"
              "    print(json.dumps({'literals': ['neg( open(d1) )', 'neg(open(d1))']}"
              " if r['op'] == 'monitor' else {'sensed': ['open(d1)'], "
              "'took': {'doopen( d1 )': 2}, 'failed': ['doopen(d1)']}), flush=True)\n")
    with ProcessWorld([sys.executable, "-c", script], fluents=DOOR_FLUENTS) as world:
        assert world.monitor(0) == ["neg(open(d1))"]
        assert not world.takes_time
        out = world.execute(0, ["doopen(d1)"])
        assert world.takes_time  # it reported a took > 0: planning while acting is on
        assert (out.sensed, out.took, out.failed) == (["open(d1)"], {"doopen(d1)": 2},
                                                      ["doopen(d1)"])


def test_the_budget_cuts_a_hanging_world_before_its_timeout() -> None:
    """The fault names the budget: the 30 s timeout did not end the wait."""
    world = ProcessWorld(faulty("hang", 1), timeout=30, deadline=time.perf_counter() + 0.3)
    with pytest.raises(WorldFault, match="time budget exhausted while waiting for the "
                                         "world's answer to monitor at step 0"):
        world.monitor(0)
    world.close()
    assert gone(world.pid)


def test_close_kills_what_the_world_started(tmp_path) -> None:
    pidfile = tmp_path / "pids"
    world = ProcessWorld(faulty("spawn", 1, pidfile), timeout=30)
    import threading

    threading.Thread(target=lambda: pytest.raises(WorldFault, world.monitor, 0),
                     daemon=True).start()
    parent, child = pids(pidfile, 2)
    assert alive(parent) and alive(child)
    world.close()
    assert gone(parent) and gone(child)


def test_a_world_that_ignores_end_is_killed_after_the_grace() -> None:
    world = ProcessWorld(faulty("deaf", 0))
    world.monitor(0)
    world.end("goal")
    assert world.process.returncode == -signal.SIGKILL  # killed, it did not exit
    assert gone(world.pid)


def test_a_command_that_cannot_start_is_a_fault() -> None:
    with pytest.raises(WorldFault, match="cannot start the world command "
                                         "'/nonexistent/world': No such file"):
        ProcessWorld(["/nonexistent/world"])


# -- the controllers ------------------------------------------------------------------


def test_the_case_study_over_the_protocol_lives_the_same_story() -> None:
    """examples/world_server.py serving domains/baall/world.lp: the same events as the
    simulator in process (but the planning times, and whether a plan was prepared while
    acting: the server reports took, so the controller plans while acting), the goal,
    and the server gone."""
    facts = translate(*BAALL)

    def story(world) -> list[dict]:
        ctl = OnlineController(facts, world, Settings(max_actions=1))
        ctl.run()
        return [{k: v for k, v in e.items() if k not in ("ms", "acting")} for e in ctl.events]

    local = story(SimulatedWorld.from_file(facts, "domains/baall/world.lp"))
    world = ProcessWorld([sys.executable, str(SERVER), *BAALL, "domains/baall/world.lp"],
                         fluents=fluents_of(facts))
    remote = story(world)
    world.end(remote[-1]["event"])
    assert world.takes_time
    assert remote == local
    assert remote[-1] == {"event": "goal", "step": 13}
    assert {"event": "postdicted", "literal": "ab_doopen(d1)", "step": 0} in remote
    assert {"event": "explained", "action": "exoclosed(d3)", "step": 7} in remote
    assert gone(world.pid)


def test_the_tree_controller_turns_a_fault_into_the_failed_event() -> None:
    facts = translate(*DOOR)
    with ProcessWorld(faulty("error", 2), fluents=fluents_of(facts)) as world:
        ctl = Controller(facts, world, Settings())
        final = ctl.run()
    assert final == ctl.events[-1]
    assert final["event"] == "failed"
    assert "world fault: the world reported an error at execute at step 0: motor stalled" \
        == final["reason"]
    assert [e["event"] for e in ctl.events[:-1]] == ["plan", "exec"]


@pytest.mark.parametrize("mode, tree", [("hang", False), ("slow", False), ("hang", True)])
def test_a_run_ends_at_its_budget_whatever_the_world_does(mode: str, tree: bool) -> None:
    """SPEC §5: a run ends in goal or failed by the budget, however long the world's
    timeout: a hanging world is cut at the end of the budget, and the failure says so."""
    facts = translate(*(DOOR if tree else BAALL))  # the tree planner: a problem it plans fast
    budget = 1.0
    deadline = time.perf_counter() + budget
    with ProcessWorld(faulty(mode, 3), timeout=60, deadline=deadline) as world:
        settings = Settings(max_actions=1, budget=budget, paths=False if tree else None)
        ctl = (Controller if tree else OnlineController)(facts, world, settings)
        final = ctl.run()
    assert final["event"] == "failed" and ctl.events[-1] is final
    assert "time budget exhausted" in final["reason"], final
    if mode == "hang":
        assert final["reason"].startswith("world fault: time budget exhausted while waiting")


# -- the command line -----------------------------------------------------------------


def online(*args: str, timeout: float = 60) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(RUN), "online", *args, "--json"],
                          capture_output=True, text=True, cwd=ROOT, timeout=timeout)


def events(proc: subprocess.CompletedProcess) -> list[dict]:
    return [json.loads(line) for line in proc.stdout.splitlines()]


def command(argv: list[str]) -> str:
    return " ".join(shlex.quote(a) for a in argv)


@pytest.mark.parametrize("mode, message", [
    ("error", "the world reported an error at execute at step 0: motor stalled"),
    ("garbage", "the world's answer to execute at step 0 is not JSON: "
                "'<<< all systems nominal >>>'"),
    ("kill", "the world was killed by SIGKILL before answering execute at step 0"),
    ("hang", "the world did not answer execute at step 0 within 0.5 s (--world-timeout)"),
    ("repeat", "the world answered execute at step 0 for step -1 (repeated step number)"),
])
def test_cli_a_world_fault_ends_the_run_with_the_failed_event(tmp_path, mode: str,
                                                             message: str) -> None:
    pidfile = tmp_path / "pid"
    proc = online(*DOOR, "--world-cmd", command(faulty(mode, 2, pidfile)),
                  "--world-timeout", "0.5")
    assert proc.returncode == 1, proc.stderr
    evs = events(proc)
    assert evs[-1] == {"event": "failed", "reason": f"world fault: {message}"}
    # every event before the fault was printed: the plan and the action sent
    assert [e["event"] for e in evs[:-1]] == ["plan", "exec"]
    assert "Traceback" not in proc.stderr
    assert gone(pids(pidfile, 1)[0])


def test_cli_the_case_study_through_world_cmd_is_the_same_as_with_world() -> None:
    world = "domains/baall/world.lp"
    direct = online(*BAALL, "--world", world)
    remote = online(*BAALL, "--world-cmd", command([sys.executable, str(SERVER), *BAALL,
                                                    world]))
    assert direct.returncode == remote.returncode == 0, remote.stderr

    def strip(evs: list[dict]) -> list[dict]:  # the server reports took: remote thinks
        return [{k: v for k, v in e.items() if k not in ("ms", "acting")} for e in evs]

    assert strip(events(remote)) == strip(events(direct))
    assert not any("acting" in e for e in events(direct))  # an instant world: no thinking
    assert events(remote)[-1] == {"event": "goal", "step": 13}


def test_cli_a_lying_world_is_a_contradiction_and_the_chair_goes_on(tmp_path) -> None:
    """The lying door sensor of test_online_paths.py, in another process."""
    pidfile = tmp_path / "pid"
    cmd = command([sys.executable, str(LYING), *BAALL, "domains/baall/world_ok.lp",
                   str(pidfile)])
    proc = online(*BAALL, "--world-cmd", cmd, "--max-exo", "0", "--concurrency", "1")
    assert proc.returncode == 0, proc.stderr
    evs = events(proc)
    assert {"event": "contradiction", "step": 3, "literal": "neg(open(d1))",
            "known": "open(d1)"} in evs
    assert evs[-1] == {"event": "goal", "step": 7}
    assert gone(pids(pidfile, 1)[0])


def test_cli_a_hanging_world_is_cut_by_the_budget(tmp_path) -> None:
    pidfile = tmp_path / "pid"
    proc = online(*DOOR, "--world-cmd", command(faulty("hang", 2, pidfile)),
                  "--world-timeout", "60", "--budget", "1.5")
    assert proc.returncode == 1
    assert events(proc)[-1] == {
        "event": "failed",
        "reason": "world fault: time budget exhausted while waiting for the world's "
                  "answer to execute at step 0"}
    assert gone(pids(pidfile, 1)[0])


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_cli_an_interrupt_ends_the_run_and_the_world(tmp_path, sig: int) -> None:
    pidfile = tmp_path / "pids"
    proc = subprocess.Popen(
        [sys.executable, str(RUN), "online", *DOOR, "--json", "--world-cmd",
         command(faulty("spawn", 2, pidfile)), "--world-timeout", "60"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT)
    lines = []
    assert proc.stdout is not None
    for line in proc.stdout:  # the action is sent: the controller waits for the world
        lines.append(json.loads(line))
        if lines[-1]["event"] == "exec":
            break
    parent, child = pids(pidfile, 2)
    proc.send_signal(sig)
    out, err = proc.communicate(timeout=20)
    lines += [json.loads(line) for line in out.splitlines()]
    assert proc.returncode == 1, err
    assert lines[-1] == {"event": "failed", "reason": "interrupted"}
    assert "Traceback" not in err
    assert gone(parent) and gone(child)


def test_cli_world_cmd_usage(tmp_path) -> None:
    proc = online(*DOOR, "--world-cmd", "/nonexistent/world")
    assert proc.returncode == 1
    assert events(proc) == [{"event": "failed", "reason": "world fault: cannot start the "
                             "world command '/nonexistent/world': No such file or directory"}]
    for bad, message in [
        (["--world-cmd", "'unclosed"], "--world-cmd: No closing quotation"),
        (["--world-cmd", "  "], "--world-cmd: expected a command"),
        (["--world-cmd", "x", "--world", "w.lp"], "not allowed with argument"),
        (["--world-cmd", "x", "--world-timeout", "0"], "--world-timeout 0.0: expected"),
        (["--world-cmd", "x", "--state", "2"], "--state needs a CLG --world FILE"),
    ]:
        proc = online(*DOOR, *bad)
        assert proc.returncode == 2, bad
        assert re.search(re.escape(message), proc.stderr), (bad, proc.stderr)
        assert "Traceback" not in proc.stderr
    assert os.path.exists(FAULTY)


# -- whatever the world answers ---------------------------------------------------------

JSON = st.recursive(
    st.none() | st.booleans() | st.integers(-3, 3) | st.floats(allow_nan=False)
    | st.sampled_from(["open(d1)", "neg(open(d1))", "doopen(d1)", "open(d1", "neg(x)",
                       "", "é", "1", "neg(neg(open(d1)))", '"open(d1)"']),
    lambda inner: st.lists(inner, max_size=3)
    | st.dictionaries(st.sampled_from(["literals", "sensed", "took", "failed", "step",
                                       "error", "doopen(d1)", "x"]), inner, max_size=4),
    max_leaves=8)
LITERALS = st.lists(st.sampled_from(["open(d1)", "neg(open(d1))", "ab_doopen(d1)",
                                     "neg( ab_doopen(d1) )"]), max_size=3)
VALID = st.fixed_dictionaries(
    {"literals": LITERALS, "sensed": LITERALS},
    optional={"took": st.fixed_dictionaries({"doopen(d1)": st.integers(0, 9)}),
              "failed": st.just(["doopen(d1)"]), "step": st.just(0)})
ANSWER = st.one_of(
    VALID.map(json.dumps),
    JSON.map(json.dumps),
    st.dictionaries(st.sampled_from(["literals", "sensed", "took", "failed", "step"]), JSON,
                    min_size=1).map(json.dumps),
    # the shell world gets its line as an argument, which cannot hold a NUL byte
    st.text(alphabet=st.characters(blacklist_categories=["Cs"],
                                   blacklist_characters="\n\r\x00"),
            max_size=40),
)


def test_any_answer_is_a_result_or_a_fault() -> None:
    """One answer line, any line: the world call returns what the protocol allows, or
    raises WorldFault; nothing else escapes.  Both happened, many times."""
    seen: Counter[str] = Counter()

    @settings(max_examples=60, derandomize=True, deadline=None, database=None)
    @given(answer=ANSWER, op=st.sampled_from(["monitor", "execute"]))
    def prop(answer: str, op: str) -> None:
        # a shell world: reads the request, writes the line, then waits for stdin's end
        argv = ["sh", "-c", 'read -r request; printf "%s\\n" "$1"; cat >/dev/null', "sh",
                answer]
        with ProcessWorld(argv, timeout=5, fluents=DOOR_FLUENTS) as world:
            try:
                if op == "monitor":
                    result = world.monitor(0)
                    assert all(lit.startswith(("open(", "ab_", "neg(")) for lit in result)
                else:
                    out = world.execute(0, ["doopen(d1)"])
                    assert set(out.took) | set(out.failed) <= {"doopen(d1)"}
                    assert all(isinstance(s, int) and s >= 0 for s in out.took.values())
                seen["answer"] += 1
            except WorldFault as fault:
                assert str(fault)
                seen["fault"] += 1
        assert gone(world.pid)

    prop()
    assert seen["answer"] >= 3 and seen["fault"] >= 20, seen
