"""A simulated world: the World interface from the facts and a world file.

A real robot (or a ROS bridge) implements :class:`World`; :class:`SimulatedWorld`
implements it from the problem's facts (SPEC §2) and a world file (SPEC §3):

    from hapx.worlds.simulated import SimulatedWorld
    world = SimulatedWorld.from_file(facts, "domains/door/world.lp")
    world.monitor(0)                       # ['...'] literals of the monitored fluents at 0
    out = world.execute(0, ["doopen(d1)"])  # Outcome(sensed=[...], took={...}, failed=[...])
    world.monitor(1); world.execute(1, ["senseopen(d1)"]); ...

Steps go in order: at every step t the controller calls ``monitor(t)`` (optional) and
then ``execute(t, actions)`` exactly once (``execute(t, [])`` when the agent idles),
which advances the world to t+1.  Literals and actions are printed clingo symbols
(``"open(d1)"``, ``"neg(open(d1))"``, ``"doopen(d1)"``).

World file: ASP facts ``true(F).`` (F true at step 0, every other fluent false),
``happens(A,T).`` (exogenous A really happens at T, its effects hold at T+1) and
``took(A,T,S).`` (A executed at T really took S seconds).  Anything else is an
:class:`translator.InputError` naming file, line and column.
"""

from __future__ import annotations

import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import clingo
import clingo.ast as cast

from hapx.solver.solve import facts_of
from hapx.solver.statements import parse_statements
from hapx.worlds.world import Outcome, WorldError
from translator import HiddenLiteral, InputError, hidden_state

__all__ = ["SimulatedWorld", "is_pddl_world", "load_world"]

Symbol = clingo.Symbol


def _is_neg(lit: Symbol) -> bool:
    return lit.type == clingo.SymbolType.Function and lit.name == "neg" and len(lit.arguments) == 1


def _fluent(lit: Symbol) -> Symbol:
    return lit.arguments[0] if _is_neg(lit) else lit


def _holds(lit: Symbol, state: frozenset[Symbol]) -> bool:
    return (_fluent(lit) not in state) if _is_neg(lit) else (lit in state)


def _literal(fluent: Symbol, state: frozenset[Symbol]) -> Symbol:
    return fluent if fluent in state else clingo.Function("neg", [fluent])


def _uniq(items: Iterable) -> list:
    return list(dict.fromkeys(items))


class _Problem:
    """The facts of SPEC §2 that the simulation needs, read from the grounded facts."""

    def __init__(self, facts: str) -> None:
        read = facts_of(facts)  # hapx.solver.solve: ground once, shared with the controller
        self.fluents: set[Symbol] = set()
        self.actions: set[Symbol] = set()
        self.exogenous: set[Symbol] = set()
        self.requestable: set[Symbol] = set()  # exogenous actions a plan may request
        self.eps: dict[Symbol, list[Symbol]] = {}
        self.cond: dict[Symbol, list[Symbol]] = {}
        self.eff: dict[Symbol, list[Symbol]] = {}
        self.pre: dict[Symbol, list[Symbol]] = {}
        self.kp: dict[Symbol, list[Symbol]] = {}
        self.init: list[Symbol] = []
        self.duration: dict[Symbol, int] = {}  # action -> nominal seconds (the Max)
        self.oneof: dict[Symbol, list[Symbol]] = {}
        self.orclause: dict[Symbol, list[Symbol]] = {}
        monitors: dict[Symbol, list[Symbol]] = {}  # monitors(M,F): M -> [F]
        pairs = {
            "monitors": monitors,
            "hasEP": self.eps,
            "hasCond": self.cond,
            "hasEff": self.eff,
            "hasPre": self.pre,
            "hasKP": self.kp,
            "oneof": self.oneof,
            "orClause": self.orclause,
        }
        singles = {"fl": self.fluents, "a": self.actions, "ea": self.exogenous,
                   "requestable": self.requestable}
        # by signature (a name's atoms sorted), not atom by atom: each name and
        # arity of a symbol is a call into clingo
        for (name, arity), syms in read.by_signature.items():
            if arity == 1 and name in singles:
                singles[name].update(sym.arguments[0] for sym in syms)
            elif arity == 1 and name == "init":
                self.init.extend(sorted(sym.arguments[0] for sym in syms))
            elif arity == 3 and name == "duration":
                for sym in sorted(syms):
                    action, _, seconds = sym.arguments
                    if seconds.type == clingo.SymbolType.Number:
                        self.duration[action] = seconds.number
            elif arity == 2 and name in pairs:
                for sym in sorted(syms):
                    first, second = sym.arguments
                    pairs[name].setdefault(first, []).append(second)
        self.exogenous &= self.actions
        # the monitored fluents: monitors(M,F), F is reported while M holds
        self.monitorable: list[tuple[Symbol, Symbol]] = sorted(
            (f, m) for m, watched in monitors.items() for f in watched
            if m in self.fluents and f in self.fluents)


@dataclass
class _Fact:
    symbol: Symbol
    line: int
    column: int

    @property
    def position(self) -> tuple[int, int]:
        return self.line, self.column


def _term(node: cast.AST) -> Symbol | None:
    """The symbol of a ground, operator-free term, else None."""
    t = node.ast_type
    if t == cast.ASTType.SymbolicTerm:
        return node.symbol
    if t == cast.ASTType.Function and not node.external:
        args = [_term(a) for a in node.arguments]
        ground = [a for a in args if a is not None]
        if len(ground) < len(args):
            return None
        return clingo.Function(node.name, ground)
    if (
        t == cast.ASTType.UnaryOperation
        and node.operator_type == cast.UnaryOperator.Minus
        and node.argument.ast_type == cast.ASTType.SymbolicTerm
        and node.argument.symbol.type == clingo.SymbolType.Number
    ):
        return clingo.Number(-node.argument.symbol.number)
    return None


def _parse_world(text: str, file: str) -> list[_Fact]:
    """The facts of a world file with their positions; InputError for anything else."""
    stmts = parse_statements(text, file)
    facts: list[_Fact] = []
    for st in stmts:
        loc = st.location.begin
        line, col = loc.line, loc.column
        if st.ast_type == cast.ASTType.Comment:
            continue
        if st.ast_type == cast.ASTType.Program and st.name == "base" and not st.parameters:
            continue
        expected = "expected a fact true(F), happens(A,T), took(A,T,S) or refuses(A)"
        if st.ast_type != cast.ASTType.Rule or len(st.body) != 0:
            raise InputError(file, line, col, f"{expected}, got '{st}'")
        head = st.head
        if (
            head.ast_type != cast.ASTType.Literal
            or head.sign != cast.Sign.NoSign
            or head.atom.ast_type != cast.ASTType.SymbolicAtom
        ):
            raise InputError(file, line, col, f"{expected}, got '{st}'")
        sym = _term(head.atom.symbol)
        if sym is None or sym.type != clingo.SymbolType.Function:
            raise InputError(file, line, col, f"{expected} with ground terms, got '{st}'")
        facts.append(_Fact(sym, line, col))
    return facts


# ---------------------------------------------------------------------------


class SimulatedWorld:
    """A deterministic world simulated from the problem's facts and a world file.

    How long an executed action really takes (``Outcome.took``, seconds): ``took(A,T,S)``
    of the world file; otherwise ``durations`` (keyed by the printed action), if given;
    otherwise the problem's ``:duration`` (the longest, MAX, of an interval); otherwise
    1 second when the problem has no durations at all and 0 when it has some (an action
    without ``:duration`` takes no time, as in encodings/time.lp).
    Failed actions (preconditions false in the true state) have no effect and sense nothing.
    Exogenous actions of the world file take effect like executed actions (their
    conditional effects evaluated at their step; preconditions, if any, must hold).
    ``act_seconds``: real seconds that ``execute`` takes for a step at which the agent
    acts (a sleep; idle steps take none), so that the controller plans while it acts
    (hapx.control.acting; ``online --act-seconds S``).  It does not change ``took``.
    """

    def __init__(
        self,
        facts: str,
        world: str,
        world_file: str = "<world>",
        *,
        durations: Mapping[str, int] | None = None,
        initial: Sequence[HiddenLiteral] | None = None,
        act_seconds: float = 0.0,
    ) -> None:
        if not 0 <= act_seconds < float("inf"):
            raise ValueError(f"act_seconds {act_seconds}: expected seconds >= 0")
        self.act_seconds = act_seconds
        self.world_file = world_file
        self._p = _Problem(facts)
        self._durations = dict(durations or {})
        self._happens: dict[int, list[Symbol]] = {}
        self._took: dict[tuple[Symbol, int], int] = {}
        self._refuses: set[Symbol] = set()  # requests the world never carries out
        true: dict[Symbol, _Fact] = {}
        p = self._p
        for fact in _parse_world(world, world_file):
            sym, args = fact.symbol, fact.symbol.arguments

            def err(msg: str, fact: _Fact = fact) -> InputError:
                return InputError(world_file, fact.line, fact.column, msg)

            if sym.name == "true" and len(args) == 1:
                if args[0] not in p.fluents:
                    raise err(f"unknown fluent '{args[0]}' in '{sym}'")
                true.setdefault(args[0], fact)
            elif sym.name == "happens" and len(args) == 2:
                act, t = args
                if act not in p.actions:
                    raise err(f"unknown action '{act}' in '{sym}'")
                if act not in p.exogenous:
                    raise err(f"'{act}' is not an exogenous action (in '{sym}')")
                if t.type != clingo.SymbolType.Number or t.number < 0:
                    raise err(f"step must be a non-negative integer in '{sym}'")
                lst = self._happens.setdefault(t.number, [])
                if act not in lst:
                    lst.append(act)
            elif sym.name == "refuses" and len(args) == 1:
                if args[0] not in p.requestable:
                    raise err(f"'{args[0]}' is not a requestable action (in '{sym}')")
                self._refuses.add(args[0])
            elif sym.name == "took" and len(args) == 3:
                act, t, s = args
                if act not in p.actions:
                    raise err(f"unknown action '{act}' in '{sym}'")
                if t.type != clingo.SymbolType.Number or t.number < 0:
                    raise err(f"step must be a non-negative integer in '{sym}'")
                if s.type != clingo.SymbolType.Number or s.number < 0:
                    raise err(f"seconds must be a non-negative integer in '{sym}'")
                self._took[(act, t.number)] = s.number
            else:
                raise err(
                    f"unknown predicate {sym.name}/{len(args)}: "
                    "expected true/1, happens/2, took/3 or refuses/1"
                )
        mentioned = true  # where each fluent's value at step 0 comes from
        if initial is not None:  # a CLG hidden state: the fluents known true in init, plus
            if true:           # the hidden literals' (which the world file must not repeat)
                raise InputError(world_file, *next(iter(true.values())).position,
                                 "true/1 facts and a hidden state: give one of them")
            true, mentioned = self._hidden(initial)
        state0 = frozenset(true)
        self._check_initial(state0, mentioned)
        self._states: list[frozenset[Symbol]] = [state0]

    @classmethod
    def from_file(
        cls,
        facts: str,
        path: str | Path,
        *,
        durations: Mapping[str, int] | None = None,
        act_seconds: float = 0.0,
    ) -> SimulatedWorld:
        """Read the world file at ``path``."""
        try:
            text = Path(path).read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise InputError(str(path), 1, 1, f"cannot read world file: {exc}") from None
        return cls(facts, text, str(path), durations=durations, act_seconds=act_seconds)

    @property
    def takes_time(self) -> bool:
        """Its steps take real time (``act_seconds``): the controller plans meanwhile."""
        return self.act_seconds > 0

    # -- initial state ----------------------------------------------------

    def _hidden(
        self, initial: Sequence[HiddenLiteral]
    ) -> tuple[dict[Symbol, _Fact], dict[Symbol, _Fact]]:
        """The state at step 0 of a CLG hidden state (SPEC §5): the fluents known true in
        the problem's init plus the hidden positive literals, less the negative ones;
        and where each hidden literal is.  Hidden fluents that no action, sensor or goal
        mentions (not in fl/1) cannot matter and are left out."""
        here = _Fact(clingo.Function("init"), 1, 1)
        true = {lit: here for lit in self._p.init if not _is_neg(lit)}
        mentioned: dict[Symbol, _Fact] = {}
        for hidden in initial:
            fluent = clingo.parse_term(hidden.fluent)
            if fluent not in self._p.fluents:
                continue
            fact = _Fact(fluent, hidden.line, hidden.column)
            mentioned[fluent] = fact
            if hidden.positive:
                true[fluent] = fact
            else:
                true.pop(fluent, None)
        return true, mentioned

    def _check_initial(self, state: frozenset[Symbol], mentioned: dict[Symbol, _Fact]) -> None:
        def fail(what: str, lits: list[Symbol], culprit: bool = False) -> None:
            # point at the fact (true(F), a hidden literal) that makes a literal false,
            # or (culprit: too many true) the last that makes one true
            pos = (1, 1)
            for lit in reversed(lits) if culprit else lits:
                f = _fluent(lit)
                if f in mentioned and _holds(lit, state) == culprit:
                    pos = mentioned[f].position
                    break
            raise InputError(
                self.world_file,
                pos[0],
                pos[1],
                f"world contradicts the problem's initial knowledge: {what}",
            )

        p = self._p
        for lit in p.init:
            if not _holds(lit, state):
                fail(f"init({lit}) is false in the world", [lit])
        for g, lits in sorted(p.oneof.items()):
            n = sum(_holds(lit, state) for lit in lits)
            if n != 1:
                shown = ", ".join(str(x) for x in lits)
                fail(f"oneof group {g} ({shown}) has {n} true literals, not exactly 1", lits,
                     culprit=n > 1)
        for g, lits in sorted(p.orclause.items()):
            if not any(_holds(lit, state) for lit in lits):
                shown = ", ".join(str(x) for x in lits)
                fail(f"or group {g} ({shown}) has no true literal", lits)

    # -- stepping ---------------------------------------------------------

    @property
    def current_step(self) -> int:
        """The step the world is at: the next ``execute`` must be for this step."""
        return len(self._states) - 1

    def _state_at(self, step: int) -> frozenset[Symbol]:
        if not isinstance(step, int) or step < 0 or step > self.current_step:
            raise WorldError(
                f"step {step} is not reached yet (the world is at step {self.current_step})"
            )
        return self._states[step]

    def state(self, step: int) -> frozenset[str]:
        """The fluents true at ``step`` (any step up to the current one)."""
        return frozenset(str(f) for f in self._state_at(step))

    def holds(self, literal: str, step: int) -> bool:
        """Whether ``literal`` (``F`` or ``neg(F)``) holds in the true state at ``step``."""
        return _holds(clingo.parse_term(literal), self._state_at(step))

    def exogenous(self, step: int) -> list[str]:
        """The exogenous actions that the world file lets happen at ``step``."""
        return [str(a) for a in self._happens.get(step, [])]

    def monitor(self, step: int) -> list[str]:
        """Literals (sorted) of every fluent F monitored at ``step`` (monitors(M,F): M
        holds)."""
        state = self._state_at(step)
        return sorted(str(_literal(f, state)) for f, m in self._p.monitorable if m in state)

    def execute(self, step: int, actions: list[str]) -> Outcome:
        """Execute ``actions`` at ``step`` (= the current step) and advance to ``step + 1``."""
        if step != self.current_step:
            raise WorldError(
                f"execute({step}) out of order: the world is at step {self.current_step}"
            )
        p = self._p
        state = self._states[step]
        acts: list[Symbol] = []
        for text in actions:
            try:
                act = clingo.parse_term(text)
            except RuntimeError as exc:
                raise WorldError(f"cannot parse action '{text}': {exc}") from None
            if act not in p.actions:
                raise WorldError(f"unknown action '{text}' at step {step}")
            if act in p.exogenous and act not in p.requestable:
                raise WorldError(f"'{text}' is exogenous: the agent cannot execute it")
            acts.append(act)
        acts = _uniq(acts)
        if acts and self.act_seconds > 0:
            time.sleep(self.act_seconds)  # the robot acts; the controller thinks meanwhile

        out = Outcome()
        effective: list[Symbol] = []
        for act in acts:
            name = str(act)
            if (act, step) in self._took:
                out.took[name] = self._took[(act, step)]
            else:
                default = p.duration.get(act, 0 if p.duration else 1)
                out.took[name] = int(self._durations.get(name, default))
            if act in self._refuses:  # a request nobody carries out
                out.failed.append(name)
            elif all(_holds(lit, state) for lit in p.pre.get(act, [])):
                effective.append(act)
            else:
                out.failed.append(name)
        out.sensed = _uniq(str(_literal(f, state)) for act in effective for f in p.kp.get(act, []))
        for act in self._happens.get(step, []):
            if all(_holds(lit, state) for lit in p.pre.get(act, [])):
                effective.append(act)

        # The agent's effects first, then the exogenous ones: where someone else undoes
        # what the agent just did at the same step (Mary closes the door as it opens),
        # the exogenous action wins, as it would in the world.
        exo = set(self._happens.get(step, [])) | {a for a in effective if a in p.requestable}
        pos: dict[Symbol, Symbol] = {}  # fluent -> action making it true
        neg: dict[Symbol, Symbol] = {}  # fluent -> action making it false
        for group in ([a for a in effective if a not in exo], [a for a in effective if a in exo]):
            gpos: dict[Symbol, Symbol] = {}
            gneg: dict[Symbol, Symbol] = {}
            for act in group:
                for ep in p.eps.get(act, []):
                    if not all(_holds(lit, state) for lit in p.cond.get(ep, [])):
                        continue
                    for eff in p.eff.get(ep, []):
                        (gneg if _is_neg(eff) else gpos).setdefault(_fluent(eff), act)
            clash = sorted(set(gpos) & set(gneg))
            if clash:
                f = clash[0]
                raise WorldError(
                    f"complementary effects at step {step}: {gpos[f]} makes {f} true "
                    f"and {gneg[f]} makes it false"
                )
            for f, act in gpos.items():
                neg.pop(f, None)
                pos[f] = act
            for f, act in gneg.items():
                pos.pop(f, None)
                neg[f] = act
        self._states.append(frozenset((state - set(neg)) | set(pos)))
        return out


def is_pddl_world(path: str | Path) -> bool:
    """A CLG world (a problem with ``:hidden``, a file of ``(:hidden ...)`` clauses): a
    ``.pddl`` file, or one whose first character beyond blanks and ``;`` comments is
    ``(`` (an ASP world file starts with a fact or a ``%`` comment)."""
    if str(path).lower().endswith(".pddl"):
        return True
    try:
        text = Path(path).read_bytes().decode("utf-8", "replace")
    except OSError:
        return False
    for line in text.splitlines():
        line = line.strip()
        if line and not line.startswith(";"):
            return line.startswith("(")
    return False


def load_world(
    facts: str,
    path: str | Path,
    *,
    domain: str | Path | None = None,
    problem: str | Path | None = None,
    state: int | None = None,
    durations: Mapping[str, int] | None = None,
    act_seconds: float = 0.0,
) -> SimulatedWorld:
    """The simulated world of a world file (SPEC §3) or of a CLG file's ``state``-th
    hidden state (SPEC §5; 1-based, default 1), whose literals are read against
    ``domain`` and ``problem`` (the files ``facts`` were translated from)."""
    if is_pddl_world(path):
        if domain is None or problem is None:
            raise ValueError("a CLG world needs the domain and problem files")
        literals = hidden_state(domain, problem, path, 1 if state is None else state)
        return SimulatedWorld(facts, "", str(path), durations=durations, initial=literals,
                              act_seconds=act_seconds)
    if state is not None:
        raise InputError(str(path), 1, 1, f"--state {state}: only a CLG world (a .pddl "
                         "file of hidden states) has numbered states")
    return SimulatedWorld.from_file(facts, path, durations=durations, act_seconds=act_seconds)
