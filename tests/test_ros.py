"""hapx over ROS 1 (SPEC §6, docs/ROS.md): ``online --ros`` against ``ros-world``.

Every test that needs ROS starts its own master (``rosmaster --core``) on a free
localhost port, with ROS_MASTER_URI, ROS_HOME and ROS_LOG_DIR of its own, and a
topic namespace of its own; when it ends, no process whose command line names that
namespace (the hapx processes and their ROS bridges) and no master is left.

ROS is needed: without it these tests fail (they are never skipped) and say how to
get it; ``.ci/run`` installs it.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import uuid
import xmlrpc.client
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from hapx.ros import ros_python

ROOT = Path(__file__).resolve().parents[1]
RUN = ROOT / "tools" / "run.py"
BAALL = ("domains/baall/domain.pddl", "domains/baall/problem.pddl")
WORLD = "domains/baall/world.lp"
PACKAGES = "ros-core python3-rospy python3-std-msgs"


def ros_missing() -> str | None:
    """Why ROS cannot run here (None: it can)."""
    python = ros_python()
    if shutil.which("rosmaster") is None:
        return "there is no rosmaster command"
    probe = subprocess.run([python, "-c", "import rospy, std_msgs.msg"],
                           capture_output=True, text=True)
    if probe.returncode != 0:
        tail = (probe.stderr.strip().splitlines() or ["?"])[-1]
        return f"{python} cannot import rospy and std_msgs ({tail})"
    return None


def alive(pid: int) -> bool:
    """The process exists and is not a zombie."""
    try:
        os.kill(pid, 0)
        stat = Path(f"/proc/{pid}/stat").read_text()
    except (ProcessLookupError, FileNotFoundError):
        return False
    except PermissionError:
        return True
    return stat.rsplit(")", 1)[1].split()[0] not in ("Z", "X")


def processes_naming(text: str) -> list[tuple[int, str]]:
    """The live processes whose command line contains ``text`` (from /proc)."""
    out = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit() or int(entry.name) == os.getpid():
            continue
        try:
            argv = (entry / "cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        line = " ".join(a.decode("utf-8", "replace") for a in argv if a)
        if text in line and alive(int(entry.name)):
            out.append((int(entry.name), line))
    return out


def none_left(text: str, seconds: float = 5.0) -> list[tuple[int, str]]:
    """Wait until no process names ``text``; those still there after ``seconds``."""
    end = time.monotonic() + seconds
    while True:
        left = processes_naming(text)
        if not left or time.monotonic() > end:
            return left
        time.sleep(0.05)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@dataclass
class Ros:
    """A ROS master of one test, the environment to reach it, a namespace."""

    env: dict[str, str]
    ns: str
    master: subprocess.Popen
    tmp: Path
    started: list[subprocess.Popen] = field(default_factory=list)

    def hapx(self, *args: str, stderr_name: str, **popen: object) -> subprocess.Popen:
        err = (self.tmp / stderr_name).open("w")
        proc = subprocess.Popen([sys.executable, str(RUN), *args], cwd=ROOT, env=self.env,
                                stdout=subprocess.PIPE, stderr=err, text=True, **popen)
        err.close()
        self.started.append(proc)
        return proc

    def world(self, *extra: str, wait: bool = True) -> subprocess.Popen:
        """``hapx ros-world`` serving the case study's world, in a process group of its
        own (the test may stop or kill it, bridge and all); ready when ``wait``."""
        proc = self.hapx("ros-world", *BAALL, WORLD, "--ros-ns", self.ns, *extra,
                         stderr_name="world.err", start_new_session=True)
        if wait:
            end = time.monotonic() + 30
            while "serving" not in self.stderr("world.err"):
                assert proc.poll() is None, self.stderr("world.err")
                assert time.monotonic() < end, "ros-world did not get ready in 30 s"
                time.sleep(0.02)
        return proc

    def online(self, *extra: str) -> subprocess.Popen:
        return self.hapx("online", *BAALL, "--ros", "--ros-ns", self.ns, "--json",
                         "--concurrency", "1", *extra, stderr_name="online.err")

    def nodes(self) -> set[str]:
        """The nodes the master knows (publishers, subscribers, services)."""
        code, _, state = xmlrpc.client.ServerProxy(self.env["ROS_MASTER_URI"]).getSystemState(
            "/hapx_test")
        assert code == 1
        return {node for part in state for _, nodes in part for node in nodes}

    def stderr(self, name: str) -> str:
        path = self.tmp / name
        return path.read_text() if path.exists() else ""


@pytest.fixture
def ros(tmp_path: Path):
    why = ros_missing()
    if why is not None:
        pytest.fail(f"ROS 1 is not installed: {why}.  .ci/run installs it "
                    f"(apt-get install -y {PACKAGES}); or set HAPX_ROS_PYTHON to a "
                    "Python that has rospy", pytrace=False)
    home = tmp_path / "ros"
    (home / "log").mkdir(parents=True)
    port = free_port()
    uri = f"http://127.0.0.1:{port}"
    env = dict(os.environ, ROS_MASTER_URI=uri, ROS_HOME=str(home),
               ROS_LOG_DIR=str(home / "log"), ROS_IP="127.0.0.1")
    env.pop("ROS_HOSTNAME", None)
    env.pop("ROS_NAMESPACE", None)
    log = (tmp_path / "master.log").open("w")
    master = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env,
                              stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    log.close()
    end = time.monotonic() + 20
    while True:
        try:
            xmlrpc.client.ServerProxy(uri).getPid("/hapx_test")
            break
        except OSError:
            assert master.poll() is None, (tmp_path / "master.log").read_text()
            assert time.monotonic() < end, "the ROS master did not start in 20 s"
            time.sleep(0.05)
    ns = f"/hapx_test_{uuid.uuid4().hex[:12]}"
    state = Ros(env=env, ns=ns, master=master, tmp=tmp_path)
    try:
        yield state
    finally:
        for proc in state.started:  # what a failed test left: not to pile up
            if proc.poll() is None:
                try:
                    os.killpg(proc.pid, signal.SIGKILL)
                except (ProcessLookupError, PermissionError):
                    proc.kill()
            proc.wait(timeout=10)
            if proc.stdout is not None:
                proc.stdout.close()
        left = none_left(ns, 5)
        for pid, _ in left:
            os.kill(pid, signal.SIGKILL)
        os.killpg(master.pid, signal.SIGKILL)
        master.wait(timeout=10)
        assert not alive(master.pid)
        assert not left, f"processes of the test left: {left}"


def events(text: str) -> list[dict]:
    return [json.loads(line) for line in text.splitlines()]


def strip(evs: list[dict], keys: tuple[str, ...] = ("ms",)) -> list[dict]:
    return [{k: v for k, v in e.items() if k not in keys} for e in evs]


def direct(*extra: str) -> list[dict]:
    """The case study with the simulated world in process: the reference."""
    proc = subprocess.run([sys.executable, str(RUN), "online", *BAALL, "--world", WORLD,
                           "--json", "--concurrency", "1", *extra],
                          capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert proc.returncode == 0, proc.stderr
    return events(proc.stdout)


def finish(proc: subprocess.Popen, seconds: float = 60) -> tuple[str, int]:
    """The rest of the process's output and its status.  Read through its stdout
    object, not by communicate(timeout=...), which reads the pipe's descriptor and
    would miss the lines that read_until_exec's iteration has buffered already."""
    try:
        proc.wait(timeout=seconds)
    except subprocess.TimeoutExpired:
        proc.kill()
        raise
    out = proc.stdout.read() if proc.stdout is not None else ""
    if proc.stderr is not None:
        proc.stderr.read()
    return out, proc.returncode


def read_until_exec(proc: subprocess.Popen, count: int) -> list[dict]:
    """The events up to the ``count``-th ``exec`` (the world is then mid-run)."""
    got: list[dict] = []
    assert proc.stdout is not None
    execs = 0
    for line in proc.stdout:
        got.append(json.loads(line))
        execs += got[-1]["event"] == "exec"
        if execs == count:
            return got
    raise AssertionError(f"the run ended before {count} actions: {got}")


# -- the case study through ROS ------------------------------------------------------------


def test_the_case_study_through_ros_lives_the_same_story_as_with_world(ros: Ros) -> None:
    reference = direct()
    world = ros.world()
    out, status = finish(ros.online())
    assert status == 0, ros.stderr("online.err")
    remote = events(out)
    assert remote[-1] == {"event": "goal", "step": 13}
    # The world node reports what each action took (1 s, the simulator's default), so
    # the controller thinks while it acts and its plan events say at which step
    # ("acting"), as with --world-cmd (tests/test_worldproc.py).  Nothing else differs.
    assert strip(remote, ("ms", "acting")) == strip(reference, ("ms", "acting"))
    assert not any("acting" in e for e in reference)
    assert {k for e in remote for k in e} - {k for e in reference for k in e} == {"acting"}
    assert world.wait(timeout=10) == 0  # the controller's end: the world node exits
    assert "the controller ended the run: goal" in ros.stderr("world.err")
    assert none_left(ros.ns) == []
    assert ros.nodes() == set()  # both nodes left the master: no stale registrations


def test_without_thinking_the_events_are_those_of_world_but_for_the_times(ros: Ros) -> None:
    reference = direct("--no-think")
    world = ros.world()
    out, status = finish(ros.online("--no-think"))
    assert status == 0, ros.stderr("online.err")
    assert strip(events(out)) == strip(reference)
    assert strip(reference) == strip(direct())  # --no-think changes nothing in process
    assert world.wait(timeout=10) == 0
    assert none_left(ros.ns) == []


def test_the_world_node_may_start_after_the_controller(ros: Ros) -> None:
    online = ros.online("--world-timeout", "20")
    time.sleep(1.0)
    world = ros.world(wait=False)
    out, status = finish(online)
    assert status == 0, ros.stderr("online.err") + ros.stderr("world.err")
    assert events(out)[-1] == {"event": "goal", "step": 13}
    assert world.wait(timeout=10) == 0
    assert none_left(ros.ns) == []


# -- faults: every one a failed event that names its cause, no process left ----------------


TIMEOUT = 4.0


def test_a_world_node_killed_mid_run_is_a_fault_that_says_it_left(ros: Ros) -> None:
    """Noticed as the node leaving, not as a request unanswered within the timeout."""
    world = ros.world("--act-seconds", "0.3")
    online = ros.online("--world-timeout", f"{TIMEOUT:g}")
    before = read_until_exec(online, 3)
    os.kill(world.pid, signal.SIGKILL)  # hapx ros-world only: its bridge must go itself
    out, status = finish(online)
    evs = before + events(out)
    assert status == 1, ros.stderr("online.err")
    assert evs[-1]["event"] == "failed"
    assert evs[-1]["reason"].startswith("world fault: "), evs[-1]
    assert "the ROS world node left: nothing subscribes to " + ros.ns in evs[-1]["reason"]
    assert sum(e["event"] == "failed" for e in evs) == 1
    assert "Traceback" not in ros.stderr("online.err")
    assert none_left(ros.ns) == [], "the world's bridge outlived it"


def test_a_world_node_that_stops_answering_is_a_timeout_fault(ros: Ros) -> None:
    world = ros.world("--act-seconds", "0.3")
    online = ros.online("--world-timeout", f"{TIMEOUT:g}")
    read_until_exec(online, 3)
    os.killpg(world.pid, signal.SIGSTOP)  # the node and its bridge: alive, silent
    try:
        out, status = finish(online)
    finally:
        os.killpg(world.pid, signal.SIGKILL)
        world.wait(timeout=10)
    last = events(out)[-1]
    assert status == 1, ros.stderr("online.err")
    assert last["event"] == "failed"
    assert last["reason"].startswith("world fault: the world did not answer "), last
    assert last["reason"].endswith(f"within {TIMEOUT:g} s (--world-timeout)"), last
    assert none_left(ros.ns) == []


def test_no_world_node_is_a_failed_event_that_says_so(ros: Ros) -> None:
    out, status = finish(ros.online("--world-timeout", "2"))
    assert status == 1
    (last,) = events(out)
    assert last["event"] == "failed"
    assert (f"no ROS world node subscribes to {ros.ns}/monitor" in last["reason"]
            or "did not answer monitor at step 0 within 2 s" in last["reason"]), last
    assert none_left(ros.ns) == []


def test_no_master_is_a_failed_event_and_ros_world_says_so(ros: Ros) -> None:
    ros.env["ROS_MASTER_URI"] = f"http://127.0.0.1:{free_port()}"  # nobody there
    out, status = finish(ros.online())
    assert status == 1
    (last,) = events(out)
    assert last["event"] == "failed"
    assert "no ROS master at ROS_MASTER_URI=" + ros.env["ROS_MASTER_URI"] in last["reason"]
    world = ros.world(wait=False)
    assert world.wait(timeout=30) == 1
    assert "no ROS master at ROS_MASTER_URI=" in ros.stderr("world.err")
    assert none_left(ros.ns) == []


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL], ids=["SIGTERM", "SIGKILL"])
def test_a_controller_that_ends_leaves_no_bridge(ros: Ros, sig: int) -> None:
    world = ros.world("--act-seconds", "0.3")
    online = ros.online()
    read_until_exec(online, 2)
    online.send_signal(sig)
    out, status = finish(online, 30)
    assert none_left("controller --ns " + ros.ns) == []  # the controller's bridge
    if sig == signal.SIGTERM:  # a failed event, and the world is told: it exits
        assert status == 1
        assert events(out)[-1] == {"event": "failed", "reason": "interrupted"}
        assert world.wait(timeout=10) == 0, ros.stderr("world.err")
        assert "the controller ended the run: failed" in ros.stderr("world.err")
    else:  # nobody told the world: it waits for the next controller, until a signal
        assert world.poll() is None
        world.send_signal(signal.SIGTERM)
        assert world.wait(timeout=10) == 1
        assert "interrupted" in ros.stderr("world.err")
    assert none_left(ros.ns) == []


# -- the command line ------------------------------------------------------------------------


@pytest.mark.parametrize("args, message", [
    (["--ros", "--world", WORLD], "not allowed with argument"),
    (["--world", WORLD, "--ros-ns", "/a"], "--ros-ns needs --ros"),
    (["--ros", "--ros-ns", "a//b"], "is not a ROS graph name"),
    (["--ros", "--ros-ns", "/1a"], "is not a ROS graph name"),
    (["--ros", "--state", "2"], "--state needs a CLG --world FILE"),
    (["--ros", "--act-seconds", "1"], "--act-seconds needs a simulated --world FILE"),
])
def test_usage(args: list[str], message: str) -> None:
    proc = subprocess.run([sys.executable, str(RUN), "online", *BAALL, *args],
                          capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert proc.returncode == 2
    assert message in proc.stderr
    assert proc.stdout == ""


def test_ros_world_usage() -> None:
    proc = subprocess.run([sys.executable, str(RUN), "ros-world", *BAALL, WORLD,
                           "--ros-ns", "x y"], capture_output=True, text=True, cwd=ROOT,
                          timeout=60)
    assert proc.returncode == 2
    assert "is not a ROS graph name" in proc.stderr
    proc = subprocess.run([sys.executable, str(RUN), "ros-world", *BAALL, "/nonexistent.lp"],
                          capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert proc.returncode == 2
    assert "/nonexistent.lp" in proc.stderr
