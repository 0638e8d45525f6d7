"""Still steps (hapx.planning.state.KnowledgeState.still): a step over which the world stood
still (nothing with an effect proposition executed, no exogenous action in the
problem) is merged with the step after it, so the window of W steps reaches back
over W steps at which something may have changed.

The property: along random narratives of random problems (actions known to be
executable, idle steps, sensing results from a random true world), every state the
updates derive, rolling or one-shot, merged or not, knows only what is true in that
world, at the real steps it names; and merging keeps knowledge that the window alone
would have dropped.
"""

from __future__ import annotations

from collections import Counter

import clingo
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hapx.planning.state import (
    KnowledgeState,
    RollingUpdate,
    state_externals,
    still_steps,
    update,
)
from hapx.solver.solve import facts_of
from hapx.worlds.simulated import SimulatedWorld
from hapx.worlds.world import WorldError
from tests.strategies import GenProblem, problems
from tests.test_online_paths import true_state


def _f(name: str, *args: object) -> clingo.Symbol:
    return clingo.Function(name, [a if isinstance(a, clingo.Symbol) else clingo.Number(a)
                                  for a in args])


def test_merged_states_are_true() -> None:
    """Every state along random narratives, merged or not, knows only what is true
    (the property of the module docstring).  Among them, many with merged still steps,
    with knowledge about steps before the window, and states that no longer cover the
    initial step (hapx.planning.state.KnowledgeState.initial_step)."""
    seen: Counter[str] = Counter()

    @settings(max_examples=60, deadline=None, database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(problems(), st.integers(0, 1 << 20), st.sampled_from([1, 2]), st.booleans(),
           st.lists(st.integers(0, 9), min_size=4, max_size=10))
    def prop(gp: GenProblem, pick: int, window: int, rolling: bool,
             choices: list[int]) -> None:
        changing = still_steps(gp.facts)
        assert changing is not None  # the generated problems have no exogenous actions
        picked = true_state(gp, pick)
        if picked is None:
            return
        true = picked[1]
        world = SimulatedWorld(gp.facts, true)
        facts = facts_of(gp.facts)
        pre: dict[str, list[str]] = {}
        for a, lit in facts.args("hasPre", 2):
            pre.setdefault(str(a), []).append(str(lit))
        actions = sorted(str(a[0]) for a in facts.args("a", 1))
        consts = {"past_window": window}
        state = update(gp.facts, None, [], 0, consts).state
        if state is None:
            return
        updater = RollingUpdate(gp.facts, window, consts, 1) if rolling else None
        plain = state  # the same narrative, nothing merged
        seen["narratives"] += 1
        for step, choice in enumerate(choices):
            now = state.now()
            # an action whose preconditions are known, or (choice 0, or none) idle
            executable = [a for a in actions if all(p in now for p in pre.get(a, []))]
            action = executable[choice % len(executable)] if executable and choice else None
            try:
                outcome = world.execute(step, [action] if action else [])
            except WorldError:  # complementary effects: the world cannot do it
                return
            assert not outcome.failed
            narrative = [_f("exec", clingo.parse_term(action), step, 0)] if action else [
                _f("idle", step, 0)]
            # (as the controller writes it: sensed(L,T) for the action of step T)
            narrative += [_f("sensed", clingo.parse_term(lit), step) for lit in outcome.sensed]
            still = [] if action in changing else [step]
            if updater is not None:
                new = updater.update(state, narrative, step + 1, still=still).state
            else:
                new = update(gp.facts, state, narrative, step + 1, consts, still=still).state
            unmerged = update(gp.facts, plain, narrative, step + 1, consts).state
            # an executed action the h-approximation does not allow (none the planner
            # would choose) ends the narrative, merged or not
            assert (new is None) == (unmerged is None), (gp.facts, true, choices, step)
            if new is None:
                return
            judge(new, world, gp.facts, true, choices)
            plain = unmerged
            seen["states"] += 1
            seen["merged"] += bool(new.still)
            seen["beyond_window"] += sum(1 for _, t in new.knows if t < new.step - window)
            seen["uncovered"] += new.initial_step() is None
            state = new

    prop()
    print(f"\nmerged narratives: {dict(seen)}")
    assert seen["narratives"] >= 30, seen
    assert seen["merged"] >= 100, seen
    assert seen["beyond_window"] >= 100, seen
    assert seen["uncovered"] >= 10, seen


def judge(state: KnowledgeState, world: SimulatedWorld, facts: str, true: str,
          choices: list[int]) -> None:
    for lit, t in state.knows:
        assert world.holds(lit, t), (
            f"unsound: at step {state.step} known {lit} about step {t} (still "
            f"{sorted(state.still)} from {state.still_from})\n{facts}\n{true}\n{choices}")
    for lit in state.initial:
        assert world.holds(lit, 0), f"unsound initial {lit} at {state.step}\n{facts}\n{true}"


def test_a_state_without_still_steps_is_its_own_program() -> None:
    """Nothing merged: the program's steps are the real ones, the initial step is 0."""
    s = KnowledgeState(3, frozenset({("p", 1), ("q", 3)}), frozenset({("ep(a,0)", 2)}))
    assert [s.virtual(t) for t in range(4)] == [0, 1, 2, 3]
    assert s.initial_step() == 0
    assert s.facts().split() == ["state(p,1).", "state(q,3).", "stateApp(ep(a,0),2)."]


def test_still_steps_merge_with_the_step_after_them() -> None:
    """Steps 2 and 3 still: real steps 2, 3, 4 are one program step (4), step 1 is 3,
    step 0 is 2; knowledge about a merged step is stated once for the program."""
    s = KnowledgeState(4, frozenset({("p", 2), ("p", 3), ("p", 4), ("q", 1)}),
                       frozenset({("ep(a,0)", 1)}), still=frozenset({2, 3}))
    assert [s.virtual(t) for t in range(5)] == [2, 3, 4, 4, 4]
    assert s.real_steps(0) == {4: [4, 3, 2], 3: [1], 2: [0]}
    assert s.initial_step() == 2
    assert s.facts().split() == ["state(p,4).", "state(q,3).", "stateApp(ep(a,0),3)."]
    # a state that keeps nothing before step 1 no longer covers the initial step
    later = KnowledgeState(4, s.knows, s.applied, still=frozenset({2, 3}), still_from=1)
    assert later.initial_step() is None
    assert later.real_steps(0) == {4: [4, 3, 2], 3: [1]}
    # nor does one whose still steps all lay before what it keeps
    trimmed = KnowledgeState(4, frozenset({("p", 3)}), still_from=3, still_before=2)
    assert trimmed.initial_step() is None
    assert "initialStep" not in {a.name for a in state_externals(trimmed, 2)}
