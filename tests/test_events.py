"""The typed events and plan object (hapx/model/events.py) and their JSON Schema
(docs/events.schema.json): the JSON of each type is the JSON of SPEC §3, key for key
and in order; the schema file is what the types derive; every kind has its entry;
and the checks that tests/conftest.py runs on every emitted event catch a malformed
one."""

from __future__ import annotations

import json
from types import SimpleNamespace

import jsonschema
import pytest

from hapx.control.core import RunCore
from hapx.model import events
from tests.eventschema import SCHEMA, check_event, check_plan, problem, validator

DOOR = ("domains/door/domain.pddl", "domains/door/problem.pddl")


def test_the_schema_file_is_derived_from_the_types() -> None:
    assert SCHEMA.read_text() == events.schema_text(), (
        "docs/events.schema.json is stale: PYTHONPATH=. python -m hapx.model.events "
        "> docs/events.schema.json")


def test_the_schema_is_a_draft_2020_12_schema() -> None:
    whole = json.loads(SCHEMA.read_text())
    assert whole["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    jsonschema.Draft202012Validator.check_schema(whole)


def test_every_kind_has_a_schema_entry_and_every_entry_a_kind() -> None:
    defs = json.loads(SCHEMA.read_text())["$defs"]
    event = defs["event"]
    listed = event["properties"]["event"]["enum"]
    cased = [case["if"]["properties"]["event"]["const"] for case in event["allOf"]]
    assert listed == cased == list(events.KINDS)
    assert len(events.KINDS) == len(set(events.KINDS))
    # every event type has its definition, with its kind, in its kind's case ...
    for case in event["allOf"]:
        then = case["then"]
        refs = [r["$ref"] for r in then.get("oneOf", [then])]
        kind = case["if"]["properties"]["event"]["const"]
        types = [t for t in events.EVENT_TYPES if t.kind == kind]
        assert refs == [f"#/$defs/{t.__name__}" for t in types], kind
    # ... and every definition of an event is one of the types
    with_kind = {name for name, d in defs.items()
                 if "event" in d.get("properties", {}) and "const" in d["properties"]["event"]}
    assert with_kind == {t.__name__ for t in events.EVENT_TYPES}
    for t in events.EVENT_TYPES:
        assert defs[t.__name__]["properties"]["event"] == {"const": t.kind}
    assert [r["$ref"] for r in defs["plan"]["oneOf"]] == [
        f"#/$defs/{t.__name__}" for t in events.PLAN_TYPES]


# -- the JSON of the types is today's JSON ----------------------------------------------

EXAMPLES = [
    (events.Exec("doopen(d1)", 0, 0),
     {"event": "exec", "action": "doopen(d1)", "step": 0, "branch": 0}),
    (events.Exec("roll(home,hub)", 1, 0, start=10),
     {"event": "exec", "action": "roll(home,hub)", "step": 1, "branch": 0, "start": 10}),
    (events.Request("fixdoor(d1)", 0, 0),
     {"event": "request", "action": "fixdoor(d1)", "step": 0, "branch": 0}),
    (events.Refused("fixdoor(d1)", 0), {"event": "refused", "action": "fixdoor(d1)", "step": 0}),
    (events.Sensed("neg(open(d1))", 1), {"event": "sensed", "literal": "neg(open(d1))", "step": 1}),
    (events.Postdicted("ab_doopen(d1)", 0),
     {"event": "postdicted", "literal": "ab_doopen(d1)", "step": 0}),
    (events.Explained("exoclose(d3)", 5),
     {"event": "explained", "action": "exoclose(d3)", "step": 5}),
    (events.Contradiction(3, "neg(open(d1))", "open(d1)"),
     {"event": "contradiction", "step": 3, "literal": "neg(open(d1))", "known": "open(d1)"}),
    (events.Took(0, 90, 10), {"event": "took", "step": 0, "seconds": 90, "planned": 10}),
    (events.Goal(13), {"event": "goal", "step": 13}),
    (events.Goal(4, index=1), {"event": "goal", "step": 4, "index": 1}),
    (events.Goal(2, start=70), {"event": "goal", "step": 2, "start": 70}),
    (events.Failed("interrupted"), {"event": "failed", "reason": "interrupted"}),
    (events.PathPlanEvent(2, None, 0, 1.5, 1, 2, 0, [events.Assumption("open(d1)", 0)],
                          [events.Occurrence("reportopen(d1)", 0, 0)]),
     {"event": "plan", "horizon": 2, "strength": None, "m_value": 0, "ms": 1.5, "exogenous": 1,
      "actions": 2, "from": 0, "assumed": [{"literal": "open(d1)", "step": 0}],
      "occurrences": [{"action": "reportopen(d1)", "step": 0, "branch": 0}]}),
    (events.PathPlanEvent(7, None, 0, 3.0, 0, 4, 3, [], [], acting=2),
     {"event": "plan", "horizon": 7, "strength": None, "m_value": 0, "ms": 3.0, "exogenous": 0,
      "actions": 4, "from": 3, "assumed": [], "occurrences": [], "acting": 2}),
    (events.PlanEvent(2, 100, 0.4, 0, 0, 1, 0, 0, [events.Occurrence("roll(home,hub)", 0, 0)],
                      [events.Branch(0, 0, 1, "neg(open(d1))")], [events.Leaf(0, True)],
                      deadlines=[events.Deadline("at(office)", 100, None)], acting=0),
     {"event": "plan", "horizon": 2, "strength": 100, "ms": 0.4, "m_value": 0, "exogenous": 0,
      "actions": 1, "from": 0, "branch": 0,
      "occurrences": [{"action": "roll(home,hub)", "step": 0, "branch": 0}],
      "branches": [{"step": 0, "parent": 0, "child": 1, "literal": "neg(open(d1))"}],
      "leaves": [{"branch": 0, "goal": True}],
      "deadlines": [{"literal": "at(office)", "seconds": 100, "latest": None}], "acting": 0}),
    (events.NoPlan("no-plan", 1), {"status": "no-plan", "horizon": 1}),
    (events.NoPlan("timeout", None, "time limit reached before horizon 0"),
     {"status": "timeout", "horizon": None, "reason": "time limit reached before horizon 0"}),
]


@pytest.mark.parametrize(("record", "expected"), EXAMPLES,
                         ids=[f"{type(r).__name__}-{i}" for i, (r, _) in enumerate(EXAMPLES)])
def test_the_json_of_a_record_is_todays_key_for_key_in_order(record, expected) -> None:
    got = record.to_json()
    assert list(got.items()) == list(expected.items())
    assert json.dumps(got) == json.dumps(expected)
    assert type(record).from_json(got) == record
    if isinstance(record, events.Event):
        check_event(got)
        assert validator("event").is_valid(got)  # the whole of $defs/event, too
    else:
        check_plan(got)


def test_a_plan_object_is_todays_and_matches_the_schema() -> None:
    from hapx.api import plan_facts, translate

    plan = plan_facts(translate(*DOOR))
    assert list(plan) == ["status", "horizon", "strength", "m_value", "exogenous", "actions",
                          "occurrences", "branches", "leaves", "knowledge", "graph"]
    check_plan(plan)
    assert events.PlanObject.from_json(plan).to_json() == plan
    event = events.PlanEvent.of(plan, 12.34, 0, 0).to_json()
    assert event["ms"] == 12.3 and event["occurrences"] == plan["occurrences"]
    check_event(event)


def test_a_timed_plan_object_matches_the_schema() -> None:
    from hapx.api import translate
    from hapx.planning.timed import plan_timed

    facts = translate("domains/commute/domain.pddl", "domains/commute/problem.pddl")
    plan = plan_timed(facts)
    assert list(plan)[-5:] == ["starts", "makespan", "time_bound", "deadlines", "ms"]
    assert all("start" in occ for occ in plan["occurrences"])
    check_plan(plan)
    check_plan(plan_timed(facts, horizon=1))  # no plan, with its reason


# -- a malformed event is caught -------------------------------------------------------

MALFORMED = [
    {"event": "sensed", "literal": "open(d1)"},  # no step
    {"event": "sensed", "literal": "open(d1)", "step": "1"},  # a step that is no number
    {"event": "sensed", "literal": "open(d1)", "step": 1, "branch": 0},  # a key too many
    {"event": "exec", "action": "doopen(d1)", "step": 0, "branch": 0, "start": None},
    {"event": "goal", "step": True},  # a bool is no step
    {"event": "teleported", "step": 3},  # no such kind
    {"literal": "open(d1)", "step": 1},  # no kind
    {"event": "plan", "horizon": 2, "strength": 100, "ms": 12.5},  # neither plan shape
    {"event": "plan", "horizon": 2, "strength": 100, "m_value": 0, "ms": 1.0, "exogenous": 0,
     "actions": 1, "from": 0, "assumed": [], "occurrences": []},  # a path's with a strength
    ["not", "an", "object"],
]


@pytest.mark.parametrize("event", MALFORMED, ids=range(len(MALFORMED)))
def test_a_malformed_event_is_caught(event) -> None:
    assert problem(event) is not None
    assert not validator("event").is_valid(event)  # the whole of $defs/event, too
    with pytest.raises(AssertionError, match="does not match events.schema.json"):
        check_event(event)


def test_the_emit_of_a_test_run_catches_a_malformed_event() -> None:
    """tests/conftest.py wraps RunCore.emit: an event whose JSON does not match fails
    at the emit (the dataclasses do not check their field types at run time)."""
    seen: list[dict] = []
    core = SimpleNamespace(events=[], on_event=seen.append)
    RunCore.emit(core, events.Sensed("open(d1)", 1))
    assert core.events == seen == [{"event": "sensed", "literal": "open(d1)", "step": 1}]
    with pytest.raises(AssertionError, match="does not match"):
        RunCore.emit(core, events.Sensed("open(d1)", "1"))
