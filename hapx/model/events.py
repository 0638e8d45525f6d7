"""The online events and the plan object of SPEC §3 (with §5's), as types.

An event is one line of ``online --json`` (what a controller's ``on_event`` callback
gets); the plan object is what ``plan --json`` prints and what the planners read from
an answer set (``hapx.model.plan.plan_from_atoms``).  Each is a dataclass here
whose fields are the object's keys in the order they are printed, and ``to_json()``
gives the object:

* a field made by ``optional()`` is a key only some objects have: left out when None;
* every other field is always there, ``null`` when None (a path plan's strength);
* an event's first key is ``"event"``, its kind (the class variable ``kind``);
* the field ``from_`` is the key ``from`` (``FROM``: a Python keyword is no field name).

``from_json`` reads an object back.  ``schema()`` is the JSON Schema (draft 2020-12)
of the events and plan objects, derived from these types: docs/events.schema.json is
its output (``python -m hapx.model.events``), and the tests validate every event a
test run emits against that file.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import operator
import types
from collections.abc import Callable, Mapping
from typing import Any, ClassVar, Literal, Self, Union, get_args, get_origin, get_type_hints

#: An event or plan object as JSON (what ``to_json`` gives).
JSON = dict[str, Any]


def optional() -> Any:
    """A key only some objects have: left out of the JSON object when None."""
    return dataclasses.field(default=None, metadata={"optional": True})


#: The metadata of a field whose key is ``from`` (a Python keyword); written out in
#: each ``dataclasses.field`` call, which mypy reads as a field without a default.
FROM = {"key": "from"}


class Record:
    """A JSON object of SPEC §3 as a dataclass (see the module text)."""

    __slots__ = ()

    def to_json(self) -> JSON:
        return _serialiser(type(self))(self)

    @classmethod
    def from_json(cls, obj: Mapping[str, Any]) -> Self:
        """The record of a JSON object (nested objects read as records too)."""
        fields = {name: _from_json(hint, obj[json_key])
                  for name, json_key, _, hint in _fields(cls) if json_key in obj}
        return cls(**fields)


class Event(Record):
    """One event of the online event stream."""

    __slots__ = ()
    kind: ClassVar[str]


#: Per record type: (field name, key, left out when None, type) of each field, in order.
_FIELDS: dict[type, tuple[tuple[str, str, bool, Any], ...]] = {}
#: Per record type: its ``to_json`` (``_serialiser``).
_SERIALISERS: dict[type, Callable[[Record], JSON]] = {}


def _fields(cls: type) -> tuple[tuple[str, str, bool, Any], ...]:
    if cls not in _FIELDS:
        hints = get_type_hints(cls)
        _FIELDS[cls] = tuple(
            (f.name, f.metadata.get("key", f.name), f.metadata.get("optional", False),
             hints[f.name])
            for f in dataclasses.fields(cls)
        )
    return _FIELDS[cls]


def _serialiser(cls: type) -> Callable[[Record], JSON]:
    """The ``to_json`` of a record type, written out as one dict display per type: a
    plan object is made at every solve, with a knows/4 entry per known literal, and a
    loop over the fields of each would cost several times the dictionary itself."""
    if cls in _SERIALISERS:
        return _SERIALISERS[cls]
    always, omitted = [], []
    for name, json_key, optional_key, hint in _fields(cls):
        value = f"self.{name}"
        record = _record_in(hint)
        if record is not None and get_origin(_without_none(hint)) is list:
            value = f"[v.to_json() for v in {value}]"
        elif record is not None:
            value = f"{value}.to_json()"
        if optional_key:
            omitted.append(f"    if self.{name} is not None:\n"
                           f"        out[{json_key!r}] = {value}\n")
        else:
            nullable = type(None) in get_args(hint) and record is not None
            always.append(f"{json_key!r}: "
                          + (f"None if self.{name} is None else {value}" if nullable else value))
    if issubclass(cls, Event):
        always.insert(0, f"'event': {cls.kind!r}")
    source = ("def to_json(self):\n"
              f"    out = {{{', '.join(always)}}}\n"
              + "".join(omitted)
              + "    return out\n")
    namespace: dict[str, Any] = {}
    exec(source, namespace)
    _SERIALISERS[cls] = namespace["to_json"]
    return _SERIALISERS[cls]


def _from_json(hint: Any, value: Any) -> Any:
    record = _record_in(hint)
    if record is None or value is None:
        return value
    if isinstance(value, list):
        return [record.from_json(v) for v in value]
    return record.from_json(value)


def _record_in(hint: Any) -> type[Record] | None:
    """The record type in a field's type (``R``, ``list[R]``, ``... | None``), if any."""
    if isinstance(hint, type) and issubclass(hint, Record):
        return hint
    for arg in get_args(hint):
        found = _record_in(arg)
        if found is not None:
            return found
    return None


# -- the parts of plans ------------------------------------------------------------------


@dataclasses.dataclass(slots=True)
class Occurrence(Record):
    """An occurrence of ``action`` at node (``step``, ``branch``) of a plan; ``start``:
    when it starts, in seconds (a timed plan)."""

    action: str
    step: int
    branch: int
    start: int | None = optional()


@dataclasses.dataclass(slots=True)
class Branch(Record):
    """A sensing split at ``step``: branch ``child`` leaves ``parent`` and takes
    ``literal`` (``neg(F)``; null when no split/3 atom names the fluent)."""

    step: int
    parent: int
    child: int
    literal: str | None


@dataclasses.dataclass(slots=True)
class Leaf(Record):
    """The leaf of ``branch`` at the horizon; ``goal``: the goal is known there."""

    branch: int
    goal: bool


@dataclasses.dataclass(slots=True)
class Knowledge(Record):
    """A knows/4 atom: in ``branch``, at step ``at``, ``literal`` is known to hold at
    ``step``."""

    literal: str
    step: int
    at: int
    branch: int


@dataclasses.dataclass(slots=True)
class Assumption(Record):
    """The sensing result ``literal`` that a path plan assumes at ``step``."""

    literal: str
    step: int


@dataclasses.dataclass(slots=True)
class Deadline(Record):
    """A deadline(L,S) of the problem: ``literal`` L, to be known within ``seconds`` S;
    ``latest``: when the plan knows it at the latest (null: some goal leaf never)."""

    literal: str
    seconds: int
    latest: int | None


@dataclasses.dataclass(slots=True)
class NodeStart(Record):
    """When node (``step``, ``branch``) of a timed plan starts, in seconds."""

    step: int
    branch: int
    start: int


# -- the plan object (plan --json) -------------------------------------------------------


@dataclasses.dataclass(slots=True)
class GraphNode(Record):
    """A node of a plan graph: an occurrence of ``action`` (null: a terminal node,
    where the path ends; a goal node when ``graph.goal`` lists it), at ``step``
    (the earliest step at which some path of the plan reaches it)."""

    id: int
    action: str | None
    step: int


@dataclasses.dataclass(slots=True)
class GraphEdge(Record):
    """An edge of a plan graph: after node ``from`` comes node ``to``, when the
    sensing at ``from`` had the result ``literal`` (null: ``from`` does not split),
    ``steps`` steps later (1: the next step, 0: at the same step, a concurrent action;
    more: idle steps between, or the steps to a terminal node where the path's
    knowledge of the goal is reached)."""

    from_: int = dataclasses.field(metadata=FROM)
    to: int = dataclasses.field()
    literal: str | None = dataclasses.field()
    steps: int = dataclasses.field()


@dataclasses.dataclass(slots=True)
class PlanGraph(Record):
    """A plan as a graph (SPEC §6): equal sub-plans are one set of nodes.  Node 0 is
    the root; ``goal``: the terminal nodes at which the goal is known; ``size``: the
    number of nodes (CPOR's plan size: action nodes and goal nodes); ``unfolded``: the
    number of action occurrences of the tree it unfolds to."""

    nodes: list[GraphNode]
    edges: list[GraphEdge]
    goal: list[int]
    size: int
    unfolded: int


@dataclasses.dataclass(slots=True)
class PlanObject(Record):
    """A plan (``plan --json``): its horizon and figures (``strength`` and ``m_value`` in
    percent, ``exogenous`` the exogenous occurrences, ``actions`` the agent's), the
    tree (``occurrences``, ``branches``, ``leaves``) and every knows/4 atom of the
    answer set.  A timed plan (``plan --timed``) adds the start of every node, the
    makespan, the durations used, its deadlines and the milliseconds it took."""

    status: Literal["plan"]
    horizon: int
    strength: int
    m_value: int
    exogenous: int
    actions: int
    occurrences: list[Occurrence]
    branches: list[Branch]
    leaves: list[Leaf]
    knowledge: list[Knowledge]
    starts: list[NodeStart] | None = optional()
    makespan: int | None = optional()
    time_bound: str | None = optional()
    deadlines: list[Deadline] | None = optional()
    ms: float | None = optional()
    graph: PlanGraph | None = optional()


@dataclasses.dataclass(slots=True)
class NoPlan(Record):
    """No plan (``status`` says why) up to ``horizon``, the last one tried (null: none
    was); ``reason`` in words (a timed plan)."""

    status: Literal["no-plan", "timeout"]
    horizon: int | None
    reason: str | None = optional()


# -- the events (online --json) ----------------------------------------------------------


@dataclasses.dataclass(slots=True)
class PlanEvent(Event):
    """A plan tree adopted by the tree controller at node (``from``, ``branch``): the
    figures of its plan object, ``ms`` the milliseconds it took to find, and the tree;
    ``deadlines``: when each deadline's literal is known at the latest (a timed run);
    ``acting``: the step whose actions ran while it was found."""

    kind = "plan"
    horizon: int
    strength: int
    ms: float
    m_value: int
    exogenous: int
    actions: int
    from_: int = dataclasses.field(metadata=FROM)
    branch: int
    occurrences: list[Occurrence]
    branches: list[Branch]
    leaves: list[Leaf]
    deadlines: list[Deadline] | None = optional()
    acting: int | None = optional()

    @classmethod
    def of(cls, plan: Mapping[str, Any], ms: float, step: int, branch: int,
           deadlines: list[Deadline] | None = None, acting: int | None = None) -> PlanEvent:
        """The event of a plan object adopted at node (step, branch), found in ``ms``."""
        return cls(
            horizon=plan["horizon"], strength=plan["strength"], ms=round(ms, 1),
            m_value=plan["m_value"], exogenous=plan["exogenous"], actions=plan["actions"],
            from_=step, branch=branch,
            occurrences=[Occurrence.from_json(o) for o in plan["occurrences"]],
            branches=[Branch.from_json(b) for b in plan["branches"]],
            leaves=[Leaf.from_json(leaf) for leaf in plan["leaves"]],
            deadlines=deadlines, acting=acting,
        )


@dataclasses.dataclass(slots=True)
class PathPlanEvent(Event):
    """A path plan adopted by the path controller at step ``from`` (``strength`` is
    always null: a path has no branches to count): the sensing results it assumes and
    its occurrences; ``acting``: the step whose actions ran while it was found."""

    kind = "plan"
    horizon: int
    strength: None
    m_value: int
    ms: float
    exogenous: int
    actions: int
    from_: int = dataclasses.field(metadata=FROM)
    assumed: list[Assumption]
    occurrences: list[Occurrence]
    acting: int | None = optional()


@dataclasses.dataclass(slots=True)
class Exec(Event):
    """``action`` executed at node (``step``, ``branch``); ``start``: the robot's clock
    then, in seconds (a timed run)."""

    kind = "exec"
    action: str
    step: int
    branch: int
    start: int | None = optional()


@dataclasses.dataclass(slots=True)
class Request(Exec):
    """A requestable exogenous ``action`` sent to the world at node (``step``,
    ``branch``) (sent, not awaited: encodings/request.lp)."""

    kind = "request"


@dataclasses.dataclass(slots=True)
class Refused(Event):
    """The world did not carry out the request ``action`` of ``step``."""

    kind = "refused"
    action: str
    step: int


@dataclasses.dataclass(slots=True)
class Sensed(Event):
    """A sensing result or a changed monitoring report: ``literal`` at ``step``."""

    kind = "sensed"
    literal: str
    step: int


@dataclasses.dataclass(slots=True)
class Postdicted(Event):
    """Learnt later: the abnormality ``literal`` held at ``step``."""

    kind = "postdicted"
    literal: str
    step: int


@dataclasses.dataclass(slots=True)
class Explained(Event):
    """An exogenous ``action`` abduced at ``step`` to explain what was observed."""

    kind = "explained"
    action: str
    step: int


@dataclasses.dataclass(slots=True)
class Contradiction(Event):
    """``literal``, observed about ``step``, contradicts ``known`` and no exogenous
    action within the bound explains it; the observation is believed (SPEC §5)."""

    kind = "contradiction"
    step: int
    literal: str
    known: str


@dataclasses.dataclass(slots=True)
class Took(Event):
    """The actions of ``step`` took ``seconds``, not the ``planned`` seconds (a timed
    run)."""

    kind = "took"
    step: int
    seconds: int
    planned: int


@dataclasses.dataclass(slots=True)
class Goal(Event):
    """The goal is known at ``step``; ``index``: which goal (goals that arrive while
    running, SPEC §5: 0 is the problem's); ``start``: the robot's clock (a timed run)."""

    kind = "goal"
    step: int
    index: int | None = optional()
    start: int | None = optional()


@dataclasses.dataclass(slots=True)
class Failed(Event):
    """The run ends without the goal, for ``reason``."""

    kind = "failed"
    reason: str


#: Every event type; a kind may have several shapes (a tree's plan, a path's).
EVENT_TYPES: tuple[type[Event], ...] = (
    PlanEvent, PathPlanEvent, Exec, Request, Refused, Sensed, Postdicted, Explained,
    Contradiction, Took, Goal, Failed,
)
#: The event kinds, in the order of EVENT_TYPES.
KINDS: tuple[str, ...] = tuple(dict.fromkeys(t.kind for t in EVENT_TYPES))
#: The plan object's shapes.
PLAN_TYPES: tuple[type[Record], ...] = (PlanObject, NoPlan)


# -- the JSON Schema ---------------------------------------------------------------------

SCHEMA_DRAFT = "https://json-schema.org/draft/2020-12/schema"
_SCALARS = {int: "integer", float: "number", str: "string", bool: "boolean",
            type(None): "null"}


def schema() -> JSON:
    """The JSON Schema of an event (``$defs/event``) and of a plan object
    (``$defs/plan``); the document itself admits either (a line of ``online --json``
    or the object of ``plan --json``, as ``hapx report`` reads them)."""
    defs: JSON = {}
    by_kind = {k: [t for t in EVENT_TYPES if t.kind == k] for k in KINDS}
    cases = []
    for kind, shapes in by_kind.items():
        refs = [_ref(t, defs) for t in shapes]
        cases.append({
            "if": {"properties": {"event": {"const": kind}}, "required": ["event"]},
            "then": refs[0] if len(refs) == 1 else {"oneOf": refs},
        })
    event = {
        "description": "One line of online --json: \"event\" says which kind.",
        "type": "object",
        "properties": {"event": {"enum": list(KINDS)}},
        "required": ["event"],
        "allOf": cases,
    }
    plan = {"description": "The object of plan --json.",
            "oneOf": [_ref(t, defs) for t in PLAN_TYPES]}
    return {
        "$schema": SCHEMA_DRAFT,
        "title": "hapx: the online events and the plan object (SPEC §3)",
        "description": "Derived from hapx/model/events.py by `python -m hapx.model.events`.",
        "oneOf": [{"$ref": "#/$defs/event"}, {"$ref": "#/$defs/plan"}],
        "$defs": {"event": event, "plan": plan, **dict(sorted(defs.items()))},
    }


def _ref(cls: type[Record], defs: JSON) -> JSON:
    """A reference to the schema of ``cls``, defined in ``defs`` on first use."""
    if cls.__name__ not in defs:
        defs[cls.__name__] = None  # a record that contains itself refers to itself
        properties: JSON = {}
        if issubclass(cls, Event):
            properties["event"] = {"const": cls.kind}
        required = list(properties)
        for _, json_key, omitted, hint in _fields(cls):
            if omitted:
                hint = _without_none(hint)
            else:
                required.append(json_key)
            properties[json_key] = _type_schema(hint, defs)
        defs[cls.__name__] = {
            "description": " ".join((cls.__doc__ or "").split()).replace("``", "`"),
            "type": "object",
            "properties": properties,
            "required": required,
            "additionalProperties": False,
        }
    return {"$ref": f"#/$defs/{cls.__name__}"}


def _without_none(hint: Any) -> Any:
    """A field's type without None (``X | None``: ``X``)."""
    if get_origin(hint) not in (Union, types.UnionType):
        return hint
    args = [a for a in get_args(hint) if a is not type(None)]
    return functools.reduce(operator.or_, args) if args else hint


def _type_schema(hint: Any, defs: JSON) -> JSON:
    """The schema of the values of a field's type."""
    if isinstance(hint, type) and issubclass(hint, Record):
        return _ref(hint, defs)
    origin, args = get_origin(hint), get_args(hint)
    if origin is list:
        return {"type": "array", "items": _type_schema(args[0], defs)}
    if origin is Literal:
        return {"const": args[0]} if len(args) == 1 else {"enum": list(args)}
    if origin in (Union, types.UnionType):
        parts = [_type_schema(a, defs) for a in args]
        if all(list(p) == ["type"] and isinstance(p["type"], str) for p in parts):
            return {"type": [p["type"] for p in parts]}
        return {"anyOf": parts}
    return {"type": _SCALARS[hint]}


def schema_text() -> str:
    """The schema as docs/events.schema.json holds it."""
    return json.dumps(schema(), indent=2, ensure_ascii=False) + "\n"


if __name__ == "__main__":
    print(schema_text(), end="")
