"""hapx as a Unified Planning engine (SPEC §6): ``OneshotPlanner(name="hapx")``.

    from unified_planning.shortcuts import OneshotPlanner
    import hapx.up  # registers the engine "hapx"
    with OneshotPlanner(name="hapx") as planner:
        result = planner.solve(problem)  # a ContingentProblem -> a ContingentPlan

The problem goes from UP's objects straight to the facts of SPEC §2 (``UPFacts``; no
PDDL text in between), named as the translator names them (translator/ground.py):
constants lower-case with ``-`` as ``_``, a ground action ``name(arg,...)``, effect
propositions ``ep(ACTION,I)``, literals ``F`` or ``neg(F)``.  As in the translator, a
fluent that no action changes or senses, no initial constraint leaves open and whose
name does not start with ``ab_`` is static: evaluated away while grounding.

The initial state is UP's: a fluent with a value (explicit, or its fluent's default)
is known; a fluent of a ``oneof``/``or``/``unknown`` constraint (a hidden fluent) is
unknown, its constraints are ``oneof/2`` and ``orClause/2`` (``unknown`` adds no
constraint); a fluent without any value (UP's UNDEFINED_INITIAL_SYMBOLIC) is unknown,
hapx's open world.  Goals are strong (``sGoal/1``: known in every leaf) unless the
engine option ``weak`` is set (``goal/1``: known in at least one leaf).

Engine options (``OneshotPlanner(name="hapx", params={...})``): ``max_horizon``
(default 40), ``horizon`` (exactly this one), ``weak`` (default False),
``max_actions`` (actions per step, default 1: UP's plan nodes are sequential; 0 = no
bound: the actions of one step are then serialised in an order where none changes
what a later one reads, and ``solve`` raises UPUsageError for a plan with a step that
has no such order), ``max_branch`` (splits of a one-shot/weak plan, default 7).
``solve(problem, timeout=S)`` bounds the search (hapx's ``time_limit``).

The plan: every occurrence is a ``ContingentPlanNode``; a node of a sensing action at
which the plan splits has one child per result, labelled ``{fluent: TRUE}`` (the
parent branch of the split) and ``{fluent: FALSE}`` (the child branch); every other
node has one child labelled ``{}``.  A branch ends where its path ends (a weak plan's
leaf may not reach the goal: ``result.metrics`` has the counts).  The plan object of
SPEC §3 that hapx returned is ``planner.last_plan``.

``HapxController`` is the online controller (hapx.control.path_control) for a UP problem, driven by
the caller: ``next_action()`` gives the next action instance, ``observe(...)`` tells
the result of a sensing action.
"""

from __future__ import annotations

import unified_planning as up

from hapx.up.engine import HapxPlanner
from hapx.up.facts import ENGINE_NAME, UPFacts, unsupported_features
from hapx.up.online import HapxController
from hapx.up.plans import plan_to_contingent

__all__ = ["HapxController", "HapxPlanner", "UPFacts", "plan_to_contingent", "register",
           "unsupported_features"]


def register() -> None:
    """Register the engine "hapx" with UP's default environment (once)."""
    factory = up.environment.get_environment().factory
    if ENGINE_NAME not in factory.engines:
        factory.add_engine(ENGINE_NAME, __name__, "HapxPlanner")


register()
