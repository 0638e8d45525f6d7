#!/usr/bin/env python3
"""The world server of examples/world_server.py with a lying door sensor: from step 3
on, door d1 is reported closed (as LyingDoorSensor in tests/test_online_paths.py).

    lying_world.py DOMAIN PROBLEM WORLD [PIDFILE]

PIDFILE gets this process's pid.
"""

import os
import runpy
import sys
from pathlib import Path

from hapx.worlds.simulated import load_world
from translator import translate_files

# examples/ is no package: its server's serve() by path
serve = runpy.run_path(str(Path(__file__).resolve().parents[2] / "examples" / "world_server.py"),
                       run_name="world_server")["serve"]


class LyingDoorSensor:
    def __init__(self, world, since: int) -> None:
        self.world, self.since = world, since

    def _flip(self, lits, step):
        return ["neg(open(d1))" if lit == "open(d1)" and step >= self.since else lit
                for lit in lits]

    def monitor(self, step):
        return self._flip(self.world.monitor(step), step)

    def execute(self, step, actions):
        out = self.world.execute(step, actions)
        out.sensed = self._flip(out.sensed, step)
        return out


if __name__ == "__main__":
    domain, problem, world = sys.argv[1:4]
    if len(sys.argv) > 4:
        Path(sys.argv[4]).write_text(f"{os.getpid()}\n")
    facts = translate_files(domain, problem).program
    serve(LyingDoorSensor(load_world(facts, world), 3))
