"""The encodings' headers and docstrings say what the rules do (hapx.solver.encdoc), and
docs/PREDICATES.md is generated from them."""

from __future__ import annotations

from pathlib import Path

import pytest

from hapx.solver.encdoc import markdown, problems, read_encoding, read_encodings
from hapx.solver.encodings import ENCODINGS

REPO = Path(__file__).resolve().parents[1]


def test_every_header_is_true() -> None:
    encodings = read_encodings(ENCODINGS)
    assert len(encodings) >= 9  # hapx_base, online, explain, quality, time, path, state, ...
    assert problems(encodings) == []


def test_the_predicate_docs_are_up_to_date() -> None:
    expected = markdown(read_encodings(ENCODINGS))
    assert (REPO / "docs/PREDICATES.md").read_text() == expected, "run `make docs`"
    # what the reader needs is there: the central predicate with one line an argument
    assert "### `knows(L,T,T1,B)`" in expected
    assert "* `T1`: the step at which it is known (T <= T1)" in expected


def test_the_parser_reads_heads_shows_bodies_and_externals(tmp_path: Path) -> None:
    f = tmp_path / "x.lp"
    f.write_text("%*\nPurpose: test\n*%\n"
                 "#external e(X) : d(X).\n{ c(X) : d(X) } :- b(X).\nh(X) :- b(X), not g(X).\n"
                 "#show h/1.\n#show k(X) : b(X).\n#defined g/1.\n#const n = 1.\n")
    enc = read_encoding(f)
    assert enc.defined == {("e", 1), ("c", 1), ("h", 1)}
    assert enc.externals == {("e", 1)}
    assert enc.shown == {("h", 1), ("k", 1)}
    assert enc.read >= {("b", 1), ("d", 1), ("g", 1)}
    assert enc.declared == {("g", 1)} and enc.consts == {"n"}


HEADER = """%*
Purpose: a test encoding.
Input predicates:  in/1
Used predicates:   used/1
Output predicates: out/1
Defined predicates: inner/1
*%
%*! in(X)
An input.
Args:
  - X: a thing
*%
%*! out(X)
An output.
Args:
  - X: a thing
*%
"""


@pytest.mark.parametrize(
    ("rules", "problem"),
    [
        ("out(X) :- in(X), used(X). inner(1).", None),
        ("out2(X) :- in(X), used(X). inner(1). #show out/1.",
         "x.lp: output out/1 is not defined there"),
        ("out(X) :- in(X), used(X). inner(1).",
         "x.lp: output out/1 is not shown there (#show, also in a file it includes)"),
        ("out(X) :- used(X). inner(1). #show out/1.",
         "x.lp: input in/1 is neither read nor #external there"),  # and its docstring is stale:
        ("out(X) :- in(X). inner(1). #show out/1.", "x.lp: used used/1 is not read there"),
        ("out(X) :- in(X), used(X). #show out/1.",
         "x.lp: inner/1 is said to be defined there but is not"),
    ],
)
def test_the_check_finds_each_kind_of_lie(tmp_path: Path, rules: str, problem: str | None) -> None:
    (tmp_path / "x.lp").write_text(HEADER + rules + ("\n#show out/1.\n" if problem is None else ""))
    (tmp_path / "y.lp").write_text("%*\nPurpose: defines used/1.\n*%\nused(1).\n")
    found = problems(read_encodings(tmp_path))
    assert found[:1] == ([] if problem is None else [problem])
    assert len(found) == (2 if problem and "input" in problem else 1 if problem else 0), found


def test_the_check_finds_stale_and_incomplete_docstrings(tmp_path: Path) -> None:
    (tmp_path / "x.lp").write_text(
        HEADER.replace("  - X: a thing\n*%\n%*! out", "  - Y: a thing\n*%\n%*! out")
        + "%*! gone(X,Y)\nNo longer defined.\n*%\n"
        + "%*! n\nA constant that is not there.\n*%\n#const m = 1.\n"
        + "out(X) :- in(X), used(X). inner(1). used(1). #show out/1.\n")
    found = problems(read_encodings(tmp_path))
    assert found == [
        "x.lp:8: the Args: of in(X) are ['Y'], not its parameters",
        "x.lp:18: docstring of gone(X,Y), but gone/2 does not occur there",
        "x.lp:18: the docstring of gone(X,Y) has no Args: (one line an argument: '  - X: ...')",
        "x.lp:21: docstring of an unknown constant n",
    ]


@pytest.mark.parametrize(
    ("doc", "problem"),
    [
        ("%*! inner(X)\nAn inner thing.\n*%\n",
         "x.lp:18: the docstring of inner(X) has no Args: (one line an argument: '  - X: ...')"),
        ("%*! pair(X,Y)\nA pair.\nArgs:\n  - X: a thing\n*%\n",
         "x.lp:18: the Args: of pair(X,Y) are ['X'], not its parameters"),
        ("%*! pair(X,Y)\nA pair.\nArgs:\n  - Y: a thing\n  - X: a thing\n*%\n",
         "x.lp:18: the Args: of pair(X,Y) are ['Y', 'X'], not its parameters"),
        ("%*! pair(X,Y)\nA pair.\nArgs:\n  - X: a thing\n  - Y: another\n*%\n", None),
        ("%*! inputError\nA 0-ary predicate needs no Args:.\n*%\n", None),
    ],
)
def test_a_docstring_needs_one_args_line_a_parameter(tmp_path: Path, doc: str,
                                                      problem: str | None) -> None:
    (tmp_path / "x.lp").write_text(
        HEADER + doc + "out(X) :- in(X), used(X). inner(1). used(1). pair(1,2).\n"
        "inputError :- pair(2,1).\n#show out/1.\n")
    assert problems(read_encodings(tmp_path)) == ([] if problem is None else [problem])


def test_a_predicate_or_constant_is_documented_once(tmp_path: Path) -> None:
    (tmp_path / "x.lp").write_text(
        HEADER
        + "%*! out(X)\nAgain, next to its rule.\nArgs:\n  - X: a thing\n*%\n"
        + "%*! n\nA constant.\n*%\n#const n = 1.\n"
        + "out(X) :- in(X), used(X). inner(1). #show out/1.\n")
    (tmp_path / "y.lp").write_text(
        "%*\nPurpose: defines used/1.\n*%\n"
        "%*! used(X)\nUsed.\nArgs:\n  - X: a thing\n*%\nused(1).\n"
        "%*! in(X)\nRead here too.\nArgs:\n  - X: a thing\n*%\nused(X) :- in(X).\n"
        "%*! n\nThe same constant.\n*%\n#const n = 1.\n"
        "%*! out(X,Y)\nAnother arity: another predicate.\nArgs:\n  - X: a\n  - Y: b\n*%\n"
        "out(1,2).\n")
    assert problems(read_encodings(tmp_path)) == [
        "x.lp:18: a second docstring of out/1 (the first is at x.lp:13):"
        " document it once, elsewhere a plain % comment",
        "y.lp:10: a second docstring of in/1 (the first is at x.lp:8):"
        " document it once, elsewhere a plain % comment",
        "y.lp:16: a second docstring of the constant n (the first is at x.lp:23):"
        " document it once, elsewhere a plain % comment",
    ]
    # merged into one docstring each (a plain comment where the second one was): none
    (tmp_path / "y.lp").write_text(
        "%*\nPurpose: defines used/1.\n*%\nused(1).\n% in/1: see x.lp\nused(X) :- in(X).\n"
        "% n: see x.lp\n#const n = 1.\n")
    x = (tmp_path / "x.lp").read_text()
    (tmp_path / "x.lp").write_text(x.replace(
        "%*! out(X)\nAgain, next to its rule.\nArgs:\n  - X: a thing\n*%\n", "% out/1: rule\n"))
    assert problems(read_encodings(tmp_path)) == []
