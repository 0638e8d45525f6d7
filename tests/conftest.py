"""Shared set-up of the tests: where the shared contingent benchmarks are.

They sit beside the clone, at ``<repo>/../shared/benchmarks/contingent`` (the CI
clone has ../shared beside it too), or where the environment variable
HAPX_BENCHMARKS says.  Missing benchmarks fail the tests that read them, never skip
them: a run without them would pass having checked less.  And every event a
controller emits is checked against docs/events.schema.json.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import pytest

REPO = Path(__file__).resolve().parents[1]
BESIDE = REPO.parent / "shared" / "benchmarks" / "contingent"


def contingent_dir() -> Path:
    """The folder of the contingent benchmarks (one folder an instance, each with its
    domain.pddl and problem.pddl); fails the caller when it has none.  For use at
    import time too (parametrize lists): a module that calls it then fails to collect,
    with this message."""
    named = os.environ.get("HAPX_BENCHMARKS")
    path = Path(named) if named else BESIDE
    if not any(path.glob("*/domain.pddl")):
        where = "HAPX_BENCHMARKS" if named else "the folder beside the clone"
        pytest.fail(f"the shared contingent benchmarks are not at {path} ({where}): put "
                    f"them at {BESIDE} or set HAPX_BENCHMARKS to their folder",
                    pytrace=False)
    return path


@pytest.fixture(scope="session")
def contingent() -> Path:
    """The folder of the contingent benchmarks (contingent_dir())."""
    return contingent_dir()


@pytest.fixture(autouse=True)
def events_match_the_schema(monkeypatch: pytest.MonkeyPatch) -> None:
    """Every event a controller emits (RunCore.emit, where every event becomes its JSON
    object) matches docs/events.schema.json (tests/eventschema.py): a mismatch fails
    the test at the emit that made it."""
    from hapx.control.core import RunCore
    from tests.eventschema import check_event

    emit = RunCore.emit

    def checked(self: RunCore, event: Any) -> dict[str, Any]:
        out = emit(self, event)
        check_event(out)
        return out

    monkeypatch.setattr(RunCore, "emit", checked)
