"""The answer sets of the encodings do not depend on clasp's preprocessing.

clasp's equivalence preprocessing (``--eq``, on by default) gave wrong answer sets for
a variant of hapx_base.lp's goal test (wGoal/2 through ``not goalUnknown(T,B)``, a
goal literal not known): on the door problem at horizon 2 it enumerated 10 answer
sets, 6 of them knowing the door open after opening it without sensing it, where
``--eq=0`` gives the 4 of the encoding as it is; a constraint that one of the six
satisfies made the program unsatisfiable.  The plans were unsound with every
solver (tests/test_dropin.py, the spec tests).  These tests compare the answer sets
with and without that preprocessing: on the door problem, where that variant fails
them, and on random problems with the tree and the path encodings (which that
variant passes: the bug needs the door's shape), so that a rule written in a form
that meets such a bug fails here and not only where a plan happens to show it."""

from __future__ import annotations

from collections import Counter

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hapx.api import translate
from hapx.solver.encodings import encoding_files
from hapx.solver.multishot import solve_raw
from tests.strategies import GenProblem, problems


def _models(facts: str, horizon: int, files: list[str], consts: dict, options: list[str]):
    return sorted(sorted(str(a) for a in atoms)
                  for atoms, _ in solve_raw(facts, horizon, files, consts, options))


def test_answer_sets_do_not_depend_on_clasp_eq() -> None:
    """On random programs, tree and path, with and without --eq=0: the same answer sets;
    many programs had some."""
    seen: Counter[str] = Counter()

    @settings(max_examples=40, deadline=None, database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow])
    @given(problems(), st.integers(2, 3), st.booleans())
    def prop(gp: GenProblem, horizon: int, path: bool) -> None:
        files = encoding_files(["hapx_base", "path"] if path else ["hapx_base"])
        consts = {"max_branch": 0, "strong_goals": 0} if path else {}
        default = _models(gp.facts, horizon, files, consts, [])
        plain = _models(gp.facts, horizon, files, consts, ["--eq=0"])
        assert default == plain
        seen["programs"] += bool(default)
        seen["models"] += len(default)

    prop()
    assert seen["programs"] >= 8, seen
    assert seen["models"] >= 40, seen


@pytest.mark.parametrize("horizon", [2, 3])
def test_the_door_answer_sets_do_not_depend_on_clasp_eq(horizon: int) -> None:
    """The problem the variant above went wrong on."""
    facts = translate("domains/door/domain.pddl", "domains/door/problem.pddl")
    files = encoding_files(["hapx_base"])
    default = _models(facts, horizon, files, {}, [])
    assert default == _models(facts, horizon, files, {}, ["--eq=0"])
    assert len(default) >= 4
