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

    plain, groups = set(), {"oneof": {}, "orClause": {}}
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
