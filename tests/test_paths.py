"""Path plans (encodings/path.lp) and the relaxed-reachability bound (hapx.planning.reach).

* Soundness: a path plan's knowledge holds in every possible world that agrees with
  the path's assumed sensing results.  A path is judged by the possible-worlds
  reference as the tree it stands for: every assumed result is a split, the path
  follows the assumed side (a child branch when the assumption is negative).
* The bound: no path plan is shorter than hapx.planning.reach says, and when it says no
  number of steps can do, no path plan exists up to a horizon well beyond.
"""

from __future__ import annotations

from collections import Counter

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hapx.planning.paths import horizons, read_path
from hapx.planning.reach import Reachability
from hapx.solver.atoms import split_atom
from hapx.solver.encodings import encoding_files
from hapx.solver.multishot import solve_raw
from tests.reference import Problem, check_plan, failure_message
from tests.strategies import GenProblem, problems
from tests.test_online_paths import true_state

PATH = encoding_files(["hapx_base", "path"])
PATH_CONSTS = {"max_branch": 0, "strong_goals": 0}


def path_as_tree(atoms: list, horizon: int) -> dict:
    """The SPEC §3 plan dict of the tree a path stands for."""
    occ, assumed, knows, goal = [], {}, [], False
    for atom in atoms:
        name, args = split_atom(str(atom))
        if name == "occ":
            occ.append((int(args[1]), args[0]))
        elif name == "assumed":
            assumed[int(args[1])] = args[0]
        elif name == "knows":
            knows.append((args[0], int(args[1]), int(args[2])))
        elif name == "wGoal" and int(args[0]) == horizon:
            goal = True
    branch_at: dict[int, int] = {}  # step -> the path's branch id there
    current, next_id, branches = 0, 1, []
    for t in range(horizon + 1):
        branch_at[t] = current
        if t in assumed:
            lit = assumed[t]
            fluent = lit[4:-1] if lit.startswith("neg(") else lit
            branches.append(
                {"step": t, "parent": current, "child": next_id, "literal": f"neg({fluent})"}
            )
            if lit.startswith("neg("):
                current = next_id
            next_id += 1
    leaves = [{"branch": b, "goal": goal and b == current} for b in range(next_id)]
    return {
        "status": "plan",
        "horizon": horizon,
        "occurrences": [{"action": a, "step": t, "branch": branch_at[t]} for t, a in occ],
        "branches": branches,
        "leaves": leaves,
        "knowledge": [
            {"literal": lit, "step": t, "at": t1, "branch": branch_at[t1]} for lit, t, t1 in knows
        ],
    }


def test_path_plans_are_sound_under_their_assumptions() -> None:
    """Every path plan, judged by the reference as the tree it stands for, is sound;
    many of them assume sensing results, positive and negative."""
    seen: Counter[str] = Counter()

    @settings(max_examples=150, deadline=None, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(problems())
    def prop(gp: GenProblem) -> None:
        # a path is a weak plan: its leaf reaches the goal, the other sides are not planned
        problem = Problem.from_facts(gp.facts.replace("sGoal(", "goal("))
        for h in (1, 2, 3):
            for atoms, _ in solve_raw(gp.facts, h, PATH, PATH_CONSTS, limit=5):
                plan = path_as_tree(atoms, h)
                report = check_plan(problem, plan)
                assert not report.violations, failure_message(problem, plan, report,
                                                               report.violations)
                seen["paths"] += 1
                assumed = [str(a.arguments[0]) for a in atoms if a.match("assumed", 3)]
                seen["assumed"] += len(assumed)
                seen["negative"] += sum(1 for lit in assumed if lit.startswith("neg("))

    prop()
    assert seen["paths"] >= 50, seen
    assert seen["assumed"] >= 20, seen
    assert seen["negative"] >= 5, seen


@settings(max_examples=120, deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(problems())
def test_the_bound_is_a_lower_bound(gp: GenProblem) -> None:
    reach = Reachability(gp.facts)
    init = [str(a.arguments[0]) for a in _atoms(gp.facts) if a.match("init", 1)]
    bound = reach.bound(init, most=6)
    first = None
    for h in range(0, 5):
        found = solve_raw(gp.facts, h, PATH, PATH_CONSTS, limit=1)
        if found:
            first = read_path(found[0][0], 0, h, 0.0).goal_at
            break
    if first is not None:
        assert bound is not None and bound <= first, (bound, first, gp.facts)


def _atoms(facts: str) -> list:
    import clingo

    ctl = clingo.Control(logger=lambda c, m: None)
    ctl.add("base", [], facts)
    ctl.ground([("base", [])])
    return [a.symbol for a in ctl.symbolic_atoms]


def test_door_bound_and_an_unreachable_goal() -> None:
    from hapx.api import translate

    facts = translate("domains/door/domain.pddl", "domains/door/problem.pddl")
    reach = Reachability(facts)
    assert reach.bound(["neg(open(d1))"]) == 1  # relaxed: sensing may give either result
    assert reach.bound(["open(d1)"]) == 0
    far = Reachability(facts + "fl(far). goal(far).")
    assert far.bound(["neg(open(d1))"]) is None
    # a sensor behind a precondition: two steps
    near = Reachability(
        facts + "fl(near). hasPre(senseopen(d1),near). a(walk). hasEP(walk,ep(walk,0)). "
        "hasEff(ep(walk,0),near)."
    )
    assert near.bound(["neg(open(d1))", "neg(near)"]) == 2


def test_horizon_schedules() -> None:
    """linear: every length from the bound; geometric: about 1.5 times the last; hinted:
    the hint first when it lies above the bound and within the most, then on from it
    (no shorter length can have a plan when the hint has none)."""
    assert list(horizons(3, 7)) == [3, 4, 5, 6, 7]
    assert list(horizons(2, 12, "geometric")) == [2, 3, 5, 8, 12]
    assert list(horizons(3, 9, "hinted", hint=6)) == [6, 7, 8, 9]
    assert list(horizons(3, 6, "hinted", hint=2)) == [3, 4, 5, 6]  # below the bound
    assert list(horizons(3, 5, "hinted", hint=8)) == [3, 4, 5]  # beyond the most
    assert list(horizons(3, 5, "hinted")) == [3, 4, 5]


def test_slices_ahead_change_no_plan_length() -> None:
    """Slices ground ahead of the length tried (hapx.planning.paths.AHEAD) leave every solve's
    answer as it was: the first path from the initial state of the linear ladder of
    lengths has the same status and length with none, with 2 and with 5 slices ahead,
    nothing is done after the horizon, and the steps after the horizon are the ones
    switched idle (rolling.lp's beyond/1).  The schedule ``shortest`` (one solve a
    few steps beyond the bound, minimising the goal step: encodings/goalstep.lp) finds
    a path just as short, also when it solves at a length beyond it.  It compared
    plans, some with idle slices, and some whose shortest solve was at a length longer
    than the path it found."""
    seen: Counter[str] = Counter()

    @settings(max_examples=40, deadline=None, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(problems())
    def prop(gp: GenProblem) -> None:
        from hapx.planning.rolling import RollingPlanner
        from hapx.planning.state import update

        consts = {"past_window": 2}
        state = update(gp.facts, None, [], 0, consts).state
        if state is None:
            return
        planners = [RollingPlanner(gp.facts, 2, consts, shortest=False) for _ in range(3)]
        results = [p.plan(state, max_horizon=5, ahead=a)
                   for p, a in zip(planners, (0, 2, 5), strict=True)]
        shortest = RollingPlanner(gp.facts, 2, consts, shortest=True).plan(state, max_horizon=5)
        statuses = [r.status for r in (*results, shortest)]
        assert len(set(statuses)) == 1, (statuses, gp.facts)
        if results[0].plan is None:
            return
        lengths = [r.plan.goal_at for r in (*results, shortest)]
        assert len(set(lengths)) == 1, (lengths, gp.facts)
        # the shortest path ends at its goal step (its solve's length may lie beyond it)
        assert shortest.plan.horizon == shortest.plan.goal_at
        assert all(t < shortest.plan.goal_at for t in shortest.plan.actions), shortest.plan
        # (PathResult.horizon: the length of the last solve, from the path's start)
        seen["shortest_beyond_goal"] += (
            shortest.horizon > shortest.plan.goal_at - shortest.plan.start)
        seen["plans"] += 1
        for p, r in zip(planners[1:], results[1:], strict=True):
            assert all(t < r.plan.horizon for t in r.plan.actions), (r.plan, gp.facts)
            # the planner made exactly the steps after the last solve's horizon idle
            # (beyond/1; what that changes is the search's effort, never its answer: an
            # action after the horizon is already ruled out once the goal is reached)
            planner = p.planner
            assert planner._beyond == set(range(planner.query + 1, planner.grounded + 1))
            seen["idle_beyond"] += bool(planner._beyond)

    prop()
    assert seen["plans"] >= 10, seen
    assert seen["idle_beyond"] >= 10, seen
    assert seen["shortest_beyond_goal"] >= 5, seen


def _path_at(facts: str, state, length: int, consts: dict) -> bool:
    """Whether a path plan of ``length`` steps from ``state`` exists (one solve, the
    bound not asked)."""
    import time

    from hapx.planning.paths import search, state_planner

    res = search(state_planner(facts, state, consts), state.step, 0, length, length, "linear",
                 time.perf_counter(), None, ahead=0)
    return res.plan is not None


def test_the_bound_is_a_lower_bound_from_every_lived_state() -> None:
    """From every knowledge state of a lived path (the path controller against a
    random true world), no path plan is shorter than hapx.planning.reach says, and none exists
    when it says none can: what the state knows now of a literal it keeps from being
    sensed the other way (until an action may change it), what it knows of a fluent
    no action changes, for good.  It checked bounds above 0 and claims of no plan at all
    (what the state knows now rarely raises the bound of these small problems: the
    case study below is the case in point)."""
    seen: Counter[str] = Counter()

    @settings(max_examples=40, deadline=None, database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(problems(), st.integers(0, 1 << 20))
    def prop(gp: GenProblem, pick: int) -> None:
        from hapx.control.path_control import OnlineController
        from hapx.control.tree_control import Settings
        from hapx.planning.paths import lower_bound
        from hapx.worlds.simulated import SimulatedWorld

        picked = true_state(gp, pick)
        if picked is None:
            return
        consts = {"past_window": 2}
        ctl = OnlineController(gp.facts, SimulatedWorld(gp.facts, picked[1]),
                               Settings(max_horizon=5, budget=30, past_window=2, max_steps=8),
                               keep_history=True)
        ctl.run()
        for state in ctl.states.values():
            seen["states"] += 1
            bound = lower_bound(gp.facts, state, 6)
            if bound is None:
                seen["none"] += 1
                assert not _path_at(gp.facts, state, 4, consts), (state, gp.facts)
            elif bound > 0:
                seen["bounded"] += 1
                assert not _path_at(gp.facts, state, bound - 1, consts), (bound, state, gp.facts)

    prop()
    assert seen["bounded"] >= 10, seen
    assert seen["none"] >= 5, seen


def test_the_case_study_bound_knows_the_broken_door() -> None:
    """After the chair has found d1 closed and postdicted that it is broken (step 2),
    the relaxation no longer senses d1 open (d1 is known closed now, and the only
    action that opens it needs it not broken, which it stays): 7 steps to the
    bathroom through d2, not 5 through d1; and no path of 6 steps exists."""
    from hapx.api import translate
    from hapx.control.path_control import OnlineController
    from hapx.control.tree_control import Settings
    from hapx.planning.paths import lower_bound
    from hapx.worlds.simulated import SimulatedWorld

    facts = translate("domains/baall/domain.pddl", "domains/baall/problem.pddl")
    world = SimulatedWorld.from_file(facts, "domains/baall/world.lp")
    ctl = OnlineController(facts, world, Settings(max_actions=1, max_steps=3),
                           keep_history=True)
    ctl.run()
    state = ctl.states[2]
    assert ("ab_doopen(d1)", 2) in state.knows and "neg(open(d1))" in state.now()
    known = {lit for lit, _ in state.knows} | set(state.initial)
    assert Reachability(facts).bound(known, most=20) == 5  # without what is known now
    assert lower_bound(facts, state, 20) == 7
    assert not _path_at(facts, state, 6, {"past_window": 2})
    # the relaxed plan the planner is hinted (encodings/hint.lp) goes through d2 then,
    # and no longer drives through d1
    bound, plan = Reachability(facts).relaxed_plan(state.literals, most=20,
                                                   now=state.now())
    assert bound == 7
    assert any("d2" in a for a in plan) and not any(a.startswith("drive(d1") for a in plan)


def test_hints_change_no_answer_set() -> None:
    """encodings/hint.lp only orders the search: with any actions hinted, the path
    program has exactly the answer sets it has without a hint (all of them
    enumerated, with --heuristic=Domain).  It compared programs with answer sets and
    hints."""
    seen: Counter[str] = Counter()

    @settings(max_examples=60, deadline=None, database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(problems(), st.integers(0, 1 << 10))
    def prop(gp: GenProblem, pick: int) -> None:
        hinted = [a for i, a in enumerate(gp.actions) if pick >> i & 1]
        files = encoding_files(["hapx_base", "path", "hint"])
        for h in (1, 2):
            plain = solve_raw(gp.facts, h, files, PATH_CONSTS)
            facts = gp.facts + "hinting.\n" + "".join(f"hint({a}).\n" for a in hinted)
            with_hints = solve_raw(facts, h, files, PATH_CONSTS)

            def drop_hints(atoms: list) -> frozenset[str]:  # hint.lp's own atoms
                return frozenset(str(a) for a in atoms
                                 if a.name not in ("hint", "hinting", "usedHint", "hintSenses"))

            assert {drop_hints(a) for a, _ in plain} == {drop_hints(a) for a, _ in with_hints}
            seen["compared"] += bool(hinted and plain)
            seen["models"] += len(plain)

    prop()
    assert seen["compared"] >= 20, seen
    assert seen["models"] >= 100, seen


def test_the_rolling_planner_hints_a_relaxed_plan_but_not_what_was_done() -> None:
    """RollingPlanner.plan switches on hint/1 for the actions of the relaxed plan
    from the state (hapx.planning.reach), less the ``done`` ones (the controller's actions
    executed for this goal: the relaxation cannot see that doing one again tells
    nothing new, medpks010's second stain)."""
    from hapx.api import translate
    from hapx.planning.paths import reachability
    from hapx.planning.rolling import RollingPlanner
    from hapx.planning.state import update

    facts = translate("domains/baall/domain.pddl", "domains/baall/problem.pddl")
    state = update(facts, None, [], 0, {}).state
    _, relaxed = reachability(facts).relaxed_plan(state.literals, now=state.now())
    done = {sorted(relaxed)[0]}
    planner = RollingPlanner(facts, 2)
    res = planner.plan(state, max_horizon=12, done=done)
    assert res.plan is not None
    hinted = {str(a.arguments[0]) for a in planner.on if a.match("hint", 1)}
    assert hinted == relaxed - done and len(hinted) >= 3


def test_a_search_that_drops_its_hints_finds_the_same_shortest_path() -> None:
    """hapx.planning.paths._solve: a hinted solve that has not ended within HINT_CONFLICTS
    conflicts goes on without the hints, for a better model than its best (or any);
    with a budget of 1 conflict (nearly every solve goes on), the schedule
    ``shortest`` still finds a path exactly as short as the ladder of lengths.  Solves
    did go on without their hints."""
    seen: Counter[str] = Counter()

    @settings(max_examples=60, deadline=None, database=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(problems())
    def prop(gp: GenProblem) -> None:
        import hapx.planning.paths as paths
        from hapx.planning.rolling import RollingPlanner
        from hapx.planning.state import update

        consts = {"past_window": 2}
        state = update(gp.facts, None, [], 0, consts).state
        if state is None:
            return
        ladder = RollingPlanner(gp.facts, 2, consts, shortest=False).plan(state, max_horizon=5)
        saved = paths.HINT_CONFLICTS
        paths.HINT_CONFLICTS = 1
        try:
            rolling = RollingPlanner(gp.facts, 2, consts, shortest=True)
            shortest = rolling.plan(state, max_horizon=5)
        finally:
            paths.HINT_CONFLICTS = saved
        assert shortest.status == ladder.status, (shortest, ladder, gp.facts)
        if ladder.plan is not None:
            assert shortest.plan.goal_at == ladder.plan.goal_at, (shortest, ladder, gp.facts)
            seen["plans"] += 1
        seen["unhinted"] += rolling.planner.unhinted

    prop()
    assert seen["plans"] >= 10, seen
    assert seen["unhinted"] >= 5, seen


def test_a_goal_outside_knowable_gets_a_program_without_it(monkeypatch) -> None:
    """rolling.lp has goal/1 externals for the knowable literals only.  A goal outside
    them (here knowable/1 is made to leave out the goal literal) must not drop out of
    the program, where a path would then reach the goal without it: the planner builds
    the program without knowable/1 and plans for the whole goal, as without the
    restriction."""
    from hapx.api import translate
    from hapx.planning.paths import reachability
    from hapx.planning.rolling import RollingPlanner
    from hapx.planning.state import update

    facts = translate("domains/baall/domain.pddl", "domains/baall/problem.pddl")
    state = update(facts, None, [], 0, {}).state
    goal = reachability(facts).goal
    full = RollingPlanner(facts, 2).plan(state, max_horizon=12)
    real = type(reachability(facts)).knowable
    monkeypatch.setattr(type(reachability(facts)), "knowable",
                        lambda self, known: real(self, known) - set(goal))
    planner = RollingPlanner(facts, 2)
    res = planner.plan(state, max_horizon=12)
    assert planner.knowable is None
    assert full.plan is not None and res.plan is not None
    assert res.plan.goal_at == full.plan.goal_at
    # and a program with knowable/1 switches every goal literal's external
    monkeypatch.undo()
    planner = RollingPlanner(facts, 2)
    planner.plan(state, max_horizon=12)
    assert planner.knowable is not None and set(goal) <= planner.knowable
    assert {str(a.arguments[0]) for a in planner.on if a.match("goal", 1)} == set(goal)
