"""A world in another process (SPEC §5): the JSON-lines protocol of ``--world-cmd``.

:class:`ProcessWorld` implements :class:`hapx.worlds.world.World` by talking to a program
(a ROS 2 node, a smart home gateway, ``examples/world_server.py``) on its stdin and
stdout, one JSON object per line; its stderr passes through.  docs/WORLD_PROTOCOL.md
is the guide for writing such a program.

    > {"op": "monitor", "step": 3}
    < {"literals": ["open(d1)", "neg(open(d3))"]}
    > {"op": "execute", "step": 3, "actions": ["drive(d2,bedroom,office)"]}
    < {"sensed": ["neg(open(d3))"], "took": {"drive(d2,bedroom,office)": 4}, "failed": []}
    > {"op": "end", "result": "goal"}

Whatever the program does, a request ends within ``timeout`` seconds (and before
``deadline``, the end of the run's budget): an answer that is not a valid object of
the protocol, an ``{"error": ...}`` answer, silence, or the program's exit raise
:class:`WorldFault`, whose message names the cause.  The program runs in a process
group of its own, and :meth:`ProcessWorld.close` kills that group, so that nothing
the world started outlives the run.
"""

from __future__ import annotations

import json
import os
import queue
import shlex
import signal
import subprocess
import threading
import time
from collections.abc import Sequence

import clingo

from hapx.model.problem import problem_of
from hapx.worlds.world import Outcome, World, WorldError

__all__ = ["ProcessWorld", "WorldFault", "fluents_of"]

#: The longest answer line (bytes) the controller reads; longer is a fault.
MAX_LINE = 1 << 20
#: Seconds the world may take to exit after ``end`` before its group is killed.
END_GRACE = 0.5
#: How much of a line is quoted in a message.
QUOTE = 80
#: How much of a world's error text goes into the failed event's reason.
MAX_ERROR = 500


class WorldFault(WorldError):  # noqa: N818 - a fault of the world, not of hapx
    """The world process cannot be trusted to go on: it answered an error or garbage,
    did not answer in time, or exited.  The message names the cause."""


def _quote(data: bytes | str) -> str:
    text = data.decode("utf-8", "replace") if isinstance(data, bytes) else data
    text = text.rstrip("\r\n")
    return repr(text if len(text) <= QUOTE else text[:QUOTE] + "...")


def _quiet(_code: clingo.MessageCode, _message: str) -> None:
    """clingo's parse messages: the fault says what was wrong."""


def fluents_of(facts: str) -> set[str]:
    """The fluents (printed) of the problem's facts: what a world may report."""
    return set(problem_of(facts).fluents)


def _is_neg(term: clingo.Symbol) -> bool:
    return (term.type == clingo.SymbolType.Function and term.name == "neg"
            and len(term.arguments) == 1)


class ProcessWorld:
    """The world as a program that answers JSON lines (SPEC §5).

    ``argv``: the command and its arguments.  ``timeout``: seconds per answer.
    ``deadline``: a ``time.perf_counter()`` value after which no request waits (the
    end of the run's budget; None: only ``timeout``).  ``fluents`` (printed clingo
    terms), if given, are what literals may name: a literal of another fluent is a
    fault, as is a ``took`` or ``failed`` entry for an action that was not executed."""

    def __init__(
        self,
        argv: Sequence[str],
        *,
        timeout: float = 10.0,
        deadline: float | None = None,
        fluents: set[str] | None = None,
    ) -> None:
        if not argv:
            raise WorldFault("no world command given")
        self.command = shlex.join(argv)
        self.timeout = timeout
        self.deadline = deadline
        self.fluents = fluents
        self._lines: queue.Queue[bytes | None] = queue.Queue()
        self._step = 0  # the step of the next request
        self._closed = False
        self.faulted = False  # it raised a WorldFault: not to be trusted with more
        # some answer reported a 'took' of more than 0 seconds (hapx.control.acting.takes_time)
        self.takes_time = False
        try:
            self.process = subprocess.Popen(
                list(argv),
                stdin=subprocess.PIPE,
                stdout=subprocess.PIPE,
                stderr=None,  # the world's messages pass through
                start_new_session=True,  # a process group of its own: close() kills it
            )
        except (OSError, ValueError) as exc:
            reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc)
            raise WorldFault(f"cannot start the world command {self.command!r}: {reason}") from None
        self.pid = self.process.pid
        self._reader = threading.Thread(target=self._read, daemon=True, name="world-reader")
        self._reader.start()

    # -- the World protocol ----------------------------------------------------------

    def monitor(self, step: int) -> list[str]:
        """The world's ``literals`` for ``step``."""
        try:
            self._check_step(step, "monitor")
            answer = self._request({"op": "monitor", "step": step}, f"monitor at step {step}")
            return self._literals(answer, "literals", f"monitor at step {step}")
        except WorldFault:
            self.faulted = True
            raise

    def execute(self, step: int, actions: list[str]) -> Outcome:
        """The world's ``sensed``, ``took`` and ``failed`` for ``actions`` at ``step``."""
        try:
            return self._execute(step, actions)
        except WorldFault:
            self.faulted = True
            raise

    def _execute(self, step: int, actions: list[str]) -> Outcome:
        self._check_step(step, "execute")
        what = f"execute at step {step}"
        answer = self._request({"op": "execute", "step": step, "actions": list(actions)}, what)
        out = Outcome(sensed=self._literals(answer, "sensed", what))
        executed = {self._canonical(a, what, "an action") for a in actions}
        took = answer.get("took", {})
        if not isinstance(took, dict):
            raise WorldFault(f"the world's answer to {what}: 'took' is not an object")
        for name, seconds in took.items():
            action = self._canonical(name, what, "an action")
            if action not in executed:
                raise WorldFault(f"the world's answer to {what}: 'took' names {name!r}, "
                                 "which was not executed")
            if isinstance(seconds, bool) or not isinstance(seconds, int) or seconds < 0:
                raise WorldFault(f"the world's answer to {what}: 'took' of {name!r} is "
                                 f"{seconds!r}, not a whole number of seconds >= 0")
            out.took[action] = seconds
            if seconds > 0:  # a world whose steps take time: the controller thinks meanwhile
                self.takes_time = True
        failed = answer.get("failed", [])
        if not isinstance(failed, list):
            raise WorldFault(f"the world's answer to {what}: 'failed' is not a list")
        for name in failed:
            action = self._canonical(name, what, "an action")
            if action not in executed:
                raise WorldFault(f"the world's answer to {what}: 'failed' names {name!r}, "
                                 "which was not executed")
            out.failed.append(action)
        self._step = step + 1
        return out

    def state(self, step: int) -> frozenset[str]:
        """A real world keeps its ground truth to itself."""
        raise NotImplementedError("a world in another process does not tell its true state")

    # -- the end ---------------------------------------------------------------------

    def end(self, result: str) -> None:
        """Tell the world the run is over (``goal`` or ``failed``; no answer), give it
        END_GRACE seconds to exit, then kill its process group.  A world that faulted
        is not told: its group is killed at once."""
        if self._closed or self.faulted:
            self.close()
            return
        try:
            self._send({"op": "end", "result": result})
            if self.process.stdin is not None:
                self.process.stdin.close()
        except (OSError, ValueError):
            pass  # it is gone already
        self._wait_exit(END_GRACE)
        self.close()

    def close(self) -> None:
        """Kill the world's process group (idempotent), and reap the world."""
        if self._closed:
            return
        self._closed = True
        try:
            os.killpg(self.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
        for stream in (self.process.stdin, self.process.stdout):
            try:
                if stream is not None:
                    stream.close()
            except OSError:
                pass
        try:
            self.process.wait(timeout=5)
        except subprocess.TimeoutExpired:  # pragma: no cover - SIGKILL does not fail
            pass

    def __enter__(self) -> ProcessWorld:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- talking ---------------------------------------------------------------------

    def _read(self) -> None:
        """The reader thread: every line of the world's stdout, then None at its end."""
        stream = self.process.stdout
        assert stream is not None
        try:
            while True:
                line = stream.readline(MAX_LINE + 1)
                if not line:
                    break
                self._lines.put(line)
                if len(line) > MAX_LINE:
                    break
        except (OSError, ValueError):
            pass
        self._lines.put(None)

    def _check_step(self, step: int, op: str) -> None:
        if self._closed:
            raise WorldFault("the world process is closed")
        if not isinstance(step, int) or step != self._step:
            raise WorldFault(f"{op} at step {step} out of order: the world is at step "
                             f"{self._step}")

    def _send(self, request: dict) -> None:
        stdin = self.process.stdin
        assert stdin is not None
        stdin.write((json.dumps(request) + "\n").encode("utf-8"))
        stdin.flush()

    def _request(self, request: dict, what: str) -> dict:
        """Send ``request``, return the world's answer (a dict without ``error``)."""
        if not self._lines.empty():
            line = self._lines.get_nowait()
            if line is None:
                raise WorldFault(self._exited(f"before {what}"))
            raise WorldFault(f"the world wrote a line that answers no request (before "
                             f"{what}): {_quote(line)}")
        try:
            self._send(request)
        except (OSError, ValueError):
            raise WorldFault(self._exited(f"before {what}")) from None
        line = self._next_line(what)
        if len(line) > MAX_LINE:
            raise WorldFault(f"the world's answer to {what} is longer than {MAX_LINE} bytes")
        try:
            answer = json.loads(line.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError, RecursionError):
            raise WorldFault(f"the world's answer to {what} is not JSON: {_quote(line)}") from None
        if not isinstance(answer, dict):
            raise WorldFault(f"the world's answer to {what} is not a JSON object: "
                             f"{_quote(line)}")
        if "error" in answer:
            text = answer["error"] if isinstance(answer["error"], str) else \
                json.dumps(answer["error"])
            if len(text) > MAX_ERROR:
                text = text[:MAX_ERROR] + "..."
            raise WorldFault(f"the world reported an error at {what}: {text}")
        if "step" in answer:
            at = answer["step"]
            if isinstance(at, bool) or not isinstance(at, int) or at != request["step"]:
                order = "repeated" if isinstance(at, int) and at < request["step"] else \
                    "out of order"
                raise WorldFault(f"the world answered {what} for step {at!r} ({order} "
                                 f"step number)")
        return answer

    def _next_line(self, what: str) -> bytes:
        wait = self.timeout
        budget = False
        if self.deadline is not None and self.deadline - time.perf_counter() < wait:
            wait, budget = max(self.deadline - time.perf_counter(), 0.0), True
        try:
            line = self._lines.get(timeout=wait)
        except queue.Empty:
            if budget:
                raise WorldFault(f"time budget exhausted while waiting for the world's "
                                 f"answer to {what}") from None
            raise WorldFault(f"the world did not answer {what} within {self.timeout:g} s "
                             "(--world-timeout)") from None
        if line is None:
            raise WorldFault(self._exited(f"before answering {what}"))
        return line

    def _wait_exit(self, seconds: float) -> int | None:
        """The world's exit status once it has exited (within ``seconds``), else None;
        the process is not reaped, so that its group id stays its own until close()."""
        end = time.perf_counter() + seconds
        while True:
            try:
                info = os.waitid(os.P_PID, self.pid, os.WEXITED | os.WNOHANG | os.WNOWAIT)
            except ChildProcessError:
                return self.process.returncode
            if info is not None:
                if info.si_code == os.CLD_EXITED:
                    return info.si_status
                return -info.si_status
            if time.perf_counter() >= end:
                return None
            time.sleep(0.01)

    def _exited(self, when: str) -> str:
        status = self._wait_exit(0.5)
        if status is None:
            return f"the world closed its output {when}"
        if status < 0:
            try:
                name = signal.Signals(-status).name
            except ValueError:
                name = f"signal {-status}"
            return f"the world was killed by {name} {when}"
        return f"the world exited with status {status} {when}"

    # -- reading answers ---------------------------------------------------------------

    def _canonical(self, text: object, what: str, kind: str) -> str:
        if not isinstance(text, str):
            raise WorldFault(f"the world's answer to {what}: {text!r} is not a string "
                             f"({kind} is a printed clingo term)")
        if not (text.isascii() and text.isprintable()):  # clingo stops at a NUL
            raise WorldFault(f"the world's answer to {what}: {text!r} is not {kind} "
                             "(printable ASCII)")
        try:
            return str(clingo.parse_term(text, logger=_quiet))
        except (RuntimeError, ValueError):
            raise WorldFault(f"the world's answer to {what}: {text!r} is not {kind} "
                             "(a clingo term)") from None

    def _literals(self, answer: dict, key: str, what: str) -> list[str]:
        values = answer.get(key)
        if not isinstance(values, list):
            got = "missing" if key not in answer else "not a list"
            raise WorldFault(f"the world's answer to {what}: {key!r} is {got} "
                             f"(answer {_quote(json.dumps(answer))})")
        out: list[str] = []
        for value in values:
            literal = self._canonical(value, what, "a literal")
            term = clingo.parse_term(literal, logger=_quiet)
            fluent = term.arguments[0] if _is_neg(term) else term
            if self.fluents is not None and str(fluent) not in self.fluents:
                raise WorldFault(f"the world's answer to {what}: {value!r} is not a literal "
                                 "of a fluent of the problem")
            opposite = str(fluent) if _is_neg(term) else f"neg({fluent})"
            if opposite in out:
                raise WorldFault(f"the world's answer to {what} reports both {literal} "
                                 f"and {opposite}")
            if literal not in out:
                out.append(literal)
        return out


def answer(world: World, request: object) -> dict | None:
    """The answer of ``world`` to one request of the world protocol (SPEC §5), as a
    world process gives it (None: ``end``, no answer): the server side of
    ProcessWorld, for examples/world_server.py and the ROS world node."""
    if not isinstance(request, dict):
        return {"error": "expected a JSON object"}
    op, step = request.get("op"), request.get("step")
    if op == "end":
        return None
    if isinstance(step, bool) or not isinstance(step, int):
        return {"error": f"{op}: expected an integer step"}
    try:
        if op == "monitor":
            return {"step": step, "literals": world.monitor(step)}
        if op == "execute":
            actions = request.get("actions", [])
            if not isinstance(actions, list) or not all(isinstance(a, str) for a in actions):
                return {"error": "execute: expected a list of actions (strings)"}
            out = world.execute(step, actions)
            return {"step": step, "sensed": out.sensed, "took": out.took, "failed": out.failed}
    except WorldError as err:
        return {"error": str(err)}
    return {"error": f"unknown op {op!r} (expected monitor, execute or end)"}
