"""Online control with plan trees: the loop of the seed's Figure "System Architecture".

Find a first weak plan by incrementing the horizon, start executing it at once,
feed every executed action and every sensing result back into one running
multi-shot solver (``#external`` atoms of ``encodings/online.lp``), and re-plan,
with a longer horizon if need be, whenever the world disagrees with the plan.
Unexpected changes of monitored fluents are explained by abducing exogenous
actions (``encodings/explain.lp``); with ``optimize`` the plans are chosen by the
seed's quality criteria (``encodings/quality.lp``) while acting.

The controller is in three parts: this loop (act, feed the world's answers back,
keep or re-plan, events), the online solver it feeds (``hapx.control.tree_solver``:
``TreeSolver`` and its plans, ``Model``) and the deadline bookkeeping
(``hapx.control.deadlines``).  The path controller of ``hapx.control.path_control`` is the
default for weak goals; this one serves --optimize, time and --from-scratch.

The controller talks to the world only through ``hapx.worlds.world.World``
(``monitor(step)``, ``execute(step, actions)``), so a robot can replace the
simulator.  Events (SPEC §3) go to a callback as dictionaries.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from typing import Any

import clingo

from hapx.control.acting import Acting, thinks
from hapx.control.core import Event, RunCore, sensed_atom
from hapx.control.deadlines import Deadlines
from hapx.control.settings import Settings
from hapx.control.tree_solver import Model, TreeSolver, follow
from hapx.model import events
from hapx.planning.explain import abnormality_knowledge, explain
from hapx.solver.multishot import Planner
from hapx.worlds.world import Outcome, World

#: What a failed search up to the horizon bound does not prove.
LONGER = "a longer one may have a plan (--max-horizon)"


class Controller(RunCore):
    """The tree strategy: one multi-shot solver over the whole narrative."""

    def __init__(
        self,
        facts: str,
        world: World,
        settings: Settings | None = None,
        on_event: Callable[[Event], None] | None = None,
    ) -> None:
        super().__init__(facts, world, settings, on_event)
        self.deadlines = sorted(self.problem.deadlines)
        self.timed = self.problem.timed if self.s.timed is None else self.s.timed
        # the robot's clock, the start of every lived node, what each took (deadlines)
        self.timeline = Deadlines(self.deadlines)
        self.solver = TreeSolver(facts, self.s, self.timed, self.timeline.took, self.remaining)
        self.pending: list[clingo.Symbol] = []  # narrative since the last solve
        self.model: Model | None = None  # the plan the controller acts on
        self.path: list[tuple[int, int]] = []  # the nodes (step, branch) really lived
        # planning while acting: per step thought over (self.thinking), "step",
        # "horizons" searched, "interrupted" by the world's answer, "found": the horizon
        # of a stronger plan, "adopted": whether it was kept, "replan": the answer
        # needed a re-plan; think_next: the horizon the extension goes on from
        self.think_next = 0
        self.must_replan = False  # the narrative lost something the plan counted on

    # -- the problem and the solver (hapx.control.tree_solver) --------------------------
    @property
    def facts(self) -> str:
        return self.solver.facts

    @facts.setter
    def facts(self, text: str) -> None:
        self.solver.facts = text

    @property
    def narrative(self) -> list[clingo.Symbol]:
        return self.solver.narrative

    @narrative.setter
    def narrative(self, atoms: list[clingo.Symbol]) -> None:
        self.solver.narrative = atoms

    @property
    def planner(self) -> Planner | None:
        return self.solver.planner

    @property
    def consts(self) -> dict[str, int | str]:
        return self.solver.consts

    def _solve(self, horizon: int, relax: bool = False) -> tuple[str, Model | None]:
        return self.solver.solve(horizon, relax)

    def _plan_from(self, low: int, relax: bool = False) -> tuple[str, Model | None, int]:
        return self.solver.plan_from(low, relax)

    def _plan_growing(self, low: int, retry_low: int) -> tuple[str, Model | None, int]:
        return self.solver.plan_growing(low, retry_low)

    # -- the narrative (RunCore) ----------------------------------------------------------
    def feed(self, atoms: Iterable[clingo.Symbol]) -> None:
        for atom in atoms:
            self.solver.feed(atom)
            self.pending.append(atom)

    def forget(self, atoms: set[clingo.Symbol]) -> list[clingo.Symbol]:
        self.narrative = [a for a in self.narrative if a not in atoms]
        self.pending = [a for a in self.pending if a not in atoms]
        return self.narrative

    # -- the loop -------------------------------------------------------------------
    def _run(self) -> Event:
        t0 = time.perf_counter()
        self.monitor(0)
        status, model, horizon = self._plan_growing(0, 0)
        if model is None:
            if status != "no-plan":
                return self.fail("time budget exhausted while planning")
            return self.fail(
                self._deadline_reason(0, 0, 0)
                or f"no plan up to horizon {self.s.max_horizon}; {LONGER}"
            )
        self._plan_event(model, (time.perf_counter() - t0) * 1000)
        self.model = model
        step, branch = 0, 0
        # what the initial state knows (the first plan's knowledge at step 0 about step
        # 0) is no postdiction
        self.report_postdicted(self._abnormality_knowledge(model, 0, 0), 0)
        while True:
            self.path.append((step, branch))
            if model.has("wGoal", step, branch):
                return self.emit(events.Goal(step, start=self.clock if self.timed else None))
            if step >= model.horizon:
                return self.fail(f"horizon {model.horizon} reached without the goal")
            actions = model.actions_at(step, branch, self.exogenous)
            self.timeline.begin(step, branch)
            outcome, stronger, refused = self.act(
                step, branch, actions, self.clock if self.timed else None)
            if refused:
                stronger = None  # found with the request in the narrative
            if stronger is not None:
                sensed = [sensed_atom(lit, step) for lit in outcome.sensed]
                model = self._adopt(model, stronger, step, branch, outcome.sensed, sensed)
            # follow the real sensing result into the child branch, if it was negative
            branch = follow(model, step, branch, outcome.sensed)
            step += 1
            self.monitor(step)
            model = self._replan(model, step, branch)
            if model is None:
                return self.events[-1]
            self.model = model
            self._report(model, step, branch)

    def execute(self, step: int, branch: int, actions: list[str]) -> tuple[Outcome, Any]:
        """The world's answer; meanwhile (when the world takes time) the seed's horizon
        extension looks for a stronger plan (``_think``), returned beside the outcome."""
        model = self.model  # the plan being acted on
        assert model is not None
        stronger = None
        # asked at every step: a world process tells with its first answers
        if thinks(self.s.think, self.world):  # the world acts in a worker thread
            acting = Acting(self.world, step, actions)
            stronger = self._think(model, step, branch, acting)
            outcome, _ = acting.result()
        else:
            outcome = self.world.execute(step, actions)
        seconds = max(outcome.took.values(), default=0)
        self.timeline.took_seconds(step, branch, seconds)  # time.lp's took(t,b,d)
        if self.timed:
            planned = model.node_duration(step, branch)
            if planned != seconds:
                self.emit(events.Took(step, seconds, planned))
        return outcome, stronger

    def refuse(self, step: int, branch: int, refused: list[str]) -> None:
        """RunCore.refuse, then a new solver (its facts changed) and a re-plan."""
        super().refuse(step, branch, refused)
        self.solver.reset()
        self.must_replan = True

    def _replan(self, old: Model, step: int, branch: int) -> Model | None:
        """Keep the plan if the world did what it projected; otherwise re-solve with the
        new narrative, with a longer horizon if the old one fails."""
        start = time.perf_counter()
        pending, self.pending = self.pending, []
        missed = self._missed(old, step)
        if missed:
            self.decision_ms.append((time.perf_counter() - start) * 1000)
            self.fail(missed)
            return None
        must, self.must_replan = self.must_replan, False
        if not must and self._agrees(old, step, branch, pending):
            self.decision_ms.append((time.perf_counter() - start) * 1000)
            return old
        if self.thinking and self.thinking[-1]["step"] == step - 1:
            self.thinking[-1]["replan"] = True  # the answer needed a re-plan
        self.think_next = 0  # the extension starts anew from the new plan
        self.solver.spare_ids(branch)
        status, model = self._solve(old.horizon)
        horizon = old.horizon
        if model is None and status == "no-plan":
            status, model, horizon = self._plan_growing(old.horizon + 1, old.horizon)
        ms = (time.perf_counter() - start) * 1000
        self.replan_ms.append(ms)
        self.decision_ms.append(ms)
        if model is None:
            reason = "time budget exhausted"
            if status == "no-plan":
                self._explain_failure(step, branch)
                reason = self._deadline_reason(step, branch, old.horizon) or (
                    f"no plan from step {step} up to horizon {self.s.max_horizon}; {LONGER}"
                )
            self.fail(reason)
            return None
        if horizon != old.horizon or model.path_actions(step, branch) != old.path_actions(
            step, branch
        ):
            self._plan_event(model, ms, step, branch)
        return model

    # -- planning while acting ---------------------------------------------------------
    def _think(self, model: Model, step: int, branch: int, acting: Acting) -> Model | None:
        """While the world executes the actions of node (step, branch) (``acting``): the
        seed's horizon extension.  Horizons model.horizon+1, +2, ... up to max_horizon
        (from where the last extension stopped), each searched until its optimum (or
        every model without --optimize), opt_budget seconds after its first model, or
        the world's answer, which interrupts it (the search is cancelled).  The best
        plan found that is stronger than the current one, the current one judged with
        the same narrative (``_judge``): higher strength, then with --optimize the
        quality order of quality.lp (fewer exogenous actions, strength, m-value, fewer
        actions).  None if there is none.  Whether it agrees with what the world then
        reports is for ``_adopt`` to tell."""
        record: dict = {"step": step, "horizons": [], "interrupted": False, "found": None,
                        "adopted": False, "replan": False, "done": False}
        self.thinking.append(record)
        best: Model | None = None
        bar: tuple | None = None  # the key to beat
        for horizon in range(max(model.horizon + 1, self.think_next), self.s.max_horizon + 1):
            if acting.done.is_set() or self.remaining() <= 0:
                record["interrupted"] = acting.done.is_set()
                break
            self.think_next = horizon
            record["horizons"].append(horizon)
            began = time.perf_counter()
            found, finished = self.solver.search_while(horizon, acting.done, self._key)
            found_ms = (time.perf_counter() - began) * 1000
            if found is not None and found.reaches_goal_below(step, branch):
                if bar is None:
                    bar = self._key(self.solver.judge(model, step, branch) or model)
                if self._key(found) > bar:
                    best, bar = found, self._key(found)
                    record["found"] = horizon
                    record["ms"] = found_ms
            if not finished:
                record["interrupted"] = True
                break
            self.think_next = horizon + 1
        record["done"] = True
        return best

    def _key(self, model: Model) -> tuple:
        """What "stronger" means: strength first, then (--optimize) quality.lp's levels
        in their order (clingo's cost vector: lower is better)."""
        quality = tuple(-c for c in model.cost) if self.s.optimize else ()
        return (model.plan["strength"], quality)

    def _adopt(
        self, model: Model, stronger: Model, step: int, branch: int, lits: list[str],
        sensed: list[clingo.Symbol],
    ) -> Model:
        """After the world's answer: the stronger plan found while acting, if it agrees
        with what was executed (it was solved with it) and sensed (it projected every
        result, and the goal is still reached below the node the results lead to); a
        ``plan`` event with ``"acting"`` (the step whose actions ran).  Otherwise the
        current plan."""
        child = follow(stronger, step, branch, lits)
        if not self._agrees(stronger, step + 1, child, sensed):
            return model
        self.thinking[-1]["adopted"] = True
        self.think_next = stronger.horizon + 1
        self._plan_event(stronger, self.thinking[-1]["ms"], step + 1, child, acting=step)
        return stronger

    def _agrees(self, model: Model, step: int, branch: int, new: list[clingo.Symbol]) -> bool:
        """The model projected every new sensing result, still reaches the goal below
        the current node and, with the real durations so far, still meets every
        deadline (so re-solving would find this plan again)."""
        if self.deadlines and not self._meets_deadlines(model, step, branch):
            return False
        for atom in new:
            if atom.match("sensed", 2):
                lit, at = atom.arguments[0], atom.arguments[1].number
                known = model.has("knows", lit, at, at, branch) or model.has(
                    "knows", lit, at, at + 1, branch
                )
                if not known:
                    return False
        return model.reaches_goal_below(step, branch)

    # -- time (hapx.control.deadlines) ------------------------------------------------------
    @property
    def clock(self) -> int:
        return self.timeline.clock

    @property
    def started(self) -> dict[tuple[int, int], int]:
        return self.timeline.started

    @property
    def took(self) -> list[tuple[int, int, int]]:
        return self.timeline.took

    def arrivals(self, model: Model, step: int, branch: int) -> list[events.Deadline]:
        """Per deadline: when its literal becomes known at the latest (hapx.control.deadlines)."""
        return self.timeline.arrivals(model, step, branch, self.path)

    def _missed(self, model: Model, step: int) -> str | None:
        return self.timeline.missed(model, step, self.path)

    def _meets_deadlines(self, model: Model, step: int, branch: int) -> bool:
        return self.timeline.met(model, step, branch, self.path)

    def _deadline_reason(self, step: int, branch: int, low: int) -> str | None:
        """When no plan meets the deadlines: is it the deadlines?  (A plan that ignores
        them, time.lp's relaxDeadlines, exists.)  The reason, or None."""
        if not (self.timed and self.deadlines):
            return None
        status, relaxed, horizon = self._plan_from(low, relax=True)
        if relaxed is None:
            return None
        return self.timeline.unreachable(relaxed, step, branch, self.path, self.s.max_horizon)

    def _plan_event(
        self, model: Model, ms: float, step: int = 0, branch: int = 0, acting: int | None = None
    ) -> None:
        # where it was adopted, and the tree itself (hapx.report draws it); ``acting``:
        # found while the actions of that step ran (hapx.control.acting)
        deadlines = self.arrivals(model, step, branch) if self.timed and self.deadlines else None
        self.emit(events.PlanEvent.of(model.plan, ms, step, branch, deadlines, acting))

    def _abnormality_knowledge(self, model: Model, step: int,
                               branch: int) -> list[tuple[str, int]]:
        """``(literal, step)`` of what the plan knows at ``step`` in ``branch``."""
        return [(lit, t) for lit, t, _ in
                abnormality_knowledge(model.atoms, step, {branch}, self.postdictions.abnormal)]

    def _report(self, model: Model, step: int, branch: int) -> None:
        """Postdicted abnormalities and abduced exogenous actions, once each."""
        self.report_postdicted(self._abnormality_knowledge(model, step, branch), step)
        for atom in model.atoms:
            if atom.match("exoHappened", 3):
                self.report_explained(str(atom), str(atom.arguments[0]),
                                      atom.arguments[1].number)

    def _explain_failure(self, step: int, branch: int) -> None:
        """No plan: still say what the narrative tells (postdictions, explanations)."""
        narrative = "".join(f"{a}." for a in self.narrative)
        result = explain(
            self.facts, narrative, step, self.s.max_branch, self.s.max_exo, self.s.exo_mod
        )
        for p in result["postdicted"]:
            if p["branch"] == branch:
                self.emit(events.Postdicted(p["literal"], p["step"]))
        for e in result["explanations"][:1]:
            for x in e:
                self.emit(events.Explained(x["action"], x["step"]))
