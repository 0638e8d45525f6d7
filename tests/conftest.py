"""Fixtures for every test under tests/."""

from __future__ import annotations

from typing import Any

import pytest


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
