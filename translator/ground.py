"""Grounding of a ``Task`` and emission of the facts of SPEC §2.

Static predicates (no action changes them, nobody observes them, the problem
leaves none of their atoms open) are closed world from ``:init`` and are
evaluated away here; only fluents reach the facts.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterator

from .errors import InputError
from .pddl import ActionSchema, Atom, Lit, Task, asp

MAX_CLOSED_ATOMS = 1_000_000  # per predicate, for the closed-world init


def fluent_predicates(task: Task) -> set[str]:
    """Predicates that are fluents in the sense of SPEC §1."""
    fluents = {p for p in task.predicates if asp(p).startswith("ab_")}
    for action in task.actions:
        fluents |= {ep.effect.atom.pred for ep in action.effects}
        fluents |= {atom.pred for atom in action.observes}
    for fact in task.init:
        if fact.kind != "lit":
            fluents |= {lit.atom.pred for lit in fact.lits}
    return fluents


def atom_term(atom: Atom) -> str:
    if not atom.args:
        return asp(atom.pred)
    return f"{asp(atom.pred)}({','.join(asp(a) for a in atom.args)})"


def lit_term(lit: Lit) -> str:
    return atom_term(lit.atom) if lit.positive else f"neg({atom_term(lit.atom)})"


def _substitute(lit: Lit, binding: dict[str, str]) -> Lit:
    args = tuple(binding.get(a, a) for a in lit.atom.args)
    return Lit(Atom(lit.atom.pred, args), lit.positive)


class Grounder:
    def __init__(self, task: Task) -> None:
        self.task = task
        self.fluents = fluent_predicates(task)
        self.true_statics = {fact.lits[0].atom for fact in task.init
                             if fact.kind == "lit" and fact.lits[0].positive
                             and fact.lits[0].atom.pred not in self.fluents}
        self._members: dict[str, list[str]] = {}

    def is_fluent(self, lit: Lit) -> bool:
        return lit.atom.pred in self.fluents

    def holds(self, lit: Lit) -> bool:
        """Truth of a ground static literal."""
        return (lit.atom in self.true_statics) == lit.positive

    def members(self, typ: str) -> list[str]:
        """Constants and objects of type ``typ`` or one of its subtypes."""
        if typ not in self._members:
            self._members[typ] = [o for o, t in self.task.objects.items()
                                  if self.task.is_subtype(t, typ)]
        return self._members[typ]

    def bindings(self, action: ActionSchema) -> Iterator[dict[str, str]]:
        """Parameter bindings under which every static precondition holds.

        Each static precondition is checked as soon as its last variable is
        bound, so that e.g. ``(adj ?i ?j)`` prunes before the product grows.
        """
        order = {var: i + 1 for i, (var, _) in enumerate(action.params)}
        due: list[list[Lit]] = [[] for _ in range(len(order) + 1)]
        for lit in action.pre:
            if not self.is_fluent(lit):
                due[max((order[a] for a in lit.atom.args if a in order), default=0)].append(lit)

        def ok(level: int, binding: dict[str, str]) -> bool:
            return all(self.holds(_substitute(lit, binding)) for lit in due[level])

        def extend(level: int, binding: dict[str, str]) -> Iterator[dict[str, str]]:
            if level == len(action.params):
                yield dict(binding)
                return
            var, typ = action.params[level]
            for obj in self.members(typ):
                binding[var] = obj
                if ok(level + 1, binding):
                    yield from extend(level + 1, binding)
            binding.pop(var, None)

        if ok(0, {}):
            yield from extend(0, {})


def ground(task: Task, closed_init: bool | None = None) -> list[str]:
    """The sorted, deduplicated facts of ``task``."""
    g = Grounder(task)
    facts: set[str] = set()
    used: set[Atom] = set()  # fluent atoms in the facts, each gets fl/1

    def lit(literal: Lit) -> str:
        used.add(literal.atom)
        return lit_term(literal)

    effect_owner: dict[str, tuple[str, ActionSchema]] = {}  # exogenous effect -> action
    for action in task.actions:
        for binding in g.bindings(action):
            args = [binding[v] for v, _ in action.params]
            term = atom_term(Atom(action.name, tuple(args)))
            facts.add(f"a({term}).")
            if action.duration is not None:
                facts.add(f"duration({term},{action.duration[0]},{action.duration[1]}).")
            if action.exogenous:
                facts.add(f"ea({term}).")
            if action.requestable:
                facts.add(f"requestable({term}).")
            for pre in action.pre:
                if g.is_fluent(pre):
                    facts.add(f"hasPre({term},{lit(_substitute(pre, binding))}).")
            observed = {Atom(a.pred, tuple(binding.get(x, x) for x in a.args))
                        for a in action.observes}
            used |= observed
            kps = {atom_term(atom) for atom in observed}
            facts |= {f"hasKP({term},{kp})." for kp in kps}
            eps: list[tuple[frozenset[Lit], Lit]] = []
            for ep in action.effects:
                conds = [_substitute(c, binding) for c in ep.conditions]
                if not all(g.holds(c) for c in conds if not g.is_fluent(c)):
                    continue
                key = (frozenset(c for c in conds if g.is_fluent(c)),
                       _substitute(ep.effect, binding))
                if key not in eps:
                    eps.append(key)
            for i, (fluent_conds, effect) in enumerate(eps):
                ep_term = f"ep({term},{i})"
                facts.add(f"hasEP({term},{ep_term}).")
                facts.add(f"hasEff({ep_term},{lit(effect)}).")
                facts |= {f"hasCond({ep_term},{lit(c)})." for c in fluent_conds}
                # the seed's monitoring: an unconditional effect mon_f with :observe f
                name = asp(effect.atom.pred)
                if not fluent_conds and effect.positive and name.startswith("mon_"):
                    watched = atom_term(effect.atom)[4:]
                    if watched in kps:
                        facts.add(f"hasMon({term},{watched}).")
                if action.exogenous:
                    _check_disjoint(effect_owner, lit_term(effect), term, action)

    for goal in task.goals:
        if g.is_fluent(goal.lit):
            facts.add(f"{goal.kind}({lit(goal.lit)}).")
        elif not g.holds(goal.lit):
            raise InputError.at(goal.pos, f"goal can never hold: {lit_term(goal.lit)} is "
                                "static (no action changes it) and false initially")
    for deadline in task.deadlines:
        if g.is_fluent(deadline.lit):
            facts.add(f"deadline({lit(deadline.lit)},{deadline.seconds}).")
        elif not g.holds(deadline.lit):
            raise InputError.at(deadline.pos, f"deadline can never be met: "
                                f"{lit_term(deadline.lit)} is static (no action changes it) "
                                "and false initially")
    # closed world: only atoms that an action, a sensor or a goal mentions can matter
    facts |= _init_facts(g, closed_init, lit, relevant=set(used))
    facts |= {f"fl({atom_term(atom)})." for atom in used}
    # what the input language says by name (SPEC §1), said as facts, so that nothing
    # after the translator reads a name: the abnormalities (predicates ab_*) and the
    # monitoring pseudo-fluents (mon_f: while it holds, f is reported)
    terms = {atom_term(atom) for atom in used}
    for atom in used:
        name = asp(atom.pred)
        if name.startswith("ab_"):
            facts.add(f"abnormal({atom_term(atom)}).")
        if name.startswith("mon_") and atom_term(atom)[4:] in terms:
            facts.add(f"monitors({atom_term(atom)},{atom_term(atom)[4:]}).")
    return sorted(facts)


def _check_disjoint(owner: dict[str, tuple[str, ActionSchema]], effect: str,
                    term: str, action: ActionSchema) -> None:
    first, _ = owner.setdefault(effect, (term, action))
    if first != term:
        raise InputError.at(action.pos, f"exogenous actions {first} and {term} both have "
                            f"the effect {effect} (their effects must be disjoint)")


def contingent(task: Task) -> bool:
    """Whether ``task`` is contingent PDDL, whose ``:init`` is closed world (an unlisted
    fluent is false unless ``oneof``, ``or`` or ``unknown`` names it): the domain
    declares ``:contingent``, or the problem says what is not known the way CLG
    problems do (``oneof``, ``or``, ``unknown``, a ``:hidden`` section).  Otherwise the
    h-approximation's open world: an unlisted fluent is unknown."""
    return (":contingent" in task.requirements or task.hidden
            or any(fact.kind != "lit" for fact in task.init))


def _init_facts(g: Grounder, closed_init: bool | None,
                lit: Callable[[Lit], str], relevant: set[Atom]) -> set[str]:
    task = g.task
    closed = contingent(task) if closed_init is None else closed_init
    facts: set[str] = set()
    listed: dict[Atom, bool] = {}  # atom -> its listed value
    open_atoms: set[Atom] = set()  # atoms in oneof, or, unknown
    groups = {"oneof": itertools.count(), "or": itertools.count()}
    for fact in task.init:
        if fact.kind == "lit":
            literal = fact.lits[0]
            if listed.setdefault(literal.atom, literal.positive) != literal.positive:
                raise InputError.at(fact.pos, f"init lists both {atom_term(literal.atom)} "
                                    "and its negation")
            if g.is_fluent(literal):
                facts.add(f"init({lit(literal)}).")
            continue
        open_atoms |= {member.atom for member in fact.lits}
        if fact.kind in groups:
            group = next(groups[fact.kind])
            name = "oneof" if fact.kind == "oneof" else "orClause"
            facts |= {f"{name}({group},{lit(member)})." for member in fact.lits}
    if closed:
        for pred in sorted(g.fluents):
            domains = [g.members(t) for t in task.predicates[pred]]
            size = 1
            for d in domains:
                size *= len(d)
            if size > MAX_CLOSED_ATOMS:
                raise InputError.at(task.predicate_pos[pred], f"closed-world init of {pred} "
                                    f"would need {size} atoms (more than {MAX_CLOSED_ATOMS})")
            for args in itertools.product(*domains):
                atom = Atom(pred, args)
                if atom in relevant and atom not in listed and atom not in open_atoms:
                    facts.add(f"init({lit(Lit(atom, False))}).")
    return facts
