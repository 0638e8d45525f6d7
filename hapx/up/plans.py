"""A SPEC §3 plan object to UP's ContingentPlan (``plan_to_contingent``): the
sequential order of each parallel step, when one is sound."""

from __future__ import annotations

from unified_planning.exceptions import (
    UPUsageError,
)
from unified_planning.plans import ContingentPlan, ContingentPlanNode

from hapx.model.literal import fluent_of
from hapx.solver.solve import facts_of
from hapx.up.facts import UPFacts

# ---------------------------------------------------------------------------
# the plan dict (SPEC §3) -> ContingentPlan


def plan_to_contingent(plan: dict, mapping: UPFacts) -> ContingentPlan:
    """The UP plan of a SPEC §3 plan object (status "plan")."""
    env = mapping.problem.environment
    em = env.expression_manager
    parent: dict[int, tuple[int, int]] = {}  # child branch -> (parent, split step)
    splits: dict[tuple[int, int], tuple[int, str]] = {}  # (step, parent) -> (child, literal)
    for br in plan.get("branches", []):
        parent[br["child"]] = (br["parent"], br["step"])
        if br.get("literal") is None:
            raise UPUsageError(f"hapx: a split without a sensing result: {br}")
        if (br["step"], br["parent"]) in splits:
            raise UPUsageError(f"hapx: two splits of branch {br['parent']} at step "
                               f"{br['step']}")
        splits[(br["step"], br["parent"])] = (br["child"], br["literal"])
    acts: dict[tuple[int, int], list[str]] = {}  # (step, owner branch) -> actions
    for occ in plan.get("occurrences", []):
        if occ["action"] in mapping.actions:  # not an exogenous occurrence
            acts.setdefault((occ["step"], occ["branch"]), []).append(occ["action"])
    horizon = int(plan.get("horizon") or 0)

    def owner(b: int, t: int) -> int:
        while b in parent and t <= parent[b][1]:
            b = parent[b][0]
        return b

    reads, writes = _reads_writes(mapping.facts)

    done: dict[tuple[int, int], list[str]] = {}

    def ordered(b: int, t: int) -> list[str]:
        """The actions at step t on branch b's path, one after the other, in an order
        in which each sees the state it saw in the step: an action that changes what
        another reads (its executability conditions, the conditions of its effects,
        what it senses) comes after it.  Among those free to go, the one sensing the
        split's fluent first, then the other sensing actions, then the rest (the same
        order for a split's child at the split step as for its parent).  UPUsageError
        when no order is sound: hapx's step is parallel, and a sequence that gives
        some action another state than the step's would be a different plan."""
        own = owner(b, t)
        if (t, own) in done:
            return done[(t, own)]
        split = splits.get((t, own))
        fluent = fluent_of(split[1]) if split else None

        def rank(a: str) -> tuple[int, str]:
            kps = mapping.kps.get(a, set())
            return (0 if fluent in kps else 1 if kps else 2, a)

        left = sorted(acts.get((t, own), []), key=rank)
        out: list[str] = []
        while left:
            # free: an action none of whose writes another remaining action reads
            free = [a for a in left
                    if not any(writes.get(a, set()) & reads.get(o, set())
                               for o in left if o != a)]
            if not free:
                raise UPUsageError(
                    f"hapx: the actions {', '.join(left)} of step {t} change what each "
                    "other reads: no sequence of them means what the parallel step "
                    "means, so the plan has no ContingentPlan (it is planner.last_plan); "
                    "plan with max_actions 1 for a plan of one action a step")
            out.append(free[0])
            left.remove(free[0])
        if split is not None and not any(fluent in mapping.kps.get(a, ()) for a in out):
            raise UPUsageError(f"hapx: the split at step {t} of branch {own} on {fluent} "
                               "has no action that senses it")
        done[(t, own)] = out
        return out

    def build(b: int, t: int, k: int) -> ContingentPlanNode | None:
        while True:
            here = ordered(b, t)
            if k < len(here):
                break
            t, k = t + 1, 0
            if t >= horizon:
                return None
        term = here[k]
        node = ContingentPlanNode(mapping.action_instance(term))
        split = splits.get((t, b))
        # the plan branches at the step's first action that senses the split's fluent;
        # the actions after it in the step are in both branches (a split's child shares
        # its parent's step)
        if split is not None and k == next(
                i for i, a in enumerate(here) if fluent_of(split[1]) in mapping.kps.get(a, ())):
            child, literal = split
            fluent, value = mapping.literal(literal)
            for branch, v in ((b, not value), (child, value)):
                sub = build(branch, t, k + 1)
                if sub is not None:
                    node.add_child({fluent: em.Bool(v)}, sub)
        else:
            sub = build(b, t, k + 1)
            if sub is not None:
                node.add_child({}, sub)
        return node

    root = build(0, 0, 0)
    return ContingentPlan(root, env)


def _reads_writes(facts: str) -> tuple[dict[str, set[str]], dict[str, set[str]]]:
    """Action -> the fluents it reads (executability conditions, conditions of its
    effect propositions, what it senses), and -> the fluents its effects change."""
    read = facts_of(facts)
    reads: dict[str, set[str]] = {}
    writes: dict[str, set[str]] = {}
    owner = {str(e): str(a) for a, e in read.args("hasEP", 2)}
    for a, lit in read.args("hasPre", 2):
        reads.setdefault(str(a), set()).add(fluent_of(str(lit)))
    for a, f in read.args("hasKP", 2):
        reads.setdefault(str(a), set()).add(str(f))
    for e, lit in read.args("hasCond", 2):
        reads.setdefault(owner.get(str(e), ""), set()).add(fluent_of(str(lit)))
    for e, lit in read.args("hasEff", 2):
        writes.setdefault(owner.get(str(e), ""), set()).add(fluent_of(str(lit)))
    return reads, writes
