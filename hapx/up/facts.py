"""UP objects to the facts of SPEC §2: ``UPFacts`` maps a ContingentProblem, and
the problem kinds the engine supports."""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any

import unified_planning as up
from unified_planning.exceptions import (
    UPProblemDefinitionError,
    UPUnsupportedProblemTypeError,
)
from unified_planning.model import FNode, ProblemKind
from unified_planning.plans import ActionInstance

from translator.pddl import asp

ENGINE_NAME = "hapx"

_ASP_CONSTANT = re.compile(r"[a-z][a-zA-Z0-9_]*\Z")  # as translator/pddl.py


def _supported_kind() -> ProblemKind:
    kind = ProblemKind(version=2)
    kind.set_problem_class("ACTION_BASED")
    kind.set_problem_class("CONTINGENT")  # SensingAction, oneof / or / unknown constraints
    kind.set_typing("FLAT_TYPING")
    kind.set_typing("HIERARCHICAL_TYPING")
    kind.set_conditions_kind("NEGATIVE_CONDITIONS")
    kind.set_conditions_kind("EQUALITIES")  # of objects and parameters: evaluated away
    kind.set_effects_kind("CONDITIONAL_EFFECTS")
    kind.set_initial_state("UNDEFINED_INITIAL_SYMBOLIC")  # no value: unknown (open world)
    return kind


SUPPORTED_KIND = _supported_kind()


def _no(message: str) -> UPUnsupportedProblemTypeError:
    """UP's error for what hapx does not support (the kind check lets it through only
    with ``skip_checks``)."""
    return UPUnsupportedProblemTypeError(f"hapx: {message}")


def unsupported_features(kind: ProblemKind) -> list[str]:
    """The features of ``kind`` that hapx does not support (sorted)."""
    return sorted(set(kind.features) - set(SUPPORTED_KIND.features))


def unsupported_message(kind: ProblemKind) -> str:
    return (f"hapx cannot solve this problem: it has the unsupported feature(s) "
            f"{', '.join(unsupported_features(kind))} (hapx plans with boolean fluents, "
            "instantaneous and sensing actions, conditional effects, negative conditions, "
            "equalities of objects and oneof/or/unknown initial constraints)")


# ---------------------------------------------------------------------------
# UP objects -> SPEC §2 facts

Key = tuple[str, tuple[str, ...]]  # a ground fluent: UP fluent name, UP object names
Arg = tuple[str, str]  # ("p", parameter name) | ("o", object name)
TLit = tuple[bool, str, str, tuple[Arg, ...]]  # polarity, "atom" | "eq", fluent, args


@dataclass
class UPFacts:
    """The SPEC §2 facts of a UP problem, and the names back to UP's objects.

    ``facts`` (one a line, sorted, as ``translator.Translation.program``);
    ``actions``: ground action term -> (UP action, UP objects); ``fluents``: ground
    fluent term -> UP fluent expression."""

    problem: Any
    weak: bool = False
    facts: str = ""
    actions: dict[str, tuple[Any, tuple[Any, ...]]] = field(default_factory=dict)
    fluents: dict[str, FNode] = field(default_factory=dict)
    kps: dict[str, set[str]] = field(default_factory=dict)  # action -> sensed fluents
    unsolvable: str | None = None  # a goal that can never hold (static and false)

    def __post_init__(self) -> None:
        self._names: dict[str, str] = {}  # ASP constant -> UP name
        self._build()

    # -- names --------------------------------------------------------------------
    def _const(self, name: str, what: str) -> str:
        constant = asp(name)
        if not _ASP_CONSTANT.match(constant) or constant == "not":
            raise UPProblemDefinitionError(
                f"hapx: {what} name '{name}' cannot become an ASP constant "
                "(expected a letter, then letters, digits, '_' or '-')")
        other = self._names.setdefault(constant, name)
        if other != name:
            raise UPProblemDefinitionError(
                f"hapx: names '{other}' and '{name}' both become the ASP constant '{constant}'")
        return constant

    def _term(self, name: str, args: Iterable[str], what: str) -> str:
        head = self._const(name, what)
        args = [self._const(a, "object") for a in args]
        return f"{head}({','.join(args)})" if args else head

    # -- expressions ----------------------------------------------------------------
    @staticmethod
    def _arg(exp: FNode) -> Arg:
        if exp.is_parameter_exp():
            return ("p", exp.parameter().name)
        if exp.is_object_exp():
            return ("o", exp.object().name)
        raise _no(f"the argument {exp} is neither a parameter nor an object")

    def _conj(self, exp: FNode) -> list[TLit] | None:
        """A condition as a conjunction of template literals; None: constant false."""
        if exp.is_true():
            return []
        if exp.is_false():
            return None
        if exp.is_and():
            out: list[TLit] = []
            for arg in exp.args:
                part = self._conj(arg)
                if part is None:
                    return None
                out += part
            return out
        positive = True
        while exp.is_not():
            positive, exp = not positive, exp.arg(0)
        if exp.is_fluent_exp() and exp.fluent().type.is_bool_type():
            return [(positive, "atom", exp.fluent().name, tuple(self._arg(a) for a in exp.args))]
        if exp.is_equals():
            return [(positive, "eq", "", tuple(self._arg(a) for a in exp.args))]
        if exp.is_true() or exp.is_false():
            return [] if exp.is_true() == positive else None
        raise _no(f"the condition {exp} is not a conjunction of literals")

    def _atom(self, exp: FNode) -> Key:
        if not exp.is_fluent_exp() or not exp.fluent().type.is_bool_type():
            raise _no(f"{exp} is not a boolean fluent")
        return exp.fluent().name, tuple(self._arg(a)[1] for a in exp.args)

    def _literal(self, exp: FNode) -> tuple[Key, bool]:
        positive = True
        while exp.is_not():
            positive, exp = not positive, exp.arg(0)
        return self._atom(exp), positive

    # -- the facts --------------------------------------------------------------------
    def _build(self) -> None:
        p = self.problem
        contingent = isinstance(p, up.model.ContingentProblem)
        hidden: set[Key] = set()
        oneof: list[list[tuple[Key, bool]]] = []
        orclause: list[list[tuple[Key, bool]]] = []
        if contingent:
            hidden = {self._literal(f)[0] for f in p.hidden_fluents}
            oneof = [[self._literal(f) for f in group] for group in p.oneof_constraints]
            for group in p.or_constraints:
                lits = [self._literal(f) for f in group]
                # UP's unknown(f) is or(not f, f): no constraint, only unknown
                if not (len(lits) == 2 and lits[0][0] == lits[1][0]
                        and lits[0][1] != lits[1][1]):
                    orclause.append(lits)
        self._fluents_by_name = {f.name: f for f in p.fluents}
        self._objects_by_name = {o.name: o for o in p.all_objects}
        for f in p.fluents:
            if not f.type.is_bool_type():
                raise _no(f"the fluent {f.name} is not boolean")
        # which fluents are fluents (SPEC §1): changed, sensed, open, or ab_*
        dynamic = {f.name for f in p.fluents if asp(f.name).startswith("ab_")}
        dynamic |= {key[0] for key in hidden}
        for action in p.actions:
            if not isinstance(action, up.model.InstantaneousAction):
                raise _no(f"the action {action.name} is not instantaneous")
            dynamic |= {e.fluent.fluent().name for e in action.effects}
            if isinstance(action, up.model.SensingAction):
                dynamic |= {f.fluent().name for f in action.observed_fluents}
        self.dynamic = dynamic
        explicit: dict[Key, bool] = {}
        for fexp, value in p.explicit_initial_values.items():
            if not value.is_bool_constant():
                raise _no(f"the initial value {fexp} := {value} is not boolean")
            explicit[self._atom(fexp)] = value.bool_constant_value()
        defaults: dict[str, bool | None] = {}
        for f in p.fluents:
            d = p.fluents_defaults.get(f)
            defaults[f.name] = None if d is None else d.bool_constant_value()

        def initially(key: Key) -> bool | None:
            return explicit[key] if key in explicit else defaults[key[0]]

        facts: set[str] = set()
        used: set[Key] = set()

        def lit(key: Key, positive: bool) -> str:
            used.add(key)
            term = self._fluent_term(key)
            return term if positive else f"neg({term})"

        for action in p.actions:
            self._ground_action(action, initially, lit, used, facts)
        for goal in p.goals:
            conj = self._conj(goal)
            if conj is None:
                self.unsolvable = f"the goal {goal} is false"
                continue
            for positive, kind, name, args in conj:
                objs = tuple(a for _, a in args)
                if kind == "eq" or name not in dynamic:
                    truth = (objs[0] == objs[1]) if kind == "eq" else bool(initially((name, objs)))
                    if truth != positive:
                        self.unsolvable = (f"the goal {goal} can never hold: {name}{objs} is "
                                           "static (no action changes it) and false initially")
                    continue
                facts.add(f"{'goal' if self.weak else 'sGoal'}({lit((name, objs), positive)}).")
        relevant = set(used)
        for key, v in explicit.items():  # what the initial state lists, as the translator
            if key[0] in dynamic:
                facts.add(f"init({lit(key, v)}).")
        for n, group in enumerate(oneof):
            facts |= {f"oneof({n},{lit(k, pos)})." for k, pos in group}
        for n, group in enumerate(orclause):
            facts |= {f"orClause({n},{lit(k, pos)})." for k, pos in group}
        for key in relevant:  # the closed world of the defaults (contingent PDDL: false)
            if key not in explicit and key not in hidden and defaults[key[0]] is not None:
                facts.add(f"init({lit(key, bool(defaults[key[0]]))}).")
        terms = {self._fluent_term(k): k for k in used}
        facts |= {f"fl({t})." for t in terms}
        for t, key in terms.items():
            name = asp(key[0])
            if name.startswith("ab_"):
                facts.add(f"abnormal({t}).")
            if name.startswith("mon_") and t[4:] in terms:
                facts.add(f"monitors({t},{t[4:]}).")
        self.facts = "".join(f + "\n" for f in sorted(facts))

    def _fluent_term(self, key: Key) -> str:
        term = self._term(key[0], key[1], "fluent")
        if term not in self.fluents:
            fluent = self._fluents_by_name[key[0]]
            objs = [self._objects_by_name[o] for o in key[1]]
            self.fluents[term] = fluent(*objs) if objs else fluent()
        return term

    def _ground_action(
        self,
        action: Any,
        value: Callable[[Key], bool | None],
        lit: Callable[[Key, bool], str],
        used: set[Key],
        facts: set[str],
    ) -> None:
        p = self.problem
        pre: list[TLit] = []
        for cond in action.preconditions:
            part = self._conj(cond)
            if part is None:
                return
            pre += part
        effects = []
        for e in action.effects:
            if e.is_forall() or not e.is_assignment() or not e.value.is_bool_constant():
                raise _no(f"the effect {e} of {action.name} is not a literal")
            conds = self._conj(e.condition)
            if conds is None:
                continue
            tmpl = (e.value.bool_constant_value(), "atom", e.fluent.fluent().name,
                    tuple(self._arg(a) for a in e.fluent.args))
            effects.append((conds, tmpl))
        observed = []
        if isinstance(action, up.model.SensingAction):
            observed = [(True, "atom", f.fluent().name, tuple(self._arg(a) for a in f.args))
                        for f in action.observed_fluents]
        params = list(action.parameters)
        order = {prm.name: i + 1 for i, prm in enumerate(params)}

        def static(t: TLit) -> bool:
            return t[1] == "eq" or t[2] not in self.dynamic

        def level(t: TLit) -> int:
            return max((order[a] for k, a in t[3] if k == "p"), default=0)

        due: list[list[TLit]] = [[] for _ in range(len(params) + 1)]
        for t in pre:
            if static(t):
                due[level(t)].append(t)

        def ground(t: TLit, binding: Mapping[str, str]) -> tuple[str, ...]:
            return tuple(binding[a] if k == "p" else a for k, a in t[3])

        def holds(t: TLit, binding: Mapping[str, str]) -> bool:
            objs = ground(t, binding)
            truth = objs[0] == objs[1] if t[1] == "eq" else bool(value((t[2], objs)))
            return truth == t[0]

        def bindings(i: int, binding: dict[str, str]) -> Iterator[dict[str, str]]:
            if not all(holds(t, binding) for t in due[i]):
                return
            if i == len(params):
                yield dict(binding)
                return
            prm = params[i]
            if not prm.type.is_user_type():
                raise _no(f"the parameter {prm.name} of {action.name} is "
                                   "not of a user type")
            for obj in p.objects(prm.type):
                binding[prm.name] = obj.name
                yield from bindings(i + 1, binding)
            binding.pop(prm.name, None)

        for binding in bindings(0, {}):
            args = [binding[prm.name] for prm in params]
            term = self._term(action.name, args, "action")
            self.actions[term] = (action, tuple(self._objects_by_name[a] for a in args))
            facts.add(f"a({term}).")
            for t in pre:
                if not static(t):
                    facts.add(f"hasPre({term},{lit((t[2], ground(t, binding)), t[0])}).")
            kps = set()
            for t in observed:
                key = (t[2], ground(t, binding))
                used.add(key)
                kps.add(self._fluent_term(key))
            facts |= {f"hasKP({term},{kp})." for kp in kps}
            if kps:
                self.kps[term] = kps
            eps: list[tuple[frozenset[tuple[Key, bool]], tuple[Key, bool]]] = []
            for conds, eff in effects:
                if not all(holds(c, binding) for c in conds if static(c)):
                    continue
                ep_key = (frozenset(((c[2], ground(c, binding)), c[0]) for c in conds
                                    if not static(c)),
                          ((eff[2], ground(eff, binding)), eff[0]))
                if ep_key not in eps:
                    eps.append(ep_key)
            for i, (ep_conds, (atom, positive)) in enumerate(eps):
                ep = f"ep({term},{i})"
                facts.add(f"hasEP({term},{ep}).")
                facts.add(f"hasEff({ep},{lit(atom, positive)}).")
                facts |= {f"hasCond({ep},{lit(k, pos)})." for k, pos in ep_conds}
                watched = self._fluent_term(atom)[4:]
                if (not ep_conds and positive and asp(atom[0]).startswith("mon_")
                        and watched in kps):
                    facts.add(f"hasMon({term},{watched}).")

    # -- back to UP -------------------------------------------------------------------
    def action_instance(self, term: str) -> ActionInstance:
        action, objs = self.actions[term]
        return ActionInstance(action, objs)

    def literal(self, text: str) -> tuple[FNode, bool]:
        """A hapx literal (``open(d1)``, ``neg(open(d1))``) as (UP fluent, value)."""
        if text.startswith("neg(") and text.endswith(")"):
            return self.fluents[text[4:-1]], False
        return self.fluents[text], True

    def hapx_literal(self, exp: FNode, value: bool = True) -> str:
        """A UP fluent expression (or its negation) and a value as a hapx literal."""
        (key, positive) = self._literal(exp)
        term = self._fluent_term(key)
        return term if positive == value else f"neg({term})"
