"""The deadline bookkeeping of the tree controller (``hapx.control.tree_control``).

The robot's clock (the sum of the real durations of the executed nodes), the start
time of every lived node, and per ``deadline(L,S)`` fact of the problem (SPEC §2,
encodings/time.lp) the questions the controller asks of a plan:

* ``arrivals(model, step, branch, lived)``: the latest time, over the goal leaves
  below the current node, at which L becomes known;
* ``met(...)``: every deadline is met by the plan from here on;
* ``missed(...)``: a deadline that is already past on the lived path (no plan can
  help): the reason, or None;
* ``unreachable(...)``: the reason when only a plan that ignores the deadlines
  exists (time.lp's ``relaxDeadlines``).

``model`` is the controller's ``Model`` (its ``plan`` a SPEC §3 object, ``has``,
``node_duration``); ``lived`` the nodes (step, branch) the robot really went through.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import clingo

from hapx.model.events import Deadline
from hapx.model.plan import Plan

Node = tuple[int, int]


class Deadlines:
    def __init__(self, deadlines: Sequence[tuple[clingo.Symbol, int]]) -> None:
        self.deadlines = list(deadlines)  # (literal, seconds), sorted
        self.clock = 0  # seconds: the sum of the real durations so far
        self.started: dict[Node, int] = {}  # the clock when each lived node began
        self.took: list[tuple[int, int, int]] = []  # (step, branch, seconds) executed

    def __bool__(self) -> bool:
        return bool(self.deadlines)

    def begin(self, step: int, branch: int) -> None:
        """The node (step, branch) starts now."""
        self.started[(step, branch)] = self.clock

    def took_seconds(self, step: int, branch: int, seconds: int) -> None:
        """The node (step, branch) really took ``seconds`` (time.lp's part took(t,b,d))."""
        self.took.append((step, branch, seconds))
        self.clock += seconds

    def arrivals(self, model: Any, step: int, branch: int,
                 lived: Sequence[Node]) -> list[Deadline]:
        """Per deadline(L,S): the latest time, over the goal leaves below the current
        node (step, branch), at which L becomes known (``latest``; None without such a
        leaf): the robot's clock now, plus the nominal durations (time.lp's nodeDur)
        of the nodes still to run on the leaf's path; a time of the past where L was
        already known on the lived path."""
        plan = Plan(model.plan)
        paths = []
        for leaf in plan.goal_leaves:
            path = plan.path_to(model.horizon, leaf)
            if (step, branch) in path:
                paths.append([node for node in path if node[0] >= step])
        out = []
        for lit, seconds in self.deadlines:
            past = [
                self.started[(t, b)]
                for (t, b) in lived
                if t < step and model.has("knows", lit, t, t, b)
            ]
            latest = None
            for path in paths:
                at, clock = None, self.clock
                for t, b in path:
                    if model.has("knows", lit, t, t, b):
                        at = clock
                        break
                    clock += model.node_duration(t, b)
                if past:
                    at = min(past)
                if at is None:  # a goal leaf where L never becomes known
                    latest = None
                    break
                latest = at if latest is None else max(latest, at)
            out.append(Deadline(str(lit), seconds, latest))
        return out

    def met(self, model: Any, step: int, branch: int, lived: Sequence[Node]) -> bool:
        return all(
            d.latest is not None and d.latest <= d.seconds
            for d in self.arrivals(model, step, branch, lived)
        )

    def missed(self, model: Any, step: int, lived: Sequence[Node]) -> str | None:
        """A deadline already past: its literal was not known on the lived path in time
        and the clock is beyond it (no plan can help).  The reason, or None."""
        late = []
        for lit, seconds in self.deadlines:
            if self.clock <= seconds:
                continue
            if any(
                t < step and self.started[(t, b)] <= seconds and model.has("knows", lit, t, t, b)
                for t, b in lived
            ):
                continue
            late.append(f"{lit} within {seconds} s")
        if not late:
            return None
        return f"deadline missed: {'; '.join(late)}; clock {self.clock} s at step {step}"

    def unreachable(
        self, relaxed: Any, step: int, branch: int, lived: Sequence[Node], max_horizon: int
    ) -> str:
        """The reason when ``relaxed``, a plan that ignores the deadlines, is all there
        is up to ``max_horizon``."""
        late = [
            f"{d.literal} within {d.seconds} s (a plan that ignores it: "
            + ("never known" if d.latest is None else f"known at {d.latest} s")
            + ")"
            for d in self.arrivals(relaxed, step, branch, lived)
            if d.latest is None or d.latest > d.seconds
        ] or [f"{lit} within {s} s" for lit, s in self.deadlines]
        return (
            f"deadline unreachable on every plan up to horizon {max_horizon}: "
            + "; ".join(late)
            + f"; clock {self.clock} s at step {step}"
        )
