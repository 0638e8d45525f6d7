"""Run every case of every ``spec_tests/cases/*.toml`` as one pytest test.

Test ids are ``file.toml::case name``; select one with ``-k``, e.g.
``.venv/bin/python -m pytest spec_tests -k "door and postdicts"``.
A case file that cannot be read shows up as a failing test of its own, with
the reason, instead of a collection error.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from spec_tests.runner import Case, CaseError, check_case, parse_file

CASES = Path(__file__).resolve().parent / "cases"


def _params() -> list:
    params = []
    for path in sorted(CASES.glob("*.toml")):
        for entry in parse_file(path):
            params.append(pytest.param(entry, id=entry.id))
    return params


@pytest.mark.parametrize("case", _params())
def test_case(case: Case | CaseError) -> None:
    if isinstance(case, CaseError):
        pytest.fail(f"bad case file: {case}", pytrace=False)
    message = None
    try:
        check_case(case)
    except AssertionError as failure:
        message = str(failure)
    if message is not None:
        pytest.fail(message, pytrace=False)
