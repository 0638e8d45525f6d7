"""Read the TOML spec cases and check them against clingo's answer sets.

A case names a logic program (encoding files, an optional PDDL domain and
problem run through the translator, inline facts, a narrative) and lists
expectations about its answer sets; ``README.md`` in this directory gives the
format.  The program is ground and solved once per case with every answer set
enumerated (``0``); each expectation becomes a clintest test
(``Assert(All(), Contains(...))`` and friends) fed with those answer sets.

Answer sets are compared on their shown atoms (the encodings' output contract), or
on all their atoms where a case says ``compare = "all"`` (internal predicates).
Expected atoms are parsed with ``clingo.parse_term``, so spacing does not matter.

Public functions:

* ``load_cases(path)``: the cases of one TOML file, or ``CaseError``;
* ``parse_file(path)``: the same, one entry per case, a broken case as its
  ``CaseError`` (so one bad case does not hide the good ones);
* ``check_case(case)``: solve and check; ``AssertionError`` with a readable
  report when an expectation fails.
"""

from __future__ import annotations

import functools
import tomllib
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import clingo
from clingo.symbol import Symbol, SymbolType
from clintest.assertion import And as AllOf
from clintest.assertion import Contains, Implies, Optimal
from clintest.assertion import Not as NotAssertion
from clintest.assertion import Or as AnyOf
from clintest.assertion import True_ as Always
from clintest.quantifier import All, Exact, GreaterEqual
from clintest.quantifier import Any as Some
from clintest.test import And as Both
from clintest.test import Assert, Test

from hapx.solver.solve import Solver

#: The repository root: encoding, domain and problem paths are relative to it.
ROOT = Path(__file__).resolve().parents[1]

DEFAULT_ENCODINGS = ("encodings/hapx_base.lp",)

#: Quantifiers of ``[[case.expect]]``, with the keys each one takes.
QUANTIFIERS: dict[str, frozenset[str]] = {
    "all": frozenset({"atoms"}),
    "some": frozenset({"atoms"}),
    "none": frozenset({"atoms"}),
    "optimal": frozenset({"atoms"}),
    "exactly": frozenset({"count", "atoms"}),
    "sat": frozenset(),
    "unsat": frozenset(),
}

#: Keys that set up the program; allowed in a case and in ``[defaults]``.
PROGRAM_KEYS = frozenset(
    {
        "encodings",
        "domain",
        "problem",
        "closed_init",
        "facts",
        "narrative",
        "horizon",
        "consts",
        "options",
        "theory",
        "parts",
        "compare",
    }
)
#: ``compare``: which atoms of an answer set the expectations see: the shown ones (the
#: encodings' output contract, the default) or all of them (internal predicates).
COMPARES = ("shown", "all")
#: ``theory = "dl"``: solve with clingo-dl (``&diff`` atoms, encodings/time.lp).
THEORIES = ("dl",)
CASE_KEYS = PROGRAM_KEYS | {"name", "note", "expect"}
FILE_KEYS = frozenset({"case", "defaults"})

#: How many answer sets a failure report lists before it says "... and N more".
REPORT_MODELS = 8


class CaseError(ValueError):
    """A case file that cannot be read: ``str(e)`` is ``FILE: case 'NAME': MESSAGE``."""

    def __init__(self, file: Path, case: str | None, message: str) -> None:
        self.file = file
        self.case = case
        self.message = message
        shown = _display(file)
        where = shown if case is None else f"{shown}: case '{case}'"
        super().__init__(f"{where}: {message}")

    @property
    def id(self) -> str:
        """The test id this error stands for (``file::case`` or the file alone)."""
        return f"{self.file.name}::{self.case if self.case is not None else '<file>'}"


def _display(file: Path) -> str:
    """``file`` relative to the working directory when it is below it."""
    try:
        return str(file.resolve().relative_to(Path.cwd()))
    except ValueError:
        return str(file)


@dataclass(frozen=True)
class Expect:
    """One ``[[case.expect]]`` entry: a quantifier over answer sets and its atoms."""

    index: int
    quantifier: str
    atoms: tuple[Symbol, ...] = ()
    count: int | None = None

    def describe(self) -> str:
        """The entry as the TOML that wrote it, on one line."""
        parts = [f'in = "{self.quantifier}"']
        if self.count is not None:
            parts.append(f"count = {self.count}")
        if self.atoms:
            parts.append("atoms = [" + ", ".join(f'"{a}"' for a in self.atoms) + "]")
        return f"expect[{self.index}] " + ", ".join(parts)


@dataclass(frozen=True)
class Case:
    """One ``[[case]]`` of a TOML file, with ``[defaults]`` filled in."""

    file: Path
    name: str
    expects: tuple[Expect, ...]
    encodings: tuple[str, ...] = DEFAULT_ENCODINGS
    domain: str | None = None
    problem: str | None = None
    closed_init: bool | None = None
    facts: str = ""
    narrative: str = ""
    horizon: int | None = None
    consts: dict[str, int | str] = field(default_factory=dict)
    options: tuple[str, ...] = ()
    theory: str | None = None
    parts: tuple[tuple[str, tuple[int, ...]], ...] = ()
    compare: str = "shown"
    note: str = ""

    @property
    def id(self) -> str:
        """The pytest id: ``file.toml::case name``."""
        return f"{self.file.name}::{self.name}"

    def clingo_arguments(self) -> list[str]:
        """``0`` (all answer sets), the constants, then the case's own options."""
        args = ["0"]
        if self.horizon is not None:
            args += ["-c", f"horizon={self.horizon}"]
        for name, value in self.consts.items():
            args += ["-c", f"{name}={value}"]
        args += self.options
        wants_optimum = any(e.quantifier == "optimal" for e in self.expects)
        if wants_optimum and not any(o.startswith("--opt-mode") for o in self.options):
            args.append("--opt-mode=optN")
        return args


# ---------------------------------------------------------------------------
# Reading case files
# ---------------------------------------------------------------------------


def load_cases(path: str | Path) -> list[Case]:
    """All cases of one TOML file; the first problem found raises ``CaseError``."""
    cases = []
    for entry in parse_file(path):
        if isinstance(entry, CaseError):
            raise entry
        cases.append(entry)
    return cases


def parse_file(path: str | Path) -> list[Case | CaseError]:
    """One entry per ``[[case]]`` of the file: the ``Case``, or why it is broken.

    A problem with the file as a whole (TOML syntax, unknown top-level key,
    bad ``[defaults]``) gives a single ``CaseError`` for the file.
    """
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as exc:
        return [CaseError(path, None, f"cannot read: {exc}")]
    except tomllib.TOMLDecodeError as exc:
        return [CaseError(path, None, f"TOML syntax error: {exc}")]
    try:
        _check_keys(path, None, "file", data, FILE_KEYS)
        defaults = data.get("defaults", {})
        if not isinstance(defaults, dict):
            raise CaseError(path, None, "[defaults] must be a table")
        _check_keys(path, None, "[defaults]", defaults, PROGRAM_KEYS)
        defaults = _program_fields(path, None, defaults)
        raw_cases = data.get("case", [])
        if not isinstance(raw_cases, list) or not raw_cases:
            raise CaseError(path, None, "no [[case]] tables")
    except CaseError as exc:
        return [exc]

    entries: list[Case | CaseError] = []
    seen: set[str] = set()
    for number, raw in enumerate(raw_cases):
        name = raw.get("name") if isinstance(raw, dict) else None
        label = name if isinstance(name, str) and name else f"#{number}"
        try:
            if label in seen:
                raise CaseError(path, label, "another case in this file has the same name")
            seen.add(label)
            entries.append(_parse_case(path, label, raw, defaults))
        except CaseError as exc:
            entries.append(exc)
    return entries


def _parse_case(path: Path, label: str, raw: Any, defaults: dict[str, Any]) -> Case:
    if not isinstance(raw, dict):
        raise CaseError(path, label, "[[case]] must be a table")
    if not isinstance(raw.get("name"), str) or not raw["name"]:
        raise CaseError(path, label, 'missing name = "..."')
    _check_keys(path, label, "[[case]]", raw, CASE_KEYS)
    fields = dict(defaults)
    fields.update(_program_fields(path, label, raw))
    note = raw.get("note", "")
    if not isinstance(note, str):
        raise CaseError(path, label, "note must be a string")

    raw_expects = raw.get("expect")
    if not isinstance(raw_expects, list) or not raw_expects:
        raise CaseError(path, label, "no [[case.expect]] entries: a case must expect something")
    expects = tuple(_parse_expect(path, label, i, e) for i, e in enumerate(raw_expects))
    if fields.get("domain") is None and fields.get("problem") is not None:
        raise CaseError(path, label, "problem given without domain")
    if fields.get("domain") is not None and fields.get("problem") is None:
        raise CaseError(path, label, "domain given without problem")
    return Case(file=path, name=raw["name"], expects=expects, note=note, **fields)


def _parse_expect(path: Path, label: str, index: int, raw: Any) -> Expect:
    where = f"expect[{index}]"
    if not isinstance(raw, dict):
        raise CaseError(path, label, f"{where} must be a table")
    quantifier = raw.get("in")
    if quantifier not in QUANTIFIERS:
        known = ", ".join(QUANTIFIERS)
        raise CaseError(path, label, f"{where}: in = {quantifier!r} is not one of: {known}")
    allowed = QUANTIFIERS[quantifier]
    _check_keys(path, label, f'{where} (in = "{quantifier}")', raw, allowed | {"in"})

    atoms = raw.get("atoms", [])
    if not isinstance(atoms, list) or not all(isinstance(a, str) for a in atoms):
        raise CaseError(path, label, f"{where}: atoms must be a list of strings")
    if quantifier in ("all", "some", "none", "optimal") and not atoms:
        raise CaseError(path, label, f'{where}: in = "{quantifier}" needs atoms = [...]')
    count = raw.get("count")
    if quantifier == "exactly" and (
        not isinstance(count, int) or isinstance(count, bool) or count < 0
    ):
        raise CaseError(path, label, f'{where}: in = "exactly" needs count = N (N >= 0)')
    return Expect(
        index=index,
        quantifier=quantifier,
        atoms=tuple(_parse_atom(path, label, where, a) for a in atoms),
        count=count,
    )


def _parse_atom(path: Path, label: str, where: str, text: str) -> Symbol:
    try:
        symbol = clingo.parse_term(text)
    except RuntimeError as exc:
        reason = str(exc).strip().splitlines()[0].removeprefix("<string>:")
        raise CaseError(path, label, f"{where}: atom {text!r} does not parse: {reason}") from None
    if symbol.type != SymbolType.Function:
        raise CaseError(path, label, f"{where}: {text!r} is not an atom")
    return symbol


def _program_fields(path: Path, label: str | None, raw: dict[str, Any]) -> dict[str, Any]:
    """The program-setting keys of a case or of ``[defaults]``, type-checked."""
    out: dict[str, Any] = {}

    def fail(message: str) -> CaseError:
        return CaseError(path, label, message)

    for key in ("domain", "problem", "facts", "narrative"):
        if key in raw:
            if not isinstance(raw[key], str):
                raise fail(f"{key} must be a string")
            out[key] = raw[key]
    for key in ("encodings", "options"):
        if key in raw:
            value = raw[key]
            if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
                raise fail(f"{key} must be a list of strings")
            out[key] = tuple(value)
    if "horizon" in raw:
        value = raw["horizon"]
        if not isinstance(value, int) or isinstance(value, bool) or value < 0:
            raise fail("horizon must be an integer >= 0")
        out["horizon"] = value
    if "compare" in raw:
        if raw["compare"] not in COMPARES:
            raise fail(f"compare must be one of {', '.join(map(repr, COMPARES))}")
        out["compare"] = raw["compare"]
    if "theory" in raw:
        if raw["theory"] not in THEORIES:
            raise fail(f"theory must be one of {', '.join(map(repr, THEORIES))}")
        out["theory"] = raw["theory"]
    if "parts" in raw:
        value = raw["parts"]
        if not isinstance(value, list) or not all(
            isinstance(p, list)
            and p
            and isinstance(p[0], str)
            and all(isinstance(a, int) and not isinstance(a, bool) for a in p[1:])
            for p in value
        ):
            raise fail('parts must be a list of ["name", integer, ...], e.g. [["took", 0, 0, 50]]')
        out["parts"] = tuple((p[0], tuple(p[1:])) for p in value)
    if "closed_init" in raw:
        if not isinstance(raw["closed_init"], bool):
            raise fail("closed_init must be true or false")
        out["closed_init"] = raw["closed_init"]
    if "consts" in raw:
        consts = raw["consts"]
        if not isinstance(consts, dict):
            raise fail("consts must be a table, e.g. consts = { max_branch = 3 }")
        for name, value in consts.items():
            if isinstance(value, bool) or not isinstance(value, (int, str)):
                raise fail(f"consts.{name} must be an integer or a string (a term)")
        if "horizon" in consts:
            raise fail("give the horizon as horizon = N, not in consts")
        out["consts"] = dict(consts)
    return out


def _check_keys(
    path: Path,
    label: str | None,
    where: str,
    table: dict[str, Any],
    allowed: Iterable[str],
) -> None:
    unknown = sorted(set(table) - set(allowed))
    if unknown:
        raise CaseError(
            path,
            label,
            f"unknown key {', '.join(map(repr, unknown))} in {where}; "
            f"allowed: {', '.join(sorted(allowed)) or '(none)'}",
        )


# ---------------------------------------------------------------------------
# Solving
# ---------------------------------------------------------------------------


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


# ---------------------------------------------------------------------------
# Checking
# ---------------------------------------------------------------------------


def clintest_test(expect: Expect) -> Test:
    """The clintest test that decides ``expect``.

    ``All()`` holds on zero answer sets, so "all", "none" and "optimal" also
    demand at least one (proven optimal) answer set.
    """
    has_all = AllOf(*(Contains(a) for a in expect.atoms))
    at_least_one = Assert(GreaterEqual(1), Always())
    match expect.quantifier:
        case "all":
            return Both(Assert(All(), has_all), at_least_one)
        case "some":
            return Assert(Some(), has_all)
        case "none":
            has_any = AnyOf(*(Contains(a) for a in expect.atoms))
            return Both(Assert(All(), NotAssertion(has_any)), at_least_one)
        case "exactly":
            assert expect.count is not None
            return Assert(Exact(expect.count), has_all if expect.atoms else Always())
        case "sat":
            return at_least_one
        case "unsat":
            return Assert(Exact(0), Always())
        case "optimal":
            return Both(
                Assert(All(), Implies(Optimal(), has_all)),
                Assert(GreaterEqual(1), Optimal()),
            )
    raise ValueError(f"unknown quantifier {expect.quantifier!r}")


def holds(expect: Expect, solution: Solution) -> bool:
    """Feed the answer sets to the clintest test of ``expect``; its verdict."""
    test = clintest_test(expect)
    for answer_set in solution.answer_sets:
        if not test.on_model(answer_set):  # type: ignore[arg-type]
            break
    test.on_finish(solution.result)  # type: ignore[arg-type]
    return test.outcome().is_certainly_true()


def check_case(case: Case, root: Path = ROOT) -> Solution:
    """Solve ``case`` and check every expectation.

    Raises ``AssertionError`` naming, for each failed expectation, the missing
    (or, for "none", the present) atoms per answer set and the model count.
    """
    solution = solve(case, root)
    failures = [e for e in case.expects if not holds(e, solution)]
    if failures:
        raise AssertionError(report(case, solution, failures))
    return solution


def report(case: Case, solution: Solution, failures: Sequence[Expect]) -> str:
    """The failure message: one block per failed expectation, then clingo's messages."""
    models = solution.answer_sets
    optimal = [m for m in models if m.optimality_proven]
    count = _plural(len(models))
    if optimal:
        count += f", {len(optimal)} proven optimal"
    failed = f"{len(failures)} of {len(case.expects)} expectations failed"
    lines = [f"{case.id}: {failed} ({count})"]
    if case.note:
        lines.append(f"  note: {case.note}")
    for expect in failures:
        lines.append(f"  {expect.describe()}")
        lines += ["    " + line for line in _explain(expect, models)]
        lines += ["    " + line for line in _hints(expect, solution)]
    errors = sorted({a for m in models for a in m.atoms if a.match("error", 1)})
    if errors:
        lines.append("  error/1 atoms in the answer sets: " + ", ".join(map(str, errors)))
    if solution.messages:
        lines.append("  clingo said:")
        lines += ["    " + line for m in solution.messages[:10] for line in m.splitlines()]
    lines.append("  call: " + call_line(case))
    return "\n".join(lines)


def call_line(case: Case) -> str:
    """The case's clingo call as a shell line (inline facts shown as a placeholder)."""
    inputs = list(case.encodings)
    solver = "python -m clingodl" if case.theory == "dl" else "clingo"
    if case.domain is not None:
        inputs.append(f"<translation of {case.domain} {case.problem}>")
    if case.facts.strip() or case.narrative.strip():
        inputs.append("<the case's facts and narrative>")
    parts = [f"(parts: {', '.join(f'{n}{a}' for n, a in case.parts)})"] if case.parts else []
    return " ".join([solver, *inputs, *case.clingo_arguments(), *parts])


def _explain(expect: Expect, models: list[AnswerSet]) -> list[str]:
    def atoms(symbols: Iterable[Symbol]) -> str:
        return ", ".join(map(str, symbols))

    def lacking(pool: list[AnswerSet]) -> list[str]:
        out = []
        for m in pool:
            missing = [a for a in expect.atoms if a not in m.atoms]
            if missing:
                out.append(f"{m.title()} lacks: {atoms(missing)}")
        return _capped(out)

    if expect.quantifier in ("all", "none", "sat") and not models:
        why = ' (an empty "all" would hold vacuously)' if expect.quantifier == "all" else ""
        return [f"there is no answer set{why}"]
    match expect.quantifier:
        case "all":
            return lacking(models)
        case "some":
            if not models:
                return ["there is no answer set"]
            nowhere = [a for a in expect.atoms if not any(a in m.atoms for m in models)]
            if len(nowhere) == len(expect.atoms):
                return [f"in no answer set at all: {atoms(nowhere)}"]
            out = ["no answer set contains all of them together"]
            if nowhere:
                out.append(f"in no answer set at all: {atoms(nowhere)}")
            closest = sorted(models, key=lambda m: sum(a not in m.atoms for a in expect.atoms))
            return [*out, "closest:", *("  " + line for line in lacking(closest[:3]))]
        case "none":
            out = []
            for m in models:
                present = [a for a in expect.atoms if a in m.atoms]
                if present:
                    out.append(f"{m.title()} contains: {atoms(present)}")
            return _capped(out)
        case "exactly":
            if not expect.atoms:
                return [f"expected {_plural(expect.count or 0)}, found {len(models)}"]
            matching = [m for m in models if all(a in m.atoms for a in expect.atoms)]
            return [
                f"expected {_plural(expect.count or 0)} containing all the atoms, "
                f"found {len(matching)} of {len(models)}: "
                + (", ".join(str(m.number) for m in matching) or "none")
            ]
        case "unsat":
            out = [f"expected no answer set, found {len(models)}"]
            first = models[0]
            out.append(f"{first.title()} shows: {atoms(first.shown) or '(nothing shown)'}")
            return out
        case "optimal":
            optimal = [m for m in models if m.optimality_proven]
            if not optimal:
                return [
                    f"none of the {len(models)} answer sets was proven optimal",
                    "(does the program minimize? is --opt-mode=optN in effect?)",
                ]
            return lacking(optimal)
    return []


def _hints(expect: Expect, solution: Solution) -> list[str]:
    """Point at expected atoms whose predicate does not occur in the ground program."""
    out = []
    for name, arity in sorted({(a.name, len(a.arguments)) for a in expect.atoms}):
        if (name, arity) not in solution.signatures:
            out.append(f"hint: no {name}/{arity} atom in the ground program (typo? never derived?)")
    return out


def _capped(lines: list[str]) -> list[str]:
    if len(lines) <= REPORT_MODELS:
        return lines
    return [*lines[:REPORT_MODELS], f"... and {len(lines) - REPORT_MODELS} more"]


def _plural(n: int) -> str:
    return f"{n} answer set" + ("" if n == 1 else "s")
