"""Tests of the translator: PDDL-like text -> the facts of SPEC §2."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import contingent_dir
from translator import InputError, translate_files, translate_text

REPO = Path(__file__).resolve().parents[1]
BAD = REPO / "tests" / "data" / "bad"
BENCHMARKS = contingent_dir()

DOOR_DOMAIN = """; the seed's door example
(define (domain door)
  (:types door)
  (:predicates (open ?d - door) (ab_doopen ?d - door))
  (:action doopen
     :parameters (?d - door)
     :effect (when (not (ab_doopen ?d)) (open ?d)))
  (:action senseopen
     :parameters (?d - door)
     :observe (open ?d)))
"""
DOOR_PROBLEM = """(define (problem door1) (:domain door)
  (:objects d1 - door)
  (:init (not (open d1)))
  (:goal weak (open d1)))
"""
DOOR_FACTS = [
    "a(doopen(d1)).",
    "a(senseopen(d1)).",
    "abnormal(ab_doopen(d1)).",
    "fl(ab_doopen(d1)).",
    "fl(open(d1)).",
    "goal(open(d1)).",
    "hasCond(ep(doopen(d1),0),neg(ab_doopen(d1))).",
    "hasEP(doopen(d1),ep(doopen(d1),0)).",
    "hasEff(ep(doopen(d1),0),open(d1)).",
    "hasKP(senseopen(d1),open(d1)).",
    "init(neg(open(d1))).",
]


def facts(domain_body: str, problem_body: str = "", objects: str = "",
          requirements: str = "", closed_init: bool | None = None) -> list[str]:
    """Facts of a small domain ``d`` and problem, given their inner sections."""
    domain = f"(define (domain d) {requirements} {domain_body})"
    problem = f"(define (problem p) (:domain d) (:objects {objects}) {problem_body})"
    return translate_text(domain, problem, closed_init=closed_init).facts


def error(domain: str, problem: str = DOOR_PROBLEM) -> str:
    with pytest.raises(InputError) as info:
        translate_text(domain, problem)
    return str(info.value)


# -- the door example and small snippets ---------------------------------------


def test_door_example() -> None:
    t = translate_text(DOOR_DOMAIN, DOOR_PROBLEM)
    assert t.facts == DOOR_FACTS
    assert t.program == "\n".join(DOOR_FACTS) + "\n"


def test_door_example_from_files(tmp_path: Path) -> None:
    (tmp_path / "d.pddl").write_text(DOOR_DOMAIN)
    (tmp_path / "p.pddl").write_text(DOOR_PROBLEM)
    assert translate_files(tmp_path / "d.pddl", str(tmp_path / "p.pddl")).facts == DOOR_FACTS


def test_static_predicates_are_evaluated_away() -> None:
    got = facts(
        """(:types room)
           (:predicates (at ?r - room) (connects ?a ?b - room))
           (:action drive :parameters (?a ?b - room)
              :precondition (and (at ?a) (connects ?a ?b))
              :effect (and (not (at ?a)) (at ?b)))""",
        "(:init (at r1) (connects r1 r2)) (:goal strong (and (at r2) (connects r1 r2)))",
        "r1 r2 - room")
    assert got == [
        "a(drive(r1,r2)).", "fl(at(r1)).", "fl(at(r2)).",
        "hasEP(drive(r1,r2),ep(drive(r1,r2),0)).", "hasEP(drive(r1,r2),ep(drive(r1,r2),1)).",
        "hasEff(ep(drive(r1,r2),0),neg(at(r1))).", "hasEff(ep(drive(r1,r2),1),at(r2)).",
        "hasPre(drive(r1,r2),at(r1)).", "init(at(r1)).", "sGoal(at(r2)).",
    ]


def test_when_with_conjunctive_effect_gives_one_ep_per_literal() -> None:
    got = facts("""(:predicates (p) (q) (r) (s))
                   (:action go :effect (when (and (p) (q)) (and (r) (not (s)))))""",
                "(:init (unknown (p)) (unknown (q)))", closed_init=False)
    assert got == [
        "a(go).", "fl(p).", "fl(q).", "fl(r).", "fl(s).",
        "hasCond(ep(go,0),p).", "hasCond(ep(go,0),q).",
        "hasCond(ep(go,1),p).", "hasCond(ep(go,1),q).",
        "hasEP(go,ep(go,0)).", "hasEP(go,ep(go,1)).",
        "hasEff(ep(go,0),r).", "hasEff(ep(go,1),neg(s)).",
    ]


def test_nested_when_conjoins_conditions() -> None:
    unknown = "(:init (unknown (p)) (unknown (q)))"
    nested = facts("(:predicates (p) (q) (r)) (:action go :effect (when (p) (when (q) (r))))",
                   unknown)
    flat = facts("(:predicates (p) (q) (r)) (:action go :effect (when (and (p) (q)) (r)))",
                 unknown)
    assert nested == flat
    assert "hasCond(ep(go,0),q)." in nested


def test_static_conditions_of_effects() -> None:
    got = facts(
        """(:predicates (big ?x) (red ?x) (p ?x))
           (:action paint :parameters (?x) :effect (and (when (big ?x) (p ?x))
                                                         (when (red ?x) (not (p ?x)))))""",
        "(:init (big o1))", "o1")
    assert "hasEff(ep(paint(o1),0),p(o1))." in got  # condition true: disappears
    assert not any(f.startswith("hasCond") for f in got)
    assert "hasEP(paint(o1),ep(paint(o1),1))." not in got  # condition false: EP dropped


def test_type_hierarchy_constants_and_name_mapping() -> None:
    got = facts(
        """(:types door window - portal portal)
           (:constants main-door - door)
           (:predicates (OPEN ?p - portal))
           (:action Close-It :parameters (?p - portal) :effect (not (open ?p)))""",
        "", "w-1 - window x - object")
    assert [f for f in got if f.startswith("a(")] == ["a(close_it(main_door)).",
                                                     "a(close_it(w_1))."]


def test_init_groups_unknown_and_ab_fluents() -> None:
    got = facts(
        """(:predicates (at ?x) (ab_x ?x) (lit ?x))""",
        """(:init (oneof (at a) (at b)) (or (at a) (not (lit a))) (oneof (lit a) (lit b))
                  (unknown (lit b)) (at c))""",
        "a b c")
    assert got == [
        "fl(at(a)).", "fl(at(b)).", "fl(at(c)).", "fl(lit(a)).", "fl(lit(b)).",
        "init(at(c)).",
        "oneof(0,at(a)).", "oneof(0,at(b)).", "oneof(1,lit(a)).", "oneof(1,lit(b)).",
        "orClause(0,at(a)).", "orClause(0,neg(lit(a))).",
    ]
    # ab_ predicates are fluents even if nothing changes them: never evaluated away
    got = facts("(:predicates (ab_x ?x)) (:action a1 :parameters (?x) :precondition (ab_x ?x))",
                "", "o")
    assert got == ["a(a1(o)).", "abnormal(ab_x(o)).", "fl(ab_x(o)).", "hasPre(a1(o),ab_x(o))."]


def test_goals_weak_strong_maintain_and_static() -> None:
    got = facts("(:predicates (p) (q) (s)) (:action go :effect (and (p) (q)))",
                "(:init (s)) (:goal weak (p)) (:goal (and (q) (s))) (:maintain (not (p)))")
    assert [f for f in got if "oal(" in f] == ["goal(p).", "mGoal(neg(p)).", "sGoal(q)."]
    with pytest.raises(InputError, match=r"problem.pddl:1:\d+: error: goal can never hold"):
        facts("(:predicates (p) (s)) (:action go :effect (p))", "(:goal (s))")


def test_facts_are_sorted_unique_and_deterministic() -> None:
    one = translate_text(DOOR_DOMAIN, DOOR_PROBLEM).facts
    assert one == sorted(set(one)) == translate_text(DOOR_DOMAIN, DOOR_PROBLEM).facts


# -- the seed's flat forms and standard PDDL give the same facts ---------------


def test_flat_and_standard_forms_agree() -> None:
    flat = facts(
        """(:types door)
           (:predicates (open ?d - door) (locked ?d - door) (ab_doopen ?d - door))
           (:action doopen :parameters (?d - door)
              :executable (and (not (locked ?d)))
              :effect when (and (not (ab_doopen ?d)) (not (locked ?d))) (open ?d))""",
        "(:init (not (open d1)) (not (locked d1)) (unknown (locked d1))) "
        "(:goal strong (open d1))",
        "d1 - door")
    standard = facts(
        """(:TYPES Door)
           (:PREDICATES (Open ?d - Door) (Locked ?d - Door) (ab_doOpen ?d - Door))
           (:action doOpen :parameters (?d - DOOR)
              :precondition (not (locked ?d))
              :effect (and (when (and (not (ab_doopen ?d)) (not (Locked ?d)))
                                 (and (open ?d)))))""",
        "(:init (and (not (open D1)) (not (locked d1)) (unknown (LOCKED d1)))) "
        "(:goal (open d1))",
        "D1 - door")
    assert flat == standard


def test_actions_without_parameters() -> None:
    assert facts("(:predicates (p)) (:action look :observe (p))") == [
        "a(look).", "fl(p).", "hasKP(look,p)."]
    assert facts("(:predicates (p)) (:action look :parameters () :observe (p))") == [
        "a(look).", "fl(p).", "hasKP(look,p)."]


# -- closed-world init ----------------------------------------------------------

CLOSED_DOMAIN = """(:types pos)
   (:predicates (at ?p - pos) (seen ?p - pos))
   (:action look :parameters (?p - pos) :observe (seen ?p))"""
CLOSED_PROBLEM = "(:init (at p1) (unknown (seen p2)) (oneof (at p2) (at p3)))"


def test_closed_world_init() -> None:
    got = facts(CLOSED_DOMAIN, CLOSED_PROBLEM, "p1 p2 p3 - pos", closed_init=True)
    assert [f for f in got if f.startswith("init(")] == [
        "init(at(p1)).", "init(neg(seen(p1))).", "init(neg(seen(p3))).",
    ]
    assert "fl(seen(p3))." in got


def test_closed_world_leaves_out_atoms_nothing_mentions() -> None:
    domain = """(:types pos)
       (:constants p1 - pos)
       (:predicates (at ?p - pos))
       (:action jump :effect (at p1))"""
    got = facts(domain, "(:init)", "p2 p3 - pos", closed_init=True)
    assert [f for f in got if f.startswith(("init(", "fl("))] == [
        "fl(at(p1)).", "init(neg(at(p1))).",
    ]


def test_closed_world_follows_contingent_pddl() -> None:
    """Closed world when the domain declares :contingent or the problem says what is
    not known as CLG problems do (oneof, or, unknown, :hidden); open world otherwise,
    and either way when the caller says so (--closed-init, --open-init)."""
    args = (CLOSED_DOMAIN, CLOSED_PROBLEM, "p1 p2 p3 - pos")
    contingent = "(:requirements :strips :contingent)"
    closed = facts(*args, closed_init=True)
    assert facts(*args, requirements=contingent) == closed
    assert facts(*args) == closed  # its oneof and unknown make it contingent PDDL
    assert facts(*args, requirements=contingent, closed_init=False) == facts(
        *args, closed_init=False)
    assert "init(neg(seen(p1)))." not in facts(*args, closed_init=False)
    # nothing said of what is not known: the h-approximation's open world
    plain = (CLOSED_DOMAIN, "(:init (at p1))", "p1 p2 p3 - pos")
    assert facts(*plain) == facts(*plain, closed_init=False)
    assert "init(neg(seen(p1)))." not in facts(*plain)
    hidden = (CLOSED_DOMAIN, "(:init (at p1)) (:hidden (seen p1))", "p1 p2 p3 - pos")
    assert facts(*hidden) == facts(*hidden, closed_init=True)


# -- monitoring and exogenous actions ------------------------------------------


def test_monitor_forms_agree() -> None:
    short = facts("""(:types door) (:predicates (open ?d - door))
                     (:action monopen :parameters (?d - door) :monitor (open ?d))""",
                  "", "d1 - door")
    seed = facts("""(:types door) (:predicates (open ?d - door))
                    (:action monopen :parameters (?d - door)
                       :effect (mon_open ?d) :observe (open ?d))""",
                 "", "d1 - door")
    assert short == seed == [
        "a(monopen(d1)).", "fl(mon_open(d1)).", "fl(open(d1)).",
        "hasEP(monopen(d1),ep(monopen(d1),0)).", "hasEff(ep(monopen(d1),0),mon_open(d1)).",
        "hasKP(monopen(d1),open(d1)).", "hasMon(monopen(d1),open(d1)).",
        "monitors(mon_open(d1),open(d1)).",
    ]


def test_exogenous_actions() -> None:
    got = facts("""(:predicates (open ?d))
                   (:exogenous exoclose :parameters (?d) :effect (not (open ?d)))""",
                "", "d1")
    assert got == ["a(exoclose(d1)).", "ea(exoclose(d1)).", "fl(open(d1)).",
                   "hasEP(exoclose(d1),ep(exoclose(d1),0)).",
                   "hasEff(ep(exoclose(d1),0),neg(open(d1))).",
                   ]


def test_exogenous_effects_must_be_disjoint() -> None:
    with pytest.raises(InputError, match="exogenous actions exoa and exob both have"):
        facts("""(:predicates (p))
                 (:exogenous exoa :effect (p))
                 (:exogenous exob :effect (p))""")


# -- bad input ------------------------------------------------------------------

DOOR = DOOR_DOMAIN


@pytest.mark.parametrize(("domain", "problem", "where", "message"), [
    (DOOR.replace("(open ?d)))\n", "(open ?d))\n"), DOOR_PROBLEM, "domain.pddl:5:3",
     "unbalanced parentheses"),
    (DOOR + ")", DOOR_PROBLEM, "domain.pddl:11:1", "unbalanced parentheses"),
    (DOOR.replace("(:types", "(:typez"), DOOR_PROBLEM, "domain.pddl:3:3",
     "unknown domain section :typez"),
    (DOOR.replace("(domain door)", "(domain door) oops"), DOOR_PROBLEM, "domain.pddl:2:23",
     "unexpected token"),
    (DOOR.replace(":observe", ":observe (open ?d) :oops"), DOOR_PROBLEM, "domain.pddl:10",
     "unknown action field :oops"),
    (DOOR.replace("(open ?d)))", "(opne ?d)))", 1), DOOR_PROBLEM, "domain.pddl:7:42",
     "unknown predicate opne"),
    (DOOR.replace("(open ?d)))", "(open ?d ?d)))", 1), DOOR_PROBLEM, "domain.pddl:7:41",
     "wrong arity"),
    (DOOR.replace("(?d - door)", "(?d - dor)", 1), DOOR_PROBLEM, "domain.pddl:6:24",
     "undeclared type dor"),
    (DOOR, DOOR_PROBLEM.replace("(open d1)))", "(open d9)))"), "problem.pddl:3:21",
     "undeclared object or constant d9"),
    (DOOR.replace("(open ?d)))", "(open d1)))", 1), DOOR_PROBLEM, "domain.pddl:7:47",
     "undeclared constant d1"),
    (DOOR.replace("(ab_doopen ?d))", "(ab_doopen ?x))", 1), DOOR_PROBLEM, "domain.pddl:7:36",
     "variable ?x is not among the parameters of action doopen"),
    (DOOR.replace("(:types door)", "(:types door door)"), DOOR_PROBLEM, "domain.pddl:3:16",
     "duplicate type door"),
    (DOOR.replace("(:action senseopen", "(:action doopen"), DOOR_PROBLEM, "domain.pddl:8:12",
     "duplicate action doopen"),
    (DOOR.replace("(ab_doopen ?d - door))", "(ab_doopen ?d - door) (open ?x))"),
     DOOR_PROBLEM, "domain.pddl:4:56", "duplicate predicate open"),
    (DOOR, DOOR_PROBLEM.replace("d1 - door", "d1 d1 - door"), "problem.pddl:2:16",
     "duplicate object d1"),
    (DOOR, DOOR_PROBLEM.replace("d1 - door", "d1 2d - door"), "problem.pddl:2:16",
     "cannot become an ASP constant"),
    (DOOR, DOOR_PROBLEM.replace("d1 - door", "d1 d$ - door"), "problem.pddl:2:16",
     "cannot become an ASP constant"),
    (DOOR, DOOR_PROBLEM.replace("d1 - door", "d1 d-2 d_2 - door"), "problem.pddl:2:20",
     "names 'd-2' and 'd_2' both become the ASP constant 'd_2'"),
    (DOOR, DOOR_PROBLEM.replace("(:init", "(:init (oneof (and (open d1)) (open d1))"),
     "problem.pddl:3:17", "unsupported"),
    (DOOR, DOOR_PROBLEM.replace("(:goal weak", "(:goal ?d"), "problem.pddl:4:10",
     "expected weak, strong or a condition"),
    (DOOR, DOOR_PROBLEM.replace("(:goal weak (open d1))", "(:goal weak (open ?d))"),
     "problem.pddl:4:21", "variable ?d in the problem"),
    (DOOR.replace(":effect (when", ":effect (or"), DOOR_PROBLEM, "domain.pddl:7:15",
     "(or ...) is not supported here"),
    ("", DOOR_PROBLEM, "domain.pddl:1:1", "empty file"),
    ("; nothing but a comment\n", DOOR_PROBLEM, "domain.pddl:1:1", "empty file"),
    (DOOR, "\n\x00\x01\x02", "problem.pddl:2:1", "binary data"),
    ("(" * 20000 + ")" * 20000, DOOR_PROBLEM, "domain.pddl:1:", "nested deeper"),
    ("(" * 20000, DOOR_PROBLEM, "domain.pddl:1:20000", "unbalanced parentheses"),
])
def test_bad_input(domain: str, problem: str, where: str, message: str) -> None:
    text = error(domain, problem)
    assert text.startswith(where), text
    assert ": error: " in text and message in text, text


def test_exogenous_overlap_names_both_actions() -> None:
    domain = DOOR.replace("(:action senseopen", """(:exogenous exoclose :parameters (?d - door)
        :effect (not (open ?d)))
      (:exogenous exojam :parameters (?d - door) :effect (and (not (open ?d))))
      (:action senseopen""")
    text = error(domain)
    assert text.startswith("domain.pddl:10:7: error: exogenous actions exoclose(d1) "
                           "and exojam(d1) both have the effect neg(open(d1))"), text


def test_input_error_fields() -> None:
    e = InputError("f.pddl", 3, 7, "something")
    assert str(e) == "f.pddl:3:7: error: something"
    assert (e.file, e.line, e.column, e.message) == ("f.pddl", 3, 7, "something")


def test_missing_and_binary_files(tmp_path: Path) -> None:
    (tmp_path / "p.pddl").write_text(DOOR_PROBLEM)
    with pytest.raises(InputError, match=r"nope\.pddl:1:1: error: cannot read file"):
        translate_files(tmp_path / "nope.pddl", tmp_path / "p.pddl")
    with pytest.raises(InputError, match=r"not_utf8\.pddl:2:22: error: binary data"):
        translate_files(BAD / "not_utf8.pddl", tmp_path / "p.pddl")


# -- command line ---------------------------------------------------------------


def run_cli(*args: str | Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "translator", *map(str, args)],
                          cwd=REPO, capture_output=True, text=True, timeout=60)


def test_cli_prints_facts_and_writes_file(tmp_path: Path) -> None:
    (tmp_path / "d.pddl").write_text(DOOR_DOMAIN)
    (tmp_path / "p.pddl").write_text(DOOR_PROBLEM)
    done = run_cli(tmp_path / "d.pddl", tmp_path / "p.pddl")
    assert done.returncode == 0 and done.stdout.splitlines() == DOOR_FACTS
    out = tmp_path / "facts.lp"
    done = run_cli(tmp_path / "d.pddl", tmp_path / "p.pddl", "--closed-init", "-o", out)
    assert done.returncode == 0 and done.stdout == ""
    assert "init(neg(ab_doopen(d1)))." in out.read_text().splitlines()


@pytest.mark.parametrize(("domain", "where"), [
    (BAD / "unbalanced.pddl", "unbalanced.pddl:2:3: error: unbalanced parentheses"),
    (BAD / "not_utf8.pddl", "not_utf8.pddl:2:22: error: binary data"),
    (BAD / "undeclared_constant.pddl", "undeclared_constant.pddl:3:31: error: undeclared"),
    (BAD / "missing.pddl", "missing.pddl:1:1: error: cannot read file"),
])
def test_cli_errors(tmp_path: Path, domain: Path, where: str) -> None:
    (tmp_path / "p.pddl").write_text(DOOR_PROBLEM)
    done = run_cli(domain, tmp_path / "p.pddl")
    assert done.returncode == 2
    assert done.stdout == "" and "Traceback" not in done.stderr
    assert done.stderr.startswith(str(domain)) and where in done.stderr, done.stderr


def test_cli_deep_nesting(tmp_path: Path) -> None:
    (tmp_path / "d.pddl").write_text("(" * 20000 + ")" * 20000)
    (tmp_path / "p.pddl").write_text(DOOR_PROBLEM)
    done = run_cli(tmp_path / "d.pddl", tmp_path / "p.pddl")
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert "nested deeper" in done.stderr


# -- the public contingent benchmarks -------------------------------------------

INSTANCES = sorted(p.name for p in BENCHMARKS.glob("*") if (p / "domain.pddl").exists())


def test_all_ten_benchmarks_are_there() -> None:
    assert len(INSTANCES) == 10


@pytest.mark.parametrize("name", INSTANCES)
def test_benchmark_translates(name: str) -> None:
    t = translate_files(BENCHMARKS / name / "domain.pddl", BENCHMARKS / name / "problem.pddl")
    kinds = {f.split("(", 1)[0] for f in t.facts}
    assert {"a", "fl", "init", "sGoal"} <= kinds
    assert {"hasKP", "hasEff"} <= kinds
    assert t.facts == sorted(set(t.facts))
    assert all(f.endswith(").") for f in t.facts)
    fluents = {f[3:-2] for f in t.facts if f.startswith("fl(")}
    inits = {f[5:-2].removeprefix("neg(").removesuffix(")") if f.startswith("init(neg(")
             else f[5:-2] for f in t.facts if f.startswith("init(")}
    assert inits <= fluents
