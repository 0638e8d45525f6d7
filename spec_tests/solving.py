"""Assemble a spec case's program and enumerate its answer sets with clingo.

The program is the case's encodings, the translation of its PDDL domain and problem
(if it names them), its inline facts and its narrative; it is ground and solved once
with every answer set enumerated (``0``).  Answer sets keep their shown atoms (the
encodings' output contract), or all their atoms where a case says ``compare = "all"``
(internal predicates).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import clingo
from clingo.symbol import Symbol

from hapx.solver.solve import Solver
from spec_tests.casefile import Case

#: The repository root: encoding, domain and problem paths are relative to it.
ROOT = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class AnswerSet:
    """What the checks need of a ``clingo.Model``, kept after solving ends.

    It answers ``contains``, ``symbols`` and ``optimality_proven`` like a
    model, so clintest's assertions run on it unchanged; ``contains`` looks
    at every atom, shown or not.
    """

    number: int
    atoms: frozenset[Symbol]
    shown: tuple[Symbol, ...]
    cost: tuple[int, ...]
    optimality_proven: bool

    def contains(self, symbol: Symbol) -> bool:
        return symbol in self.atoms

    def symbols(self, atoms: bool = False, shown: bool = False, **_: bool) -> list[Symbol]:
        chosen: set[Symbol] = set()
        if atoms:
            chosen |= self.atoms
        if shown:
            chosen |= set(self.shown)
        return sorted(chosen)

    def title(self) -> str:
        extra = []
        if self.cost:
            extra.append("cost " + " ".join(map(str, self.cost)))
        if self.optimality_proven:
            extra.append("optimal")
        return f"answer set {self.number}" + (f" ({', '.join(extra)})" if extra else "")


@dataclass
class Solution:
    """All answer sets of a case's program, with what clingo said on the way."""

    answer_sets: list[AnswerSet]
    messages: list[str]
    signatures: set[tuple[str, int]]
    result: clingo.SolveResult | None = None


class CaseRunError(AssertionError):
    """The case's program could not be assembled, ground or solved."""


@functools.cache
def _translate(domain: Path, problem: Path, closed_init: bool | None) -> str:
    try:
        from translator import InputError, translate_files
    except ImportError as exc:
        raise CaseRunError(
            f"the case names a domain, but the translator package cannot be imported: {exc}"
        ) from None
    try:
        return translate_files(domain, problem, closed_init=closed_init).program
    except InputError as exc:
        raise CaseRunError(f"translating {domain} {problem} failed:\n  {exc}") from None


def program_text(case: Case, root: Path = ROOT) -> str:
    """Translated facts (if the case names a domain), then facts, then narrative."""
    parts = []
    if case.domain is not None and case.problem is not None:
        domain, problem = root / case.domain, root / case.problem
        for file in (domain, problem):
            if not file.is_file():
                raise CaseRunError(f"{case.id}: no such file: {file}")
        parts.append(f"% translated from {case.domain} {case.problem}\n")
        parts.append(_translate(domain, problem, case.closed_init))
    if case.facts.strip():
        parts.append("% facts\n" + case.facts.strip() + "\n")
    if case.narrative.strip():
        parts.append("% narrative\n" + case.narrative.strip() + "\n")
    return "".join(parts)


def solve(case: Case, root: Path = ROOT) -> Solution:
    """Ground and solve the case's program, enumerating every answer set."""
    messages: list[str] = []

    def logger(_code: clingo.MessageCode, message: str) -> None:
        messages.append(message.rstrip())

    def failed(stage: str, exc: Exception) -> CaseRunError:
        said = "\n".join("  " + line for m in messages for line in m.splitlines())
        return CaseRunError(f"{case.id}: {stage} failed: {exc}" + (f"\n{said}" if said else ""))

    files = [root / e for e in case.encodings]
    for file in files:
        if not file.is_file():
            raise CaseRunError(f"{case.id}: no such encoding: {file}")
    text = program_text(case, root)
    try:
        solver = Solver(given_options=case.clingo_arguments(), theory=case.theory == "dl",
                        logger=logger, message_limit=50, defaults=False)
    except RuntimeError as exc:
        raise failed(f"clingo options {case.clingo_arguments()}", exc) from None
    try:
        solver.load(files)
        solver.add(text)
    except RuntimeError as exc:
        raise failed("parsing", exc) from None
    try:
        solver.ground([("base", []), *case.parts])
    except RuntimeError as exc:
        raise failed("grounding", exc) from None
    theory = solver.theory

    answer_sets: list[AnswerSet] = []

    def on_model(model: clingo.Model) -> None:
        values: list[Symbol] = []
        if theory is not None:  # the difference-logic assignment, as atoms dl(X,V)
            values = [
                clingo.Function("dl", [key, clingo.Number(value)])
                for key, value in theory.assignment(model.thread_id)
            ]
        answer_sets.append(
            AnswerSet(
                number=len(answer_sets) + 1,
                atoms=frozenset([*model.symbols(atoms=case.compare == "all",
                                                shown=case.compare == "shown"), *values]),
                shown=tuple(model.symbols(shown=True)),
                cost=tuple(model.cost),
                optimality_proven=model.optimality_proven,
            )
        )

    signatures = {(name, arity) for name, arity, _ in solver.ctl.symbolic_atoms.signatures}
    if theory is not None:
        signatures.add(("dl", 2))  # the assignment, added to each answer set
    result = solver.solve(on_model=on_model, read=None).result
    assert isinstance(result, clingo.SolveResult)
    return Solution(answer_sets, messages, signatures, result)
