"""The engine ``HapxPlanner``: ``OneshotPlanner(name="hapx")``."""

from __future__ import annotations

import warnings
from typing import IO, Any

import unified_planning.engines.mixins as mixins
from unified_planning.engines import Credits, Engine, PlanGenerationResult
from unified_planning.engines.results import PlanGenerationResultStatus as Status
from unified_planning.exceptions import (
    UPUsageError,
)
from unified_planning.model import ProblemKind

from hapx.api import plan_facts
from hapx.up.facts import ENGINE_NAME, SUPPORTED_KIND, UPFacts, unsupported_message
from hapx.up.plans import plan_to_contingent

# ---------------------------------------------------------------------------
# the engine

_CREDITS = Credits(
    "hapx",
    "the hapx authors",
    "see the hapx repository",
    "https://github.com/",
    "see the hapx repository",
    "hapx: contingent planning with sensing and postdiction (the h-approximation) in ASP.",
    "hapx translates a contingent problem into an answer-set program (clingo) whose stable "
    "models are conditional plans; knowledge is derived with inertia, causation, sensing "
    "and postdiction (Eppe, Bhatt & Dylla, LPNMR 2013).",
)

_OPTIONS = {"max_horizon", "horizon", "weak", "max_actions", "max_branch", "workers"}


class HapxPlanner(Engine, mixins.OneshotPlannerMixin):
    """The UP engine "hapx": a ContingentProblem -> a ContingentPlan (module docstring)."""

    def __init__(self, **options: Any) -> None:
        Engine.__init__(self)
        mixins.OneshotPlannerMixin.__init__(self)
        unknown = sorted(set(options) - _OPTIONS)
        if unknown:
            raise UPUsageError(f"hapx: unknown option(s) {', '.join(unknown)} "
                               f"(known: {', '.join(sorted(_OPTIONS))})")
        self.max_horizon = int(options.get("max_horizon", 40))
        horizon = options.get("horizon")
        self.horizon = None if horizon is None else int(horizon)
        self.weak = _boolean(options.get("weak", False))
        self.max_actions = int(options.get("max_actions", 1))
        self.max_branch = int(options.get("max_branch", 7))
        workers = options.get("workers")
        self.workers = None if workers is None else int(workers)
        self.last_plan: dict | None = None  # the SPEC §3 plan object of the last solve
        self.last_facts: UPFacts | None = None
        self._checked = False

    @property
    def name(self) -> str:
        return ENGINE_NAME

    @staticmethod
    def supported_kind() -> ProblemKind:
        return SUPPORTED_KIND

    @staticmethod
    def supports(problem_kind: ProblemKind) -> bool:
        return problem_kind <= SUPPORTED_KIND

    @staticmethod
    def get_credits(**kwargs: Any) -> Credits | None:
        return _CREDITS

    def solve(self, problem: Any, heuristic: Any = None, timeout: float | None = None,
              output_stream: IO[str] | None = None, warm_start_plan: Any = None,
              **kwargs: Any) -> PlanGenerationResult:
        """UP's solve, with UP's check of the problem kind saying which features hapx
        does not support: with ``error_on_failed_checks`` (an engine UP chose by kind)
        UPUsageError, otherwise (an engine chosen by name) a warning and the result
        UNSUPPORTED_PROBLEM; with ``skip_checks`` that result alone."""
        self._checked = False
        if not self.skip_checks:
            kind = problem.kind
            if not self.supports(kind):
                if self.error_on_failed_checks:
                    raise UPUsageError(unsupported_message(kind))

                warnings.warn(unsupported_message(kind), stacklevel=2)
                return self._unsupported_result(kind)
            self._checked = True  # _solve need not compute the kind again
        return super().solve(problem, heuristic, timeout, output_stream, warm_start_plan,
                             **kwargs)

    def _unsupported_result(self, kind: ProblemKind) -> PlanGenerationResult:
        return PlanGenerationResult(Status.UNSUPPORTED_PROBLEM, None, self.name,
                                    log_messages=[_log(unsupported_message(kind))])

    def _solve(self, problem: Any, heuristic: Any = None, timeout: float | None = None,
               output_stream: IO[str] | None = None) -> PlanGenerationResult:
        if heuristic is not None:
            warnings.warn("hapx does not use a heuristic function", stacklevel=2)
        checked, self._checked = self._checked, False
        if not checked:  # skip_checks: UP's usual answer
            kind = problem.kind
            if not self.supports(kind):
                return self._unsupported_result(kind)
        mapping = UPFacts(problem, weak=self.weak)
        self.last_facts = mapping
        if mapping.unsolvable:
            return PlanGenerationResult(Status.UNSOLVABLE_PROVEN, None, self.name,
                                        log_messages=[_log(mapping.unsolvable)])

        def progress(text: str) -> None:
            if output_stream is not None:
                output_stream.write(text + "\n")

        plan = plan_facts(
            mapping.facts,
            horizon=self.horizon,
            max_horizon=self.max_horizon,
            max_branch=self.max_branch,
            max_actions=self.max_actions,
            weak=self.weak,
            time_limit=timeout,
            progress=progress,
            workers=self.workers,
        )
        self.last_plan = plan
        status = plan.get("status")
        metrics = {"horizon": str(plan.get("horizon"))}
        if status == "plan":
            leaves = plan.get("leaves", [])
            metrics |= {
                "strength": str(plan.get("strength")),
                "actions": str(plan.get("actions")),
                "leaves": str(len(leaves)),
                "goal_leaves": str(sum(1 for leaf in leaves if leaf["goal"])),
            }
            return PlanGenerationResult(Status.SOLVED_SATISFICING,
                                        plan_to_contingent(plan, mapping), self.name,
                                        metrics=metrics)
        if status == "timeout":
            return PlanGenerationResult(Status.TIMEOUT, None, self.name, metrics=metrics)
        # no plan up to the horizon bound: not a proof that there is none
        return PlanGenerationResult(Status.UNSOLVABLE_INCOMPLETELY, None, self.name,
                                    metrics=metrics)


def _boolean(value: Any) -> bool:
    if isinstance(value, str):  # params from a configuration file are strings
        return value.strip().lower() in ("1", "true", "yes", "weak")
    return bool(value)


def _log(message: str) -> Any:
    from unified_planning.engines.results import LogLevel, LogMessage

    return LogMessage(LogLevel.INFO, message)
