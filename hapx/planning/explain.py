"""Explain a narrative: what must have been abnormal, and who changed the world.

Given the problem's facts and a narrative (``exec/3``, ``sensed/2``, ``idle/2``
facts), solve the online program with ``explain.lp`` and ``quality.lp`` over the
steps of the narrative, with the goal left out (nothing is planned), minimising the
number of exogenous actions (the seed's criterion @4).  The result lists the
postdicted abnormalities and every optimal explanation (a set of exogenous
occurrences); no model means the narrative contradicts the domain even with the
allowed number of exogenous actions.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable

import clingo
from clingo import ast

from hapx.model.problem import facts_without, problem_of
from hapx.solver.encodings import program
from hapx.solver.multishot import solve_raw
from hapx.solver.solve import derive_facts, facts_of
from hapx.solver.statements import parse_statements
from translator import InputError

NARRATIVE = {("exec", 3), ("sensed", 2), ("idle", 2)}


def read_narrative(text: str, name: str = "<narrative>") -> tuple[str, int]:
    """Check a narrative file; return it and its last step."""
    last = 0

    def on_statement(stm: ast.AST) -> None:
        nonlocal last
        if stm.ast_type == ast.ASTType.Program or stm.ast_type == ast.ASTType.Comment:
            return
        pos = stm.location.begin
        where = (name, pos.line, pos.column)
        if stm.ast_type != ast.ASTType.Rule or stm.body:
            raise InputError(*where, "expected a fact exec(A,T,B), sensed(L,T) or idle(T,B)")
        atom = stm.head.atom if stm.head.ast_type == ast.ASTType.Literal else None
        sym = getattr(atom, "symbol", None)
        if sym is None or sym.ast_type != ast.ASTType.Function:
            raise InputError(*where, "expected a fact exec(A,T,B), sensed(L,T) or idle(T,B)")
        if (sym.name, len(sym.arguments)) not in NARRATIVE:
            raise InputError(
                *where,
                f"unknown narrative fact {sym.name}/{len(sym.arguments)}"
                " (expected exec/3, sensed/2 or idle/2)",
            )
        step_arg = sym.arguments[1] if sym.name != "idle" else sym.arguments[0]
        try:
            step = clingo.parse_term(str(step_arg)).number
        except (RuntimeError, TypeError) as err:
            raise InputError(*where, f"the step {step_arg} is not a number") from err
        last = max(last, step)

    for stm in parse_statements(text, name, "the narrative"):
        on_statement(stm)
    return text, last


def abnormal_fluents(facts: str) -> frozenset[str]:
    """The fluents the facts declare abnormalities (abnormal/1: the translator says so
    of the predicates named ab_..., SPEC §1)."""
    return problem_of(facts).abnormal


def abnormality_knowledge(
    atoms: Iterable[clingo.Symbol], at: int, branches: set[int], abnormal: Collection[str]
) -> set[tuple[str, int, int]]:
    """(literal, step, branch) of every knows(L,step,at,branch) about an abnormal fluent
    (``abnormal``, abnormal_fluents)."""
    found = set()
    for a in atoms:
        if (
            a.match("knows", 4)
            and a.arguments[2].number == at
            and a.arguments[3].number in branches
        ):
            lit = a.arguments[0]
            fluent = lit.arguments[0] if lit.match("neg", 1) else lit
            if str(fluent) in abnormal:
                found.add((str(lit), a.arguments[1].number, a.arguments[3].number))
    return found


def earliest_steps(known: set[tuple[str, int, int]]) -> dict[tuple[str, int], int]:
    """(literal, branch) -> the earliest step it is known to have held."""
    earliest: dict[tuple[str, int], int] = {}
    for lit, step, branch in known:
        key = (lit, branch)
        earliest[key] = min(step, earliest.get(key, step))
    return earliest


#: The signatures of the goals (SPEC §2): what a program that plans nothing leaves out.
GOALS = (("goal", 1), ("sGoal", 1))


def without_goals(facts: str) -> str:
    """The facts without goal/1 and sGoal/1: nothing needs to be planned
    (hapx.model.problem.facts_without)."""
    goalless = facts_without(facts, GOALS)
    if facts_of(facts).plain:  # the same facts but goal/1 and sGoal/1
        derive_facts(goalless, facts, GOALS)
    return goalless


def plain_facts(text: str) -> bool:
    """Every atom of ``text`` is a fact (no rule leaves one open: no choice, external
    or disjunction)."""
    return facts_of(text).plain


def explain(
    facts: str,
    narrative: str,
    horizon: int,
    max_branch: int = 7,
    max_exo: int = -1,
    exo_mod: int = 10,
) -> dict:
    """Postdictions and optimal explanations of a narrative up to ``horizon``."""
    abnormal = abnormal_fluents(facts)
    facts = without_goals(facts)
    files = program("explain", optimize=True)  # quality.lp: the fewest exogenous actions
    consts = {"max_branch": max_branch, "strong_goals": 0, "max_exo": max_exo, "exo_mod": exo_mod}
    models = solve_raw(
        facts + "\n" + narrative, horizon, files, consts, ["--opt-mode=optN"]
    )
    optimal = [atoms for atoms, is_opt in models if is_opt] or [m for m, _ in models[-1:]]
    if not optimal:
        return {"status": "inconsistent", "horizon": horizon, "postdicted": [], "explanations": []}
    postdicted = None
    explanations = []
    for atoms in optimal:
        leaves = {
            a.arguments[1].number
            for a in atoms
            if a.match("uBr", 2) and a.arguments[0].number == horizon
        }
        found = abnormality_knowledge(atoms, horizon, leaves, abnormal)
        postdicted = found if postdicted is None else postdicted & found
        expl = sorted(
            (str(a.arguments[0]), a.arguments[1].number, a.arguments[2].number)
            for a in atoms
            if a.match("exoHappened", 3)
        )
        if expl not in explanations:
            explanations.append(expl)
    earliest = earliest_steps(postdicted or set())
    return {
        "status": "explained",
        "horizon": horizon,
        "postdicted": [
            {"literal": lit, "step": step, "branch": branch}
            for (lit, branch), step in sorted(earliest.items())
        ],
        "explanations": [
            [{"action": a, "step": t, "branch": b} for a, t, b in e] for e in explanations
        ],
    }


def explanation_text(result: dict) -> str:
    if result["status"] != "explained":
        return (
            f"no explanation: the narrative contradicts the domain up to step "
            f"{result['horizon']} (with the allowed number of exogenous actions)"
        )
    lines = [f"narrative up to step {result['horizon']}"]
    for p in result["postdicted"]:
        lines.append(
            f"postdicted  {p['literal']} (held from step {p['step']} on, branch {p['branch']})"
        )
    if not result["postdicted"]:
        lines.append("postdicted  no abnormality")
    for i, e in enumerate(result["explanations"], 1):
        what = ", ".join(f"{x['action']} at step {x['step']}" for x in e) or "nothing happened"
        lines.append(f"explanation {i}: {what}")
    return "\n".join(lines)
