"""The world the online controller acts in: the interface.

A real robot (or a ROS bridge, or a program behind the world protocol: hapx.worlds.
process) implements :class:`World`; :class:`hapx.worlds.simulated.SimulatedWorld`
implements it from the problem's facts (SPEC §2) and a world file (SPEC §3).

Steps go in order: at every step t the controller calls ``monitor(t)`` (optional) and
then ``execute(t, actions)`` exactly once (``execute(t, [])`` when the agent idles),
which advances the world to t+1.  Literals and actions are printed clingo symbols
(``"open(d1)"``, ``"neg(open(d1))"``, ``"doopen(d1)"``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

__all__ = ["Outcome", "World", "WorldError"]


class WorldError(Exception):
    """The world cannot go on: out-of-order calls, unknown actions, conflicting effects."""


@dataclass
class Outcome:
    """What the agent learns from executing actions at one step."""

    sensed: list[str] = field(default_factory=list)
    """Sensing results: for each executed action A and hasKP(A,F), F or neg(F) at the step."""
    took: dict[str, int] = field(default_factory=dict)
    """Seconds each executed action really took."""
    failed: list[str] = field(default_factory=list)
    """Executed actions whose preconditions did not hold: they had no effect."""


class World(Protocol):
    """The narrow interface between the online controller and the world (robot or simulation)."""

    def monitor(self, step: int) -> list[str]:
        """Literals of every fluent monitored at ``step`` (monitors(M,F): M holds)."""
        ...

    def execute(self, step: int, actions: list[str]) -> Outcome:
        """Execute ``actions`` at ``step``; the world then advances to ``step + 1``."""
        ...

    def state(self, step: int) -> frozenset[str]:
        """The fluents true at ``step``: ground truth (a robot may raise NotImplementedError)."""
        ...





