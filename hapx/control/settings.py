"""The settings of an online run, shared by both strategies (``hapx online``'s options)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from hapx.planning.paths import AHEAD


@dataclass
class Settings:
    max_horizon: int = 20
    max_branch: int = 4  # weak plans are paths: ids for the splits on one path suffice
    max_actions: int = 0
    optimize: bool = False
    opt_budget: float = 1.0  # seconds of optimisation per re-plan after the first model
    budget: float = 120.0  # wall clock for the whole run
    # Planning while acting (hapx.control.acting): while the world executes a step, the tree
    # controller extends the horizon (the seed's extension) and keeps a stronger plan,
    # the path controller prepares the plan for the sensing outcome its path does not
    # assume.  None: when the world takes time (act_seconds, a world process that
    # reports took > 0); True / False: always / never.
    think: bool | None = None
    from_scratch: bool = False
    exo_mod: int = 10
    max_exo: int = -1
    # Durations and deadlines (encodings/time.lp, clingo-dl): None = when the problem
    # has duration/3 or deadline/2 facts.  Planning uses the longest durations.
    timed: bool | None = None
    # Knowledge about at most past_window steps back (hapx_base.lp); -1: no bound.
    past_window: int = -1
    options: Sequence[str] = ()
    # Path plans from the knowledge state (hapx.control.path_control, the default for weak online
    # planning); False: the tree controller below.  optimize, time and from_scratch
    # always use the tree controller.
    paths: bool | None = None
    # The path controller: at most this many steps in the whole run (0: no limit; the
    # budget still ends it).  max_horizon bounds each path (steps ahead of the state).
    max_steps: int = 0
    # The path controller: when no path is found within max_horizon (the relaxed bound
    # of hapx.planning.reach beyond it, or no plan up to it), search further, up to
    # path_control.GROW_LIMIT times max_horizon, within the budget, unless the goal is
    # proven unreachable (``hapx online`` without --max-horizon); False: a hard bound.
    grow_horizon: bool = False
    # The path controller: merge the steps over which the world stood still (sensing
    # and idle steps of a problem without exogenous actions) with the step after them,
    # so that the window counts only the steps at which something may have changed
    # (hapx.planning.state.KnowledgeState.still).  False: the window counts every step.
    merge_still: bool = True
    # How the programs are ground and searched: each default is the faster way, the
    # other kept for bench/run.py to compare whole runs.  The path controller: hint
    # the actions of a relaxed plan to the solver (encodings/hint.lp; False:
    # hapx_base.lp's heuristic alone), and ground ``ahead`` slices beyond the length a
    # search tries next (hapx.planning.paths.AHEAD; 0: only the slices it needs).
    hints: bool = True
    ahead: int = AHEAD
    # Both strategies: a program's first slices ground as one upto(hi) instance; False:
    # the first slice alone and a step(t) instance per slice after it
    # (hapx.solver.multishot.Planner).
    spans: bool = True
