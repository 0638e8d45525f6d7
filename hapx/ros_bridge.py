"""The ROS 1 side of ``hapx online --ros`` and ``hapx ros-world`` (docs/ROS.md).

This file runs under the interpreter that has ``rospy`` (Debian's ``/usr/bin/python3``
with ``python3-rospy`` and ``python3-std-msgs``), not in hapx's virtual environment:
it imports nothing of hapx, only the standard library and, once started, ``rospy``
and ``std_msgs``.  It speaks hapx's JSON-lines world protocol (SPEC §5,
docs/WORLD_PROTOCOL.md) on its stdin/stdout and carries it over ROS topics:

    python3 ros_bridge.py controller --ns /hapx [--timeout S]
        stdin: §5 requests from hapx (hapx.worlds.process.ProcessWorld);  stdout: the
        world node's answers.  Publishes /hapx/monitor, /hapx/execute, /hapx/end;
        subscribes to /hapx/monitored and /hapx/outcome.

    python3 ros_bridge.py world --ns /hapx
        The mirror image, for ``hapx ros-world``: stdout: the requests that arrive on
        /hapx/monitor, /hapx/execute, /hapx/end (the first line is ``{"ready": ...}``
        or ``{"error": ...}``);  stdin: the answers, which it publishes on
        /hapx/monitored and /hapx/outcome.

Every message is a ``std_msgs/String`` whose ``data`` is one JSON object: the §5
request or answer plus ``run`` (a random id of the controller's run) and ``seq`` (the
request's number in the run), which the world copies into its answer.  Nothing but
protocol lines is ever written to the protocol's stdout: file descriptor 1 is moved
aside at start and whatever else prints (rospy's log) goes to stderr.

The bridge exits when its stdin ends or its parent process is gone, so that it never
outlives the hapx process that started it.
"""

from __future__ import annotations

import argparse
import json
import os
import queue
import re
import select
import signal
import socket
import sys
import threading
import time
import uuid
import warnings

#: The requests (controller -> world) and answers (world -> controller), by op.
REQUEST_TOPIC = {"monitor": "monitor", "execute": "execute", "end": "end"}
ANSWER_TOPIC = {"monitor": "monitored", "execute": "outcome"}
#: Seconds with nothing subscribed to a request topic (after a world was) before the
#: world counts as gone.
GONE_AFTER = 0.5
#: Seconds the ``end`` message has to leave before the bridge exits.
END_FLUSH = 0.05
#: Seconds to reach the ROS master before saying it is not there.
MASTER_WAIT = 3.0
#: A ROS graph name: ``/a/b_c``, ``a``; no ``//``, no trailing ``/``.
NAME = re.compile(r"/?[A-Za-z][A-Za-z0-9_]*(/[A-Za-z][A-Za-z0-9_]*)*")
INSTALL = ("install ros-core python3-rospy python3-std-msgs "
           "(apt-get; .ci/run installs them)")


def log(text: str) -> None:
    print(f"hapx ros bridge: {text}", file=sys.stderr, flush=True)


class Protocol:
    """The JSON-lines channel to the hapx process: stdin, and the real stdout (moved
    to another descriptor, so that nothing else can write on it)."""

    def __init__(self) -> None:
        out = os.dup(1)
        os.dup2(2, 1)  # fd 1 is stderr from now on: rospy's prints cannot break a line
        sys.stdout = sys.stderr
        self._out = os.fdopen(out, "w", encoding="utf-8", buffering=1)
        self._in = sys.stdin.buffer
        self._lock = threading.Lock()
        self.parent = os.getppid()

    def write(self, obj: dict | str) -> None:
        """One line: ``obj`` as JSON, or a line of text as it is."""
        text = obj if isinstance(obj, str) else json.dumps(obj)
        with self._lock:
            try:
                self._out.write(text + "\n")
                self._out.flush()
            except (BrokenPipeError, OSError, ValueError):
                os._exit(0)  # hapx is gone: so are we

    def read(self) -> bytes:
        """A line of stdin; b'' at its end."""
        try:
            return self._in.readline()
        except (OSError, ValueError):
            return b""

    def pending(self) -> bool:
        """Whether stdin has something to read (a line, or its end)."""
        ready, _, _ = select.select([self._in], [], [], 0)
        return bool(ready)

    def ended(self) -> bool:
        """Whether stdin has ended (checked when no answer is due: a line now is
        unasked for, and dropped)."""
        if not self.pending():
            return False
        line = self.read()
        if line:
            log(f"ignored a line nobody asked for: {line[:80]!r}")
        return not line

    def orphaned(self) -> bool:
        return os.getppid() != self.parent


def start_ros(name: str):
    """Import rospy and std_msgs, check the master, start the node; (rospy, String)
    or a message why not."""
    try:
        import rosgraph
        import rospy
        from std_msgs.msg import String
    except ImportError as err:
        return f"{sys.executable} cannot import rospy ({err}): {INSTALL}"
    uri = rosgraph.get_master_uri()
    old = socket.getdefaulttimeout()
    socket.setdefaulttimeout(MASTER_WAIT)
    try:
        rosgraph.Master(f"/{name}").getPid()
    except Exception as err:  # noqa: BLE001 - socket, XML-RPC and protocol errors alike
        return f"no ROS master at ROS_MASTER_URI={uri} ({err})"
    finally:
        socket.setdefaulttimeout(old)
    rospy.init_node(name, anonymous=True, disable_signals=True)
    return rospy, String


def publisher(rospy, String, topic: str, latch: bool = False):  # noqa: N803
    with warnings.catch_warnings():  # queue_size=None: publish() writes at once
        warnings.simplefilter("ignore")
        return rospy.Publisher(topic, String, queue_size=None, latch=latch)


def unregister(rospy, pubs: dict, subs: list) -> None:
    """Tell the master this node is gone: its topics, /rosout and its logger services
    (milliseconds; rospy.signal_shutdown takes more than the half second hapx gives
    after ``end``), so that the next run meets no stale node."""
    for topic in [*pubs.values(), *subs]:
        try:
            topic.unregister()
        except Exception:  # noqa: BLE001, S110 - leaving anyway
            pass
    try:
        import rosgraph

        name, uri = rospy.get_name(), rospy.get_node_uri()
        master = rosgraph.Master(name)
        published, subscribed, services = master.getSystemState()
        for topic, nodes in published:
            if name in nodes:
                master.unregisterPublisher(topic, uri)
        for topic, nodes in subscribed:
            if name in nodes:
                master.unregisterSubscriber(topic, uri)
        for service, nodes in services:
            if name in nodes:
                master.unregisterService(service, master.lookupService(service))
    except Exception:  # noqa: BLE001, S110 - leaving anyway
        pass


def parse(data: str) -> dict | None:
    try:
        obj = json.loads(data)
    except (json.JSONDecodeError, RecursionError):
        return None
    return obj if isinstance(obj, dict) else None


# -- the controller's side ------------------------------------------------------------


class ControllerBridge:
    """hapx's requests out to the world node; its answers back (SPEC §5 on stdout)."""

    def __init__(self, proto: Protocol, ns: str, timeout: float) -> None:
        self.proto = proto
        self.ns = ns
        self.timeout = timeout
        self.run = uuid.uuid4().hex
        self.seq = 0
        self.pending: tuple[str, int] | None = None  # (op, seq) awaiting its answer
        self.answer: str | None = None
        self.cond = threading.Condition()
        self.warned: set[str] = set()
        started = start_ros("hapx_online")
        self.fault = started if isinstance(started, str) else None
        if self.fault is None:
            self.rospy, String = started  # noqa: N806
            self.pubs = {op: publisher(self.rospy, String, f"{ns}/{topic}")
                         for op, topic in REQUEST_TOPIC.items()}
            self.subs = [self.rospy.Subscriber(f"{ns}/{topic}", String, self._heard,
                                               callback_args=op)
                         for op, topic in ANSWER_TOPIC.items()]

    def _heard(self, msg, op: str) -> None:
        answer = parse(msg.data)
        with self.cond:
            if answer is not None and "run" in answer and answer["run"] != self.run:
                return  # another run's (a latched answer to an earlier controller)
            if self.pending is None or self.pending[0] != op:
                self._warn(op, f"ignored a message on {self.ns}/{ANSWER_TOPIC[op]} that "
                           f"answers no request: {msg.data[:80]!r}")
                return
            if answer is not None and "seq" in answer and answer["seq"] != self.pending[1]:
                return  # an earlier request's answer, delivered again
            self.answer = msg.data
            self.cond.notify_all()

    def _warn(self, key: str, text: str) -> None:
        if key not in self.warned:
            self.warned.add(key)
            log(text)

    def serve(self) -> int:
        while True:
            line = self.proto.read()
            if not line:
                return 0
            request = parse(line.decode("utf-8", "replace"))
            if request is None or request.get("op") not in REQUEST_TOPIC:
                self.proto.write({"error": "the ROS bridge got a request it cannot read"})
                continue
            if self.fault is not None:
                if request["op"] == "end":
                    return 0
                self.proto.write({"error": self.fault})
                continue
            if request["op"] == "end":
                self._end(request)
                return 0
            answer = self._ask(request)
            if answer is not None:
                self.proto.write(answer)

    def _end(self, request: dict) -> None:
        pub = self.pubs["end"]
        if pub.get_num_connections() > 0:
            pub.publish(data=json.dumps({**request, "run": self.run}))
            time.sleep(END_FLUSH)

    def _ask(self, request: dict) -> dict | str | None:
        """The answer line to ``request``; None when hapx gave up waiting for it (it
        wrote ``end``, or closed stdin: the next read sees which)."""
        op = request["op"]
        pub = self.pubs[op]
        topic = f"{self.ns}/{REQUEST_TOPIC[op]}"
        # a world must be listening: a request published to nobody is lost
        give_up = time.monotonic() + 0.8 * self.timeout
        while pub.get_num_connections() == 0:
            if self.proto.orphaned():
                os._exit(0)
            if self.proto.pending():
                return None
            if time.monotonic() > give_up:
                return {"error": f"no ROS world node subscribes to {topic} (is `hapx "
                                 f"ros-world` or the robot's world node running, with "
                                 f"ROS_MASTER_URI={os.environ.get('ROS_MASTER_URI', 'http://localhost:11311')}"
                                 "?)"}
            time.sleep(0.01)
        self.seq += 1
        with self.cond:
            self.pending, self.answer = (op, self.seq), None
        pub.publish(data=json.dumps({**request, "run": self.run, "seq": self.seq}))
        nobody = None  # since when nothing subscribes to the topic
        with self.cond:
            while self.answer is None:
                self.cond.wait(0.02)
                if self.answer is not None:
                    break
                if self.proto.orphaned():
                    os._exit(0)
                if self.proto.pending():  # hapx stopped waiting (interrupted: 'end')
                    self.pending = None
                    return None
                if self.rospy.is_shutdown():
                    self.pending = None
                    return {"error": "the ROS node of the controller shut down"}
                if pub.get_num_connections() > 0:
                    nobody = None
                elif nobody is None:
                    nobody = time.monotonic()
                elif time.monotonic() - nobody > GONE_AFTER:
                    self.pending = None
                    return {"error": f"the ROS world node left: nothing subscribes to "
                                     f"{topic} any more"}
            data, self.pending, self.answer = self.answer, None, None
        answer = parse(data)
        if answer is None:  # not an object: passed on as it came, hapx names the fault
            return " ".join(data.splitlines()) or '""'
        answer.pop("run", None)
        answer.pop("seq", None)
        return json.dumps(answer)


# -- the world's side -----------------------------------------------------------------


class WorldBridge:
    """Requests from ROS to the hapx world process (stdout); its answers back to ROS."""

    def __init__(self, proto: Protocol, ns: str) -> None:
        self.proto = proto
        self.ns = ns
        self.requests: queue.Queue[tuple[str, str]] = queue.Queue()
        self.last: tuple[object, object] | None = None  # (run, seq) of the last request
        self.last_answer: tuple[str, str] | None = None  # (op, data) published for it
        started = start_ros("hapx_world")
        if isinstance(started, str):
            self.fault: str | None = started
            return
        self.fault = None
        self.rospy, String = started  # noqa: N806
        self.pubs = {op: publisher(self.rospy, String, f"{ns}/{topic}", latch=True)
                     for op, topic in ANSWER_TOPIC.items()}
        self.subs = [self.rospy.Subscriber(f"{ns}/{topic}", String, self._heard,
                                           callback_args=op)
                     for op, topic in REQUEST_TOPIC.items()]

    def _heard(self, msg, op: str) -> None:
        self.requests.put((op, msg.data))

    def serve(self) -> int:
        if self.fault is not None:
            self.proto.write({"error": self.fault})
            return 1
        self.proto.write({"ready": True, "node": self.rospy.get_name(), "ns": self.ns})
        while True:
            try:
                op, data = self.requests.get(timeout=0.2)
            except queue.Empty:
                if self.proto.orphaned() or self.rospy.is_shutdown() or self.proto.ended():
                    return 0
                continue
            request = parse(data)
            if request is None:
                log(f"ignored a request on {self.ns}/{op} that is not a JSON object: "
                    f"{data[:80]!r}")
                continue
            key = (request.get("run"), request.get("seq"))
            if op != "end" and self.last is not None and key == self.last:
                if self.last_answer is not None:  # the same request again: same answer
                    self.pubs[self.last_answer[0]].publish(data=self.last_answer[1])
                continue
            if (op != "end" and self.last is not None and key[0] == self.last[0]
                    and isinstance(key[1], int) and isinstance(self.last[1], int)
                    and key[1] < self.last[1]):
                continue  # an earlier request of this run, delivered again
            ids = {k: request.pop(k) for k in ("run", "seq") if k in request}
            request["op"] = op
            self.proto.write(request)
            if op == "end":
                continue  # no answer; hapx ros-world exits and closes our stdin
            self.last, self.last_answer = key, None
            line = self.proto.read()
            if not line:
                return 0
            answer = parse(line.decode("utf-8", "replace"))
            if answer is None:
                answer = {"error": "the world process answered something that is not a "
                                   "JSON object"}
            answer.update(ids)
            text = json.dumps(answer)
            self.pubs[op].publish(data=text)
            self.last_answer = (op, text)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("mode", choices=["controller", "world"])
    parser.add_argument("--ns", default="/hapx", help="the topics' namespace")
    parser.add_argument("--timeout", type=float, default=10.0,
                        help="the controller's --world-timeout (seconds)")
    args = parser.parse_args(argv)
    if not NAME.fullmatch(args.ns):
        parser.error(f"--ns {args.ns!r}: expected a ROS graph name such as /hapx")
    proto = Protocol()

    def interrupted(signum: int, frame: object) -> None:
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, interrupted)
    bridge: ControllerBridge | WorldBridge | None = None
    try:
        if args.mode == "controller":
            bridge = ControllerBridge(proto, args.ns, args.timeout)
        else:
            bridge = WorldBridge(proto, args.ns)
        status = bridge.serve()
    except KeyboardInterrupt:
        status = 1
    if bridge is not None and bridge.fault is None:
        unregister(bridge.rospy, bridge.pubs, bridge.subs)
    sys.stderr.flush()
    os._exit(status)  # rospy's threads would keep the process alive


if __name__ == "__main__":
    main()
