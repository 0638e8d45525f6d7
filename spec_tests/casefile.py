"""The spec cases' TOML files: the ``Case`` and ``Expect`` records and their reader.

``README.md`` in this directory gives the format.  Expected atoms are parsed with
``clingo.parse_term``, so spacing does not matter.  A broken file or case is a
``CaseError`` that names the file, the case and what is wrong.
"""

from __future__ import annotations

import tomllib
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import clingo
from clingo.symbol import Symbol, SymbolType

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
