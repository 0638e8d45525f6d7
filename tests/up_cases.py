"""The shared contingent benchmarks as UP reads them, and the judging of UP's plans by
the possible-worlds reference (tests/reference.py), for tests/test_up.py and
bench/up_bench.py.

UP 1.3's PDDLReader rejects three habits of the shared files: actions without
``:parameters`` (medpks010), types used but never declared
(medpks010: ILLNESS and STAIN; colorballs2-2: gar) and an action named as a predicate
(medpks010: ``stain``).  ``pddl_text`` adds ``:parameters ()`` and the missing types
to the text; the shared name needs UP's environment to accept it
(``error_used_name = False``), which the caller sets.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from tests import reference

ROOT = Path(__file__).resolve().parents[1]
CONTINGENT = ROOT.parent / "shared" / "benchmarks" / "contingent"
if not CONTINGENT.is_dir():
    CONTINGENT = Path("/work/shared/benchmarks/contingent")

#: the instances whose text needs UP's environment to accept a name used twice
SHARED_NAMES = {"medpks010"}


def bench(name: str) -> tuple[str, str]:
    d = CONTINGENT / name
    return str(d / "domain.pddl"), str(d / "problem.pddl")


def pddl_text(name: str) -> tuple[str, str, int]:
    """The benchmark's domain and problem text as UP 1.3's reader takes it, and how
    many fixes the domain needed."""
    domain_file, problem_file = bench(name)
    domain = Path(domain_file).read_text()
    domain, fixed = re.subn(r"(\(:action\s+[^\s()]+)(\s+)(?=:precondition|:effect|:observe)",
                            r"\1 :parameters ()\2", domain, flags=re.I)
    declared = re.search(r"\(:types([^)]*)\)", domain, flags=re.I)
    names = set(re.findall(r"[^\s()-][^\s()]*", declared.group(1))) if declared else set()
    used = re.findall(r"\s-\s+([^\s()?-][^\s()]*)", domain)
    missing = [t for t in dict.fromkeys(used) if t not in names and t.lower() != "object"]
    if missing:  # a type used but never declared: declared, under object
        if declared:
            domain = (domain[:declared.end() - 1] + " " + " ".join(missing)
                      + domain[declared.end() - 1:])
        else:
            domain = re.sub(r"(\(:requirements[^)]*\))",
                            lambda m: f"{m.group(1)}\n(:types {' '.join(missing)})",
                            domain, count=1, flags=re.I)
        fixed += 1
    return domain, Path(problem_file).read_text(), fixed


# -- judging ------------------------------------------------------------------------


def worlds(problem: reference.Problem) -> list[int]:
    """The initial states of ``problem`` (those of ``Problem.worlds``, sorted), found
    by assigning the fluents that init/1 leaves open one after the other and cutting
    a partial state as soon as a group it decides fails: ``Problem.worlds`` tries
    2**fluents states, too many for wumpus05's 38 open fluents."""
    fixed = dict(problem.init)
    free = [i for i in range(len(problem.fluents)) if i not in fixed]
    groups = [("oneof", g) for g in problem.oneof.values()]
    groups += [("or", g) for g in problem.orclause.values()]
    # the open fluents group by group, so that a group is decided early
    order: list[int] = []
    for _, g in groups:
        order += [f for f, _ in g if f in free and f not in order]
    order += [f for f in free if f not in order]
    position = {f: i for i, f in enumerate(order)}
    due: list[list[tuple[str, list]]] = [[] for _ in range(len(order) + 1)]
    for kind, g in groups:  # a group is decided once its last open fluent is set
        due[max((position[f] + 1 for f, _ in g if f in position), default=0)].append((kind, g))
    base = sum(1 << i for i, v in fixed.items() if v)

    def decided(state: int, k: int) -> bool:
        for kind, g in due[k]:
            true = sum(problem.holds(state, lt) for lt in g)
            if (kind == "oneof" and true != 1) or true == 0:
                return False
        return True

    def extend(state: int, k: int) -> Iterator[int]:
        if not decided(state, k):
            return
        if k == len(order):
            yield state
            return
        yield from extend(state, k + 1)
        yield from extend(state | 1 << order[k], k + 1)

    return sorted(extend(base, 0))


def judge_problem(facts: str) -> reference.Problem:
    """reference.Problem of the facts with its worlds from ``worlds`` (the reference
    itself refuses more than MAX_FLUENTS fluents, for its own enumeration)."""
    limit, reference.MAX_FLUENTS = reference.MAX_FLUENTS, 1 << 30
    try:
        problem = reference.Problem.from_facts(facts)
    finally:
        reference.MAX_FLUENTS = limit
    problem._worlds = worlds(problem)
    return problem


def to_spec(plan: Any, mapping: Any) -> dict:
    """The SPEC §3 plan object of a ContingentPlan: a node is an occurrence at the step
    of its depth; a node with labelled children splits: the child labelled with the
    value false goes to a new branch (literal neg(F)), the other stays.  Every branch
    is a goal leaf (strong goals)."""
    term_of = {(a.name, tuple(o.name for o in objs)): term
               for term, (a, objs) in mapping.actions.items()}
    occurrences: list[dict] = []
    branches: list[dict] = []
    ids = [0]

    def walk(node: Any, b: int, t: int) -> None:
        ai = node.action_instance
        key = (ai.action.name, tuple(p.object().name for p in ai.actual_parameters))
        occurrences.append({"action": term_of[key], "step": t, "branch": b})
        labelled = [(obs, child) for obs, child in node.children if obs]
        plain = [child for obs, child in node.children if not obs]
        assert not (labelled and plain) and len(plain) <= 1 and len(labelled) <= 2
        if labelled:
            (fluent,) = {f for obs, _ in labelled for f in obs}
            ids[0] += 1
            child_id = ids[0]
            branches.append({"step": t, "parent": b, "child": child_id,
                             "literal": f"neg({mapping.hapx_literal(fluent)})"})
            for obs, child in labelled:
                walk(child, b if obs[fluent].bool_constant_value() else child_id, t + 1)
        elif plain:
            walk(plain[0], b, t + 1)

    if plan.root_node is not None:
        walk(plan.root_node, 0, 0)
    return {
        "status": "plan",
        "horizon": 1 + max((o["step"] for o in occurrences), default=-1),
        "occurrences": occurrences,
        "branches": branches,
        "leaves": [{"branch": b, "goal": True} for b in range(ids[0] + 1)],
        "knowledge": [],
    }
