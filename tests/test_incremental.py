"""The multi-shot form leaves out the rules that can never fire (hapx.solver.incremental's
dead_rules) and so grounds the same program: the same atoms and the same answer sets
(their brave and cautious consequences) with and without them, for the path and
update programs where it leaves out hapx_base.lp's branching rules; the tree
programs keep every rule.  And the analysis itself: a rule that needs a fact false,
or an atom of a predicate whose every rule is left out, goes; a predicate that a file
declares #defined, or that no rule defines, may come from outside and stays."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

from hypothesis import HealthCheck, given, settings

from hapx import api
from hapx.planning.explain import without_goals
from hapx.planning.paths import PATH_ENCODINGS, ROLLING_ENCODINGS
from hapx.planning.state import ROLLING_UPDATE, rolling_consts, update
from hapx.solver import incremental
from hapx.solver.encodings import encoding_files
from hapx.solver.multishot import Planner, _incremental
from tests.answers import case_study_first_path, enumerated
from tests.strategies import GenProblem, problems

ROOT = Path(__file__).resolve().parents[1]


def _program(facts: str, files: list[str], consts: dict, horizon: int, eliminate: bool,
             extra: str = ""):
    """The atoms, and the union and intersection of the answer sets at ``horizon``
    (every answer set enumerated: these programs have few)."""
    planner = Planner(facts, files, dict(consts), ["--heuristic=Domain"], extra,
                      eliminate=eliminate)
    planner.extend(horizon)
    atoms = {str(a.symbol) for a in planner.ctl.symbolic_atoms}
    return atoms, enumerated(planner, horizon)


def _same(facts: str, files: list[str], consts: dict, horizon: int,
          extra: str = "", seen: Counter | None = None):
    kept = _program(facts, files, consts, horizon, False, extra)
    left_out = _program(facts, files, consts, horizon, True, extra)
    assert left_out[1] == kept[1]  # the same union and intersection of the answer sets
    # no atom more; fewer where the grounder kept atoms that the rules left out could
    # have derived (splitAt/2, read by idsUsed/3 under "not"): none of them is true in
    # any answer set (brave consequences: the union of them all)
    assert left_out[0] <= kept[0]
    assert not (kept[0] - left_out[0]) & (kept[1][0] or frozenset())
    if seen is not None:
        seen["programs"] += 1
        seen["with_models"] += kept[1][0] is not None
    return kept


def test_path_programs_leave_out_the_branching_rules() -> None:
    path = _incremental(tuple(encoding_files(ROLLING_ENCODINGS)))
    update_program = _incremental(tuple(encoding_files(ROLLING_UPDATE)))
    tree = _incremental(tuple(encoding_files(["hapx_base", "online", "explain"])))
    for text in (path, update_program):
        assert "split(T,B,F) :-" not in text and "nextBr(T,B,(N+1)) :-" not in text
        assert "assumed(" in text and "knows(L,T,T1,B) :-" in text
    assert "split(T,B,F) :-" in tree and "nextBr(T,B,(N+1)) :-" in tree


def test_the_analysis(tmp_path: Path) -> None:
    a = tmp_path / "a.lp"
    a.write_text("#defined q/1.\nf.\np(X) :- q(X), not f.\nkept(X) :- q(X).\n"
                 "g(X) :- w(X).\ne(X) :- d(X).\nd(X) :- q(X), not f.\n"
                 "d(X) :- q(X), not nothere.\n")
    b = tmp_path / "b.lp"
    b.write_text("r(X) :- p(X).\ns(X) :- r(X), q(X).\n#defined p2/1.\np2(X) :- q(X), not f.\n"
                 "t(X) :- p2(X).\n")
    text = incremental.incremental_program([str(a), str(b)], eliminate=True)
    gone = ["p(X) :- q(X); not f.", "r(X) :- p(X).", "s(X) :- r(X); q(X).",
            "d(X) :- q(X); not f.", "p2(X) :- q(X); not f."]
    stays = ["kept(X) :- q(X).", "g(X) :- w(X).", "e(X) :- d(X).",
             "d(X) :- q(X); not nothere.", "t(X) :- p2(X)."]
    for rule in gone:
        assert rule not in text, rule
    for rule in stays:
        assert rule in text, rule
    every = incremental.incremental_program([str(a), str(b)], eliminate=False)
    for rule in gone + stays:
        assert rule in every, rule
    # what the caller knows its facts do not name: q/1 (declared #defined) and w/1
    # (defined nowhere) are empty then; p2/1, declared but also defined, has no live rule
    known = incremental.incremental_program([str(a), str(b)], eliminate=True,
                                            absent=frozenset({"q", "w", "p2"}))
    for rule in [*gone, "kept(X) :- q(X).", "g(X) :- w(X).", "t(X) :- p2(X)."]:
        assert rule not in known, rule
    assert "d(X) :- q(X); not nothere." not in known and "e(X) :- d(X)." not in known


def test_the_facts_decide_what_is_absent() -> None:
    """A Planner leaves out the rules of conditional effects for a problem without
    hasCond/2, keeps them for one with it, and keeps them when its facts include a
    file (their names cannot be read then); a late predicate is never absent."""
    files = tuple(encoding_files(PATH_ENCODINGS))
    rule = "kNotFire(E,T,T1,B) :-"
    without = "fl(f). a(x). hasEP(x,ep(x,0)). hasEff(ep(x,0),f). goal(f).\n"
    assert rule not in _incremental(files, (without,))
    assert rule in _incremental(files, (without + "hasCond(ep(x,0),neg(f)).\n",))
    assert rule in _incremental(files, (without + '#include "more.lp".\n',))
    rolling = tuple(encoding_files(ROLLING_ENCODINGS))
    assert "stateLit(L) :- knowable(L)." not in _incremental(rolling, (without,))
    assert "stateLit(L) :- knowable(L)." in _incremental(rolling, (without,), ("knowable",))


def test_the_case_study_rolling_programs() -> None:
    facts = without_goals(api.translate(str(ROOT / "domains/baall/domain.pddl"),
                                        str(ROOT / "domains/baall/problem.pddl")))
    consts = {**rolling_consts({"past_window": 2, "max_actions": 1}, 2), "show_past": 0}
    atoms, _ = _same(facts, encoding_files(ROLLING_ENCODINGS), consts, 9)
    assert any(a.startswith("occ(") for a in atoms)
    _same(facts, encoding_files(ROLLING_UPDATE), {**consts, "show_past": -1}, 4)


def test_the_case_study_first_path_without_dead_rules() -> None:
    """From the initial state: a plan of 7 steps, the same with and without.
    (tests/test_spans.py grounds the same program in spans and in slices.)"""
    facts, path, extra = case_study_first_path()
    _, (brave, _) = _same(facts, encoding_files(PATH_ENCODINGS), path, 7, extra)
    assert brave is not None and any(a.startswith("occ(") for a in brave)


def test_random_problems_path_programs() -> None:
    """The path program from the initial state (path.lp, state.lp, ...) at horizon 3,
    and the rolling update program (online.lp, explain.lp, update.lp, ...); many of
    the programs compared had answer sets."""
    seen: Counter[str] = Counter()

    @settings(max_examples=30, deadline=None, database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(problems())
    def prop(gp: GenProblem) -> None:
        consts = {"past_window": 2, "exo_mod": 10, "max_exo": -1, "max_actions": 0}
        goalless = without_goals(gp.facts)
        state = update(goalless, None, [], 0, consts).state
        if state is not None:
            path = {**consts, "start": 0, "max_branch": 0, "strong_goals": 0, "weak_path": 0,
                    "show_past": 0}
            _same(gp.facts, encoding_files(PATH_ENCODINGS), path, 3,
                  state.facts(), seen)
        rolling = {**rolling_consts(consts, 2), "show_past": -1}
        _same(goalless, encoding_files(ROLLING_UPDATE), rolling, 4, seen=seen)

    prop()
    assert seen["programs"] >= 40, seen
    assert seen["with_models"] >= 20, seen


