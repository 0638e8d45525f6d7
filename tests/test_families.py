"""The instance generators of bench/families.py give the shared instances' facts at
their sizes, so that the sizes beyond them are the same family."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from hapx.api import translate

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
import families  # noqa: E402 (bench/ is not a package)


def _facts(domain: str, problem: str) -> set[str]:
    return {line for line in translate(domain, problem).splitlines() if line.strip()}


@pytest.mark.parametrize("n", [5, 15])
def test_clg_doors_is_the_shared_family(n: int, contingent: Path, tmp_path: Path) -> None:
    made = families.clg_doors(n, tmp_path)
    shared = contingent / f"doors{n}"
    mine = _facts(made["domain"], made["problem"])
    theirs = _facts(str(shared / "domain.pddl"), str(shared / "problem.pddl"))
    assert mine == theirs
    assert sum(f.startswith("oneof(") for f in mine) == n * (n // 2)  # a door per wall


def test_clg_doors_has_odd_sizes_only(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="odd sizes"):
        families.clg_doors(4, tmp_path)


def _groups(facts: set[str]) -> tuple[set[str], dict[str, list[tuple[str, ...]]]]:
    """The facts without oneof/2 and orClause/2, and those groups as sets of literals
    (their numbers follow the order the file lists them in)."""
    import re

    plain: set[str] = set()
    groups: dict[str, dict[str, set[str]]] = {"oneof": {}, "orClause": {}}
    for fact in facts:
        m = re.fullmatch(r"(oneof|orClause)\((\d+),(.*)\)\.", fact)
        if m:
            groups[m.group(1)].setdefault(m.group(2), set()).add(m.group(3))
        else:
            plain.add(fact)
    return plain, {k: sorted(tuple(sorted(g)) for g in v.values()) for k, v in groups.items()}


@pytest.mark.parametrize("n", [5, 10])
def test_clg_wumpus_is_the_shared_family(n: int, contingent: Path, tmp_path: Path) -> None:
    made = families.clg_wumpus(n, tmp_path)
    shared = contingent / f"wumpus{n:02d}"
    mine = _groups(_facts(made["domain"], made["problem"]))
    theirs = _groups(_facts(str(shared / "domain.pddl"), str(shared / "problem.pddl")))
    assert mine[0] == theirs[0]
    assert mine[1] == theirs[1]  # the same groups, numbered in another order
    assert len(mine[1]["oneof"]) == n - 2


def test_clg_medpks_is_the_shared_family(contingent: Path, tmp_path: Path) -> None:
    made = families.clg_medpks(10, tmp_path)
    shared = contingent / "medpks010"
    mine = _facts(made["domain"], made["problem"])
    assert mine == _facts(str(shared / "domain.pddl"), str(shared / "problem.pddl"))
    assert sum(f.startswith("oneof(") for f in mine) == 11


def _canonical_eps(facts: set[str]) -> set[str]:
    """The facts with each ``ep(A,K)`` named by what it is (its action, conditions and
    effect) instead of its number K, which follows the order the domain lists the
    conditional effects in."""
    import clingo

    parsed = [clingo.parse_term(f.removesuffix(".")) for f in facts]
    about: dict[str, list[str]] = {}
    for sym in parsed:
        if sym.name in ("hasCond", "hasEff") and sym.arguments[0].name == "ep":
            about.setdefault(str(sym.arguments[0]), []).append(f"{sym.name}:{sym.arguments[1]}")
    names = {ep: f"ep({ep[3:].split(',')[0]},\"{';'.join(sorted(parts))}\")"
             for ep, parts in about.items()}
    out = set()
    for fact in facts:
        for ep, name in names.items():
            fact = fact.replace(ep + ")", name + ")").replace(ep + ",", name + ",")
        out.add(fact)
    return out


def test_clg_localize_is_the_shared_family(contingent: Path, tmp_path: Path) -> None:
    made = families.clg_localize(5, tmp_path)
    shared = contingent / "localize5"
    mine = _facts(made["domain"], made["problem"])
    theirs = _facts(str(shared / "domain.pddl"), str(shared / "problem.pddl"))
    assert len(mine) == len(theirs)
    assert _canonical_eps(mine) == _canonical_eps(theirs)
    assert sum(f.startswith("oneof(") for f in mine) == 19


def test_clg_colorballs_is_the_shared_family(contingent: Path, tmp_path: Path) -> None:
    made = families.clg_colorballs(2, 2, tmp_path)
    shared = contingent / "colorballs2-2"
    mine = _groups(_facts(made["domain"], made["problem"]))
    theirs = _groups(_facts(str(shared / "domain.pddl"), str(shared / "problem.pddl")))
    assert mine == theirs
    assert len(mine[1]["oneof"]) == 4  # a place and a colour per ball


def test_clg_unix_is_the_shared_family(contingent: Path, tmp_path: Path) -> None:
    made = families.clg_unix(1, tmp_path)
    shared = contingent / "unix1"
    mine = _facts(made["domain"], made["problem"])
    assert mine == _facts(str(shared / "domain.pddl"), str(shared / "problem.pddl"))


def _count(facts: set[str], name: str) -> int:
    return sum(f.startswith(name + "(") for f in facts)


# (generator, size, fluents, actions, sensing actions, hidden states)
STRUCTURE = [
    (families.clg_ebtcs, (4,), 4 + 1 + 1, 4 + 4 + 1, 4, 4),
    (families.clg_ebtcs, (9,), 9 + 1 + 1, 9 + 9 + 1, 9, 9),
    # the truck and the airplane predicates are fluents at every place (2 n^2 + n); a
    # package at n post offices, n airports, n trucks or the airplane; sensing: a package
    # at a post office or an airport by any truck (2 n^3), at an airport by the airplane
    (families.clg_clog, (3,), 2 * 9 + 3 + 3 * 10, 2 * 27 + 8 * 9 + 2 * 3, 2 * 27 + 9, 8),
    (families.clg_clog, (5,), 2 * 25 + 5 + 5 * 16, 2 * 125 + 8 * 25 + 2 * 5, 2 * 125 + 25, 32),
    (families.clg_elog, (3,), 2 * 9 + 3 + 3 * 10, 2 * 27 + 8 * 9 + 2 * 3, 2 * 27 + 9, 8),
    (families.clg_elog, (4,), 2 * 16 + 4 + 4 * 13, 2 * 64 + 8 * 16 + 2 * 4, 2 * 64 + 16, 16),
]


@pytest.mark.parametrize("make, size, fluents, actions, sensors, states", STRUCTURE)
def test_families_without_a_shared_instance_have_their_structure(
        make, size, fluents: int, actions: int, sensors: int, states: int,
        tmp_path: Path) -> None:
    made = make(*size, tmp_path)
    facts = _facts(made["domain"], made["problem"])
    assert _count(facts, "fl") == fluents
    assert _count(facts, "a") == actions
    import clingo

    kps = [clingo.parse_term(f.removesuffix(".")) for f in facts if f.startswith("hasKP(")]
    assert len({str(kp.arguments[0]) for kp in kps}) == sensors
    hidden = Path(made["hidden"]).read_text()
    assert hidden.count("(:hidden") == states


def test_clog_and_elog_differ_in_unloading_only(tmp_path: Path) -> None:
    clog = _facts(*[families.clg_clog(3, tmp_path / "c")[k] for k in ("domain", "problem")])
    elog = _facts(*[families.clg_elog(3, tmp_path / "e")[k] for k in ("domain", "problem")])
    assert {f for f in clog ^ elog if "unload" not in f} == set()
    assert _count(elog, "hasCond") > 0 == _count(clog, "hasCond")


HIDDEN = [
    (families.clg_localize, (5,), 19), (families.clg_colorballs, (2, 1), 16),
    (families.clg_colorballs, (3, 2), (5 * 4) ** 2), (families.clg_unix, (2,), 12),
    (families.clg_ebtcs, (6,), 6), (families.clg_clog, (4,), 16),
    (families.clg_doors, (5,), 25), (families.clg_medpks, (3,), 4),
    (families.clg_wumpus, (4,), 16),
]


@pytest.mark.parametrize("make, size, count", HIDDEN)
def test_hidden_states_are_worlds_of_the_problem(make, size, count: int,
                                                 tmp_path: Path) -> None:
    """hidden.pddl holds distinct states (all, or HIDDEN_STATES sampled), each a true
    initial state the problem allows (SimulatedWorld checks init, oneof and or)."""
    from hapx.worlds.simulated import load_world

    made = make(*size, tmp_path)
    space = getattr(families, make.__name__ + "_hidden")(*size)
    assert space.count() == count
    facts = translate(made["domain"], made["problem"])
    held = Path(made["hidden"]).read_text().count("(:hidden")
    assert held == min(count, families.HIDDEN_STATES)
    seen = set()
    for state in range(1, min(held, 12) + 1):
        world = load_world(facts, made["hidden"], domain=made["domain"],
                           problem=made["problem"], state=state)
        seen.add(world.state(0))
    assert len(seen) == min(held, 12)


def test_a_sample_is_distinct_and_seeded() -> None:
    space = families.clg_colorballs_hidden(5, 2)
    one, two = space.sample(20, seed=3), space.sample(20, seed=3)
    assert one == two
    assert len({tuple(s) for s in one}) == 20
    assert space.sample(5, seed=4) != space.sample(5, seed=3)
    assert len(list(families.clg_unix_hidden(1).all())) == 4


@pytest.mark.parametrize("make, size", [(families.clg_ebtcs, (5,)), (families.clg_clog, (3,)),
                                        (families.clg_elog, (3,))])
def test_online_reaches_the_goal_in_hidden_states(make, size, tmp_path: Path) -> None:
    """hapx online with its default options (the horizon grows) against the first 3
    states of the generated hidden.pddl."""
    from hapx.control.path_control import make_controller
    from hapx.control.settings import Settings
    from hapx.worlds.simulated import load_world

    made = make(*size, tmp_path)
    facts = translate(made["domain"], made["problem"])
    for state in (1, 2, 3):
        world = load_world(facts, made["hidden"], domain=made["domain"],
                           problem=made["problem"], state=state)
        ctl = make_controller(facts, world, Settings(budget=60, grow_horizon=True))
        assert ctl.run()["event"] == "goal", (made["problem"], state)
