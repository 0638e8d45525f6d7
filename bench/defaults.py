"""Online runs with the defaults of ``hapx online`` (no --max-horizon: the horizon
grows, Settings.grow_horizon), one sampled true state each, as a markdown table.

    .venv/bin/python bench/defaults.py doors15 wumpus10 doors7 doors9 doors11

A name is a shared instance (../shared/benchmarks/contingent/NAME), or ``doorsN``,
``wumpusN`` or ``medpksN`` made by bench/families.py's generators.  Each run is in this
process (no process start), with a budget of 300 s.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import families
from instances import CONTINGENT, sample_states

from hapx.api import translate
from hapx.control.path_control import make_controller
from hapx.control.settings import Settings
from hapx.worlds.simulated import SimulatedWorld


def files(name: str) -> tuple[str, str]:
    shared = CONTINGENT / name
    if shared.is_dir():
        return str(shared / "domain.pddl"), str(shared / "problem.pddl")
    for family, make in (("doors", families.clg_doors), ("wumpus", families.clg_wumpus),
                         ("medpks", families.clg_medpks)):
        size = name.removeprefix(family)
        if name.startswith(family) and size.isdigit():
            made = make(int(size), Path(tempfile.mkdtemp()))
            return made["domain"], made["problem"]
    raise SystemExit(f"bench/defaults.py: no instance {name} (shared, doorsN, wumpusN "
                     "or medpksN)")


def run(name: str) -> str:
    domain, problem = files(name)
    facts = translate(domain, problem)
    state = sample_states(facts, 1)[0]
    world = "".join(f"true({f}).\n" for f in state)
    began = time.perf_counter()
    ctl = make_controller(facts, SimulatedWorld(facts, world),
                          Settings(budget=300, grow_horizon=True))
    final = ctl.run()
    seconds = time.perf_counter() - began
    actions = sum(1 for e in ctl.events if e["event"] == "exec")
    longest = max((e["horizon"] - e["from"] for e in ctl.events if e["event"] == "plan"),
                  default=0)
    return (f"| {name} | {final['event']} | {seconds:.1f} | {actions} | {longest} | "
            f"{final.get('reason', '')} |")


def main(names: list[str]) -> None:
    print("| instance | result | seconds | actions | longest path | reason |")
    print("|---|---|---|---|---|---|")
    for name in names:
        print(run(name), flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
