"""Translator: a PDDL-like domain and problem -> the ASP facts of SPEC §2.

    from translator import translate_files, translate_text, InputError
    t = translate_files("domain.pddl", "problem.pddl")
    t.facts    # sorted, e.g. ["a(doopen(d1)).", ..., "fl(open(d1)).", ...]
    t.program  # the facts, one a line
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from .errors import InputError
from .ground import Grounder, atom_term, ground
from .pddl import Lit, Reader
from .sexpr import Node, SList, Symbol, parse, read_source

__all__ = ["HiddenLiteral", "InputError", "Translation", "hidden_count", "hidden_state",
           "hidden_states", "translate_files", "translate_goals", "translate_text"]


@dataclass(frozen=True)
class Translation:
    facts: list[str]
    warnings: tuple[str, ...] = ()  # "FILE:LINE:COL: warning: ..." (the run goes on)

    @property
    def program(self) -> str:
        return "\n".join(self.facts) + "\n"


def translate_text(domain_text: str, problem_text: str,
                   domain_name: str = "domain.pddl", problem_name: str = "problem.pddl",
                   closed_init: bool | None = None) -> Translation:
    """Translate domain and problem texts; ``closed_init=None``: closed iff contingent PDDL
    (translator.ground.contingent)."""
    reader = Reader()
    reader.read_domain(parse(domain_text, domain_name), domain_name)
    reader.read_problem(parse(problem_text, problem_name), problem_name)
    return Translation(ground(reader.task, closed_init), tuple(reader.warnings))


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
    from .ground import lit_term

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


@dataclass(frozen=True)
class HiddenLiteral:
    """A literal of a CLG hidden state: a fluent (ASP term), its value, where it is."""

    fluent: str
    positive: bool
    line: int
    column: int


def hidden_state(domain_path: str | Path, problem_path: str | Path,
                 hidden_path: str | Path, state: int = 1) -> list[HiddenLiteral]:
    """The ``state``-th (1-based) ``(:hidden LITERAL...)`` clause of a CLG file (SPEC §5):
    a problem with ``:hidden`` sections, or a file of ``(:hidden ...)`` clauses.

    Literals are read against the domain and problem (declared predicates, arities,
    objects and types); only fluents are returned.  A static literal must agree with
    ``:init`` (the world cannot differ from what the problem fixes)."""
    return hidden_states(domain_path, problem_path, hidden_path, [state])[0]


def hidden_count(hidden_path: str | Path) -> int:
    """How many ``(:hidden ...)`` clauses a CLG file has (0: none)."""
    name = str(hidden_path)
    return len(_hidden_clauses(parse(read_source(hidden_path), name), name))


def hidden_states(domain_path: str | Path, problem_path: str | Path,
                  hidden_path: str | Path, states: Sequence[int]) -> list[list[HiddenLiteral]]:
    """The hidden states numbered ``states`` (1-based) of a CLG file, as ``hidden_state``
    reads one, the domain, problem and file read once for all of them (a sweep, SPEC §6)."""
    reader = Reader()
    reader.read_domain(parse(read_source(domain_path), str(domain_path)), str(domain_path))
    reader.read_problem(parse(read_source(problem_path), str(problem_path)), str(problem_path))
    name = str(hidden_path)
    clauses = _hidden_clauses(parse(read_source(hidden_path), name), name)
    if not clauses:
        raise InputError(name, 1, 1, "no hidden state: expected a problem with a "
                         "(:hidden LITERAL...) section or a file of (:hidden ...) clauses")
    for state in states:
        if not 1 <= state <= len(clauses):
            raise InputError(name, 1, 1, f"--state {state}: the file has {len(clauses)} "
                             "hidden state(s), numbered from 1")
    reader.file = name
    grounder = Grounder(reader.task)
    return [_hidden_literals(reader, grounder, clauses[state - 1], name) for state in states]


def _hidden_literals(reader: Reader, grounder: Grounder, clause: SList,
                     name: str) -> list[HiddenLiteral]:
    """The fluent literals of one ``(:hidden ...)`` clause, checked against the problem."""
    checked = len(reader._arg_types)
    literals: list[tuple[Node, Lit]] = []
    for item in _flatten_and(clause.items[1:]):
        literals.append((item, reader._literal(item, None)))
    task = reader.task
    for obj, typ, pos in reader._arg_types[checked:]:
        if not task.is_subtype(task.objects[obj], typ):
            raise InputError.at(pos, f"{obj} is of type {task.objects[obj]}, "
                                f"but a {typ} is expected here")
    out: list[HiddenLiteral] = []
    for node, lit in literals:
        if grounder.is_fluent(lit):
            out.append(HiddenLiteral(atom_term(lit.atom), lit.positive, node.line, node.column))
        elif not grounder.holds(lit):
            raise InputError(name, node.line, node.column,
                             f"{'' if lit.positive else 'not '}{atom_term(lit.atom)} is "
                             "static (no action changes it) and :init says otherwise")
    return out


def _hidden_clauses(nodes: list[Node], file: str) -> list[SList]:
    """The (:hidden ...) clauses at the top level or among a (define ...)'s sections."""
    clauses: list[SList] = []
    for node in nodes:
        head = node.head() if isinstance(node, SList) else None
        if isinstance(node, SList) and head == ":hidden":
            clauses.append(node)
        elif isinstance(node, SList) and head == "define":
            clauses += [s for s in node.items[2:]
                        if isinstance(s, SList) and s.head() == ":hidden"]
        else:
            raise InputError(file, node.line, node.column,
                             "expected (:hidden LITERAL...) or (define (problem ...) ...)")
    return clauses


def _flatten_and(items: tuple[Node, ...]) -> list[Node]:
    out: list[Node] = []
    for item in items:
        if isinstance(item, SList) and item.head() == "and":
            out += _flatten_and(item.items[1:])
        else:
            out.append(item)
    return out
