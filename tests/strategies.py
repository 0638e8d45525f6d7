"""Hypothesis generators of small planning problems as SPEC §2 facts.

A generated problem has 2-5 fluents, some of them abnormalities (``ab_*``:
unknown initially, never changed, used only as negative conditions), 2-5
actions with 0-2 effect propositions each (0-2 condition literals, one effect
literal), 0-2 executability conditions, optionally one sensed fluent; the
initial state is a consistent set of known literals, sometimes with a
``oneof`` group and an ``orClause``; the goal is 1-2 weak goal literals, or
strong ones.  The draws are biased towards the door pattern (an action whose
effect needs ``neg(ab_*)`` and a sensor for that effect), so that plans with
branches and postdiction are common.
"""

from __future__ import annotations

from dataclasses import dataclass

from hypothesis import strategies as st

NORMAL = ["open(d1)", "lit", "at(r1,k)", "has(k)", "on(b,c)"]
ABNORMAL = ["ab_a0", "ab_a1(d1)"]
ACTIONS = ["act0", "act1(d1)", "act2", "act3(r1,k)", "act4"]


def neg(lit: str) -> str:
    return lit[4:-1] if lit.startswith("neg(") else f"neg({lit})"


def fluent(lit: str) -> str:
    return lit[4:-1] if lit.startswith("neg(") else lit


@dataclass(frozen=True)
class GenProblem:
    facts: str
    fluents: tuple[str, ...]
    actions: tuple[str, ...]

    def __repr__(self) -> str:  # hypothesis prints this for a falsifying example
        return "GenProblem(facts=\n" + self.facts + ")"


def _lit(draw, fluents: list[str]) -> str:
    f = draw(st.sampled_from(fluents))
    return draw(st.sampled_from([f, neg(f)]))


@st.composite
def problems(draw) -> GenProblem:
    n_fl = draw(st.integers(2, 5))
    n_ab = draw(st.integers(0, min(2, n_fl - 1)))
    normal = NORMAL[: n_fl - n_ab]
    ab = ABNORMAL[:n_ab]
    facts: set[str] = {f"fl({f})." for f in normal + ab}
    facts |= {f"abnormal({f})." for f in ab}  # the translator declares them so
    # the door pattern: act0 makes normal[0] true unless ab[0]; act1 senses it
    door = bool(ab) and draw(st.integers(0, 3)) == 0

    # -- initial state -------------------------------------------------------
    free = list(normal)  # fluents still unconstrained
    if door:
        facts.add(f"init(neg({normal[0]})).")
        free.remove(normal[0])
    if len(free) >= 2 and draw(st.integers(0, 9)) < 3:
        size = draw(st.integers(2, min(3, len(free))))
        group = draw(st.permutations(free))[:size]
        for f in group:
            facts.add(f"oneof(0,{f}).")
            free.remove(f)
    init_cands = list(free)
    if len(free) >= 2 and draw(st.integers(0, 9)) < 3:
        pair = draw(st.permutations(free))[:2]
        for f in pair:
            facts.add(f"orClause(0,{draw(st.sampled_from([f, neg(f)]))}).")
            if f in init_cands:
                init_cands.remove(f)
    for f in init_cands:
        state = draw(st.sampled_from(["true", "false", "unknown"]))
        if state == "true":
            facts.add(f"init({f}).")
        elif state == "false":
            facts.add(f"init(neg({f})).")

    # -- actions -------------------------------------------------------------
    n_act = draw(st.integers(2, 5))
    actions = ACTIONS[:n_act]
    effects: list[str] = []
    effect_lits: list[str] = []
    if door:
        e = f"ep({actions[0]},0)"
        facts |= {
            f"hasEP({actions[0]},{e}).",
            f"hasCond({e},neg({ab[0]})).",
            f"hasEff({e},{normal[0]}).",
            f"hasKP({actions[1]},{normal[0]}).",
        }
        effects.append(normal[0])
        effect_lits.append(normal[0])
    for a in actions:
        facts.add(f"a({a}).")
        first = 1 if door and a == actions[0] else 0
        for i in range(first, first + draw(st.integers(0, 2 - first))):
            e = f"ep({a},{i})"
            facts.add(f"hasEP({a},{e}).")
            eff = _lit(draw, normal)
            effects.append(fluent(eff))
            effect_lits.append(eff)
            facts.add(f"hasEff({e},{eff}).")
            conds: set[str] = set()
            if ab and draw(st.booleans()):
                conds.add(f"neg({draw(st.sampled_from(ab))})")
            for _ in range(draw(st.integers(0, 2 - len(conds)))):
                conds.add(_lit(draw, normal))
            for c in sorted(conds):
                facts.add(f"hasCond({e},{c}).")
        for _ in range(draw(st.sampled_from([0, 0, 0, 1, 2]))):
            facts.add(f"hasPre({a},{_lit(draw, normal)}).")
    for a in actions:
        if not (door and a == actions[1]) and draw(st.integers(0, 9)) < 4:
            pool = effects if effects and draw(st.booleans()) else normal
            facts.add(f"hasKP({a},{draw(st.sampled_from(pool))}).")

    # -- goal ----------------------------------------------------------------
    n_goal = draw(st.integers(1, min(2, len(normal))))
    goal_fluents = draw(st.permutations(normal))[:n_goal]
    if door and normal[0] not in goal_fluents:
        goal_fluents[0] = normal[0]
    kind = "sGoal" if draw(st.integers(0, 3)) == 0 else "goal"
    for f in goal_fluents:
        # mostly a value that some effect can bring about
        made = [lt for lt in effect_lits if fluent(lt) == f]
        pool = made if made and draw(st.integers(0, 3)) else [f, neg(f)]
        facts.add(f"{kind}({draw(st.sampled_from(pool))}).")

    return GenProblem("\n".join(sorted(facts)) + "\n", tuple(normal + ab), tuple(actions))


# -- the concurrency rule: several EPs per literal, complementary EPs over mutex groups --

CELLS = ["at(c1)", "at(c2)", "at(c3)", "at(c4)"]
FEATURES = ["wall", "lamp"]


@dataclass(frozen=True)
class GridProblem(GenProblem):
    """A GenProblem in localize's pattern; ``group_kept``: the generator kept the
    cells' oneof group an exactly-one invariant (every move makes the cell it leaves
    false and the one it enters true)."""

    group_kept: bool = True


@st.composite
def grid_problems(draw) -> GridProblem:
    """Localize's pattern (SPEC §4's concurrency rule): a robot in one of 2-4 cells (a
    oneof group), 1-2 move actions whose EPs, one pair per cell, make the next cell
    true and the cell left false (complementary effects on a cell, apart only because
    the robot is in one cell); a ``check`` action with one EP per cell for each of 1-2
    features (several EPs of one action with one effect literal, some with the
    complementary one); a sensor per feature; sometimes an abnormality that breaks
    the check, or a broken move that leaves the group (it makes a cell true without
    making the one it leaves false, or the other way round: then the group is no
    mutex and the moves' complementary EPs must not share a node)."""
    n_cells = draw(st.integers(2, 4))
    cells = CELLS[:n_cells]
    feats = FEATURES[: draw(st.integers(1, 2))]
    ab = draw(st.booleans())
    facts: set[str] = {f"fl({f})." for f in cells + feats}
    if ab:
        facts |= {"fl(ab_a0).", "abnormal(ab_a0)."}
    members = cells if draw(st.integers(0, 4)) else cells[1:] if n_cells > 2 else cells
    for c in members:
        facts.add(f"oneof(0,{c}).")
    for c in cells:
        if c not in members:
            facts.add(f"init(neg({c})).")
    for f in feats:
        state = draw(st.sampled_from(["true", "false", "unknown"]))
        if state != "unknown":
            facts.add(f"init({f})." if state == "true" else f"init(neg({f})).")

    kept = True
    n_moves = draw(st.integers(1, 2))
    actions = [f"move{m}" for m in range(n_moves)] + ["check"] + [f"sense({f})" for f in feats]
    for a in actions:
        facts.add(f"a({a}).")
    for m in range(n_moves):
        a = f"move{m}"
        i = 0
        for c in members:
            target = draw(st.sampled_from(members))
            if target == c:
                continue
            add = del_ = True
            if draw(st.integers(0, 9)) == 0:
                add, del_ = draw(st.sampled_from([(True, False), (False, True)]))
                kept = False
            for eff, on in ((target, add), (f"neg({c})", del_)):
                if on:
                    e = f"ep({a},{i})"
                    i += 1
                    facts |= {f"hasEP({a},{e}).", f"hasEff({e},{eff}).", f"hasCond({e},{c})."}
        if draw(st.integers(0, 3)) == 0:
            facts.add(f"hasPre({a},{_lit(draw, feats)}).")
    i = 0
    for c in members:
        for f in feats:
            value = draw(st.sampled_from(["on", "off", "none", "on"]))
            if value == "none":
                continue
            e = f"ep(check,{i})"
            i += 1
            facts |= {f"hasEP(check,{e}).", f"hasCond({e},{c}).",
                      f"hasEff({e},{f if value == 'on' else f'neg({f})'}).", }
            if ab and draw(st.booleans()):
                facts.add(f"hasCond({e},neg(ab_a0)).")
    for f in feats:
        facts.add(f"hasKP(sense({f}),{f}).")

    kind = draw(st.sampled_from(["goal", "goal", "sGoal"]))
    target = draw(st.sampled_from(members + feats))
    facts.add(f"{kind}({target}).")
    fluents = tuple(cells + feats + (["ab_a0"] if ab else []))
    return GridProblem("\n".join(sorted(facts)) + "\n", fluents, tuple(actions), kept)
