"""The knowledge of the lived path: the path strategy's state updates.

After every step the path controller (``hapx.control.path_control``) derives the
knowledge state of the lived path from the state one step before and the narrative
since (``hapx.planning.state.update``), explaining unexpected observations by
exogenous actions within the seed's bound; when nothing explains them it believes
what it observed (``_believe_observations``).  ``LivedPathKnowledge`` holds those
methods; the controller provides the attributes they read (``states``,
``narrative``, ``explained``, ``requested``, ``exo_forgotten``, ``window``,
``rederive``, ``consts``, ``goalless``, ``rolling_ok``, ``updater``, ``changing``,
``keep_history``, ``update_ms``) and RunCore's reports.
"""

from __future__ import annotations

import clingo

from hapx.control.core import RunCore
from hapx.model import events
from hapx.model.literal import complement, fluent_of
from hapx.planning.state import KnowledgeState, RollingUpdate, Update, update
from hapx.solver.solve import Consts

#: How many steps before the last one a state update re-derives: an observation
#: at step N+1 may be explained by an exogenous action at step N-1 as well as N
#: (a sensing result of step N is about N; what changed it happened before N).
REDERIVE = 1


class LivedPathKnowledge(RunCore):
    """The state updates of the path strategy (see the module text)."""

    # the path controller's, set in its __init__
    states: dict[int, KnowledgeState]
    narrative: list[clingo.Symbol]
    explained: list[tuple[str, int]]
    requested: list[tuple[str, int]]
    exo_forgotten: int
    window: int
    rederive: int
    consts: Consts
    goalless: str
    rolling_ok: bool
    updater: RollingUpdate | None
    changing: frozenset[str] | None
    keep_history: bool
    update_ms: list[float]

    def _exo_bound(self) -> int:
        """The most exogenous actions the lived path may have.  The
        seed's bound (rules (7a)-(7c)) is one of a plan's horizon H: at most
        H mod exo_mod (or max_exo) in the lived path and the plan together.  The lived
        path at step s belongs to plans of every horizon H >= s, and among
        s..s+exo_mod-1 one has the bound exo_mod-1; the tree controller, which
        deepens the horizon, finds its plan at such an H when the rest of the horizon
        allows.  So an explanation is admitted when some horizon admits it, and the
        path plan's own requests are bounded at its horizon (pathexo.lp).  The bound
        at s itself would refuse every explanation at step 10 with exo_mod 10."""
        return self.s.max_exo if self.s.max_exo >= 0 else self.s.exo_mod - 1

    def _exo_allowed(self, step: int, since: int) -> int:
        """How many exogenous actions an update of the steps from ``since`` to ``step``
        may abduce: the bound less those abduced before ``since``."""
        before = self.exo_forgotten + sum(
            1 for _, at in [*self.explained, *self.requested] if at < since
        )
        return self._exo_bound() - before

    def _exo_used(self) -> int:
        """The exogenous actions of the lived path so far, abduced or requested: a path
        plan's requests come on top of them within the seed's bound (pathexo.lp)."""
        return self.exo_forgotten + len(self.explained) + len(self.requested)

    def _update(self, step: int) -> KnowledgeState | None:
        """The state at ``step`` from the state one step before (or REDERIVE steps
        before, when the last step alone cannot explain what was observed and the
        problem has exogenous actions) and the narrative since; events for what was
        explained and postdicted.  None (and a
        failed event): a contradiction no exogenous action within the bound explains."""
        result = None
        for back in range(1, self.rederive + 2) if step > 0 else [0]:
            since = max(step - back, 0)
            base = self.states.get(since) if step > 0 else None
            if step > 0 and base is None:
                break
            result = self._update_from(base, self.narrative, since, step)
            self.update_ms.append(result.ms)
            if result.state is not None or since == 0:
                break
        if (result is None or result.state is None) and step > 0:
            result = self._believe_observations(step, result)
        if result is None or result.state is None:
            self.fail(
                f"contradiction at step {step}: the observations contradict what is known"
                " and no exogenous action within the bound explains them"
            )
            return None
        self.states[step] = result.state
        if not self.keep_history:  # a lifelong run keeps what the next update needs
            for old in [t for t in self.states if t < step - REDERIVE]:
                del self.states[old]
            # abduced exogenous actions before the window are only counted
            old_exo = [x for x in self.explained if x[1] < step - self.window]
            self.exo_forgotten += len(old_exo)
            self.explained = [x for x in self.explained if x not in old_exo]
            self.narrative = [a for a in self.narrative if step_of(a) >= step - REDERIVE]
        for action, at in result.explained:
            if (action, at) not in self.explained:
                self.explained.append((action, at))
                self.report_explained((action, at), action, at)
        # what is known of the abnormalities: about the steps of the window, and about
        # step 0 (knowsInit/3: a fluent no applied EP may have changed since holds its
        # initial value, so the earliest step is 0, as the tree controller, which keeps
        # the whole past, derives by backward inertia)
        self.report_postdicted(
            [*result.state.knows, *((lit, 0) for lit in result.state.initial)], step)
        return result.state

    def _update_from(
        self,
        base: KnowledgeState | None,
        narrative: list[clingo.Symbol],
        since: int,
        step: int,
    ) -> Update:
        """The update from ``base`` (the state at ``since``; None: the initial state)
        to ``step`` with the narrative from ``since`` on: by the rolling update program
        (made at its first use), or by a program of its own for the initial state and
        when the controller grounds a program per decision."""
        narrative = [a for a in narrative if step_of(a) >= since]
        allowed = self._exo_allowed(step, since)
        still = self._still(narrative, since, step)
        if base is None or not self.rolling_ok:
            return update(self.goalless, base, narrative, step, self.consts, allowed, still,
                          spans=self.s.spans)
        if self.updater is None:
            self.updater = RollingUpdate(
                self.goalless, self.window, self.consts, self.rederive + 1, spans=self.s.spans
            )
        return self.updater.update(base, narrative, step, allowed, still)

    def _still(self, narrative: list[clingo.Symbol], since: int, step: int) -> list[int]:
        """The steps from ``since`` to ``step - 1`` over which the world stood still:
        nothing that may change it was executed (KnowledgeState.still)."""
        if self.changing is None:
            return []
        moved = {
            step_of(a)
            for a in narrative
            if a.match("exec", 3) and str(a.arguments[0]) in self.changing
        }
        return [t for t in range(since, step) if t not in moved]

    def _believe_observations(self, step: int, failed: Update | None) -> Update | None:
        """A contradiction (SPEC §5): the observations of the last step contradict what
        the lived path knows and no exogenous action within the bound explains them.
        Print a ``contradiction`` event per observed fluent whose complement was known,
        and believe the observation (``_believe``)."""
        base = self.states.get(step - 1)
        if base is None:
            return failed
        # what was observed in the last step, by fluent: the earliest step it is about
        # (a sensing action's result is about its own step, a report about its step)
        observed: dict[str, tuple[str, int]] = {}
        for atom in self.narrative:
            if atom.match("sensed", 2) and atom.arguments[1].number >= step - 1:
                lit, at = str(atom.arguments[0]), atom.arguments[1].number
                fluent = fluent_of(lit)
                known = min(at, base.step)  # what the state knew of that step, or of now
                if complement(lit) in {x for x, t in base.knows if t == known}:
                    if fluent not in observed or at < observed[fluent][1]:
                        observed[fluent] = (lit, at)
        if not observed:
            return failed
        for _, (lit, at) in sorted(observed.items(), key=lambda x: (x[1][1], x[0])):
            self.emit(events.Contradiction(at, lit, complement(lit)))
        return self._believe(step, observed) or failed

    def _believe(self, step: int, observed: dict[str, tuple[str, int]]) -> Update | None:
        """The state at ``step`` that believes the observations (fluent -> the literal
        observed and the step it is about): the fluent changed just before that step
        for a reason the model does not know.  That change is an action of its own,
        executed the step before (unexplained(F): an effect proposition with the
        observed literal as effect and no condition), so inertia over that step is
        blocked, what was known before stays (and with it the executability of what
        was executed), and the update derives the rest as usual.  It is no
        explanation and does not count as one.  The state keeps nothing about the
        doubted fluents before the change: the plans and updates after it do not know
        the change, and would carry the old value over it.  When even that update has
        no model (an action of the robot had an effect on the fluent at the step of
        the change), the doubted fluents are forgotten before the observation."""
        since = max(min(at for _, at in observed.values()) - 1, 0)
        base = self.states.get(since)
        if base is None:
            return None
        changes = ""
        for fluent, (lit, at) in sorted(observed.items()):
            if at > 0:
                act = f"unexplained({fluent})"
                changes += (f"a({act}). ea({act}). hasEP({act},ep({act},0)). "
                            f"hasEff(ep({act},0),{lit}). exec({act},{at - 1},0).\n")
        narrative = [a for a in self.narrative if step_of(a) >= since]
        allowed = self._exo_allowed(step, since)
        doubted = set(observed)
        result = update(self.goalless + changes, base, narrative, step, self.consts, allowed,
                        spans=self.s.spans)
        if result.state is None:  # forget the doubted fluents instead
            base = self.states.get(step - 1)
            if base is None:
                return None
            forgetful = KnowledgeState(
                base.step,
                frozenset(k for k in base.knows if fluent_of(k[0]) not in doubted),
                base.applied,
                frozenset(lit for lit in base.initial if fluent_of(lit) not in doubted),
                base.touched | doubted,
            )
            narrative = [a for a in self.narrative if step_of(a) >= step - 1]
            result = update(self.goalless, forgetful, narrative, step, self.consts,
                            self._exo_allowed(step, step - 1), spans=self.s.spans)
            if result.state is None:
                return result
        st = result.state
        result.state = KnowledgeState(
            st.step,
            frozenset(
                (lit, t) for lit, t in st.knows
                if fluent_of(lit) not in doubted or t >= observed[fluent_of(lit)][1]
            ),
            frozenset((e, t) for e, t in st.applied if "unexplained(" not in e),
            frozenset(lit for lit in st.initial if fluent_of(lit) not in doubted),
            st.touched | doubted,
        )
        return result


def step_of(atom: clingo.Symbol) -> int:
    if atom.match("idle", 2):
        return atom.arguments[0].number
    return atom.arguments[1].number
