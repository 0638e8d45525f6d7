"""The solver layer: every clingo solver of hapx is made, fed and run here.

* ``Solver(consts, options, theory=...)``: one ``clingo.Control`` with its constants
  (``-c key=value``), hapx's default options (``--heuristic=Domain``, overridden by the
  caller's), optionally clingo-dl (``theory=True``: every program added goes through
  ``ClingoDLTheory.rewrite_ast``, the theory is prepared before each solve, and each
  model's difference-logic assignment is read with it);
* ``Solver.solve(...)``: an asynchronous solve that ends in a ``Result`` of status
  ``"plan"`` (a model was found), ``"no-plan"`` (the search space is exhausted
  without one) or ``"timeout"`` (time was up, or ``interrupt()`` was called from
  another thread, before either);
* ``facts_of(text)``: the one reader of a problem's facts (SPEC §2), ground once per
  text and process, indexed by signature.

The planner (``hapx.planning.oneshot``), the timed planner (``hapx.planning.timed``), the
expansion's tree check (``hapx.planning.check``), the controllers (through ``Planner``) and
the spec runner (``spec_tests/solving.py``) all solve through this module.
"""

from __future__ import annotations

import functools
import threading
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field

import clingo

#: hapx's clingo options; the caller's options of the same name replace them.
#: The constants of a program (clingo's ``-c NAME=VALUE``): numbers, or terms as text.
Consts = Mapping[str, int | str]

DEFAULT_OPTIONS = ("--heuristic=Domain",)

PLAN, NO_PLAN, TIMEOUT = "plan", "no-plan", "timeout"

#: A program part to ground: its name and arguments (ints or symbols).
Part = tuple[str, Sequence["int | clingo.Symbol"]]


@dataclass
class Totals:
    """What this process's solvers spent so far (wall time, ms): the bench's split of a
    run into grounding and solving (``TOTALS``; ``reset()`` starts anew)."""

    ground_ms: float = 0.0
    ground_calls: int = 0
    solve_ms: float = 0.0
    solve_calls: int = 0

    def reset(self) -> None:
        self.ground_ms, self.ground_calls, self.solve_ms, self.solve_calls = 0.0, 0, 0.0, 0

    def solved(self, ms: float) -> None:
        """One more solve, of ``ms`` milliseconds."""
        self.solve_ms += ms
        self.solve_calls += 1


TOTALS = Totals()


def quiet(_code: clingo.MessageCode, _message: str) -> None:
    """A logger that drops clingo's messages (hapx reports its own errors)."""


def options(given: Sequence[str] = ()) -> list[str]:
    """clingo options: ours first, so that the caller's override them (an option
    clingo refuses to see twice, like --heuristic, is left to the caller's)."""
    names = {o.split("=", 1)[0] for o in given}
    return [*(o for o in DEFAULT_OPTIONS if o.split("=", 1)[0] not in names), *given]


def solve_options(ctl: clingo.Control) -> clingo.Configuration:
    """The ``solve`` group of ``ctl``'s configuration (clingo types every member of a
    configuration, a group or an option, as ``Configuration | str | None``)."""
    group = ctl.configuration.solve
    assert isinstance(group, clingo.Configuration)
    return group


def const_arguments(consts: Consts | None) -> list[str]:
    """``{"horizon": 3}`` -> ``["-c", "horizon=3"]`` (sorted by name)."""
    out: list[str] = []
    for key, value in sorted((consts or {}).items()):
        out += ["-c", f"{key}={value}"]
    return out


#: clingo-dl's own options: the theory is configured with these, the Control made
#: with the rest.
DL_OPTIONS = ("propagate", "dl-heuristic", "rdl", "shift-constraints", "compute-components")


def split_dl_options(given: Sequence[str]) -> tuple[list[tuple[str, str]], list[str]]:
    """Separate clingo-dl's options (as (key, value) for configure) from clingo's."""
    theory: list[tuple[str, str]] = []
    rest: list[str] = []
    for opt in given:
        name, _, value = opt.removeprefix("--").partition("=")
        if opt.startswith("--") and name in DL_OPTIONS:
            theory.append((name, value or "yes"))
        elif opt.startswith("--no-") and name[3:] in DL_OPTIONS:
            theory.append((name[3:], "no"))
        else:
            rest.append(opt)
    return theory, rest


@dataclass
class Result:
    """How a solve ended, and the model(s) it kept."""

    status: str  # PLAN | NO_PLAN | TIMEOUT
    atoms: Sequence[clingo.Symbol] = field(default_factory=list)  # of the last model kept
    models: list[Sequence[clingo.Symbol]] = field(default_factory=list)  # keep="all"
    cost: list[int] = field(default_factory=list)
    optimal: bool = False  # the last model's optimality was proven
    values: dict[str, int] = field(default_factory=dict)  # clingo-dl: variable -> value
    ms: float = 0.0
    result: clingo.SolveResult | None = None  # clingo's own summary of the search

    @property
    def found(self) -> bool:
        return self.status == PLAN


class Solver:
    """One clingo Control, optionally with clingo-dl (see the module text)."""

    def __init__(
        self,
        consts: Consts | None = None,
        given_options: Sequence[str] = (),
        theory: bool = False,
        models: int | None = None,
        logger: Callable[[clingo.MessageCode, str], None] | None = None,
        message_limit: int = 20,
        defaults: bool = True,
    ) -> None:
        theory_options: list[tuple[str, str]] = []
        rest = list(given_options)
        if theory:
            theory_options, rest = split_dl_options(given_options)
        args = [*const_arguments(consts), *(options(rest) if defaults else rest)]
        if models is not None:
            args.insert(0, str(models))
        self.ctl = clingo.Control(args, logger=logger or quiet, message_limit=message_limit)
        self.theory = None
        if theory:
            from clingodl import ClingoDLTheory

            self.theory = ClingoDLTheory()
            for key, value in theory_options:
                self.theory.configure(key, value)
            self.theory.register(self.ctl)
        self.ground_ms = 0.0  # of the last ground call
        self._lock = threading.Lock()
        self._handle: clingo.SolveHandle | None = None

    # -- programs -------------------------------------------------------------------
    def add(self, text: str, part: str = "base", params: Sequence[str] = ()) -> None:
        """Add program text (with clingo-dl: rewritten for the theory)."""
        if self.theory is None:
            self.ctl.add(part, list(params), text)
            return
        from clingo import ast

        if part != "base" or params:
            text = f"#program {part}({','.join(params)}).\n{text}" if params else (
                f"#program {part}.\n{text}")
        theory = self.theory
        with ast.ProgramBuilder(self.ctl) as builder:
            ast.parse_string(text, lambda stm: theory.rewrite_ast(stm, builder.add))

    def load(self, paths: Iterable[str]) -> None:
        """Load encoding files (with clingo-dl: rewritten for the theory)."""
        paths = [str(p) for p in paths]
        if self.theory is None:
            for path in paths:
                self.ctl.load(path)
            return
        from clingo import ast

        theory = self.theory
        with ast.ProgramBuilder(self.ctl) as builder:
            ast.parse_files(paths, lambda stm: theory.rewrite_ast(stm, builder.add))

    def ground(self, parts: Sequence[Part] = (("base", ()),)) -> None:
        """Ground the parts (arguments given as ints or symbols), in one grounder call."""
        began = time.perf_counter()
        self.ctl.ground([
            (name, [clingo.Number(a) if isinstance(a, int) else a for a in args])
            for name, args in parts
        ])
        self.ground_ms = (time.perf_counter() - began) * 1000
        TOTALS.ground_ms += self.ground_ms
        TOTALS.ground_calls += 1

    def assign(self, atom: clingo.Symbol, value: bool | None) -> None:
        self.ctl.assign_external(atom, value)

    # -- solving --------------------------------------------------------------------
    def solve(
        self,
        timeout: float | None = None,
        on_model: Callable[[clingo.Model], bool | None] | None = None,
        assumptions: Sequence[tuple[clingo.Symbol, bool]] = (),
        read: str | None = "shown",
        keep: str = "last",
        settle: float | None = None,
        stop: threading.Event | None = None,
        good_enough: Sequence[int] = (),
    ) -> Result:
        """Solve asynchronously for at most ``timeout`` seconds (None: no limit).

        ``read``: ``"shown"``: keep the shown symbols of a model (the encodings' output
        contract: nothing else is read), or None when ``on_model`` reads the model
        itself; ``keep``: the ``"last"`` model (for
        optimisation: the best so far) or ``"all"``.  ``on_model`` may return False to
        stop the search (the result is then a plan, not a time-out).  ``settle``: once
        a model is found, search at most this many seconds more for a better one
        (optimisation with a budget: the best model so far is the plan).  ``stop``: the
        search is cancelled as soon as it is set (hapx.control.acting: the world answered while
        the controller planned ahead), a time-out unless a model was found.
        ``good_enough``: an optimisation ends at a model whose cost is at most this
        (clasp's --opt-stop, compared level by level from the highest): a lower bound
        known beforehand spares the proof that nothing is cheaper."""
        began = time.perf_counter()
        if self.theory is not None:
            self.theory.prepare(self.ctl)
        res = Result(NO_PLAN)
        stopped = [False]
        first_at: list[float] = []

        def model_seen(model: clingo.Model) -> bool:
            if read is not None:
                symbols = model.symbols(shown=True)
                res.atoms = symbols
                if keep == "all":
                    res.models.append(symbols)
            res.cost = list(model.cost)
            res.optimal = model.optimality_proven
            if self.theory is not None:
                self.theory.on_model(model)
                # clingo types the values of every theory as int | float | Symbol;
                # clingo-dl's are the numbers of its integer variables
                res.values = {str(k): v  # type: ignore[misc]
                              for k, v in self.theory.assignment(model.thread_id)}
            if res.status != PLAN:
                first_at.append(time.perf_counter())
            res.status = PLAN
            go_on = on_model(model) if on_model else None
            if go_on is False:
                stopped[0] = True
                return False
            return True

        solve_options(self.ctl).opt_stop = (
            ",".join(str(c) for c in good_enough) if good_enough else "no")
        with self.ctl.solve(on_model=model_seen, async_=True,
                            assumptions=list(assumptions)) as handle:
            with self._lock:
                self._handle = handle
            try:
                if settle is None and stop is None:
                    finished = handle.wait(timeout) if timeout is not None else handle.wait()
                else:
                    finished = self._wait_until(handle, began, timeout, settle, first_at, stop)
                if not finished:
                    handle.cancel()
                outcome = handle.get()
            finally:
                with self._lock:
                    self._handle = None
        res.ms = (time.perf_counter() - began) * 1000
        TOTALS.solved(res.ms)
        res.result = outcome
        if res.status == PLAN:
            return res
        if not finished or (outcome.interrupted and not stopped[0]):
            res.status = TIMEOUT
        return res

    @staticmethod
    def _wait_until(handle: clingo.SolveHandle, began: float, timeout: float | None,
                    settle: float | None, first_at: list[float],
                    stop: threading.Event | None) -> bool:
        """Wait in slices of 10 ms until the search ends, time is up, ``settle`` seconds
        have passed since the first model, or ``stop`` is set; True when the search
        ended by itself."""
        end = None if timeout is None else began + timeout
        while True:
            now = time.perf_counter()
            ends = [e for e in (end, first_at[0] + settle if first_at and settle is not None
                                else None) if e is not None]
            if (ends and now >= min(ends)) or (stop is not None and stop.is_set()):
                return bool(handle.wait(0))
            if handle.wait(min([0.01, *(e - now for e in ends)])):
                return True

    def interrupt(self) -> None:
        """Stop the running solve (from another thread); it ends as a time-out unless
        it has found a model.  Nothing when no solve runs (``Control.interrupt`` then
        would cancel the next solve, which may be a real re-plan)."""
        with self._lock:
            if self._handle is not None:
                self._handle.cancel()


class Facts:
    """A problem's facts (SPEC §2), ground once: ``args("goal", 1)`` -> the symbols'
    argument tuples; ``strings("goal")`` -> the printed first arguments."""

    def __init__(self, text: str) -> None:
        ctl = clingo.Control(["--warn=none"], logger=quiet)
        ctl.add("base", [], text)
        ctl.ground([("base", [])])
        self._ctl: clingo.Control | None = ctl  # for ``plain``, asked of few texts
        self._plain: bool | None = None
        self.by_signature: dict[tuple[str, int], list[clingo.Symbol]] = {}
        # one look-up per signature, not a name and an arity per atom (each a call
        # into clingo, a large part of reading many facts)
        atoms = ctl.symbolic_atoms
        for name, arity, positive in atoms.signatures:
            self.by_signature.setdefault((name, arity), []).extend(
                atom.symbol for atom in atoms.by_signature(name, arity, positive))

    def atoms(self, name: str, arity: int) -> list[clingo.Symbol]:
        return self.by_signature.get((name, arity), [])

    def args(self, name: str, arity: int) -> list[tuple[clingo.Symbol, ...]]:
        return [tuple(s.arguments) for s in self.atoms(name, arity)]

    def strings(self, name: str, arity: int = 1) -> list[str]:
        """The printed first arguments of ``name/arity``, sorted."""
        return sorted(str(s.arguments[0]) for s in self.atoms(name, arity))

    def without(self, signatures: Iterable[tuple[str, int]]) -> Facts:
        """These facts less the atoms of ``signatures`` (no grounding)."""
        out = Facts.__new__(Facts)
        drop = set(signatures)
        out.by_signature = {k: v for k, v in self.by_signature.items() if k not in drop}
        out._ctl, out._plain = None, self.plain
        return out

    @property
    def plain(self) -> bool:
        """Every ground atom is a fact: the text means exactly its set of facts (no
        choice, external or disjunction leaves an atom open), so ``text()`` can stand
        for it."""
        if self._plain is None:
            assert self._ctl is not None
            self._plain = all(atom.is_fact for atom in self._ctl.symbolic_atoms)
            self._ctl = None
        return self._plain

    def text(self, without: Iterable[tuple[str, int]] = ()) -> str:
        """The facts as ASP text, one a line, less the atoms of ``without``; only for
        ``plain`` facts, which the text then means."""
        drop = set(without)
        return "".join(f"{atom}.\n" for signature, atoms in self.by_signature.items()
                       if signature not in drop for atom in atoms)


#: text -> (source text, signatures): ``text`` holds exactly the facts of the source
#: but those (derive_facts)
_DERIVED: dict[str, tuple[str, frozenset[tuple[str, int]]]] = {}


def derive_facts(text: str, source: str, dropped: Iterable[tuple[str, int]]) -> None:
    """Say that ``text`` is the facts of ``source`` without the atoms of ``dropped``
    (hapx.planning.explain.without_goals, which writes the facts anew): facts_of(text)
    is then read from facts_of(source) instead of being ground again (grounding the
    facts once more is a noticeable part of every controller's start)."""
    if len(_DERIVED) > 64:
        _DERIVED.clear()
    _DERIVED[text] = (source, frozenset(dropped))


@functools.lru_cache(maxsize=16)
def facts_of(text: str) -> Facts:
    """The facts of ``text``, ground once per process (the translator's output is read
    by the controller, the world, the reachability bound and the window)."""
    derived = _DERIVED.get(text)
    if derived is not None:
        source, dropped = derived
        return facts_of(source).without(dropped)
    return Facts(text)
