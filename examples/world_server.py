#!/usr/bin/env python3
"""A world server: a simulated world behind the JSON-lines protocol of SPEC §5.

    python examples/world_server.py DOMAIN PROBLEM WORLD [--state N] [--closed-init]

WORLD is what ``online --world`` takes: ASP facts (``true/1``, ``happens/2``,
``took/3``) or a CLG file of hidden states (``--state N``, 1-based).  The server
reads one request per line on stdin and answers each ``monitor`` and ``execute``
with one line on stdout; ``end`` (or the end of stdin) ends it.  A request it
cannot serve gets ``{"error": TEXT}``.  So the whole path of a robot bridge can
be run and tested with the simulator:

    python tools/run.py online domains/baall/domain.pddl domains/baall/problem.pddl \\
        --world-cmd "python examples/world_server.py domains/baall/domain.pddl \\
                     domains/baall/problem.pddl domains/baall/world.lp"

A bridge to a real robot has the same loop with its own ``monitor``/``execute``
(docs/WORLD_PROTOCOL.md).  Bad input files: the message on stderr, exit status 2.
Needs hapx importable, as tools/run.py does (``make venv``, or ``PYTHONPATH=.``).
"""

from __future__ import annotations

import argparse
import json
import sys

from hapx.worlds.process import answer  # the protocol's server side
from hapx.worlds.simulated import SimulatedWorld, load_world
from translator import InputError, translate_files


def serve(world: SimulatedWorld, stdin=sys.stdin, stdout=sys.stdout) -> None:
    for line in stdin:
        try:
            request = json.loads(line)
        except json.JSONDecodeError as err:
            reply: dict | None = {"error": f"not JSON: {err}"}
        else:
            reply = answer(world, request)
            if reply is None:
                return
        stdout.write(json.dumps(reply) + "\n")
        stdout.flush()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("domain")
    parser.add_argument("problem")
    parser.add_argument("world", help="world file (.lp facts) or CLG hidden states (.pddl)")
    parser.add_argument("--state", type=int, help="the N-th hidden state of a CLG world")
    parser.add_argument("--closed-init", action="store_true", default=None)
    args = parser.parse_args(argv)
    try:
        facts = translate_files(args.domain, args.problem, args.closed_init).program
        world = load_world(facts, args.world, domain=args.domain, problem=args.problem,
                           state=args.state)
    except InputError as err:
        print(err, file=sys.stderr)
        return 2
    serve(world)
    return 0


if __name__ == "__main__":
    sys.exit(main())
