"""Translator: a PDDL-like domain and problem -> the ASP facts of SPEC §2.

    from translator import translate_files, translate_text, InputError
    t = translate_files("domain.pddl", "problem.pddl")
    t.facts    # sorted, e.g. ["a(doopen(d1)).", ..., "fl(open(d1)).", ...]
    t.program  # the facts, one a line
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from .errors import InputError
from .ground import ground
from .pddl import Reader
from .sexpr import parse, read_source

__all__ = ["InputError", "Translation", "translate_files", "translate_text"]


@dataclass(frozen=True)
class Translation:
    facts: list[str]

    @property
    def program(self) -> str:
        return "\n".join(self.facts) + "\n"


def translate_text(domain_text: str, problem_text: str,
                   domain_name: str = "domain.pddl", problem_name: str = "problem.pddl",
                   closed_init: bool | None = None) -> Translation:
    """Translate domain and problem texts; ``closed_init=None``: closed iff :contingent."""
    reader = Reader()
    reader.read_domain(parse(domain_text, domain_name), domain_name)
    reader.read_problem(parse(problem_text, problem_name), problem_name)
    return Translation(ground(reader.task, closed_init))


def translate_files(domain_path: str | Path, problem_path: str | Path,
                    closed_init: bool | None = None) -> Translation:
    """Translate a domain file and a problem file."""
    domain_text = read_source(domain_path)
    problem_text = read_source(problem_path)
    return translate_text(domain_text, problem_text, str(domain_path), str(problem_path),
                          closed_init)
