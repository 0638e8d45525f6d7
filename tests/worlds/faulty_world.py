#!/usr/bin/env python3
"""A world process that goes wrong on purpose (tests/test_worldproc.py).

    faulty_world.py MODE K [PIDFILE]

Answers the protocol of SPEC §5 trivially (no monitored fluents, nothing sensed,
every action took 1 s) up to request K (1-based; monitor 0 is request 1, execute 0
request 2, ...), where it does MODE:

  hang       never answers            garbage    a line that is not JSON
  nonobject  a JSON list              error      {"error": "motor stalled"}
  exit       exits with status 3      kill       kills itself (SIGKILL)
  babble     a second, unasked line   repeat     answers with the previous step number
  alien      senses flying(pig)       badterm    senses "open(d1"
  spawn      starts a grandchild (its pid in PIDFILE too), then hangs
  deaf       answers well, ignores "end" and stdin's end (must be killed)
  slow       answers well, each answer from request K on after 0.3 s
  ok         answers well to the end

PIDFILE gets this process's pid (one line), then the grandchild's, if any.  No
imports beyond the standard library: it starts in a few milliseconds.
"""

import json
import os
import signal
import subprocess
import sys
import time


def main() -> None:
    mode, k = sys.argv[1], int(sys.argv[2])
    pidfile = sys.argv[3] if len(sys.argv) > 3 else None
    if pidfile:
        with open(pidfile, "w") as f:
            f.write(f"{os.getpid()}\n")
    n = 0
    for line in sys.stdin:
        request = json.loads(line)
        if request["op"] == "end":
            if mode == "deaf":
                time.sleep(3600)
            return
        n += 1
        step = request["step"]
        if request["op"] == "monitor":
            reply = {"literals": []}
        else:
            reply = {"sensed": [], "took": {a: 1 for a in request["actions"]}}
        if mode == "slow" and n >= k:
            time.sleep(0.3)
        if n == k:
            if mode == "hang":
                time.sleep(3600)
            elif mode == "spawn":
                child = subprocess.Popen(["sleep", "3600"])
                if pidfile:
                    with open(pidfile, "a") as f:
                        f.write(f"{child.pid}\n")
                time.sleep(3600)
            elif mode == "garbage":
                sys.stdout.write("<<< all systems nominal >>>\n")
                sys.stdout.flush()
                continue
            elif mode == "nonobject":
                reply = [1, 2]
            elif mode == "error":
                reply = {"error": "motor stalled"}
            elif mode == "exit":
                sys.exit(3)
            elif mode == "kill":
                os.kill(os.getpid(), signal.SIGKILL)
            elif mode == "babble":
                sys.stdout.write(json.dumps(reply) + "\n" + json.dumps(reply) + "\n")
                sys.stdout.flush()
                continue
            elif mode == "repeat":
                reply["step"] = step - 1
            elif mode == "alien":
                reply = {"sensed": ["flying(pig)"]} if "sensed" in reply else {
                    "literals": ["flying(pig)"]}
            elif mode == "badterm":
                reply = {"sensed": ["open(d1"]} if "sensed" in reply else {
                    "literals": ["open(d1"]}
        sys.stdout.write(json.dumps(reply) + "\n")
        sys.stdout.flush()
    if mode == "deaf":
        time.sleep(3600)


if __name__ == "__main__":
    main()
