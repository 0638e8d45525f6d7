"""Decide a spec case's expectations on its answer sets, and explain a failure.

Each expectation becomes a clintest test (``Assert(All(), Contains(...))`` and
friends) fed with the answer sets of ``spec_tests.solving.solve``; a failed one is
reported with the missing (or unwanted) atoms per answer set, hints about
predicates that were never ground, and the case's clingo call.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from pathlib import Path

from clingo.symbol import Symbol
from clintest.assertion import And as AllOf
from clintest.assertion import Contains, Implies, Optimal
from clintest.assertion import Not as NotAssertion
from clintest.assertion import Or as AnyOf
from clintest.assertion import True_ as Always
from clintest.quantifier import All, Exact, GreaterEqual
from clintest.quantifier import Any as Some
from clintest.test import And as Both
from clintest.test import Assert, Test

from spec_tests.casefile import Case, Expect
from spec_tests.solving import ROOT, AnswerSet, Solution, solve

#: How many answer sets a failure report lists before it says "... and N more".
REPORT_MODELS = 8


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
