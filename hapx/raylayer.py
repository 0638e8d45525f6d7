"""The Ray layer of ``hapx sweep`` (hapx.sweep) and ``hapx plan --ray`` (``RayRunner``).

``start_ray`` starts a local Ray of this machine's cores, or connects to a cluster
(``--address``); Ray's driver messages go to standard error (``errors_to_stderr``);
``kept`` holds the actors a run left idle in a Ray it did not start (a test's, a
benchmark's), for the next run in the same process: an actor's start costs seconds.

``RayRunner`` runs the tasks of hapx.planning (a module-level function whose first
argument is the problem's facts text, hapx.planning.pool.Tasks) on Ray actors
(``TaskWorker``), one task at a time each.  An actor keeps the facts of the problems
it has seen (sent once through Ray's object store, the same string object for every
later task, so the caches of hapx keyed by the facts text, read once per actor, stay
warm: the problem, the reachability index, the programs' text), like a worker of
the process pool.  An actor that dies in the middle of a task (``RayActorError``) is
replaced by a new one and its task runs again, on whichever actor is idle first; the
caller's future sees only the answer.

Ray is imported when a runner starts, never at import time.  A test may make a
worker die: the environment variable ``HAPX_EXPAND_CRASH=N`` (read when a runner is
made) kills the actor running the runner's N-th task (from 1) with SIGKILL, once it
has computed the answer and before it returns it.
"""

from __future__ import annotations

import logging
import os
import queue
import signal
import threading
from collections import Counter, deque
from collections.abc import Callable
from concurrent.futures import Future
from dataclasses import dataclass
from pathlib import Path
from typing import Any

__all__ = ["CRASH_VARIABLE", "RayRunner", "TaskWorker", "errors_to_stderr", "first_line",
           "kept", "start_ray"]

#: The environment variable of the test hook (the module's docstring).
CRASH_VARIABLE = "HAPX_EXPAND_CRASH"

#: Runs of one task on actors that died before the task counts as failed (its future
#: then raises the last error): a task that kills every worker it runs on is not retried
#: for ever.
MAX_ATTEMPTS = 3


def start_ray(address: str | None = None) -> bool:
    """``ray.init(address=ADDR)``, or a local Ray of this machine's cores (no
    dashboard, the workers' output not passed on, quiet, the workers as nice as this
    process) whose workers import the same hapx as this process.  A Ray already
    started in this process is kept.  Whether this call started it (and so should shut
    it down)."""
    import ray

    errors_to_stderr()
    if ray.is_initialized():
        return False
    quiet = {"log_to_driver": False, "logging_level": logging.ERROR}
    if address is not None:
        ray.init(address=address, **quiet)  # type: ignore[arg-type]
        return True
    import hapx

    root = str(Path(hapx.__file__).resolve().parents[1])  # hapx and translator
    path = os.pathsep.join(p for p in (root, os.environ.get("PYTHONPATH")) if p)
    # the workers at this process's priority: Ray's default niceness for them (15) lets
    # any other work on the host starve them, while this process only waits for them
    ray.init(address="local", num_cpus=len(os.sched_getaffinity(0)), include_dashboard=False,
             runtime_env={"env_vars": {"PYTHONPATH": path}},
             _system_config={"worker_niceness": os.nice(0)}, **quiet)  # type: ignore[arg-type]
    return True


def errors_to_stderr() -> None:
    """Ray's driver prints the messages of its raylet (a worker that died, with what
    may have killed it) on standard output, from a thread of its own, whenever they
    arrive; the standard output of hapx is its records, plans and summaries, so they
    go to standard error instead.  (``print_to_stdstream`` is Ray's private API: when
    it is not there, nothing is redirected.)"""
    from ray._private import worker

    original = getattr(worker, "print_to_stdstream", None)
    if original is None or getattr(original, "hapx_stderr", False):
        return

    def to_stderr(data: dict[str, Any], ignore_prefix: bool) -> None:
        original({**data, "is_err": True}, ignore_prefix)

    to_stderr.hapx_stderr = True  # type: ignore[attr-defined]
    worker.print_to_stdstream = to_stderr


def first_line(err: BaseException) -> str:
    text = str(err).strip()
    return text.splitlines()[0] if text else type(err).__name__


#: Actors left idle by the runs of this process while Ray keeps running, for the next
#: run: (Ray session, kind of actor) -> the idle ones (whatever the kind keeps of them).
_KEPT: dict[tuple[str, str], list[Any]] = {}


def kept(kind: str) -> list[Any]:
    """The idle actors of ``kind`` kept for the Ray this process is connected to (the
    caller takes from the list and puts back into it)."""
    import ray

    return _KEPT.setdefault((str(ray.get_runtime_context().gcs_address), kind), [])


# -- tasks on actors ------------------------------------------------------------------


class TaskWorker:
    """A Ray actor's class (``ray.remote`` is applied when a runner starts): runs a
    task, keeping the facts of the latest ``KEEP`` problems by key."""

    KEEP = 4

    def __init__(self) -> None:
        self.problems: dict[str, str] = {}

    def run(self, fn: Callable[..., Any], key: str, boxed: list[Any], args: tuple,
            crash: bool) -> tuple[int, Any]:
        """This process's id and ``fn(facts, *args)``, the facts those of ``key``
        (``boxed``: a one-element list of their object reference, fetched only when this
        actor has not kept them: a reference inside a list is not fetched by Ray before
        the call)."""
        facts = self.problems.get(key)
        if facts is None:
            import ray

            from hapx.model.problem import problem_of

            facts = ray.get(boxed[0])
            self.problems[key] = facts
            while len(self.problems) > self.KEEP:
                del self.problems[next(iter(self.problems))]
            problem_of(facts)  # the problem read once, before the first task needs it
        out = fn(facts, *args)
        if crash:
            os.kill(os.getpid(), signal.SIGKILL)  # the test hook: die with the answer
        return os.getpid(), out


@dataclass
class _Task:
    future: Future
    fn: Callable[..., Any]
    facts: str
    args: tuple
    number: int  # from 1, in the order submitted
    attempts: int = 0


@dataclass
class _Actor:
    handle: Any
    task: _Task | None = None
    ref: Any = None


class RayRunner:
    """hapx.planning.pool.Tasks on ``workers`` Ray actors (no more than the cluster has
    CPUs: an actor holds its CPU for its life) of the local Ray or of the cluster at
    ``address``.  Ray starts, and the actors are made, at the first task submitted; a
    dispatcher thread hands each task to an idle actor and takes the answers in.
    ``lost``: the actors that died with a task (each replaced, its task run again);
    ``ran_on``: the tasks answered, by the process id of the actor that ran them.

    Every task's first argument is the facts text of a problem: it goes to the object
    store once per runner, and an actor reads it once (``TaskWorker``)."""

    def __init__(self, workers: int, address: str | None = None) -> None:
        self.workers = max(1, workers)
        self.address = address
        crash = os.environ.get(CRASH_VARIABLE)
        self.crash_on = int(crash) if crash else None
        self.lost = 0
        self.ran_on: Counter[int] = Counter()
        self._started: bool | None = None  # None: not started yet
        self._submitted = 0
        # what the dispatcher thread is told: ("task", _Task), ("done", _Actor, answer),
        # ("close",)
        self._events: queue.Queue[tuple] = queue.Queue()
        self._thread: threading.Thread | None = None
        self._refs: dict[int, tuple[str, str, Any]] = {}  # id(facts) -> facts, key, reference
        self._actor_class: Any = None
        self._actors: list[_Actor] = []
        self._queue: deque[_Task] = deque()

    # -- the caller's side (one thread) --

    def submit(self, fn: Callable[..., Any], facts: str, *args: Any) -> Future:
        if self._started is None:
            self._start()
        self._submitted += 1
        task = _Task(Future(), fn, facts, args, self._submitted)
        self._events.put(("task", task))
        return task.future

    def close(self) -> None:
        """Stop the dispatcher; actors still running a task are killed, idle ones are
        kept for the next runner when Ray was not started here, else Ray shuts down."""
        if self._started is None:
            return
        self._events.put(("close",))
        if self._thread is not None:
            self._thread.join()
        import ray
        from ray.exceptions import RayError

        idle = []
        for actor in self._actors:
            if actor.task is None:
                idle.append(actor.handle)
                continue
            try:
                ray.kill(actor.handle, no_restart=True)
            except RayError:
                pass  # already gone
        for task in self._queue:
            task.future.cancel()
        if self._started:
            ray.shutdown()
        else:
            kept("tasks").extend(idle)
        self._started, self._actors = None, []

    def _start(self) -> None:
        import ray

        self._started = start_ray(self.address)
        self._actor_class = ray.remote(num_cpus=1, max_restarts=0,
                                       max_task_retries=0)(TaskWorker)
        cpus = max(1, int(ray.cluster_resources().get("CPU", 1)))
        count = min(self.workers, cpus)
        idle = [] if self._started else kept("tasks")
        while idle and len(self._actors) < count:
            self._actors.append(_Actor(idle.pop()))
        while len(self._actors) < count:
            self._actors.append(_Actor(self._actor_class.remote()))
        self._thread = threading.Thread(target=self._dispatch, name="hapx-ray-runner",
                                        daemon=True)
        self._thread.start()

    # -- the dispatcher thread --

    def _dispatch(self) -> None:
        while True:
            item = self._events.get()
            if item[0] == "close":
                return
            try:
                if item[0] == "task":
                    self._queue.append(item[1])
                else:
                    self._answer(item[1], item[2])
                self._assign()
            except BaseException as err:  # Ray failed us: every waiting task says so
                for task in [*self._queue, *(a.task for a in self._actors if a.task)]:
                    if not task.future.done():
                        task.future.set_exception(err)
                self._queue.clear()
                for actor in self._actors:
                    actor.task = actor.ref = None

    def _assign(self) -> None:
        """Each idle actor gets the oldest task not cancelled meanwhile."""
        import ray

        for actor in self._actors:
            while actor.task is None and self._queue:
                task = self._queue.popleft()
                if task.attempts == 0 and not task.future.set_running_or_notify_cancel():
                    continue  # cancelled by the caller before it ran
                if id(task.facts) not in self._refs:  # the string is kept alive there
                    self._refs[id(task.facts)] = (task.facts, _key(task.facts),
                                                  ray.put(task.facts))
                _, key, ref = self._refs[id(task.facts)]
                crash = task.number == self.crash_on and task.attempts == 0
                actor.task = task
                actor.ref = actor.handle.run.remote(task.fn, key, [ref], task.args, crash)
                actor.ref.future().add_done_callback(
                    lambda done, actor=actor, ref=actor.ref:
                    self._events.put(("done", actor, (ref, done))))

    def _answer(self, actor: _Actor, answer: tuple[Any, Future]) -> None:
        """An actor's answer: the task's result, its exception, or the actor lost (a
        new actor in its place, the task queued first to run again)."""
        from ray.exceptions import RayActorError, RayTaskError

        ref, done = answer
        if actor.ref is not ref or actor.task is None:
            return
        task, actor.task, actor.ref = actor.task, None, None
        err = done.exception()
        if err is None:
            pid, out = done.result()
            self.ran_on[pid] += 1
            task.future.set_result(out)
            return
        if isinstance(err, RayTaskError):  # the task raised: its own exception
            task.future.set_exception(err.as_instanceof_cause())
            return
        if not isinstance(err, RayActorError):
            task.future.set_exception(err)
            return
        import ray
        from ray.exceptions import RayError

        self.lost += 1
        try:
            ray.kill(actor.handle, no_restart=True)
        except RayError:
            pass  # already gone
        actor.handle = self._actor_class.remote()
        task.attempts += 1
        if task.attempts >= MAX_ATTEMPTS:
            task.future.set_exception(err)
        else:
            self._queue.appendleft(task)


def _key(facts: str) -> str:
    import hashlib

    return hashlib.sha256(facts.encode("utf-8")).hexdigest()[:24]
