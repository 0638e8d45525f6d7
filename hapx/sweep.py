"""``hapx sweep``: ``online`` once per hidden state of an instance, on Ray (SPEC §6).

The driver (``sweep``) reads the instance once: its facts, and the worlds of the
states asked for (``hidden_worlds``: the ``(:hidden ...)`` clauses A..B of a CLG
file; ``sampled_worlds``: states drawn from the problem's own ``oneof``/``or`` groups,
hapx.worlds.sample).  It hands them to Ray actors (``Worker``), one state at a time
to each; an actor is made with the facts and the settings and keeps them, and what
the controllers cache per fact set (the problem read from its ground atoms, the
relaxed reachability, the multi-shot programs' text), across its states: a state
costs its decisions, not a process start and a translation.  In a process that
keeps Ray running between sweeps (a Ray it started before: tests, a benchmark), the
workers of one sweep are kept for the next.  The actors need no file of the instance
(the facts and the worlds travel with the calls), so a cluster (``--address``) needs
only hapx installed.

Each state gives one record, appended to the results file as it comes (one JSON
object a line, flushed):

    {"state": 17, "result": "goal", "seconds": 0.84, "cpu_s": 0.82, "steps": 31, "actions": 33,
     "plans": 6, "peak_mb": 210, "pid": 4711}

``result``: ``goal``; ``failed`` (the run ended with a ``failed`` event, or the world
of the state contradicts the problem); ``timeout`` (the run used up ``--budget``, or
its worker did not answer within the budget and ``HARD_GRACE`` more and was killed);
``crashed`` (the run raised an exception, or its worker died).  Every result but
``goal`` has a ``reason``.  ``seconds``: the run's wall time in its worker (the
driver's, from the call, for a worker that was killed or died); ``cpu_s``: the CPU
seconds the worker's process used meanwhile (all its threads; null for a lost
worker), which a host's other load does not inflate as it does ``seconds``;
``steps``: the steps the world went through; ``actions``: the actions executed
(``exec`` events); ``plans``: the plans adopted (``plan`` events); ``peak_mb``: the
worker's peak RSS so far; ``pid``: the worker's process id (a dead worker's: null,
for both).  A worker that
died or was killed is replaced by a new one and the sweep goes on.  So is a worker
that has run ``restart_every`` states (``--restart-every``): a worker's memory grows
with the states it has run, and a new one starts from what one state needs.

A re-run with the same results file runs only the states that have no record there;
``retry_failed``: the states whose record is not ``goal`` run again too (their old
records are taken out of the file first).  The summary (``Summary``) is over the
records of the states asked for, old and new.

Ray is imported when a sweep starts, never at import time (``hapx plan`` does not
load it).  A test may make a worker die in the middle of a state: the environment
variable ``HAPX_SWEEP_CRASH=N`` (read by the driver and handed to the workers) kills
the worker with SIGKILL at the first action it executes for state N.
"""

from __future__ import annotations

import json
import os
import resource
import signal
import statistics
import time
from collections import deque
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

from hapx.control.settings import Settings
from hapx.raylayer import first_line, kept, start_ray
from translator import HiddenLiteral, InputError

__all__ = ["HARD_GRACE", "ResultsFile", "StateWorld", "Summary", "Worker", "hidden_worlds",
           "parse_states", "run_state", "sampled_worlds", "start_ray", "sweep"]

#: The results of a state.
RESULTS = ("goal", "failed", "timeout", "crashed")

#: Seconds beyond the per-state budget (and a quarter of it) before the driver kills a
#: worker that has not answered: a controller checks its budget between solver calls,
#: and one grounding may outlast it.
HARD_GRACE = 10.0

#: Seconds a new worker has to start (a process, its imports) before it counts as
#: failed to start; and how many workers may fail to start in a row before the sweep
#: gives up.
START_LIMIT = 180.0
START_FAILURES = 3

#: States a worker runs before a new one takes its place (``sweep``'s ``restart_every``).
RESTART_EVERY = 25

#: The environment variable of the test hook (the module's docstring).
CRASH_VARIABLE = "HAPX_SWEEP_CRASH"


class SweepError(Exception):
    """A sweep that cannot go on (its workers do not start); hapx.cli reports it."""


# -- the states ---------------------------------------------------------------------


@dataclass(frozen=True)
class StateWorld:
    """What a worker needs to make the world of state ``number``: the text of a world
    file (SPEC §3; empty for a hidden state) named ``label`` in messages, and the
    literals of a CLG hidden state (None for a world file)."""

    number: int
    text: str
    label: str
    hidden: tuple[HiddenLiteral, ...] | None = None


def parse_states(text: str) -> tuple[int, int]:
    """``A-B`` (or one number ``N``: ``N-N``) with 1 <= A <= B; ValueError otherwise."""
    first, sep, last = text.partition("-")
    try:
        a = int(first)
        b = int(last) if sep else a
    except ValueError:
        raise ValueError(f"--states {text}: expected A-B (numbers, from 1)") from None
    if not 1 <= a <= b:
        raise ValueError(f"--states {text}: expected A-B with 1 <= A <= B")
    return a, b


def hidden_worlds(domain: str, problem: str, hidden: str,
                  states: tuple[int, int] | None) -> list[StateWorld]:
    """The worlds of the hidden states ``states`` (A, B; None: all) of a CLG file,
    each read and checked against the domain and problem (translator.InputError)."""
    from translator import hidden_count, hidden_states

    count = hidden_count(hidden)
    if count == 0:
        raise InputError(hidden, 1, 1, "no hidden state: expected a problem with a "
                         "(:hidden LITERAL...) section or a file of (:hidden ...) clauses")
    first, last = states or (1, count)
    if last > count:
        raise InputError(hidden, 1, 1, f"--states {first}-{last}: the file has {count} "
                         "hidden state(s), numbered from 1")
    numbers = list(range(first, last + 1))
    literals = hidden_states(domain, problem, hidden, numbers)
    return [StateWorld(n, "", hidden, tuple(lits))
            for n, lits in zip(numbers, literals, strict=True)]


def sampled_worlds(facts: str, count: int, states: tuple[int, int] | None,
                   warn: Callable[[str], None]) -> list[StateWorld]:
    """Up to ``count`` states drawn from the problem's own uncertainty
    (hapx.worlds.sample), numbered from 1, those of ``states`` (A, B; None: all);
    ``warn`` is told when the problem has fewer distinct states than ``count``."""
    from hapx.worlds.sample import sample_states, world_text

    drawn = sample_states(facts, count)
    if len(drawn) < count:
        warn(f"the problem allows {len(drawn)} distinct initial state(s), not {count}: "
             f"sweeping {len(drawn)}")
    first, last = states or (1, len(drawn))
    if last > len(drawn):
        raise ValueError(f"--states {first}-{last}: --sample gives {len(drawn)} state(s)")
    return [StateWorld(n, world_text(drawn[n - 1]), f"<sampled state {n}>")
            for n in range(first, last + 1)]


# -- one state, in a worker -------------------------------------------------------------


def peak_mb() -> float:
    """This process's peak RSS so far (MB)."""
    return round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1)


def run_state(facts: str, settings: Settings, world: StateWorld, goals: Sequence[str] = (),
              crash_on: int | None = None) -> dict[str, Any]:
    """Run the online controller (``hapx online``'s: hapx.control.path_control's
    ``make_controller``) against the world of one state; its record."""
    from hapx.control.path_control import make_controller
    from hapx.worlds.simulated import SimulatedWorld

    began, cpu = time.perf_counter(), time.process_time()
    plans = actions = 0

    def on_event(event: dict[str, Any]) -> None:
        nonlocal plans, actions
        if event["event"] == "plan":
            plans += 1
        elif event["event"] == "exec":
            actions += 1
            if world.number == crash_on:
                os.kill(os.getpid(), signal.SIGKILL)  # the test hook: die in mid-state

    def record(result: str, reason: str | None = None, steps: int | None = None) -> dict:
        out: dict[str, Any] = {"state": world.number, "result": result,
                               "seconds": round(time.perf_counter() - began, 3),
                               "cpu_s": round(time.process_time() - cpu, 3),
                               "steps": steps, "actions": actions, "plans": plans,
                               "peak_mb": peak_mb(), "pid": os.getpid()}
        if reason is not None:
            out["reason"] = reason
        return out

    try:
        sim = SimulatedWorld(facts, world.text, world.label, initial=world.hidden)
    except InputError as err:
        return record("failed", f"bad world: {err}")
    try:
        controller = make_controller(facts, sim, settings, on_event=on_event, goals=goals)
        final = controller.run()
    except Exception as err:  # a fault of hapx: this state's record, the sweep goes on
        return record("crashed", f"{type(err).__name__}: {err}", sim.current_step)
    if final["event"] == "goal":
        return record("goal", None, sim.current_step)
    reason = str(final.get("reason", ""))
    result = "timeout" if reason.startswith("time budget exhausted") else "failed"
    return record(result, reason, sim.current_step)


class Worker:
    """A Ray actor's class (``ray.remote`` is applied when a sweep starts).  ``prepare``
    gives it a sweep's facts, settings and goals under a key, which it keeps for all the
    states of that sweep it runs (and of a later sweep of the same key, in a process
    that keeps Ray and its workers running: ``sweep``'s pool)."""

    #: The set-ups an actor keeps: the latest ones.
    KEEP = 4

    def __init__(self) -> None:
        self.setups: dict[str, tuple[str, Settings, tuple[str, ...], int | None]] = {}

    def prepare(self, key: str, facts: str, settings: Settings, goals: Sequence[str],
                crash_on: int | None) -> int:
        """Keep a sweep's set-up under ``key`` and read its problem once; the actor's
        process id."""
        from hapx.model.problem import problem_of

        self.setups.pop(key, None)
        self.setups[key] = (facts, settings, tuple(goals), crash_on)
        while len(self.setups) > self.KEEP:
            del self.setups[next(iter(self.setups))]
        problem_of(facts)
        return os.getpid()

    def run(self, key: str, world: StateWorld) -> dict[str, Any]:
        facts, settings, goals, crash_on = self.setups[key]
        return run_state(facts, settings, world, goals, crash_on)


# -- the results file -------------------------------------------------------------------


class ResultsFile:
    """The records of a sweep, one JSON object a line (``path``; None: kept in memory
    only).  ``records``: state -> its record, from the file as it was."""

    def __init__(self, path: str | None) -> None:
        self.path = path
        self.records: dict[int, dict[str, Any]] = {}
        self._out: IO[str] | None = None
        if path is None or not Path(path).exists():
            return
        try:
            text = Path(path).read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as err:
            raise InputError(path, 1, 1, f"cannot read the results file: {err}") from None
        lines = text.split("\n")
        complete = text.endswith("\n") or not text
        for number, line in enumerate(lines, 1):
            if not line.strip():
                continue
            try:
                rec = json.loads(line)
                ok = (isinstance(rec, dict) and isinstance(rec.get("state"), int)
                      and rec.get("result") in RESULTS)
            except json.JSONDecodeError:
                ok = False
            if not ok:
                if number == len(lines) and not complete:
                    break  # a line cut short by an interrupted sweep: that state runs again
                raise InputError(path, number, 1, "expected a sweep record: a JSON object "
                                 f"with \"state\" and \"result\" ({', '.join(RESULTS)})")
            self.records[rec["state"]] = rec
        if not complete:
            self._rewrite()  # the next record starts on a line of its own

    def forget(self, states: Iterable[int]) -> None:
        """Take the records of ``states`` out of the file (they run again)."""
        gone = [n for n in states if self.records.pop(n, None) is not None]
        if gone:
            self._rewrite()

    def _rewrite(self) -> None:
        assert self.path is not None
        new = Path(self.path).with_name(Path(self.path).name + ".tmp")
        new.write_text("".join(json.dumps(r) + "\n" for r in self.records.values()),
                       encoding="utf-8")
        new.replace(self.path)

    def add(self, record: dict[str, Any]) -> None:
        self.records[record["state"]] = record
        if self.path is None:
            return
        if self._out is None:
            try:
                self._out = open(self.path, "a", encoding="utf-8")  # noqa: SIM115
            except OSError as err:
                raise InputError(self.path, 1, 1,
                                 f"cannot write the results file: {err.strerror}") from err
        self._out.write(json.dumps(record) + "\n")
        self._out.flush()

    def close(self) -> None:
        if self._out is not None:
            self._out.close()
            self._out = None


# -- the summary and the progress line ---------------------------------------------------


@dataclass
class Summary:
    """The sweep's last line (SPEC §6): over the records of the states asked for."""

    records: list[dict[str, Any]]

    @property
    def goals(self) -> int:
        return sum(1 for r in self.records if r["result"] == "goal")

    @property
    def all_goal(self) -> bool:
        return self.goals == len(self.records)

    def counts(self) -> dict[str, int]:
        return {k: sum(1 for r in self.records if r["result"] == k) for k in RESULTS}

    def to_json(self) -> dict[str, Any]:
        seconds = [float(r["seconds"]) for r in self.records if r.get("seconds") is not None]

        def stat(f: Callable[[list[float]], float]) -> float | None:
            return round(f(seconds), 3) if seconds else None

        return {"event": "sweep", "states": len(self.records), "goal": self.goals,
                "median_s": stat(statistics.median), "mean_s": stat(statistics.fmean),
                "max_s": stat(max)}


@dataclass
class Progress:
    """States done/total, goals, the rest, the running median on ``stream``: one line
    rewritten in place on a terminal, one line a state otherwise."""

    total: int
    stream: IO[str] | None = None
    seconds: list[float] = field(default_factory=list)
    done: int = 0
    goals: int = 0

    def count(self, record: dict[str, Any], new: bool) -> None:
        self.done += 1
        self.goals += record["result"] == "goal"
        if record.get("seconds") is not None:
            self.seconds.append(float(record["seconds"]))
        if new:
            self.show(record)

    def line(self) -> str:
        median = f"{statistics.median(self.seconds):.2f} s" if self.seconds else "-"
        return (f"sweep: {self.done}/{self.total} states, {self.goals} goal, "
                f"{self.done - self.goals} not, median {median}")

    def show(self, record: dict[str, Any] | None = None) -> None:
        if self.stream is None:
            return
        if self.stream.isatty():
            self.stream.write("\r\033[K" + self.line())
        else:
            last = ""
            if record is not None:
                last = f" (state {record['state']}: {record['result']}"
                last += f", {record['reason']})" if "reason" in record else ")"
            self.stream.write(self.line() + last + "\n")
        self.stream.flush()

    def end(self) -> None:
        if self.stream is not None and self.stream.isatty():
            self.stream.write("\n")
            self.stream.flush()


# -- Ray (started, or connected to, by hapx.raylayer) ----------------------------------------


@dataclass
class _Slot:
    """One worker and what it does: being prepared (``world`` None) or running a state;
    ``runs``: the states it has run (in this sweep and earlier ones of the pool)."""

    actor: Any
    ref: Any = None
    world: StateWorld | None = None
    since: float = 0.0
    runs: int = 0


def _setup_key(facts: str, settings: Settings, goals: tuple[str, ...],
               crash_on: int | None) -> str:
    import hashlib

    text = json.dumps([facts, repr(settings), goals, crash_on])
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:24]


def sweep(
    facts: str,
    worlds: Sequence[StateWorld],
    settings: Settings,
    *,
    goals: Sequence[str] = (),
    address: str | None = None,
    output: str | None = None,
    retry_failed: bool = False,
    workers: int | None = None,
    restart_every: int = RESTART_EVERY,
    on_record: Callable[[dict[str, Any]], None] | None = None,
    progress: IO[str] | None = None,
) -> Summary:
    """Run ``online`` on every world (``settings.budget``: each state's budget) with
    ``workers`` Ray actors (None: one per CPU of the Ray cluster; never more than it
    has CPUs, nor than there are states to run), each replaced by a new one after
    ``restart_every`` states (0: never); each new record goes to ``output``
    (hapx.sweep.ResultsFile) and to ``on_record``.  The summary of the records of
    ``worlds``' states."""
    if restart_every < 0:
        raise ValueError(f"restart_every {restart_every}: expected a number >= 0")
    results = ResultsFile(output)
    wanted = [w.number for w in worlds]
    if retry_failed:
        results.forget(n for n in wanted if results.records.get(n, {}).get("result") != "goal")
    todo = deque(w for w in worlds if w.number not in results.records)
    shown = Progress(len(worlds), progress)
    for n in wanted:
        if n in results.records:
            shown.count(results.records[n], new=False)
    if shown.done:
        shown.show()

    def record(rec: dict[str, Any]) -> None:
        results.add(rec)
        shown.count(rec, new=True)
        if on_record is not None:
            on_record(rec)

    try:
        if todo:
            crash = os.environ.get(CRASH_VARIABLE)
            _drive(facts, settings, tuple(goals), todo, address, workers, restart_every,
                   int(crash) if crash else None, record)
    finally:
        results.close()
        shown.end()
    return Summary([results.records[n] for n in wanted if n in results.records])


def _drive(facts: str, settings: Settings, goals: tuple[str, ...], todo: deque[StateWorld],
           address: str | None, workers: int | None, restart_every: int,
           crash_on: int | None, record: Callable[[dict[str, Any]], None]) -> None:
    """The states of ``todo`` on Ray actors, one at a time each; ``record`` each record."""
    import ray
    from ray.exceptions import GetTimeoutError, RayActorError, RayError

    started = start_ray(address)
    actor_class = ray.remote(num_cpus=1, max_restarts=0, max_task_retries=0)(Worker)
    key = _setup_key(facts, settings, goals, crash_on)
    facts_ref = ray.put(facts)  # one copy in the object store for every actor
    hard = settings.budget * 1.25 + HARD_GRACE
    failed_starts = 0
    pool = [] if started else kept("sweep")

    def prepare(slot: _Slot) -> _Slot:
        """The slot's worker gets the sweep's set-up."""
        slot.world = None
        slot.ref = slot.actor.prepare.remote(key, facts_ref, settings, goals, crash_on)
        slot.since = time.perf_counter()
        return slot

    def retire(slot: _Slot) -> None:
        try:
            ray.kill(slot.actor, no_restart=True)
        except RayError:
            pass  # already gone

    def lost(slot: _Slot, result: str, reason: str) -> None:
        """The state of a worker that died or was killed: its record."""
        assert slot.world is not None
        record({"state": slot.world.number, "result": result,
                "seconds": round(time.perf_counter() - slot.since, 3), "cpu_s": None,
                "steps": None,
                "actions": None, "plans": None, "peak_mb": None, "pid": None,
                "reason": reason})

    def next_state(slot: _Slot) -> bool:
        """Give the slot the next state; False when there is none."""
        if not todo:
            return False
        slot.world = todo.popleft()
        slot.ref, slot.since = slot.actor.run.remote(key, slot.world), time.perf_counter()
        return True

    # an actor holds its CPU for its life: more actors than CPUs would never start
    cpus = max(1, int(ray.cluster_resources().get("CPU", 1)))
    count = min(workers or cpus, cpus, len(todo))
    slots: list[_Slot] = []
    while pool and len(slots) < count:  # prepared again: a call, and a dead one shows
        slots.append(prepare(pool.pop()))
    slots += [prepare(_Slot(actor_class.remote())) for _ in range(count - len(slots))]
    idle: list[_Slot] = []
    try:
        while slots:
            limits = [(START_LIMIT if s.world is None else hard) - (time.perf_counter() - s.since)
                      for s in slots]
            ready, _ = ray.wait([s.ref for s in slots], num_returns=1,
                                timeout=max(0.0, min(limits)))
            now = time.perf_counter()
            for slot in list(slots):
                replace = False
                if slot.ref in ready:
                    try:
                        value = ray.get(slot.ref)
                    except (RayActorError, GetTimeoutError) as err:
                        value, replace = None, True
                        if slot.world is not None:
                            lost(slot, "crashed", f"worker died: {first_line(err)}")
                        else:
                            failed_starts += 1
                            if failed_starts >= START_FAILURES:
                                raise SweepError(f"Ray workers do not start: "
                                                 f"{first_line(err)}") from None
                    except RayError as err:  # any other fault of Ray or of the call
                        value, replace = None, True
                        if slot.world is not None:
                            lost(slot, "crashed", f"{type(err).__name__}: {first_line(err)}")
                    if not replace:
                        if slot.world is None:
                            failed_starts = 0
                        else:
                            record(value)
                            slot.runs += 1
                            # a worker that has run its share: a new one for the next state
                            replace = 0 < restart_every <= slot.runs
                elif now - slot.since >= (START_LIMIT if slot.world is None else hard):
                    replace = True
                    if slot.world is not None:
                        lost(slot, "timeout", f"no answer within {hard:.1f} s: worker killed")
                    else:
                        failed_starts += 1
                        if failed_starts >= START_FAILURES:
                            raise SweepError(f"Ray workers do not start within "
                                             f"{START_LIMIT:.0f} s")
                else:
                    continue
                slots.remove(slot)
                if replace:
                    retire(slot)
                    if todo:
                        slots.append(prepare(_Slot(actor_class.remote())))
                elif next_state(slot):
                    slots.append(slot)
                else:
                    slot.ref, slot.world = None, None
                    idle.append(slot)
    finally:
        for slot in slots:
            retire(slot)
        if started:
            ray.shutdown()
        else:
            pool.extend(idle)


def write_report(summary: Summary, path: str, title: str, command: str) -> None:
    """The sweep's HTML page (hapx.report.sweep_html) at ``path``."""
    from hapx.report import sweep_html

    try:
        Path(path).write_text(sweep_html(summary.records, summary.to_json(), title, command),
                              encoding="utf-8")
    except OSError as err:
        raise InputError(path, 1, 1, f"cannot write the report: {err.strerror}") from err

