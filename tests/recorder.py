"""A simulated world that keeps every outcome (the property tests' judge of execution)."""

from __future__ import annotations

from hapx.worlds.simulated import SimulatedWorld


class Recorder:
    """The simulated world, with every outcome kept."""

    def __init__(self, world: SimulatedWorld) -> None:
        self.world = world
        self.failed: list[tuple[int, str]] = []

    def monitor(self, step: int) -> list[str]:
        return self.world.monitor(step)

    def execute(self, step: int, actions: list[str]):
        out = self.world.execute(step, actions)
        self.failed += [(step, a) for a in out.failed]
        return out

    def state(self, step: int):
        return self.world.state(step)
