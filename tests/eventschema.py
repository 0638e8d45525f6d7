"""The JSON Schema of the online events and the plan object (docs/events.schema.json,
derived from hapx/model/events.py) as checks for the tests.

``check_event`` and ``check_plan`` fail with what does not match; tests/conftest.py
checks every event a controller emits, and a test that reads the JSON lines of
``online --json`` (or the object of ``plan --json``) passes them to ``check_events``
(``check_plan``).
"""

from __future__ import annotations

import functools
import json
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import jsonschema
from jsonschema.exceptions import best_match

SCHEMA = Path(__file__).resolve().parents[1] / "docs" / "events.schema.json"


@functools.cache
def schema() -> dict[str, Any]:
    return json.loads(SCHEMA.read_text())


@functools.cache
def validator(name: str) -> jsonschema.Draft202012Validator:
    """The validator of ``$defs/<name>`` of the schema (``event``, ``plan``, a type)."""
    part = {k: v for k, v in schema().items() if k != "oneOf"} | {"$ref": f"#/$defs/{name}"}
    jsonschema.Draft202012Validator.check_schema(part)
    return jsonschema.Draft202012Validator(part)


@functools.cache
def shapes() -> dict[str, tuple[str, ...]]:
    """Per event kind, the definitions its case of ``$defs/event`` admits."""
    out = {}
    for case in schema()["$defs"]["event"]["allOf"]:
        then = case["then"]
        out[case["if"]["properties"]["event"]["const"]] = tuple(
            ref["$ref"].removeprefix("#/$defs/") for ref in then.get("oneOf", [then]))
    return out


def valid_event(event: Any) -> bool:
    """``event`` matches ``$defs/event``.  An object of a known kind matches exactly when
    it matches one of its kind's shapes (the one case whose ``if`` holds), which is
    checked alone: every event of a test run is checked, and the whole of
    ``$defs/event`` tries the ``if`` of every kind."""
    if isinstance(event, dict) and isinstance(event.get("event"), str):
        names = shapes().get(event["event"])
        if names is not None:
            return any(validator(name).is_valid(event) for name in names)
    return validator("event").is_valid(event)


def problem(obj: Any, part: str = "event") -> str | None:
    """Why ``obj`` does not match ``$defs/<part>`` (None: it does)."""
    if valid_event(obj) if part == "event" else validator(part).is_valid(obj):
        return None
    error = best_match(validator(part).iter_errors(obj))
    return "no error found" if error is None else f"{error.message} (at {error.json_path})"


def check_event(event: Any) -> None:
    why = problem(event, "event")
    assert why is None, f"event {event!r} does not match {SCHEMA.name}: {why}"


def check_events(events: Iterable[Any]) -> None:
    for event in events:
        check_event(event)


def check_plan(plan: Any) -> None:
    why = problem(plan, "plan")
    assert why is None, f"plan object {plan!r} does not match {SCHEMA.name}: {why}"
