"""A lower bound on the length of a path plan: relaxed reachability of knowledge.

Layer K over-approximates the literals that can be *known* K steps after the
knowledge state: every literal the state knows (about any step, or about the
initial state); the effects of possible actions whose conditions are reachable
or sensed in the same layer (causation: a sensing result about step T is known
at T+1, as is an effect applied at T); both results of a sensing action
(sensing); both signs of the conditions of an applied effect proposition
(postdiction); the members of oneof/or groups as hapx_base.lp's rules give them
from reachable literals (the last member not known false holds; in a oneof, one
member true makes the others false).  Nothing is ever deleted, so the layers only
grow; an action is possible in a layer when its executability conditions are
reachable there.  The first layer that reaches every goal literal bounds the
horizon from below; when the layers stop growing before that, no path plan exists
at any horizon (the planner is not even started).

Two things the state knows keep literals out, since knowledge is sound: the other
value of a fluent that no effect proposition changes, known of it at any step, is
never reached; and a literal whose complement is known *now* is not sensed until an
action with an effect proposition that makes it true (none of whose conditions is
out for good) is possible.  The case study after the broken door: d1 is neither
opened nor sensed open, so the bound is 7 (through d2), not 5.

This is a planning heuristic, not part of the h-approximation, and it is computed
here in Python: as a logic program (one copy of the literals per layer) it is slow
for clingo's grounder on a problem with many layers; this loop is far cheaper.  Its
soundness as a bound is tested against the planner.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable
from dataclasses import dataclass, field

from hapx.model.literal import complement, fluent_of
from hapx.model.problem import problem_of

#: How relaxed_plan's layers reached a literal: the actions that gave it (none: a
#: oneof/or group gave it) and the literals they needed for it.
Support = tuple[tuple[str, ...], list[str]]


@dataclass
class _Trace:
    """What relaxed_plan records while the layers grow: each literal's Support, and
    for a locked literal the action whose effect proposition opened it (with that
    action's executability conditions)."""

    support: dict[str, Support] = field(default_factory=dict)
    opener: dict[str, Support] = field(default_factory=dict)


def _both(lit: str) -> tuple[str, str]:
    fluent = fluent_of(lit)
    return fluent, f"neg({fluent})"


class Reachability:
    """The domain of a problem's facts, indexed once for many bounds."""

    def __init__(self, facts: str) -> None:
        problem = problem_of(facts)
        # the agent's actions, and the exogenous ones a plan may request (request.lp)
        self.actions = sorted(problem.actions)
        # the others: what an explanation may abduce (knowable, not bound)
        self.exogenous = sorted(problem.exogenous & problem.all_actions)
        every = [*self.actions, *self.exogenous]
        self.pre: dict[str, list[str]] = defaultdict(list)
        for a, lits in problem.preconditions.items():
            self.pre[a].extend(lits)
        # the fluents no effect proposition of any action (the agent's or exogenous)
        # changes: a value known of one of them is its value at every step
        self.changed = {fluent_of(ep.effect) for eps in problem.effect_propositions.values()
                        for ep in eps if ep.effect is not None}
        # per action: (conditions, effect) of each EP, the sensed fluents' literals,
        # and the literals postdiction may give (both signs of every condition)
        self.effects: dict[str, list[tuple[list[str], str]]] = {
            a: [(list(ep.conditions), ep.effect)
                for ep in problem.effect_propositions.get(a, ()) if ep.effect is not None]
            for a in every
        }
        self.senses: dict[str, set[str]] = {a: set() for a in every}
        self.postdicts: dict[str, set[str]] = {a: set() for a in every}
        for a, fluents in problem.sensors.items():
            if a in self.senses:
                for f in fluents:
                    self.senses[a] |= set(_both(f))
        for a in every:
            for conds, _ in self.effects[a]:
                for c in conds:
                    self.postdicts[a] |= set(_both(c))
        # the oneof and or groups, with hapx_base.lp's rules on them (T2): a member
        # holds when every other member is known false; in a oneof, a member known
        # true makes every other one false
        groups: dict[tuple[bool, str], set[str]] = defaultdict(set)
        for g, lits in problem.oneof.items():
            groups[(True, g)].update(lits)
        for g, lits in problem.or_clauses.items():
            groups[(False, g)].update(lits)
        self.member_of: dict[str, list[tuple[bool, list[str]]]] = defaultdict(list)
        self.negated_in: dict[str, list[list[str]]] = defaultdict(list)
        for (oneof, _), members in groups.items():
            group = sorted(members)
            for lit in group:
                self.member_of[lit].append((oneof, group))
                self.negated_in[complement(lit)].append(group)
        self.goal = problem.goal_literals

    def _close(self, reached: set[str], new: Iterable[str],
               never: frozenset[str] = frozenset(),
               support: dict[str, Support] | None = None) -> None:
        """Add ``new`` to ``reached`` and what the oneof/or groups give with it, but
        none of ``never``; ``support``: where given, each literal the groups give is
        recorded with the literals it was given from (relaxed_plan)."""
        # in name order where the supports are recorded: the first group to give a
        # literal is its support, so that a relaxed plan does not depend on the order
        # of a set (Python's string hashes differ from one process to the next)
        todo = [lit for lit in (new if support is None else sorted(new))
                if lit not in reached and lit not in never]
        reached.update(todo)

        def add(lit: str, given: list[str]) -> None:
            if lit not in reached and lit not in never:
                reached.add(lit)
                todo.append(lit)
                if support is not None:
                    support.setdefault(lit, ((), given))

        while todo:
            lit = todo.pop()
            for oneof, group in self.member_of.get(lit, ()):
                if oneof:  # the others are false
                    for other in group:
                        if other != lit:
                            add(complement(other), [lit])
            for group in self.negated_in.get(lit, ()):  # a member may be the last one left
                for member in group:
                    others = [complement(o) for o in group if o != member]
                    if all(o in reached for o in others):
                        add(member, others)

    def _never(self, known: set[str]) -> frozenset[str]:
        """A fluent no action changes keeps the value known of it: its other value can
        never be known (sound knowledge), even though sensing and postdiction are
        taken below to give both (the case study after ab_doopen(d1) is known: the
        broken door is not opened in the relaxation either)."""
        return frozenset(
            complement(lit) for lit in known
            if fluent_of(lit) not in self.changed and complement(lit) not in known
        )

    def _layer(self, reached: set[str], never: frozenset[str], locked: set[str],
               actions: list[str], trace: _Trace | None = None
               ) -> tuple[set[str], set[str]]:
        """One layer of ``actions``: the literals it adds to ``reached`` (not yet
        closed), and the locked literals an effect proposition of a possible action
        opens.  ``trace``: where given, each literal the layer adds is recorded with
        the first action (in name order) that gives it and the literals that action
        needs for it (relaxed_plan)."""
        new: set[str] = set()
        possible = [a for a in actions if all(p in reached for p in self.pre.get(a, ()))]
        opened = {e for a in possible for conds, e in self.effects[a]
                  if e in locked and not any(c in never for c in conds)}
        # what sensing in this layer tells about this very step is known at the next
        # one, in time for causation by effects applied at this step (an action that
        # senses its own condition, or a sensing action beside it, reaches the effect
        # in one step)
        sensed = {lit for a in possible for lit in self.senses[a]} - (locked - opened)
        current = set(reached)
        self._close(current, sensed, never)
        for a in possible:
            gives = set(self.postdicts[a])
            effects = {e: conds for conds, e in self.effects[a]
                       if all(c in current for c in conds)}
            gives |= set(effects)
            if trace is not None:
                self._record(trace, a, gives, effects, sensed & self.senses[a], reached,
                             opened)
            new |= gives
        new |= sensed
        return new, opened

    def _record(self, trace: _Trace, action: str, gives: set[str],
                effects: dict[str, list[str]], sensed: set[str], reached: set[str],
                opened: set[str]) -> None:
        """Record in ``trace`` how ``action`` reaches literals in this layer (the first
        action to reach one, in name order, is its support)."""
        pre = self.pre.get(action, [])
        for conds, e in self.effects[action]:
            if e in opened:
                trace.opener.setdefault(e, ((action,), [*pre, *conds]))
        for lit in sorted(gives | sensed):
            if lit in reached or lit in trace.support:
                continue
            actions: tuple[str, ...] = (action,)
            needed = [*pre, *effects.get(lit, ())]
            if lit in sensed and lit in trace.opener:  # sensed once an effect opened it
                by, before = trace.opener[lit]
                actions, needed = (action, *by), [*needed, *before]
            trace.support[lit] = (actions, needed)

    def knowable(self, known: Iterable[str]) -> frozenset[str]:
        """Every literal that may ever be known from a state that knows ``known``: the
        layers below without a goal, with the exogenous actions too (an explanation
        may abduce them and know their effects), until they stop growing (rolling.lp's
        knowable/1: the literals a later state of a run may know, when the world tells
        the truth)."""
        known = set(known)
        never = self._never(known)
        reached: set[str] = set()
        self._close(reached, known, never)
        actions = [*self.actions, *self.exogenous]
        while True:
            new, _ = self._layer(reached, never, set(), actions)
            size = len(reached)
            self._close(reached, new, never)
            if len(reached) == size:
                return frozenset(reached)

    def bound(self, known: Iterable[str], goal: Iterable[str] | None = None,
              most: int = 1000, now: Iterable[str] = ()) -> int | None:
        """The fewest steps after which every goal literal may be known, starting
        from the literals ``known`` (about any step), of which ``now`` are known about
        the present; None when no number of steps (up to ``most``) can do it."""
        return self._layers(known, goal, most, now, None)

    def relaxed_plan(self, known: Iterable[str], goal: Iterable[str] | None = None,
                     most: int = 1000, now: Iterable[str] = ()
                     ) -> tuple[int | None, frozenset[str]]:
        """``bound``'s number of steps, and the actions of a relaxed plan within it
        (none when there is no bound): from each goal literal back to what the state
        knows, through the first action (or oneof/or group) that reached each literal
        and what that needed, as FF extracts a relaxed plan.  The layers of these
        actions alone reach the goal too.  The planner's search heuristic tries them
        first (encodings/hint.lp)."""
        trace = _Trace()
        goal = list(self.goal if goal is None else goal)
        k = self._layers(known, goal, most, now, trace)
        if k is None:
            return None, frozenset()
        plan: set[str] = set()
        seen: set[str] = set()
        todo = list(goal)
        while todo:
            lit = todo.pop()
            if lit in seen:
                continue
            seen.add(lit)
            actions, needed = trace.support.get(lit, ((), []))
            plan.update(actions)
            todo.extend(needed)
        return k, frozenset(plan)

    def _layers(self, known: Iterable[str], goal: Iterable[str] | None, most: int,
                now: Iterable[str], trace: _Trace | None) -> int | None:
        goal = list(self.goal if goal is None else goal)
        known = set(known)
        never = self._never(known)
        # sensing now or later cannot tell a literal whose complement holds now, until
        # an effect proposition that makes it true may have fired (an action with one
        # is possible, and none of its conditions is in never): the case study's door
        # d1, sensed closed and broken, is not sensed open in the relaxation either
        present = set(now)
        locked = {complement(lit) for lit in present if complement(lit) not in present} - never
        reached: set[str] = set()
        self._close(reached, known, never)
        support = None if trace is None else trace.support
        for k in range(most + 1):
            if all(g in reached for g in goal):
                return k
            new, opened = self._layer(reached, never, locked, self.actions, trace)
            locked -= opened
            size = len(reached)
            self._close(reached, new, never, support)
            if len(reached) == size and not opened:
                return None  # a fixpoint without the goal
        return None
