"""Interpretation of the S-expressions: domain and problem as one ``Task``.

Names are kept as PDDL names (lower-case); each name that will appear in the
facts is checked here to map to a valid ASP constant (``asp``) and to collide
with no other name. Accepted forms are those of SPEC §1, including the
seed's flat ``:effect when COND LIT`` and ``(:goal weak COND)``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from .errors import InputError, Pos
from .sexpr import Node, SList, Symbol

RESERVED = frozenset({"and", "or", "not", "when", "oneof", "unknown", "either",
                      "forall", "exists", "imply", "neg"})
_ASP_CONSTANT = re.compile(r"[a-z][a-zA-Z0-9_]*\Z")
_ACTION_FIELDS = (":parameters", ":precondition", ":executable", ":effect",
                  ":observe", ":monitor", ":duration")
_INTEGER = re.compile(r"\+?[0-9]+\Z")
_NUMBER = re.compile(r"[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?\Z")
#: The largest duration or deadline (seconds): sums along a plan's path stay far
#: below clingo's 32-bit integers.
MAX_SECONDS = 10_000_000


def asp(name: str) -> str:
    """The ASP constant of a PDDL name."""
    return name.lower().replace("-", "_")


@dataclass(frozen=True)
class Atom:
    pred: str
    args: tuple[str, ...] = ()  # object names, or variables "?x" in schemas


@dataclass(frozen=True)
class Lit:
    atom: Atom
    positive: bool = True
    pos: Pos | None = field(default=None, compare=False)


@dataclass(frozen=True)
class EffectProp:
    """If all ``conditions`` hold, ``effect`` holds afterwards."""

    conditions: tuple[Lit, ...]
    effect: Lit


@dataclass
class ActionSchema:
    name: str
    params: tuple[tuple[str, str], ...]  # (variable, type)
    pre: list[Lit]
    effects: list[EffectProp]
    observes: list[Atom]
    exogenous: bool
    pos: Pos
    duration: tuple[int, int] | None = None  # (min, max) seconds; None: no :duration
    requestable: bool = False  # an exogenous action a plan may ask for (:requestable)


@dataclass(frozen=True)
class InitFact:
    kind: str  # "lit", "oneof", "or", "unknown"
    lits: tuple[Lit, ...]
    pos: Pos


@dataclass(frozen=True)
class Goal:
    kind: str  # fact name: "goal" (weak), "sGoal" (strong), "mGoal" (maintain)
    lit: Lit
    pos: Pos


@dataclass(frozen=True)
class Deadline:
    """Literal ``lit`` must be known to hold within ``seconds`` of the start."""

    lit: Lit
    seconds: int
    pos: Pos


@dataclass
class Task:
    domain: str = ""
    requirements: set[str] = field(default_factory=set)
    parent: dict[str, str] = field(default_factory=dict)  # type -> parent type
    objects: dict[str, str] = field(default_factory=dict)  # constant/object -> type
    predicates: dict[str, tuple[str, ...]] = field(default_factory=dict)
    predicate_pos: dict[str, Pos] = field(default_factory=dict)
    actions: list[ActionSchema] = field(default_factory=list)
    init: list[InitFact] = field(default_factory=list)
    goals: list[Goal] = field(default_factory=list)
    deadlines: list[Deadline] = field(default_factory=list)
    hidden: bool = False  # the problem has a (:hidden ...) section (CLG)

    def is_subtype(self, typ: str, ancestor: str) -> bool:
        while True:
            if typ == ancestor or ancestor == "object":
                return True
            if typ not in self.parent:
                return False
            typ = self.parent[typ]


class Reader:
    """Reads a domain, then a problem, into ``self.task``."""

    def __init__(self) -> None:
        self.task = Task()
        self.file = ""
        self._asp_names: dict[str, str] = {}  # ASP constant -> PDDL name
        self._type_uses: list[tuple[str, Pos]] = []  # checked once objects are known
        self._arg_types: list[tuple[str, str, Pos]] = []  # (object, expected type, where)
        self._action = ""  # the action being read, for messages
        self.warnings: list[str] = []  # "FILE:LINE:COL: warning: ..." (not errors)

    # -- helpers -------------------------------------------------------------

    def pos(self, node: Node) -> Pos:
        return Pos(self.file, node.line, node.column)

    def error(self, node: Node, message: str) -> InputError:
        return InputError.at(self.pos(node), message)

    def _symbol(self, node: Node, what: str) -> Symbol:
        if not isinstance(node, Symbol):
            raise self.error(node, f"expected {what}, found a list")
        return node

    def _name(self, node: Node, what: str, emitted: bool = True) -> str:
        """A declared name; ``emitted`` names must become distinct ASP constants."""
        name = self._symbol(node, f"a {what} name").name
        if name in RESERVED or name[0] in "?:-":
            raise self.error(node, f"'{name}' cannot be a {what} name")
        if emitted:
            constant = asp(name)
            if not _ASP_CONSTANT.match(constant) or constant == "not":
                raise self.error(node, f"{what} name '{name}' cannot become an ASP constant "
                                 "(expected a letter, then letters, digits, '_' or '-')")
            other = self._asp_names.setdefault(constant, name)
            if other != name:
                raise self.error(node, f"names '{other}' and '{name}' both become "
                                 f"the ASP constant '{constant}'")
        return name

    def _typed_list(self, items: tuple[Node, ...], what: str) -> list[tuple[Symbol, str]]:
        """``a b - t c`` -> [(a, t), (b, t), (c, object)], type uses recorded."""
        out: list[tuple[Symbol, str]] = []
        pending: list[Symbol] = []
        i = 0
        while i < len(items):
            item = items[i]
            if isinstance(item, Symbol) and item.name == "-":
                if not pending:
                    raise self.error(item, f"expected a {what} before '-'")
                if i + 1 == len(items):
                    raise self.error(item, "expected a type after '-'")
                typ = items[i + 1]
                if not isinstance(typ, Symbol):
                    raise self.error(typ, "unsupported type: expected a type name "
                                     "((either ...) is not supported)")
                self._type_uses.append((typ.name, self.pos(typ)))
                out += [(p, typ.name) for p in pending]
                pending = []
                i += 2
            else:
                pending.append(self._symbol(item, f"a {what}"))
                i += 1
        return out + [(p, "object") for p in pending]

    def _define(self, nodes: list[Node], kind: str) -> tuple[Symbol, list[SList]]:
        """``(define (KIND NAME) SECTION...)`` -> (NAME, sections)."""
        if not nodes:
            raise InputError(self.file, 1, 1, f"empty file: expected (define ({kind} NAME) ...)")
        top = nodes[0]
        if not isinstance(top, SList) or top.head() != "define":
            raise self.error(top, f"expected (define ({kind} NAME) ...)")
        if len(nodes) > 1:
            raise self.error(nodes[1], "unexpected text after the (define ...) form")
        if len(top.items) < 2:
            raise self.error(top, f"expected ({kind} NAME) after define")
        header = top.items[1]
        if (not isinstance(header, SList) or header.head() != kind
                or len(header.items) != 2):
            raise self.error(header, f"expected ({kind} NAME)")
        sections = []
        for node in top.items[2:]:
            if not isinstance(node, SList) or not (node.head() or "").startswith(":"):
                raise self.error(node, "unexpected token: expected a section like (:init ...)")
            sections.append(node)
        return self._symbol(header.items[1], f"a {kind} name"), sections

    # -- domain --------------------------------------------------------------

    def read_domain(self, nodes: list[Node], file: str) -> None:
        self.file = file
        name, sections = self._define(nodes, "domain")
        self.task.domain = name.name
        known = (":requirements", ":types", ":constants", ":predicates",
                 ":action", ":exogenous")
        seen: set[str] = set()
        for section in sections:
            key = section.head() or ""
            if key not in known:
                raise self.error(section, f"unknown domain section {key} "
                                 f"(expected one of {', '.join(known)})")
            if key in seen and key not in (":action", ":exogenous"):
                raise self.error(section, f"duplicate section {key}")
            seen.add(key)
        by_key = {s.head(): s for s in sections}
        if ":requirements" in by_key:
            for item in by_key[":requirements"].items[1:]:
                self.task.requirements.add(self._symbol(item, "a requirement").name)
        if ":types" in by_key:
            self._types(by_key[":types"])
        if ":constants" in by_key:
            self._objects(by_key[":constants"], "constant")
        if ":predicates" in by_key:
            self._predicates(by_key[":predicates"])
        for section in sections:
            if section.head() in (":action", ":exogenous"):
                self._action_schema(section)

    def _types(self, section: SList) -> None:
        parent = self.task.parent
        declared: set[str] = set()
        entries = self._typed_list(section.items[1:], "type")
        for sym, sup in entries:
            name = self._name(sym, "type", emitted=False)
            if name in declared:
                raise self.error(sym, f"duplicate type {name}")
            declared.add(name)
            if name != "object":
                parent[name] = sup
        for sup in list(parent.values()):  # parents are declared by their use
            if sup != "object":
                parent.setdefault(sup, "object")
        for sym, _ in entries:
            typ, seen = sym.name, set()
            while typ in parent:
                if typ in seen:
                    raise self.error(sym, f"cyclic type hierarchy at {sym.name}")
                seen.add(typ)
                typ = parent[typ]

    def _objects(self, section: SList, what: str) -> None:
        for sym, typ in self._typed_list(section.items[1:], what):
            name = self._name(sym, what)
            if name in self.task.objects:
                raise self.error(sym, f"duplicate {what} {name} (already declared)")
            if typ != "object":  # a type named by an object is declared by that use
                self.task.parent.setdefault(typ, "object")
            self.task.objects[name] = typ

    def _declare_predicate(self, sym: Node, types: tuple[str, ...]) -> None:
        name = self._name(sym, "predicate")
        if name in self.task.predicates:
            raise self.error(sym, f"duplicate predicate {name}")
        self.task.predicates[name] = types
        self.task.predicate_pos[name] = self.pos(sym)

    def _predicates(self, section: SList) -> None:
        for node in section.items[1:]:
            if not isinstance(node, SList) or not node.items:
                raise self.error(node, "expected a predicate declaration (p ?x - type ...)")
            params = self._typed_list(node.items[1:], "variable")
            for var, _ in params:
                if not var.name.startswith("?"):
                    raise self.error(var, f"expected a variable like ?x, found {var.name}")
            self._declare_predicate(node.items[0], tuple(t for _, t in params))

    def _signature(self, sym: Symbol) -> tuple[str, ...]:
        name = sym.name
        if name in self.task.predicates:
            return self.task.predicates[name]
        if name.startswith("mon_") and name[4:] in self.task.predicates:
            # the monitoring pseudo-fluent of a predicate needs no declaration
            self._declare_predicate(sym, self.task.predicates[name[4:]])
            return self.task.predicates[name]
        raise self.error(sym, f"unknown predicate {name}")

    def _action_schema(self, section: SList) -> None:
        exogenous = section.head() == ":exogenous"
        if len(section.items) < 2:
            raise self.error(section, "expected an action name")
        sym = section.items[1]
        name = self._name(sym, "action")
        if any(a.name == name for a in self.task.actions):
            raise self.error(sym, f"duplicate action {name}")
        self._action = name
        fields: list[tuple[Symbol, list[Node]]] = []
        requestable = False
        for item in section.items[2:]:
            if isinstance(item, Symbol) and item.name == ":requestable":
                if not exogenous:
                    raise self.error(item, ":requestable marks an exogenous action: "
                                     "expected it in (:exogenous ...)")
                requestable = True
                fields.append((item, []))
                continue
            if isinstance(item, Symbol) and item.name.startswith(":"):
                if item.name not in _ACTION_FIELDS:
                    raise self.error(item, f"unknown action field {item.name} "
                                     f"(expected one of {', '.join(_ACTION_FIELDS)})")
                fields.append((item, []))
            elif not fields:
                raise self.error(item, "unexpected token: expected a field like :effect")
            else:
                fields[-1][1].append(item)
        scope: dict[str, str] = {}
        params = [v for k, v in fields if k.name == ":parameters"]
        if len(params) > 1:
            raise self.error(section, "duplicate :parameters")
        if params:
            if len(params[0]) != 1 or not isinstance(params[0][0], SList):
                raise self.error(section, "expected :parameters (?x - type ...)")
            for var, typ in self._typed_list(params[0][0].items, "variable"):
                if not var.name.startswith("?") or len(var.name) < 2:
                    raise self.error(var, f"expected a variable like ?x, found {var.name}")
                if var.name in scope:
                    raise self.error(var, f"duplicate parameter {var.name}")
                scope[var.name] = typ
        pre: list[Lit] = []
        effects: list[EffectProp] = []
        observes: list[Atom] = []
        monitors: list[tuple[Atom, Node]] = []
        duration: tuple[int, int] | None = None
        for key, values in fields:
            if key.name == ":parameters":
                continue
            if key.name == ":requestable":
                if values:
                    raise self.error(values[0], "unexpected token: :requestable takes no value")
                continue
            if not values:
                raise self.error(key, f"expected a value after {key.name}")
            if key.name == ":effect":
                effects += self._flat_effect(values, scope)
                continue
            if len(values) != 1:
                raise self.error(values[1], f"unexpected token: {key.name} takes one value")
            if key.name in (":precondition", ":executable"):
                pre += self._cond(values[0], scope)
            elif key.name == ":observe":
                observes.append(self._atom(values[0], scope))
            elif key.name == ":duration":
                if duration is not None:
                    raise self.error(key, "duplicate :duration")
                duration = self._duration(values[0])
            else:
                monitors.append((self._atom(values[0], scope), values[0]))
        for atom, node in monitors:  # :monitor f == :observe f plus the effect mon_f
            mon = Symbol("mon_" + atom.pred, node.line, node.column)
            self._signature(mon)
            observes.append(atom)
            effects.append(EffectProp((), Lit(Atom(mon.name, atom.args))))
        self.task.actions.append(ActionSchema(
            name, tuple(scope.items()), pre, effects, observes, exogenous, self.pos(section),
            duration, requestable))

    # -- durations and deadlines (seconds) ------------------------------------------

    def _seconds(self, node: Node, what: str) -> int:
        """A whole number of seconds, 0..MAX_SECONDS."""
        if not isinstance(node, Symbol):
            raise self.error(node, f"expected {what} (whole seconds), found a list")
        text = node.name
        if not _INTEGER.match(text):
            if _NUMBER.match(text) and text.startswith("-"):
                raise self.error(node, f"negative {what} {text}: expected whole seconds >= 0")
            if _NUMBER.match(text):
                raise self.error(node, f"non-integer {what} {text}: expected whole seconds")
            raise self.error(node, f"expected {what} in whole seconds, found '{text}'")
        value = int(text)
        if value > MAX_SECONDS:
            raise self.error(node, f"{what} {text} is too large (at most {MAX_SECONDS} s)")
        return value

    def _duration(self, node: Node) -> tuple[int, int]:
        """``:duration D`` or ``:duration (MIN MAX)`` -> (min, max)."""
        if isinstance(node, Symbol):
            value = self._seconds(node, "duration")
            return value, value
        if len(node.items) != 2:
            raise self.error(node, "expected :duration D or :duration (MIN MAX)")
        low = self._seconds(node.items[0], "duration")
        high = self._seconds(node.items[1], "duration")
        if low > high:
            raise self.error(node, f"duration interval ({low} {high}): MIN exceeds MAX")
        return low, high

    # -- conditions, effects, literals ------------------------------------------

    def _flat_effect(self, values: list[Node], scope: dict[str, str]) -> list[EffectProp]:
        """``:effect EFFECT`` or the seed's flat ``:effect when COND EFFECT``."""
        if isinstance(values[0], Symbol) and values[0].name == "when":
            if len(values) != 3:
                raise self.error(values[0], "expected :effect when COND EFFECT")
            return self._effect(values[2], scope, self._cond(values[1], scope))
        if len(values) != 1:
            raise self.error(values[1], "unexpected token: :effect takes one effect")
        return self._effect(values[0], scope, [])

    def _effect(self, node: Node, scope: dict[str, str] | None,
                conds: list[Lit]) -> list[EffectProp]:
        if isinstance(node, SList) and node.head() == "and":
            return [ep for item in node.items[1:] for ep in self._effect(item, scope, conds)]
        if isinstance(node, SList) and node.head() == "when":
            if len(node.items) != 3:
                raise self.error(node, "expected (when COND EFFECT)")
            inner = conds + self._cond(node.items[1], scope)
            return self._effect(node.items[2], scope, inner)
        return [EffectProp(tuple(conds), self._literal(node, scope))]

    def _cond(self, node: Node, scope: dict[str, str] | None) -> list[Lit]:
        if isinstance(node, SList) and node.head() == "and":
            return [lit for item in node.items[1:] for lit in self._cond(item, scope)]
        return [self._literal(node, scope)]

    def _literal(self, node: Node, scope: dict[str, str] | None) -> Lit:
        if isinstance(node, SList) and node.head() == "not":
            if len(node.items) != 2:
                raise self.error(node, "expected (not (p ...))")
            return Lit(self._atom(node.items[1], scope), False, self.pos(node))
        return Lit(self._atom(node, scope), True, self.pos(node))

    def _atom(self, node: Node, scope: dict[str, str] | None) -> Atom:
        if not isinstance(node, SList) or not node.items:
            raise self.error(node, "expected an atom like (p ?x)")
        sym = self._symbol(node.items[0], "a predicate name")
        if sym.name in RESERVED:
            raise self.error(sym, f"({sym.name} ...) is not supported here: expected a literal")
        types = self._signature(sym)
        args = node.items[1:]
        if len(args) != len(types):
            raise self.error(node, f"wrong arity: {sym.name} takes {len(types)} "
                             f"argument(s), found {len(args)}")
        terms = (self._term(a, scope, t) for a, t in zip(args, types, strict=True))
        return Atom(sym.name, tuple(terms))

    def _term(self, node: Node, scope: dict[str, str] | None, typ: str) -> str:
        name = self._symbol(node, "a variable or an object name").name
        if name.startswith("?"):
            if scope is None:
                raise self.error(node, f"variable {name} in the problem: expected an object")
            if name not in scope:
                raise self.error(node, f"variable {name} is not among the parameters "
                                 f"of action {self._action}")
            return name
        if name not in self.task.objects:
            what = "object or constant" if scope is None else "constant"
            raise self.error(node, f"undeclared {what} {name}")
        self._arg_types.append((name, typ, self.pos(node)))
        return name

    # -- problem -------------------------------------------------------------

    def read_problem(self, nodes: list[Node], file: str) -> None:
        self.file = file
        _, sections = self._define(nodes, "problem")
        # :hidden (CLG): the true states of a world, for hapx.worlds.world, not for planning
        known = (":domain", ":requirements", ":objects", ":init", ":goal", ":maintain",
                 ":deadline", ":hidden")
        for section in sections:
            if section.head() not in known:
                raise self.error(section, f"unknown problem section {section.head()} "
                                 f"(expected one of {', '.join(known)})")
        self.task.hidden = any(s.head() == ":hidden" for s in sections)
        domains = [s for s in sections if s.head() == ":domain"]
        if not domains:
            raise self.error(nodes[0], "missing (:domain NAME)")
        for section in domains:
            if len(section.items) != 2:
                raise self.error(section, "expected (:domain NAME)")
            name = self._symbol(section.items[1], "a domain name")
            if name.name != self.task.domain:  # a typo of several public benchmarks
                self.warnings.append(f"{self.file}:{name.line}:{name.column}: warning: "
                                     f"problem is for domain {name.name}, but the domain "
                                     f"file defines {self.task.domain}")
        for section in sections:
            if section.head() == ":objects":
                self._objects(section, "object")
        for typ, pos in self._type_uses:
            if typ != "object" and typ not in self.task.parent:
                raise InputError.at(pos, f"undeclared type {typ}")
        for section in sections:
            if section.head() == ":init":
                for item in section.items[1:]:
                    self._init(item)
            elif section.head() == ":goal":
                self._goal(section)
            elif section.head() == ":maintain":
                if len(section.items) != 2:
                    raise self.error(section, "expected (:maintain COND)")
                self._goals("mGoal", section.items[1])
            elif section.head() == ":deadline":
                self._deadline(section)
            elif section.head() == ":requirements":
                for item in section.items[1:]:
                    self.task.requirements.add(self._symbol(item, "a requirement").name)
        for obj, typ, pos in self._arg_types:
            if not self.task.is_subtype(self.task.objects[obj], typ):
                raise InputError.at(pos, f"{obj} is of type {self.task.objects[obj]}, "
                                    f"but a {typ} is expected here")

    def _init(self, node: Node) -> None:
        kind = node.head() if isinstance(node, SList) else None
        if isinstance(node, SList) and kind == "and":
            for item in node.items[1:]:
                self._init(item)
        elif isinstance(node, SList) and kind in ("oneof", "or"):
            lits = []
            for member in node.items[1:]:
                head = member.head() if isinstance(member, SList) else None
                if head in RESERVED and head != "not":
                    raise self.error(member, f"unsupported: a member of ({kind} ...) "
                                     "must be a literal")
                lits.append(self._literal(member, None))
            self.task.init.append(InitFact(kind, tuple(lits), self.pos(node)))
        elif isinstance(node, SList) and kind == "unknown":
            if len(node.items) != 2:
                raise self.error(node, "expected (unknown (p ...))")
            lit = Lit(self._atom(node.items[1], None))
            self.task.init.append(InitFact("unknown", (lit,), self.pos(node)))
        else:
            self.task.init.append(InitFact("lit", (self._literal(node, None),), self.pos(node)))

    def _goal(self, section: SList) -> None:
        values = list(section.items[1:])
        kind = "sGoal"  # plain (:goal COND) is strong, as in contingent PDDL
        strength = values[0] if values else None
        if isinstance(strength, Symbol):
            values.pop(0)
            if strength.name not in ("weak", "strong"):
                raise self.error(strength, "expected weak, strong or a condition")
            kind = "goal" if strength.name == "weak" else "sGoal"
        if len(values) != 1:
            raise self.error(section, "expected (:goal [weak|strong] COND)")
        self._goals(kind, values[0])

    def _deadline(self, section: SList) -> None:
        """``(:deadline G S)``: each literal of G known within S seconds."""
        if len(section.items) != 3:
            raise self.error(section, "expected (:deadline LITERAL SECONDS)")
        seconds = self._seconds(section.items[2], "deadline")
        self.task.deadlines += [Deadline(lit, seconds, lit.pos or self.pos(section))
                                for lit in self._cond(section.items[1], None)]

    def _goals(self, kind: str, node: Node) -> None:
        self.task.goals += [Goal(kind, lit, lit.pos or self.pos(node))
                            for lit in self._cond(node, None)]
