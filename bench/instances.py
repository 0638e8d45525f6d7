"""What the benchmark runs on: its paths, limits and instances (bench/run.py).

The contingent instances with the branch ids each needs, the time limits shared by the
sections and the jobs, and the true initial states sampled for the online runs.  A
child process imports this module too (through bench/jobs.py): it imports nothing
beyond ``families`` at the top.
"""

from __future__ import annotations

from pathlib import Path

import families

BENCH = Path(__file__).resolve().parent
ROOT = BENCH.parent
GENERATED = BENCH / "generated"
CONTINGENT = families.CONTINGENT
BAALL = ROOT / "domains" / "baall"

TIME_LIMIT = 60.0  # seconds per offline instance and budget of every online run
MAX_HORIZON = 20
SEEDS = 3  # sampled true initial states per instance
WINDOWS = (-1, 3)  # past_window: unbounded (the seed's) and 3 steps back
ONLINE_K = 4  # the controller's own default (it grows the ids when it needs more)

# max_branch K per contingent instance: a strong plan needs one leaf per initial case
# it must tell apart, i.e. K >= leaves - 1.  7 (the default) unless more is needed and
# within reach; where no feasible K suffices, 7 is kept and the note says so.
BRANCHES = {
    "blocks2": (7, "default; <= 4 cases"),
    "blocks3": (7, "default"),
    "colorballs2-2": (7, "default; a strong plan needs far more (4^4 cases)"),
    "doors15": (7, "default; a strong plan needs 15^7 leaves"),
    "doors5": (24, "5 x 5 door combinations = 25 leaves"),
    "localize5": (18, "19 initial positions"),
    "medpks010": (10, "11 illnesses = 11 leaves"),
    "unix1": (7, "default; 4 directories"),
    "wumpus05": (7, "3 oneof pairs = 8 cases"),
    "wumpus10": (7, "default; up to 2^8 cases"),
}


def instances(quick: bool) -> list[Path]:
    names = ["blocks2", "blocks3"] if quick else sorted(BRANCHES)
    return [CONTINGENT / n for n in names]


def sample_states(facts: str, count: int) -> list[list[str]]:
    """Up to ``count`` distinct true initial states allowed by init/oneof/orClause
    (hapx.worlds.sample: the states ``hapx sweep --sample`` runs too)."""
    from hapx.worlds.sample import sample_states as sample

    return sample(facts, count)
