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
from .sexpr import Node, SList, Symbol, parse, read_source

__all__ = ["InputError", "Translation", "translate_files", "translate_goals", "translate_text"]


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


def translate_goals(domain_path: str | Path, problem_path: str | Path,
                    goals_path: str | Path, closed_init: bool | None = None) -> list[str]:
    """The goals of a goals file (SPEC §5), each as goal/1 or sGoal/1 facts.

    One goal per line, written like the body of ``(:goal ...)``: ``weak (at kitchen)``,
    ``(and (at bathroom) (open d4))``; blank lines and ``;`` comments are skipped.
    A goal literal must be a fluent of the problem (one its facts know as fl/1)."""
    from .ground import Grounder, lit_term

    reader = Reader()
    reader.read_domain(parse(read_source(domain_path), str(domain_path)), str(domain_path))
    reader.read_problem(parse(read_source(problem_path), str(problem_path)), str(problem_path))
    fluents = {f[3:-2] for f in ground(reader.task, closed_init) if f.startswith("fl(")}
    name = str(goals_path)
    reader.file = name  # positions in messages are the goals file's
    out: list[str] = []
    for number, line in enumerate(read_source(goals_path).splitlines(), start=1):
        body = line.split(";", 1)[0].strip()
        if not body:
            continue
        # the line where it is in the file (positions stay true), read as (:goal LINE)
        items = tuple(parse("\n" * (number - 1) + line, name))
        head = Symbol(":goal", number, 1)
        reader.task.goals = []
        reader._goal(SList((head, *items), number, 1, 1 + max(_depth(i) for i in items)))
        grounder = Grounder(reader.task)
        facts = []
        for goal in reader.task.goals:
            term = lit_term(goal.lit)
            atom = term[4:-1] if term.startswith("neg(") else term
            if atom in fluents:
                facts.append(f"{goal.kind}({term}).")
            elif not grounder.is_fluent(goal.lit) and grounder.holds(goal.lit):
                continue  # static and true: nothing to do
            else:
                raise InputError.at(goal.pos, f"goal {term} is not a fluent of the problem "
                                    "(no action changes or senses it)")
        if not facts:
            raise InputError(name, number, 1, "the goal holds already (only static literals)")
        out.append("\n".join(facts) + "\n")
    return out


def _depth(node: Node) -> int:
    return node.depth if isinstance(node, SList) else 0
