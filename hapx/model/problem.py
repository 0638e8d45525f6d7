"""A problem's facts (SPEC §2) as one typed model, read once from their ground atoms.

``problem_of(facts)`` grounds the facts once per process (``hapx.solver.solve.
facts_of``) and indexes what the controllers, the planners and the bounds ask of a
problem: its actions and which of them the agent sends, what each senses and
changes, the groups of the initial state, the goals, the abnormalities, the
monitored fluents, deadlines and durations.  Literals and terms are printed (``str``
of the clingo symbols), as the encodings' shown atoms are read.
"""

from __future__ import annotations

import functools
from collections import defaultdict
from collections.abc import Iterable
from dataclasses import dataclass

import clingo
from clingo import ast

from hapx.solver.solve import Facts, facts_of


@dataclass(frozen=True)
class EffectProposition:
    """One effect proposition (hasEP/2, hasCond/2, hasEff/2): ``action`` makes
    ``effect`` hold when every one of ``conditions`` holds."""

    name: str
    action: str
    conditions: tuple[str, ...]
    effect: str | None  # None: an EP without hasEff (malformed; errors.lp says so)


class Problem:
    """The indexed facts of one problem (see the module text)."""

    def __init__(self, text: str) -> None:
        self.text = text
        self.facts: Facts = facts_of(text)
        read = self.facts

        def singles(name: str) -> frozenset[str]:
            return frozenset(read.strings(name))

        def pairs(name: str) -> list[tuple[str, str]]:
            return [(str(x), str(y)) for x, y in read.args(name, 2)]

        self.fluents = singles("fl")
        self.all_actions = singles("a")
        self.all_exogenous = singles("ea")  # ea/1, the requestable ones among them
        self.requestable = singles("requestable")
        #: the exogenous actions the agent does not send: all but the requestable ones
        self.exogenous = self.all_exogenous - self.requestable
        #: the agent's own actions and the requests it may send
        self.actions = self.all_actions - self.exogenous
        self.init = tuple(read.strings("init"))
        self.goals = tuple(read.strings("goal"))
        self.strong_goals = tuple(read.strings("sGoal"))
        self.maintenance = tuple(read.strings("mGoal"))
        self.abnormal = singles("abnormal")
        #: monitors/2: the monitoring pseudo-fluent -> the fluent the world then reports
        self.monitors = dict(pairs("monitors"))
        self.preconditions: dict[str, tuple[str, ...]] = _grouped(pairs("hasPre"))
        #: action -> the fluents it senses (hasKP/2)
        self.sensors: dict[str, tuple[str, ...]] = _grouped(pairs("hasKP"))
        conditions = _grouped(pairs("hasCond"))
        effect = dict(pairs("hasEff"))
        self.effect_propositions: dict[str, tuple[EffectProposition, ...]] = {
            action: tuple(EffectProposition(ep, action, conditions.get(ep, ()), effect.get(ep))
                          for ep in eps)
            for action, eps in _grouped(pairs("hasEP")).items()
        }
        self.oneof: dict[str, tuple[str, ...]] = _grouped(pairs("oneof"))
        self.or_clauses: dict[str, tuple[str, ...]] = _grouped(pairs("orClause"))
        #: deadline(L,S): (literal, seconds), as the facts give them (symbols: the
        #: controllers look the literal up in models)
        self.deadlines: tuple[tuple[clingo.Symbol, int], ...] = tuple(
            (lit, s.number) for lit, s in read.args("deadline", 2))
        self.has_durations = bool(read.atoms("duration", 3))

    @property
    def goal_literals(self) -> list[str]:
        """The literals of the weak and strong goals (goal/1, sGoal/1), sorted."""
        return sorted({*self.goals, *self.strong_goals})

    @property
    def timed(self) -> bool:
        """Whether the problem has durations or deadlines (encodings/time.lp)."""
        return bool(self.deadlines or self.has_durations)

    @property
    def conditional(self) -> bool:
        """Whether some effect proposition has a condition (rules T6b, T6c postdict)."""
        return bool(self.facts.atoms("hasCond", 2))


def _grouped(pairs: list[tuple[str, str]]) -> dict[str, tuple[str, ...]]:
    out: dict[str, list[str]] = defaultdict(list)
    for key, value in pairs:
        out[key].append(value)
    return {key: tuple(values) for key, values in out.items()}


@functools.lru_cache(maxsize=16)
def problem_of(text: str) -> Problem:
    """The problem of ``text``, indexed once per process."""
    return Problem(text)


def facts_without(text: str, signatures: Iterable[tuple[str, int]]) -> str:
    """``text`` without its facts of ``signatures``.  Plain facts (Facts.plain: the
    translator's) are written anew from their ground atoms; a program that leaves atoms
    open goes through clingo's parser, and every statement but those facts is kept."""
    read = facts_of(text)
    if read.plain:
        return read.text(without=signatures)
    return statements_without(text, signatures)


def statements_without(text: str, signatures: Iterable[tuple[str, int]]) -> str:
    """``text`` read by clingo's parser, without the facts of ``signatures``: every other
    statement as the parser prints it."""
    drop = set(signatures)
    kept: list[str] = []

    def on_statement(stm: ast.AST) -> None:
        if stm.ast_type == ast.ASTType.Program:
            return
        head = getattr(stm, "head", None)
        sym = getattr(getattr(head, "atom", None), "symbol", None)
        if (sym is not None and sym.ast_type == ast.ASTType.Function
                and (sym.name, len(sym.arguments)) in drop and not getattr(stm, "body", ())):
            return
        kept.append(str(stm))

    ast.parse_string(text, on_statement)
    return "\n".join(kept) + "\n"
