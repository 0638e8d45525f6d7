"""Errors in a fact set as messages (SPEC §6): encodings/errors.lp derives an atom
``error((TEXT,ARGS...))`` for every malformed fact and every constant out of range;
``check_facts`` raises them as one ``translator.InputError``, which the ``hapx``
command prints and exits with status 2.

    from hapx.model.errors import fact_errors
    fact_errors("fl(a). init(a). init(neg(a)).")
    # ['<facts>:1:7: error: complementary initial literals: init(a), init(neg(a))']
"""

from __future__ import annotations

from collections.abc import Mapping

import clingo

from hapx.solver.encodings import program
from hapx.solver.solve import Solver
from translator import InputError


class FactError(InputError):
    """Every error of a fact set, one message a line."""

    def __init__(self, messages: list[str]) -> None:
        super().__init__("<facts>", 1, 1, messages[0])
        self.messages = messages

    def __str__(self) -> str:
        return "\n".join(self.messages)


def error_atoms(facts: str, consts: Mapping[str, int | str] | None = None) -> list[clingo.Symbol]:
    """The error/1 atoms of ``facts`` with ``consts`` (encodings/errors.lp alone: every
    rule reads facts and constants, so the grounder decides them)."""
    solver = Solver(dict(consts or {}), ["--warn=none"], defaults=False)
    solver.load(program("errors"))
    solver.add(facts)
    solver.ground()
    return sorted(s for s in solver.solve().atoms if s.match("error", 1))


def _where(facts: str, term: clingo.Symbol, source: str) -> tuple[str, int, int]:
    """The file position of the fact ``term`` in ``facts``: its first occurrence."""
    text = f"{term}."
    for number, line in enumerate(facts.splitlines(), 1):
        column = line.replace(" ", "").find(text)
        if column >= 0 and (column == 0 or line.replace(" ", "")[column - 1] in ".%"):
            return source, number, line.find(str(term).split("(")[0]) + 1
    return source, 1, 1


def message(facts: str, atom: clingo.Symbol, source: str = "<facts>") -> str:
    """``FILE:LINE:COL: error: TEXT: ARGS`` for one error/1 atom (the first argument
    that is a fact of ``facts`` gives the position)."""
    parts = atom.arguments[0].arguments
    text = parts[0].string if parts and parts[0].type == clingo.SymbolType.String else str(atom)
    args = parts[1:]
    shown = ", ".join(str(a) for a in args)
    facts_named = [a for a in args if a.type == clingo.SymbolType.Function]
    if not facts_named:  # a constant: its value
        return f"hapx: error: {text}, not {shown}"
    file, line, column = _where(facts, facts_named[0], source)
    return f"{file}:{line}:{column}: error: {text}: {shown}"


def fact_errors(facts: str, consts: Mapping[str, int | str] | None = None,
                source: str = "<facts>") -> list[str]:
    """The messages of every error in ``facts`` with ``consts``; [] when there is none."""
    return [message(facts, atom, source) for atom in error_atoms(facts, consts)]


def check_facts(facts: str, consts: Mapping[str, int | str] | None = None,
                source: str = "<facts>") -> None:
    """Raise FactError when ``facts`` (with ``consts``) have errors."""
    messages = fact_errors(facts, consts, source)
    if messages:
        raise FactError(messages)
