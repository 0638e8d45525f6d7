"""One multi-shot clingo solver over the encodings, extended one time slice at a time.

``Planner`` grounds the multi-shot form of the encodings (``hapx.solver.incremental``,
kept on disk by the files' contents) one slice per step and solves at a horizon; a
plan is read from the shown atoms (``hapx.model.plan.plan_from_atoms``).
``solve_raw`` runs the one-shot encodings at a fixed horizon.
"""

from __future__ import annotations

import functools
import hashlib
import os
import re
import tempfile
import threading
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import clingo

from hapx.model.plan import maintenance_goals, plan_from_atoms
from hapx.solver import incremental
from hapx.solver.encodings import ENCODINGS, encoding_files
from hapx.solver.solve import PLAN, Consts, Solver
from hapx.solver.solve import Result as SolverResult


def solve_raw(
    program: str,
    horizon: int,
    encodings: Sequence[str],
    consts: Consts | None = None,
    options: Sequence[str] = (),
    limit: int = 0,
) -> list[tuple[Sequence[clingo.Symbol], bool]]:
    """Every answer set of the one-shot program: (all atoms, optimality proven)."""
    solver = Solver({"horizon": horizon, **(consts or {})}, options, models=limit)
    solver.load(encodings)
    solver.add(program)
    solver.ground()
    found: list[tuple[Sequence[clingo.Symbol], bool]] = []
    solver.solve(
        on_model=lambda m: found.append((m.symbols(shown=True), m.optimality_proven)),
        read=None,
    )
    return found


def _incremental(files: tuple[str, ...], texts: Sequence[str] = (),
                 late: Iterable[str] = (), eliminate: bool = True) -> str:
    """The multi-shot form of the encodings (hapx/solver/incremental.py), without its
    dead rules when ``eliminate`` (hapx.solver.incremental.dead_rules).  ``texts``: the
    rest of the program (facts, a state); a predicate the encodings read that no
    identifier of them names, and that is not in ``late`` (added after the program is
    made), has no atoms from outside (dead_rules' ``absent``)."""
    absent: frozenset[str] = frozenset()
    if eliminate and texts and not any("#include" in t for t in texts):
        named = set().union(*(_names(t) for t in texts))
        absent = _input_names(files) - named - set(late)
    return _incremental_text(files, eliminate, absent)


_IDENTIFIER = re.compile(r"[A-Za-z_'][A-Za-z0-9_']*")


@functools.lru_cache(maxsize=8)
def _names(text: str) -> frozenset[str]:
    """The identifiers of a program text, once per text: the programs of a run share
    their facts (the same, possibly large, text in several programs)."""
    return frozenset(_IDENTIFIER.findall(text))


def _cache_path(kind: str, files: tuple[str, ...], *extra: str) -> Path:
    """Where the on-disk cache keeps ``kind`` for ``files`` (keyed by the files'
    contents, the transform's source and ``extra``)."""
    digest = hashlib.sha256(_files_digest(files))
    for part in extra:
        digest.update(part.encode() + b"\0")
    cache = Path(os.environ.get("HAPX_CACHE", Path(tempfile.gettempdir()) / "hapx-cache"))
    return cache / f"{kind}-{digest.hexdigest()[:24]}.lp"


@functools.lru_cache(maxsize=32)
def _files_digest(files: tuple[str, ...]) -> bytes:
    """The digest of the transform's source and ``files`` (names and contents), read
    once per process for both of their cache entries (_input_names, _incremental_text)."""


    digest = hashlib.sha256(Path(incremental.__file__).read_bytes())
    for name in files:
        digest.update(name.encode() + b"\0" + Path(name).read_bytes())
    # the files they #include (errors.lp) are among the encodings
    for path in sorted(ENCODINGS.glob("*.lp")):
        digest.update(path.name.encode() + b"\0" + path.read_bytes())
    return digest.digest()


def _cached(path: Path, make: Callable[[], str]) -> str:
    try:
        return path.read_text()
    except OSError:
        pass
    text = make()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(text)
        tmp.replace(path)  # atomic: parallel processes never read half a file
    except OSError:
        pass  # no cache, no harm
    return text


@functools.lru_cache(maxsize=32)
def _input_names(files: tuple[str, ...]) -> frozenset[str]:
    """hapx.solver.incremental.input_names, kept on disk beside the multi-shot form."""
    path = _cache_path("inputs", files)
    return frozenset(_cached(path, lambda: " ".join(sorted(incremental.input_names(files))))
                     .split())


@functools.lru_cache(maxsize=64)
def _incremental_text(files: tuple[str, ...], eliminate: bool,
                      absent: frozenset[str] = frozenset()) -> str:
    """The multi-shot form of the encodings: derived once per process, and kept on
    disk (keyed by the files' contents and the transform's source) so that a new
    process does not parse the encodings again before its first plan."""
    path = _cache_path("incremental", files, "eliminate" if eliminate else "keep",
                       " ".join(sorted(absent)))
    return _cached(path, lambda: incremental.incremental_program(
        list(files), eliminate=eliminate, absent=absent))


@dataclass
class SolveResult:
    status: str  # "plan" | "no-plan" | "timeout"
    horizon: int | None
    plan: dict = field(default_factory=dict)
    ms: float = 0.0


class Planner:
    """One multi-shot clingo solver, extended one time slice at a time.

    With ``theory=True`` the solver is clingo-dl's (``encodings/time.lp`` among the
    encodings): the program goes through ``ClingoDLTheory.rewrite_ast``, the theory
    is prepared before every solve, and ``values`` holds the difference-logic
    assignment (``str(variable) -> int``) of the last model.

    Two choices give the same program in two ways, the default the faster; the other
    is kept for the tests that compare them (and bench/run.py): ``spans`` (``extend``'s
    first call grounds the first slices as one ``upto(hi)`` instance; False: the first
    slice alone, ``upto(start)``, and a ``step(t)`` instance per slice after it;
    tests/test_spans.py) and ``eliminate`` (the multi-shot form leaves out the rules
    that can never fire, hapx.solver.incremental.dead_rules; False: every rule;
    tests/test_incremental.py).
    """

    def __init__(
        self,
        facts: str,
        encodings: Sequence[str] | None = None,
        consts: Consts | None = None,
        options: Sequence[str] = (),
        extra_program: str = "",
        theory: bool = False,
        late: Iterable[str] = (),
        spans: bool = True,
        eliminate: bool = True,
    ) -> None:
        """``late``: the names of the predicates whose facts may be added after this
        (hapx.planning.paths.RollingPlanner: knowable/1); the rules that read a predicate that
        neither the facts, nor ``extra_program``, nor ``late`` name are left out
        (``_incremental``)."""
        consts = dict(consts or {})
        self.start = int(consts.get("start", 0))  # the first step (state.lp: a later one)
        self.facts = facts
        self.solver = Solver(consts, options, theory=theory)
        self.ctl = self.solver.ctl
        self.theory = self.solver.theory
        self.solver.add(_incremental(tuple(encodings or encoding_files()),
                                     (facts, extra_program), late, eliminate))
        self.solver.add(facts)
        if extra_program:
            self.solver.add(extra_program)
        self.grounded = self.start - 1  # last step whose slice is ground
        self.slice_ms = 0.0  # grounding time per slice, of the last extend
        self.query: int | None = None
        self.values: dict[str, int] = {}
        self.last: SolverResult | None = None  # of the last solve
        # encodings/rolling.lp's beyond/1: the steps after the horizon of a solve are
        # made idle (the planner switches them; hapx.planning.paths.RollingPlanner sets this)
        self.idle_beyond = False
        # hapx.planning.paths: the program has encodings/hint.lp and hints switched on; the
        # solves that went on without them (hapx.planning.paths.HINT_CONFLICTS)
        self.hinted = False
        self.unhinted = 0
        self._beyond: set[int] = set()  # the steps whose beyond/1 is now true
        self.spans = spans  # extend: the first slices as one upto(hi) instance

    def ground_part(self, name: str, args: Sequence[int]) -> None:
        """Ground a part of the encodings' own (e.g. time.lp's ``took(t,b,d)``)."""
        self.solver.ground([(name, args)])

    def extend(self, horizon: int) -> None:
        """Ground the slices up to ``horizon``, in one call to the grounder: every call
        costs clingo a program update that grows with the program so far, so slices
        ground together cost much less than the same slices one call each.  The first
        call grounds the base part and the slices from the first one on as one
        instance of ``upto(hi)`` (hapx/solver/incremental.py), as one-shot grounding does:
        the grounder builds its indices once for all of them instead of once per
        slice, so this is much cheaper than one step instance per slice, and each
        time-indexed rule is there once, not once for the first slice and once for
        those after it (a second copy adds to the grounder's work for every program).
        The ground program is the same.  A later call grounds step instances: one
        instance over a range of slices then joins them with the whole program ground
        so far and costs several times more than a step instance per slice."""
        if self.grounded >= horizon:
            return
        parts: list[tuple[str, list[int]]] = []
        first = self.grounded + 1
        if first == self.start:  # one instance of each rule, from start
            last = horizon if self.spans else first  # upto(start): the first slice alone
            parts += [("base", []), ("upto", [last])]
            first = last + 1
        parts += [("step", [t]) for t in range(first, horizon + 1)]
        parts += [("check", [t]) for t in range(self.grounded + 1, horizon + 1)]
        self.solver.ground(parts)
        self.slice_ms = self.solver.ground_ms / (horizon - self.grounded)
        self.grounded = horizon

    def set_horizon(self, horizon: int) -> None:
        self.extend(horizon)
        if self.query is not None:
            self.ctl.assign_external(clingo.Function("query", [clingo.Number(self.query)]), False)
        self.ctl.assign_external(clingo.Function("query", [clingo.Number(horizon)]), True)
        self.query = horizon
        if self.idle_beyond:
            beyond = set(range(horizon + 1, self.grounded + 1))
            for t in beyond ^ self._beyond:  # the steps whose beyond/1 changes
                self.ctl.assign_external(clingo.Function("beyond", [clingo.Number(t)]), t in beyond)
            self._beyond = beyond

    def solve(
        self,
        horizon: int,
        timeout: float | None = None,
        on_model: Callable[[clingo.Model], None] | None = None,
        assumptions: Sequence[tuple[clingo.Symbol, bool]] = (),
        stop: threading.Event | None = None,
        settle: float | None = None,
        good_enough: Sequence[int] = (),
    ) -> SolveResult:
        """Solve at ``horizon``; the last (for optimisation: best) model is the plan.
        ``stop``: the search is cancelled as soon as it is set (hapx.control.acting: the world
        answered while the controller planned ahead), a time-out as far as the result
        goes.  ``settle``: at most this many seconds after the first model (an
        optimisation with a budget: the best model so far is the plan).  ``good_enough``:
        an optimisation ends at a model of at most this cost (hapx.solver.solve.Solver.solve)."""
        self.set_horizon(horizon)
        res = self.solver.solve(timeout, on_model, assumptions,
                                read=None if on_model else "shown", stop=stop, settle=settle,
                                good_enough=good_enough)
        self.values = res.values
        self.last = res  # hapx.solver.solve.Result: the cost, clingo's summary
        if res.found:
            plan = {} if on_model else plan_from_atoms(
                res.atoms, horizon, maintain=maintenance_goals(self.facts))
            return SolveResult(PLAN, horizon, plan, res.ms)
        return SolveResult(res.status, horizon, {}, res.ms)
