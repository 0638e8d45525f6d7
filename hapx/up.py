"""hapx as a Unified Planning engine (SPEC §6): ``OneshotPlanner(name="hapx")``.

    from unified_planning.shortcuts import OneshotPlanner
    import hapx.up  # registers the engine "hapx"
    with OneshotPlanner(name="hapx") as planner:
        result = planner.solve(problem)  # a ContingentProblem -> a ContingentPlan

The problem goes from UP's objects straight to the facts of SPEC §2 (``UPFacts``; no
PDDL text in between), named as the translator names them (translator/ground.py):
constants lower-case with ``-`` as ``_``, a ground action ``name(arg,...)``, effect
propositions ``ep(ACTION,I)``, literals ``F`` or ``neg(F)``.  As in the translator, a
fluent that no action changes or senses, no initial constraint leaves open and whose
name does not start with ``ab_`` is static: evaluated away while grounding.

The initial state is UP's: a fluent with a value (explicit, or its fluent's default)
is known; a fluent of a ``oneof``/``or``/``unknown`` constraint (a hidden fluent) is
unknown, its constraints are ``oneof/2`` and ``orClause/2`` (``unknown`` adds no
constraint); a fluent without any value (UP's UNDEFINED_INITIAL_SYMBOLIC) is unknown,
hapx's open world.  Goals are strong (``sGoal/1``: known in every leaf) unless the
engine option ``weak`` is set (``goal/1``: known in at least one leaf).

Engine options (``OneshotPlanner(name="hapx", params={...})``): ``max_horizon``
(default 40), ``horizon`` (exactly this one), ``weak`` (default False),
``max_actions`` (actions per step, default 1: UP's plan nodes are sequential; 0 = no
bound, the actions of one step are then serialised, sensing first), ``max_branch``
(splits of a one-shot/weak plan, default 7).  ``solve(problem, timeout=S)`` bounds the
search (hapx's ``time_limit``).

The plan: every occurrence is a ``ContingentPlanNode``; a node of a sensing action at
which the plan splits has one child per result, labelled ``{fluent: TRUE}`` (the
parent branch of the split) and ``{fluent: FALSE}`` (the child branch); every other
node has one child labelled ``{}``.  A branch ends where its path ends (a weak plan's
leaf may not reach the goal: ``result.metrics`` has the counts).  The plan object of
SPEC §3 that hapx returned is ``planner.last_plan``.

``HapxController`` is the online controller (hapx.control.path_control) for a UP problem, driven by
the caller: ``next_action()`` gives the next action instance, ``observe(...)`` tells
the result of a sensing action.
"""

from __future__ import annotations

import queue
import re
import threading
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import IO, Any

import unified_planning as up
import unified_planning.engines.mixins as mixins
from unified_planning.engines import Credits, Engine, PlanGenerationResult
from unified_planning.engines.results import PlanGenerationResultStatus as Status
from unified_planning.exceptions import (
    UPProblemDefinitionError,
    UPUnsupportedProblemTypeError,
    UPUsageError,
)
from unified_planning.model import FNode, ProblemKind
from unified_planning.plans import ActionInstance, ContingentPlan, ContingentPlanNode

from translator.pddl import asp

__all__ = ["HapxController", "HapxPlanner", "UPFacts", "plan_to_contingent", "register"]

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


def _unsupported(kind: ProblemKind) -> str:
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


# ---------------------------------------------------------------------------
# the plan dict (SPEC §3) -> ContingentPlan


def plan_to_contingent(plan: dict, mapping: UPFacts) -> ContingentPlan:
    """The UP plan of a SPEC §3 plan object (status "plan")."""
    env = mapping.problem.environment
    em = env.expression_manager
    parent: dict[int, tuple[int, int]] = {}  # child branch -> (parent, split step)
    splits: dict[tuple[int, int], tuple[int, str]] = {}  # (step, parent) -> (child, literal)
    for br in plan.get("branches", []):
        parent[br["child"]] = (br["parent"], br["step"])
        if br.get("literal") is None:
            raise UPUsageError(f"hapx: a split without a sensing result: {br}")
        if (br["step"], br["parent"]) in splits:
            raise UPUsageError(f"hapx: two splits of branch {br['parent']} at step "
                               f"{br['step']}")
        splits[(br["step"], br["parent"])] = (br["child"], br["literal"])
    acts: dict[tuple[int, int], list[str]] = {}  # (step, owner branch) -> actions
    for occ in plan.get("occurrences", []):
        if occ["action"] in mapping.actions:  # not an exogenous occurrence
            acts.setdefault((occ["step"], occ["branch"]), []).append(occ["action"])
    horizon = int(plan.get("horizon") or 0)

    def owner(b: int, t: int) -> int:
        while b in parent and t <= parent[b][1]:
            b = parent[b][0]
        return b

    reads, writes = _reads_writes(mapping.facts)

    def ordered(b: int, t: int) -> list[str]:
        """The actions at step t on branch b's path, one after the other, in an order
        in which each sees the state it saw in the step: an action that changes what
        another reads (its executability conditions, the conditions of its effects,
        what it senses) comes after it.  Among those free to go, the one sensing the
        split's fluent first, then the other sensing actions, then the rest (the same
        order for a split's child at the split step as for its parent).  UPUsageError
        when no order is sound (hapx's step is parallel: plan with max_actions 1)."""
        own = owner(b, t)
        split = splits.get((t, own))
        fluent = _fluent_of(split[1]) if split else None

        def rank(a: str) -> tuple[int, str]:
            kps = mapping.kps.get(a, set())
            return (0 if fluent in kps else 1 if kps else 2, a)

        left = sorted(acts.get((t, own), []), key=rank)
        out: list[str] = []
        while left:
            # free: an action none of whose writes another remaining action reads
            free = [a for a in left
                    if not any(writes.get(a, set()) & reads.get(o, set())
                               for o in left if o != a)]
            if not free:
                raise UPUsageError(
                    f"hapx: the actions {', '.join(left)} of step {t} change what each "
                    "other reads: no sequence of them means what the parallel step "
                    "means; plan with max_actions 1")
            out.append(free[0])
            left.remove(free[0])
        if split is not None and out and fluent not in mapping.kps.get(out[0], ()):
            raise UPUsageError(
                f"hapx: at step {t} the sensing of {fluent} cannot come first (another "
                "action of the step reads what it changes); plan with max_actions 1")
        return out

    def build(b: int, t: int, k: int) -> ContingentPlanNode | None:
        while True:
            here = ordered(b, t)
            if k < len(here):
                break
            t, k = t + 1, 0
            if t >= horizon:
                return None
        term = here[k]
        node = ContingentPlanNode(mapping.action_instance(term))
        split = splits.get((t, b))
        if split is not None and k == 0 and _fluent_of(split[1]) in mapping.kps.get(term, ()):
            child, literal = split
            fluent, value = mapping.literal(literal)
            for branch, v in ((b, not value), (child, value)):
                sub = build(branch, t, k + 1)
                if sub is not None:
                    node.add_child({fluent: em.Bool(v)}, sub)
        else:
            sub = build(b, t, k + 1)
            if sub is not None:
                node.add_child({}, sub)
        return node

    root = build(0, 0, 0)
    return ContingentPlan(root, env)


def _reads_writes(facts: str) -> tuple[dict[str, set[str]], dict[str, set[str]]]:
    """Action -> the fluents it reads (executability conditions, conditions of its
    effect propositions, what it senses), and -> the fluents its effects change."""
    from hapx.solver.solve import facts_of

    read = facts_of(facts)
    reads: dict[str, set[str]] = {}
    writes: dict[str, set[str]] = {}
    owner = {str(e): str(a) for a, e in read.args("hasEP", 2)}
    for a, lit in read.args("hasPre", 2):
        reads.setdefault(str(a), set()).add(_fluent_of(str(lit)))
    for a, f in read.args("hasKP", 2):
        reads.setdefault(str(a), set()).add(str(f))
    for e, lit in read.args("hasCond", 2):
        reads.setdefault(owner.get(str(e), ""), set()).add(_fluent_of(str(lit)))
    for e, lit in read.args("hasEff", 2):
        writes.setdefault(owner.get(str(e), ""), set()).add(_fluent_of(str(lit)))
    return reads, writes


def _fluent_of(literal: str) -> str:
    return literal[4:-1] if literal.startswith("neg(") else literal


# ---------------------------------------------------------------------------
# the engine

_CREDITS = Credits(
    "hapx",
    "the hapx authors",
    "see the hapx repository",
    "https://github.com/",
    "see the hapx repository",
    "hapx: contingent planning with sensing and postdiction (the h-approximation) in ASP.",
    "hapx translates a contingent problem into an answer-set program (clingo) whose stable "
    "models are conditional plans; knowledge is derived with inertia, causation, sensing "
    "and postdiction (Eppe, Bhatt & Dylla, LPNMR 2013).",
)

_OPTIONS = {"max_horizon", "horizon", "weak", "max_actions", "max_branch", "workers"}


class HapxPlanner(Engine, mixins.OneshotPlannerMixin):
    """The UP engine "hapx": a ContingentProblem -> a ContingentPlan (module docstring)."""

    def __init__(self, **options: Any) -> None:
        Engine.__init__(self)
        mixins.OneshotPlannerMixin.__init__(self)
        unknown = sorted(set(options) - _OPTIONS)
        if unknown:
            raise UPUsageError(f"hapx: unknown option(s) {', '.join(unknown)} "
                               f"(known: {', '.join(sorted(_OPTIONS))})")
        self.max_horizon = int(options.get("max_horizon", 40))
        horizon = options.get("horizon")
        self.horizon = None if horizon is None else int(horizon)
        self.weak = _boolean(options.get("weak", False))
        self.max_actions = int(options.get("max_actions", 1))
        self.max_branch = int(options.get("max_branch", 7))
        workers = options.get("workers")
        self.workers = None if workers is None else int(workers)
        self.last_plan: dict | None = None  # the SPEC §3 plan object of the last solve
        self.last_facts: UPFacts | None = None
        self._checked = False

    @property
    def name(self) -> str:
        return ENGINE_NAME

    @staticmethod
    def supported_kind() -> ProblemKind:
        return SUPPORTED_KIND

    @staticmethod
    def supports(problem_kind: ProblemKind) -> bool:
        return problem_kind <= SUPPORTED_KIND

    @staticmethod
    def get_credits(**kwargs: Any) -> Credits | None:
        return _CREDITS

    def solve(self, problem: Any, heuristic: Any = None, timeout: float | None = None,
              output_stream: IO[str] | None = None, warm_start_plan: Any = None,
              **kwargs: Any) -> PlanGenerationResult:
        """UP's solve, with UP's check of the problem kind saying which features hapx
        does not support: with ``error_on_failed_checks`` (an engine UP chose by kind)
        UPUsageError, otherwise (an engine chosen by name) a warning and the result
        UNSUPPORTED_PROBLEM; with ``skip_checks`` that result alone."""
        self._checked = False
        if not self.skip_checks:
            kind = problem.kind
            if not self.supports(kind):
                if self.error_on_failed_checks:
                    raise UPUsageError(_unsupported(kind))
                import warnings

                warnings.warn(_unsupported(kind), stacklevel=2)
                return self._unsupported_result(kind)
            self._checked = True  # _solve need not compute the kind again
        return super().solve(problem, heuristic, timeout, output_stream, warm_start_plan,
                             **kwargs)

    def _unsupported_result(self, kind: ProblemKind) -> PlanGenerationResult:
        return PlanGenerationResult(Status.UNSUPPORTED_PROBLEM, None, self.name,
                                    log_messages=[_log(_unsupported(kind))])

    def _solve(self, problem: Any, heuristic: Any = None, timeout: float | None = None,
               output_stream: IO[str] | None = None) -> PlanGenerationResult:
        from hapx.api import plan_facts

        if heuristic is not None:
            import warnings

            warnings.warn("hapx does not use a heuristic function", stacklevel=2)
        checked, self._checked = self._checked, False
        if not checked:  # skip_checks: UP's usual answer
            kind = problem.kind
            if not self.supports(kind):
                return self._unsupported_result(kind)
        mapping = UPFacts(problem, weak=self.weak)
        self.last_facts = mapping
        if mapping.unsolvable:
            return PlanGenerationResult(Status.UNSOLVABLE_PROVEN, None, self.name,
                                        log_messages=[_log(mapping.unsolvable)])

        def progress(text: str) -> None:
            if output_stream is not None:
                output_stream.write(text + "\n")

        plan = plan_facts(
            mapping.facts,
            horizon=self.horizon,
            max_horizon=self.max_horizon,
            max_branch=self.max_branch,
            max_actions=self.max_actions,
            weak=self.weak,
            time_limit=timeout,
            progress=progress,
            workers=self.workers,
        )
        self.last_plan = plan
        status = plan.get("status")
        metrics = {"horizon": str(plan.get("horizon"))}
        if status == "plan":
            leaves = plan.get("leaves", [])
            metrics |= {
                "strength": str(plan.get("strength")),
                "actions": str(plan.get("actions")),
                "leaves": str(len(leaves)),
                "goal_leaves": str(sum(1 for leaf in leaves if leaf["goal"])),
            }
            return PlanGenerationResult(Status.SOLVED_SATISFICING,
                                        plan_to_contingent(plan, mapping), self.name,
                                        metrics=metrics)
        if status == "timeout":
            return PlanGenerationResult(Status.TIMEOUT, None, self.name, metrics=metrics)
        # no plan up to the horizon bound: not a proof that there is none
        return PlanGenerationResult(Status.UNSOLVABLE_INCOMPLETELY, None, self.name,
                                    metrics=metrics)


def _boolean(value: Any) -> bool:
    if isinstance(value, str):  # params from a configuration file are strings
        return value.strip().lower() in ("1", "true", "yes", "weak")
    return bool(value)


def _log(message: str) -> Any:
    from unified_planning.engines.results import LogLevel, LogMessage

    return LogMessage(LogLevel.INFO, message)


# ---------------------------------------------------------------------------
# online control


class _CallerWorld:
    """hapx.worlds.world.World fed by the caller of ``HapxController``: ``execute`` hands the
    actions over and, for a sensing action, waits until the caller observed it."""

    takes_time = False

    def __init__(self, mapping: UPFacts) -> None:
        self.mapping = mapping
        self.to_caller: queue.Queue = queue.Queue()
        self.from_caller: queue.Queue = queue.Queue()
        self.closed = False

    def monitor(self, step: int) -> list[str]:
        return []  # no monitoring: UP has no monitoring actions

    def execute(self, step: int, actions: list[str]) -> Any:
        from hapx.worlds.world import Outcome, WorldError

        if self.closed:
            raise WorldError("the controller was closed")
        if not actions:
            return Outcome()
        sensed: list[str] = []
        for action in actions:
            kps = sorted(self.mapping.kps.get(action, ()))  # its hasKP facts
            self.to_caller.put(("act", step, action, kps))
            if kps:
                got = self.from_caller.get()
                if got is None:
                    raise WorldError("the controller was closed")
                sensed += got
        return Outcome(sensed=sensed)

    def state(self, step: int) -> frozenset[str]:
        raise NotImplementedError("the caller's world has no ground truth here")


class HapxController:
    """Online control of a UP problem: hapx.control.path_control.OnlineController (path plans from
    the knowledge state, postdiction, re-planning) in a thread, with a world that the
    caller feeds.

        ctl = HapxController(problem)
        while (action := ctl.next_action()) is not None:
            ...execute action...
            if ctl.pending:               # a sensing action: tell what it sensed
                ctl.observe(fluent_exp)   # or Not(fluent_exp), or {fluent_exp: False}
        ctl.goal_reached, ctl.events

    ``next_action()`` returns the next ``ActionInstance`` (one a step), or None when the
    run is over (``goal_reached``; otherwise ``failure`` says why).  After a sensing
    action, ``observe`` must tell the value of every fluent it senses before the next
    ``next_action()``.  ``events`` are the controller's events (SPEC §3, ``online
    --json``: plan, exec, sensed, postdicted, goal / failed).  Options: ``max_horizon``
    (steps ahead of each path, default 20), ``time_limit`` (seconds for the whole run,
    the caller's time included; default one day), ``max_actions`` (default 1)."""

    def __init__(self, problem: Any, *, max_horizon: int = 20, time_limit: float = 86400.0,
                 max_actions: int = 1,
                 on_event: Callable[[dict], None] | None = None) -> None:
        from hapx.control.path_control import OnlineController
        from hapx.control.settings import Settings

        kind = problem.kind
        if not HapxPlanner.supports(kind):
            raise UPUsageError(_unsupported(kind))
        self.mapping = UPFacts(problem)
        self.events: list[dict] = []
        self._on_event = on_event
        self.world = _CallerWorld(self.mapping)
        settings = Settings(max_horizon=max_horizon, max_actions=max_actions, think=False,
                            budget=time_limit)
        self.controller = OnlineController(self.mapping.facts, self.world, settings,
                                           self._event)
        self.final: dict | None = None
        self.pending: list[str] = []  # fluents (hapx terms) still to observe
        self._observed: list[str] = []
        self._error: BaseException | None = None
        self._thread: threading.Thread | None = None

    def _event(self, event: dict) -> None:
        self.events.append(event)
        if self._on_event is not None:
            self._on_event(event)

    def _run(self) -> None:
        try:
            self.world.to_caller.put(("end", self.controller.run()))
        except BaseException as exc:  # handed to the caller's thread
            self.world.to_caller.put(("error", exc))

    def next_action(self) -> ActionInstance | None:
        """The next action to execute, or None when the run is over."""
        if self.pending:
            raise UPUsageError(f"hapx: observe {', '.join(self.pending)} first")
        if self.final is not None:
            return None
        if self._thread is None:
            self._thread = threading.Thread(target=self._run, daemon=True, name="hapx-online")
            self._thread.start()
        got = self.world.to_caller.get()
        if got[0] == "error":
            self.final = {"event": "failed", "reason": repr(got[1])}
            raise got[1]
        if got[0] == "end":
            self.final = got[1]
            self._thread.join()
            return None
        _, _step, action, kps = got
        self.pending = list(kps)
        self._observed = []
        return self.mapping.action_instance(action)

    def observe(self, observation: Any, value: bool | None = None) -> None:
        """What the last sensing action sensed: a fluent expression (true), its ``Not``
        (false), a fluent expression and ``value``, a dict {fluent expression: value},
        a bool (the value of the one fluent it senses), or a hapx literal
        (``"open(d1)"``, ``"neg(open(d1))"``)."""
        if not self.pending:
            raise UPUsageError("hapx: nothing to observe (the last action senses nothing)")
        lits: list[str] = []
        if isinstance(observation, bool):
            if len(self.pending) != 1:
                raise UPUsageError(f"hapx: which fluent? {', '.join(self.pending)}")
            f = self.pending[0]
            lits.append(f if observation else f"neg({f})")
        elif isinstance(observation, str):
            lits.append(observation)
        elif isinstance(observation, Mapping):
            for fexp, v in observation.items():
                v = v.bool_constant_value() if isinstance(v, FNode) else bool(v)
                lits.append(self.mapping.hapx_literal(fexp, v))
        else:
            lits.append(self.mapping.hapx_literal(observation,
                                                  True if value is None else bool(value)))
        for lit in lits:
            f = _fluent_of(lit)
            if f not in self.pending:
                raise UPUsageError(f"hapx: {f} is not sensed now (expected "
                                   f"{', '.join(self.pending)})")
            self.pending.remove(f)
            self._observed.append(lit)
        if not self.pending:
            self.world.from_caller.put(list(self._observed))

    @property
    def done(self) -> bool:
        return self.final is not None

    @property
    def goal_reached(self) -> bool:
        return self.final is not None and self.final.get("event") == "goal"

    @property
    def failure(self) -> str | None:
        if self.final is None or self.final.get("event") == "goal":
            return None
        return str(self.final.get("reason"))

    def close(self) -> None:
        """End a run that is not over (the controller fails: "the controller was closed")."""
        self.world.closed = True
        self.world.from_caller.put(None)
        if self._thread is not None and self.final is None:
            while True:
                got = self.world.to_caller.get()
                if got[0] in ("end", "error"):
                    self.final = got[1] if got[0] == "end" else {"event": "failed",
                                                                   "reason": repr(got[1])}
                    break
            self._thread.join()

    def __enter__(self) -> HapxController:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


# ---------------------------------------------------------------------------
# registration


def register() -> None:
    """Register the engine "hapx" with UP's default environment (once)."""
    factory = up.environment.get_environment().factory
    if ENGINE_NAME not in factory.engines:
        factory.add_engine(ENGINE_NAME, __name__, "HapxPlanner")


register()
