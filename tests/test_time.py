"""Time: durations and deadlines (translator), encodings/time.lp and hapx.planning.timed
(clingo-dl).

The spec-test DSL runs plain clingo, which cannot ground ``&diff`` atoms, so the
timed encoding is tested here, on the plan objects that ``plan_timed`` returns.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hapx.planning.oneshot import plan as plan_untimed
from hapx.planning.timed import path_nodes, plan_timed, start_times_text
from hapx.solver.encodings import encoding_files
from hapx.solver.incremental import split_parts
from hapx.solver.solve import split_dl_options
from translator import InputError, translate_files, translate_text

REPO = Path(__file__).resolve().parents[1]
DOMAINS = REPO / "domains"
PY = sys.executable

# -- a small domain with two routes: one slow step, or three fast ones ---------

ROUTE_DOMAIN = """(define (domain route) (:types loc)
  (:predicates (at ?l - loc) (road ?a ?b - loc) (lane ?a ?b - loc))
  (:action crawl :parameters (?a ?b - loc) :duration 100
     :precondition (and (at ?a) (road ?a ?b)) :effect (and (at ?b) (not (at ?a))))
  (:action dash :parameters (?a ?b - loc) :duration (1 2)
     :precondition (and (at ?a) (lane ?a ?b)) :effect (and (at ?b) (not (at ?a)))))
"""


def route_problem(deadline: str = "") -> str:
    return f"""(define (problem r) (:domain route) (:objects a b c g - loc)
  (:init (road a g) (lane a b) (lane b c) (lane c g)
         (at a) (not (at b)) (not (at c)) (not (at g)))
  (:goal (at g)) {deadline})"""


def route_facts(deadline: str = "") -> str:
    return translate_text(ROUTE_DOMAIN, route_problem(deadline)).program


def actions(plan: dict) -> list[str]:
    return [o["action"] for o in sorted(plan["occurrences"], key=lambda o: o["step"])]


# -- schedule checks on plan objects -----------------------------------------------


def node_actions(plan: dict) -> dict[tuple[int, int], list[str]]:
    out: dict[tuple[int, int], list[str]] = {}
    for occ in plan["occurrences"]:
        out.setdefault((occ["step"], occ["branch"]), []).append(occ["action"])
    return out


def check_schedule(plan: dict, durations: dict[str, int], deadlines: dict[str, int]) -> None:
    """Start times follow the durations on every path; every goal leaf meets its deadlines."""
    starts = {(n["step"], n["branch"]): n["start"] for n in plan["starts"]}
    acts = node_actions(plan)
    assert starts[(0, 0)] == 0
    for leaf in plan["leaves"]:
        path = path_nodes(plan, plan["horizon"], leaf["branch"])
        assert path[0] == (0, 0)
        for node, succ in zip(path, path[1:], strict=False):
            longest = max((durations.get(a, 0) for a in acts.get(node, [])), default=0)
            assert starts[succ] == starts[node] + longest, (node, succ, plan)
    for occ in plan["occurrences"]:
        assert occ["start"] == starts[(occ["step"], occ["branch"])]
    assert plan["makespan"] == max(starts.values())
    known = {(k["literal"], k["step"], k["branch"]) for k in plan["knowledge"]
             if k["step"] == k["at"]}
    for leaf in plan["leaves"]:
        if not leaf["goal"]:
            continue
        path = path_nodes(plan, plan["horizon"], leaf["branch"])
        for literal, seconds in deadlines.items():
            first = next(n for n in path if (literal, *n) in known)
            assert starts[first] <= seconds, (literal, first, plan)


ROUTE_MAX = {"crawl(a,g)": 100, "dash(a,b)": 2, "dash(b,c)": 2, "dash(c,g)": 2}
ROUTE_MIN = {**ROUTE_MAX, "dash(a,b)": 1, "dash(b,c)": 1, "dash(c,g)": 1}


# -- (a) a deadline forces the route with more, but faster, steps -----------------


def test_without_deadline_the_short_slow_route() -> None:
    plan = plan_timed(route_facts(), max_horizon=4)
    assert plan["status"] == "plan" and plan["horizon"] == 1
    assert actions(plan) == ["crawl(a,g)"]
    assert plan["makespan"] == 100 and plan["time_bound"] == "max"
    check_schedule(plan, ROUTE_MAX, {})


def test_deadline_forces_the_long_fast_route() -> None:
    plan = plan_timed(route_facts("(:deadline (at g) 10)"), max_horizon=4)
    assert plan["status"] == "plan" and plan["horizon"] == 3
    assert actions(plan) == ["dash(a,b)", "dash(b,c)", "dash(c,g)"]
    assert [o["start"] for o in plan["occurrences"]] == [0, 2, 4]
    assert plan["makespan"] == 6
    assert plan["deadlines"] == [{"literal": "at(g)", "seconds": 10, "latest": 6}]
    check_schedule(plan, ROUTE_MAX, {"at(g)": 10})


def test_time_bound_min_is_optimistic() -> None:
    facts = route_facts("(:deadline (at g) 4)")
    assert plan_timed(facts, max_horizon=4, diagnose=False)["status"] == "no-plan"
    plan = plan_timed(facts, max_horizon=4, time_bound="min")
    assert plan["status"] == "plan" and plan["makespan"] == 3
    check_schedule(plan, ROUTE_MIN, {"at(g)": 4})
    with pytest.raises(ValueError):
        plan_timed(facts, time_bound="average")


def test_makespan_is_minimised_last() -> None:
    facts = route_facts()
    # makespan alone (no quality.lp): the fast route, even at horizon 3
    fast = plan_timed(facts, horizon=3, minimize_makespan=True)
    assert fast["makespan"] == 6 and len(actions(fast)) == 3
    # with --optimize, fewest actions (@1) comes before makespan (@0): one crawl
    few = plan_timed(facts, horizon=3, optimize=True)
    assert actions(few) == ["crawl(a,g)"] and few["makespan"] == 100
    # ... unless a deadline rules the crawl out
    timed = plan_timed(route_facts("(:deadline (at g) 10)"), horizon=4, optimize=True)
    assert timed["makespan"] == 6 and timed["actions"] == 3


# -- (b) an unreachable deadline ---------------------------------------------------------


def test_unreachable_deadline_is_no_plan_with_a_reason() -> None:
    res = plan_timed(route_facts("(:deadline (at g) 5)"), max_horizon=4)
    assert res["status"] == "no-plan" and res["horizon"] == 4
    assert res["reason"] == (
        "no plan at horizons 0..4 meets the deadline: at(g) within 5 s (durations: max); "
        "without the deadlines the fastest plan at horizon 4 takes 6 s")
    assert "meets the deadline" in start_times_text(res)


def test_cli_timed_no_plan(tmp_path: Path) -> None:
    (tmp_path / "d.pddl").write_text(ROUTE_DOMAIN)
    (tmp_path / "p.pddl").write_text(route_problem("(:deadline (at g) 1)"))
    args = [PY, str(REPO / "tools" / "run.py"), "plan", str(tmp_path / "d.pddl"),
            str(tmp_path / "p.pddl"), "--timed", "--max-horizon", "3", "-q"]
    text = subprocess.run(args, capture_output=True, text=True, timeout=60)
    assert text.returncode == 1, text.stderr
    assert text.stdout.splitlines() == [
        "no plan (no-plan, horizon 3)",
        "no plan at horizons 0..3 meets the deadline: at(g) within 1 s (durations: max); "
        "without the deadlines the fastest plan at horizon 3 takes 6 s",
    ]
    js = subprocess.run([*args, "--json"], capture_output=True, text=True, timeout=60)
    assert js.returncode == 1 and json.loads(js.stdout)["status"] == "no-plan"


def test_cli_timed_plan_text_and_json(tmp_path: Path) -> None:
    (tmp_path / "d.pddl").write_text(ROUTE_DOMAIN)
    (tmp_path / "p.pddl").write_text(route_problem("(:deadline (at g) 10)"))
    args = [PY, str(REPO / "tools" / "run.py"), "plan", str(tmp_path / "d.pddl"),
            str(tmp_path / "p.pddl"), "--timed", "-q"]
    text = subprocess.run(args, capture_output=True, text=True, timeout=60)
    assert text.returncode == 0, text.stderr
    assert "start times (durations: max, makespan 6 s):" in text.stdout
    assert "t=4 s  step 2 [b0]  dash(c,g)" in text.stdout
    assert "deadline at(g) within 10 s: known by 6 s" in text.stdout
    plan = json.loads(subprocess.run([*args, "--json"], capture_output=True, text=True,
                                     timeout=60).stdout)
    assert plan["makespan"] == 6 and plan["occurrences"][2]["start"] == 4
    # the tree and the Graphviz picture carry the start times too
    assert "step 2 [b0] t=4 s  dash(c,g)" in text.stdout
    assert "step 3 [b0] t=6 s  GOAL" in text.stdout
    dot = subprocess.run([*args, "--dot", str(tmp_path / "p.dot")], capture_output=True,
                         text=True, timeout=60)
    assert dot.returncode == 0, dot.stderr
    source = (tmp_path / "p.dot").read_text()
    assert "step 2, b0, t=4 s" in source and "makespan 6 s" in source


# -- (c) schedules along every branch, random durations -----------------------------------

DOOR_TIMED = """(define (domain door) (:types door)
  (:predicates (open ?d - door) (ab_doopen ?d - door))
  (:action doopen :parameters (?d - door) :duration {doopen}
     :effect (when (not (ab_doopen ?d)) (open ?d)))
  (:action senseopen :parameters (?d - door) :duration {senseopen} :observe (open ?d))
  (:action force :parameters (?d - door) :duration {force} :effect (open ?d)))
"""
DOOR_TIMED_PROBLEM = """(define (problem door1) (:domain door) (:objects d1 - door)
  (:init (not (open d1))) (:goal weak (open d1)) (:deadline (open d1) {deadline}))"""

interval = st.tuples(st.integers(0, 10), st.integers(0, 10)).map(sorted)


@settings(max_examples=30, deadline=None, database=None)
@given(doopen=interval, senseopen=interval, force=interval,
       deadline=st.integers(0, 30), bound=st.sampled_from(["min", "max"]))
def test_random_durations_schedule_and_deadline(
    doopen: list[int], senseopen: list[int], force: list[int], deadline: int, bound: str
) -> None:
    spans = {"doopen": doopen, "senseopen": senseopen, "force": force}
    domain = DOOR_TIMED.format(**{k: f"({lo} {hi})" for k, (lo, hi) in spans.items()})
    facts = translate_text(domain, DOOR_TIMED_PROBLEM.format(deadline=deadline)).program
    pick = 0 if bound == "min" else 1
    durations = {f"{name}(d1)": span[pick] for name, span in spans.items()}
    plan = plan_timed(facts, max_horizon=3, time_bound=bound, diagnose=False)
    # knowing open(d1) takes a force, or an open and a (later) sensing
    fastest = min(durations["force(d1)"], durations["doopen(d1)"] + durations["senseopen(d1)"])
    assert (plan["status"] == "plan") == (fastest <= deadline), plan
    if plan["status"] == "plan":
        check_schedule(plan, durations, {"open(d1)": deadline})
        assert plan["deadlines"][0]["latest"] <= deadline


def test_branching_plan_schedule_on_every_branch() -> None:
    """A strong plan with a split: both branches scheduled, both leaves in time."""
    domain = DOOR_TIMED.format(doopen=3, senseopen="(1 2)", force=4)
    problem = DOOR_TIMED_PROBLEM.format(deadline=9).replace("(:goal weak", "(:goal strong")
    # forcing the door at once is a strong plan too (one leaf); which plan the solver
    # finds first is its business, so branch 0 may not force: the plan must split
    facts = translate_text(domain, problem).program + ":- occ(force(d1),_,0).\n"
    plan = plan_timed(facts, horizon=3)
    assert plan["status"] == "plan" and len(plan["leaves"]) == 2
    durations = {"doopen(d1)": 3, "senseopen(d1)": 2, "force(d1)": 4}
    check_schedule(plan, durations, {"open(d1)": 9})
    assert all(leaf["goal"] for leaf in plan["leaves"])
    assert plan["makespan"] == 9  # open 3, sense 2, then force 4 in the failure branch


# -- (d) old files: same facts, same plans -------------------------------------------------


@pytest.mark.parametrize("name", ["door", "baall"])
def test_old_files_have_no_time_facts(name: str) -> None:
    got = translate_files(DOMAINS / name / "domain.pddl", DOMAINS / name / "problem.pddl").facts
    assert not [f for f in got if f.startswith(("duration(", "deadline("))]


def test_baall_timed_is_baall_plus_time_facts() -> None:
    old = set(translate_files(DOMAINS / "baall" / "domain.pddl",
                              DOMAINS / "baall" / "problem.pddl").facts)
    new = set(translate_files(DOMAINS / "baall_timed" / "domain.pddl",
                              DOMAINS / "baall_timed" / "problem.pddl").facts)
    assert old < new
    extra = new - old
    assert "deadline(at(bathroom),70)." in extra
    assert "duration(doopen(d1,bedroom),5,5)." in extra
    assert "duration(monopen(d4,hallway),1,1)." in extra
    assert "duration(drive(d1,bedroom,corridor),20,20)." in extra
    assert "duration(move(office,study),10,10)." in extra
    assert all(f.startswith("duration(") for f in extra - {"deadline(at(bathroom),70)."})


def test_without_durations_the_timed_plan_is_the_plan() -> None:
    facts = translate_files(DOMAINS / "door" / "domain.pddl",
                            DOMAINS / "door" / "problem.pddl").program
    timed = plan_timed(facts, max_horizon=4)
    plain = plan_untimed(facts, max_horizon=4)
    assert timed["horizon"] == plain["horizon"] == 2
    assert {n["start"] for n in timed["starts"]} == {0} and timed["makespan"] == 0
    assert timed["deadlines"] == []


def test_baall_timed_horizon_7() -> None:
    facts = translate_files(DOMAINS / "baall_timed" / "domain.pddl",
                            DOMAINS / "baall_timed" / "problem.pddl").program
    plan = plan_timed(facts, horizon=7)
    assert plan["status"] == "plan" and plan["makespan"] == 62
    assert plan["deadlines"] == [{"literal": "at(bathroom)", "seconds": 70, "latest": 62}]
    durations = {}
    for occ in plan["occurrences"]:
        name = occ["action"].split("(")[0]
        durations[occ["action"]] = {"doopen": 5, "monopen": 1, "drive": 20, "move": 10}[name]
    check_schedule(plan, durations, {"at(bathroom)": 70})


# -- (e) translator: the new syntax and its errors ------------------------------------------

DUR_DOMAIN = """(define (domain d) (:types door)
  (:predicates (open ?d - door) (st))
  (:action push :parameters (?d - door) :duration {dur} :effect (open ?d)))"""
DUR_PROBLEM = """(define (problem p) (:domain d) (:objects d1 - door)
  (:init (not (open d1))) (:goal (open d1)) {deadline})"""


def dur_facts(dur: str, deadline: str = "") -> list[str]:
    return translate_text(DUR_DOMAIN.format(dur=dur), DUR_PROBLEM.format(deadline=deadline),
                          "d.pddl", "p.pddl").facts


def test_duration_and_deadline_facts() -> None:
    assert "duration(push(d1),7,7)." in dur_facts("7")
    assert "duration(push(d1),0,12)." in dur_facts("(0 12)")
    got = dur_facts("3", "(:deadline (and (open d1) (not (st))) 40) (:deadline (open d1) 9)")
    assert [f for f in got if f.startswith("deadline(")] == [
        "deadline(open(d1),40).", "deadline(open(d1),9)."]
    # a deadline on a static literal that holds is dropped, like a static goal
    assert not [f for f in dur_facts("3", "(:deadline (not (st)) 0)") if "deadline" in f]


@pytest.mark.parametrize(("dur", "deadline", "where", "message"), [
    ("-3", "", "d.pddl:3:51", "negative duration -3: expected whole seconds >= 0"),
    ("2.5", "", "d.pddl:3:51", "non-integer duration 2.5: expected whole seconds"),
    ("soon", "", "d.pddl:3:51", "expected duration in whole seconds, found 'soon'"),
    ("(9 2)", "", "d.pddl:3:51", "duration interval (9 2): MIN exceeds MAX"),
    ("(1 2 3)", "", "d.pddl:3:51", "expected :duration D or :duration (MIN MAX)"),
    ("(1 -2)", "", "d.pddl:3:54", "negative duration -2: expected whole seconds >= 0"),
    ("((1) 2)", "", "d.pddl:3:52", "expected duration (whole seconds), found a list"),
    ("1 :duration 2", "", "d.pddl:3:53", "duplicate :duration"),
    ("20000000", "", "d.pddl:3:51", "duration 20000000 is too large (at most 10000000 s)"),
    ("1", "(:deadline (shut d1) 3)", "p.pddl:2:57", "unknown predicate shut"),
    ("1", "(:deadline (open d1) -1)", "p.pddl:2:66", "negative deadline -1"),
    ("1", "(:deadline (open d1) 1.5)", "p.pddl:2:66", "non-integer deadline 1.5"),
    ("1", "(:deadline (open d1))", "p.pddl:2:45", "expected (:deadline LITERAL SECONDS)"),
    ("1", "(:deadline (open d9) 3)", "p.pddl:2:62", "undeclared object or constant d9"),
    ("1", "(:deadline (st) 3)", "p.pddl:2:56", "deadline can never be met: st is static"),
])
def test_bad_time_values(dur: str, deadline: str, where: str, message: str) -> None:
    with pytest.raises(InputError) as info:
        dur_facts(dur, deadline)
    assert str(info.value).startswith(f"{where}: error: {message}")


def test_cli_bad_duration_is_exit_2(tmp_path: Path) -> None:
    (tmp_path / "d.pddl").write_text(DUR_DOMAIN.format(dur="-1"))
    (tmp_path / "p.pddl").write_text(DUR_PROBLEM.format(deadline=""))
    proc = subprocess.run([PY, str(REPO / "tools" / "run.py"), "plan", str(tmp_path / "d.pddl"),
                           str(tmp_path / "p.pddl"), "--timed"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert proc.stderr.strip() == (f"{tmp_path / 'd.pddl'}:3:51: error: negative duration -1: "
                                   "expected whole seconds >= 0")
    assert "Traceback" not in proc.stderr


# -- the encoding itself -----------------------------------------------------------------------


def test_time_lp_keeps_the_time_atom_convention() -> None:
    base, step, check = split_parts(encoding_files(["hapx_base", "time"]))
    assert any("&diff" in rule and "horizon" not in rule for rule in step)
    assert any("&diff" in rule and "dk(L,t,B)" in rule for rule in check)


def test_time_lp_drop_in_with_clingodl(tmp_path: Path) -> None:
    facts = tmp_path / "facts.lp"
    facts.write_text(route_facts("(:deadline (at g) 10)"))
    proc = subprocess.run(
        [PY, "-m", "clingodl", *encoding_files(["hapx_base", "time"]), str(facts),
         "-c", "horizon=3"], capture_output=True, text=True, timeout=60)
    assert "SATISFIABLE" in proc.stdout and "UNSAT" not in proc.stdout
    assert "s(3,0)=6" in proc.stdout
    proc = subprocess.run(
        [PY, "-m", "clingodl", *encoding_files(["hapx_base", "time"]), str(facts),
         "-c", "horizon=1"], capture_output=True, text=True, timeout=60)
    assert "UNSATISFIABLE" in proc.stdout


def test_dl_options_go_to_the_theory() -> None:
    theory, rest = split_dl_options(["--propagate=full", "--no-rdl", "--parallel-mode=2"])
    assert theory == [("propagate", "full"), ("rdl", "no")] and rest == ["--parallel-mode=2"]
    plan = plan_timed(route_facts("(:deadline (at g) 10)"), max_horizon=4,
                      options=["--propagate=full", "--dl-heuristic=min"])
    assert plan["makespan"] == 6
