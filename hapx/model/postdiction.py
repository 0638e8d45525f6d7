"""What counts as postdicted: one definition for the controllers, the report and the
pictures.

The seed's postdiction is knowledge about the past gained later: a sensing result at
step T1 tells what must have held at an earlier step T (rules T6b, T6c), above all
whether something was abnormal.  hapx reports an *abnormality literal* (a literal of a
fluent that abnormal/1 names) as postdicted at the first step ``at`` where it is known
about a step before ``at``, at the earliest step it is then known about, once.  What is
known at step 0 (the initial state) is not postdicted, whenever it is known again.

``Postdictions`` applies the definition step by step (an online run learns its
knowledge one step at a time); ``postdicted_in`` applies it to the knowledge of a
plan's branch.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Collection, Iterable
from typing import Any

from hapx.model.literal import fluent_of


class Postdictions:
    """The abnormality literals reported as postdicted so far in one run (or branch)."""

    def __init__(self, abnormal: Collection[str]) -> None:
        self.abnormal = frozenset(abnormal)
        self.reported: set[str] = set()

    def about(self, literal: str) -> bool:
        """Whether ``literal`` is about an abnormal fluent (abnormal/1)."""
        return fluent_of(literal) in self.abnormal

    def initially(self, known: Iterable[tuple[str, int]]) -> None:
        """What step 0 knows (``(literal, step)``): never postdicted later."""
        self.reported |= {lit for lit, _ in known if self.about(lit)}

    def learnt(self, known: Iterable[tuple[str, int]], at: int) -> list[tuple[str, int]]:
        """``(literal, step)`` of what ``known`` (``(literal, step)`` pairs known at step
        ``at``) postdicts for the first time: an abnormality literal known about a step
        before ``at``, with the earliest such step; each literal is reported once."""
        earliest: dict[str, int] = {}
        for lit, step in known:
            if self.about(lit):
                earliest[lit] = min(step, earliest.get(lit, step))
        new = sorted((lit, step) for lit, step in earliest.items()
                     if step < at and lit not in self.reported)
        self.reported |= {lit for lit, _ in new}
        return new


def postdicted_in(plan: dict[str, Any], branch: int,
                  abnormal: Collection[str]) -> list[tuple[str, int, int]]:
    """``(literal, step, at)`` of what the plan's ``branch`` postdicts, in the order
    learnt: ``Postdictions`` over the knowledge (``knowledge`` rows of the SPEC §3 plan)
    of the nodes on the way to the branch's leaf, step ``at`` by step.  Up to the step
    where a branch split off, its nodes are its parent's."""
    parent = {b["child"]: (b["parent"], b["step"]) for b in plan.get("branches", [])}

    def owner(at: int) -> int:  # the branch whose node (at, ...) lies on the way
        b = branch
        while b in parent and at <= parent[b][1]:
            b = parent[b][0]
        return b

    by_at: dict[int, list[tuple[str, int]]] = defaultdict(list)
    for k in plan.get("knowledge", []):
        if k["branch"] == owner(k["at"]):
            by_at[k["at"]].append((k["literal"], k["step"]))
    seen = Postdictions(abnormal)
    found = []
    for at in sorted(by_at):
        if at == 0:
            seen.initially(by_at[at])
            continue
        found += [(lit, step, at) for lit, step in seen.learnt(by_at[at], at)]
    return found
