"""The past window of a knowledge state: how many steps back it keeps knowledge.

A sensing result can tell what held several steps before (postdiction, rules T6b and
T6c); the knowledge state of the lived path (``hapx.planning.state``) keeps the last
W steps, and ``postdiction_window`` chooses W for a problem.  Every window is sound;
a narrower one knows less about the past and costs less at every decision.
"""

from __future__ import annotations

from hapx.model.literal import fluent_of
from hapx.model.problem import problem_of
from hapx.solver.invariants import groups_of

#: The past window of the path controller when Settings.past_window is -1 and the
#: problem needs no more (``postdiction_window``): the smallest that the case study
#: needs (the broken door's abnormality at step 0 is postdicted from the sensing
#: result known at step 2).  A wider window makes every state update and re-plan
#: costlier (more past steps to reason about at every decision).
DEFAULT_WINDOW = 2

#: The past window of a problem without conditional effects and exogenous actions
#: (``postdiction_window``).  What a wider window W adds there: a sensing result at
#: steps 1 to W-1 of a run about a fluent that changes at that very step, carried
#: back to the initial state, and what the oneof/or groups then say of other fluents
#: (tests/test_narrow_window.py: that case, and on random problems without
#: conditions the same knowledge about the present in every plan compared).
NARROW_WINDOW = 1


def postdiction_window(facts: str, merged: bool = False) -> int:
    """The default past window for a problem: DEFAULT_WINDOW, or wider when the problem
    learns a oneof group only by postdiction.  That is a group none of whose fluents is
    sensed, whose fluents are conditions of EPs with sensed effects (medpks010: the
    illness is the condition of the stain's colour; a stain is inspected, the illness
    never).  One action may then be followed by one sensing action per member, each
    postdicting about that action's step: the window must reach back over all of them
    (size + 1 steps).  ``merged``: the steps over which the world stood still are
    merged with the next (KnowledgeState.still), so sensing actions without effects
    do not count.  A problem without conditional effects (no hasCond/2) and without
    exogenous actions has nothing to postdict (rules T6b, T6c) and nothing to explain:
    NARROW_WINDOW, the one step that a sensing result about the step before needs
    (a smaller state and a smaller planning program than with DEFAULT_WINDOW).
    A heuristic of the window's size only: every window is sound."""
    problem = problem_of(facts)
    if not problem.conditional and not problem.all_exogenous:
        return NARROW_WINDOW
    sensed: dict[str, set[str]] = {}  # fluent -> the actions that sense it
    for action, fluents in problem.sensors.items():
        for f in fluents:
            sensed.setdefault(f, set()).add(action)
    changing = set(problem.effect_propositions)  # actions with an EP
    indirect: set[str] = set()  # conditions of EPs with sensed effects (``merged`` counted)
    postdicted: set[str] = set()  # the same, every sensing action counted
    touched: set[str] = set()  # fluents some EP has an effect on
    for eps in problem.effect_propositions.values():
        for ep in eps:
            if ep.effect is None:
                continue
            f = fluent_of(ep.effect)
            touched.add(f)
            if f in sensed:
                conditions = {fluent_of(c) for c in ep.conditions}
                postdicted |= conditions
                if not (merged and not sensed[f] & changing):
                    indirect |= conditions
    groups = {name: {fluent_of(lit) for lit in members}
              for name, members in problem.oneof.items()}
    unsensed = {name: m for name, m in groups.items() if not m & sensed.keys()}
    size = max((len(m) for m in unsensed.values() if m & indirect), default=0)
    # one step more for a never-sensed group learnt by postdiction that actions change
    # and keep exactly one member true (encodings/invariants.lp; localize: the robot's
    # cell, learnt from the walls that `checking` reports, changed by every move): what
    # a sensing result postdicts about the step of the action it observes must reach
    # one step further back, over the move before it, to meet what was known before
    # the move (an effect on a member that is not known exactly is not carried forward
    # over the move: the h-approximation has no case split)
    moving = [name for name, m in unsensed.items() if m & postdicted and m & touched]
    wider = DEFAULT_WINDOW + 1 if moving and set(moving) & groups_of(facts).one else 0
    return max(DEFAULT_WINDOW, size + 1 if size else 0, wider)
