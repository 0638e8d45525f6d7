"""hapx over ROS 1 (SPEC §6, docs/ROS.md): ``online --ros`` and ``ros-world``.

rospy belongs to Debian's Python (``/usr/bin/python3`` with ``python3-rospy``), not
to hapx's virtual environment, so hapx never imports it: the ROS side is
:mod:`hapx.ros_bridge`, a small program run under that interpreter, which speaks the
JSON-lines world protocol of SPEC §5 on its stdin/stdout and carries it over ROS
topics (``std_msgs/String`` holding JSON).

* ``hapx online ... --ros``: the bridge in ``controller`` mode *is* the world command:
  :func:`bridge_command` is what ``--world-cmd`` would be, and
  :class:`hapx.worlds.process.ProcessWorld` runs it with its timeouts, fault handling and
  process-group kill.  So the events are those of ``--world-cmd``, and of ``--world``.
* ``hapx ros-world ... WORLD``: :func:`serve` runs the bridge in ``world`` mode and
  answers the requests it passes on with the simulated world of the world file.

``HAPX_ROS_PYTHON`` names another interpreter that has rospy (default
``/usr/bin/python3``); ``ROS_MASTER_URI`` (default ``http://localhost:11311``),
``ROS_HOME``, ``ROS_LOG_DIR`` and ``ROS_IP``/``ROS_HOSTNAME`` are ROS's own.
"""

from __future__ import annotations

import json
import os
import select
import signal
import subprocess
import sys
from pathlib import Path
from typing import IO

from hapx.ros_bridge import NAME
from hapx.worlds.process import answer
from hapx.worlds.world import World

__all__ = ["BRIDGE", "DEFAULT_NS", "RosFault", "bridge_command", "check_ns", "serve"]

BRIDGE = Path(__file__).resolve().with_name("ros_bridge.py")
DEFAULT_NS = "/hapx"
#: Seconds ``ros-world`` gives its bridge to import rospy and reach the master.
READY_WAIT = 30.0
#: Seconds a bridge has to exit before it is killed.
EXIT_GRACE = 1.0


class RosFault(Exception):  # noqa: N818 - a fault of ROS, reported as such
    """The ROS side cannot run (no rospy, no master, the bridge died)."""


def ros_python() -> str:
    """The interpreter that runs the bridge: one that can import rospy."""
    return os.environ.get("HAPX_ROS_PYTHON") or "/usr/bin/python3"


def check_ns(ns: str) -> str:
    """``ns`` if it is a ROS graph name (``/hapx``, ``robot1/hapx``), else ValueError."""
    if not NAME.fullmatch(ns):
        raise ValueError(f"{ns!r} is not a ROS graph name (letters, digits, _ and /, "
                         "such as /hapx)")
    return ns


def bridge_command(mode: str, ns: str = DEFAULT_NS, timeout: float = 10.0) -> list[str]:
    """The command of the bridge: ``controller`` (hapx's world command with ``--ros``)
    or ``world`` (behind ``ros-world``)."""
    argv = [ros_python(), str(BRIDGE), mode, "--ns", check_ns(ns)]
    return argv + ["--timeout", f"{timeout:g}"] if mode == "controller" else argv


# -- ros-world ---------------------------------------------------------------------------


def _readline(stream: IO[bytes], seconds: float | None) -> bytes:
    """A line of ``stream`` (b'' at its end); RosFault if none within ``seconds``."""
    if seconds is not None:
        ready, _, _ = select.select([stream], [], [], seconds)
        if not ready:
            raise RosFault(f"the ROS bridge did not start within {seconds:g} s")
    return stream.readline()


def _stop(process: subprocess.Popen) -> None:
    """End the bridge: close its stdin (it exits), kill it if it does not."""
    try:
        if process.stdin is not None:
            process.stdin.close()
    except OSError:
        pass
    try:
        process.wait(timeout=EXIT_GRACE)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait(timeout=5)
    if process.stdout is not None:
        process.stdout.close()


def serve(world: World, ns: str = DEFAULT_NS, *, log: IO[str] | None = None,
          label: str = "the world") -> int:
    """Serve ``world`` as a ROS node on ``ns`` until a controller's ``end`` (0), or a
    signal or a dead bridge (1).  Messages go to ``log`` (stderr)."""
    log = sys.stderr if log is None else log

    def say(text: str) -> None:
        print(f"hapx ros-world: {text}", file=log, flush=True)

    def interrupted(signum: int, frame: object) -> None:
        raise KeyboardInterrupt

    handlers = {}
    for sig in (signal.SIGTERM, signal.SIGHUP):
        try:
            handlers[sig] = signal.signal(sig, interrupted)
        except ValueError:  # not the main thread: the caller handles signals
            pass
    try:
        process = subprocess.Popen(bridge_command("world", ns), stdin=subprocess.PIPE,
                                   stdout=subprocess.PIPE)
    except OSError as err:
        say(f"cannot start the ROS bridge {ros_python()}: {err.strerror or err}")
        return 1
    try:
        assert process.stdin is not None and process.stdout is not None
        first = _readline(process.stdout, READY_WAIT)
        hello = json.loads(first) if first.strip() else {"error": "the ROS bridge exited"}
        if "error" in hello:
            say(str(hello["error"]))
            return 1
        say(f"serving {label} as ROS node {hello.get('node')} on {ns} "
            f"(ROS_MASTER_URI={os.environ.get('ROS_MASTER_URI', 'http://localhost:11311')})")
        while True:
            line = _readline(process.stdout, None)
            if not line:
                say("the ROS bridge exited")
                return 1
            try:
                request = json.loads(line)
            except json.JSONDecodeError:
                request = None
            reply = answer(world, request)
            if reply is None and isinstance(request, dict):
                say(f"the controller ended the run: {request.get('result')}")
                return 0
            process.stdin.write((json.dumps(reply) + "\n").encode("utf-8"))
            process.stdin.flush()
    except RosFault as fault:
        say(str(fault))
        return 1
    except (BrokenPipeError, json.JSONDecodeError):
        say("the ROS bridge broke the protocol or exited")
        return 1
    except KeyboardInterrupt:
        say("interrupted")
        return 1
    finally:
        _stop(process)
        for sig, old in handlers.items():
            signal.signal(sig, old)

