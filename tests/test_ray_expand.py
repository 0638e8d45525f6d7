"""The expansion on Ray (hapx.raylayer.RayRunner, ``hapx plan --ray``): a real local
Ray, one for the module, two actors.

doors5 (the shared benchmark) has several open nodes at once, so its node plans and
its check's pieces run on the actors.  Its plan on Ray is the process pool's, JSON for
JSON; with an actor killed in the middle of a task (the test hook HAPX_EXPAND_CRASH)
the task runs again on another actor and the plan is still the pool's, which the
possible-worlds judge (tests/graph_worlds.py) accepts node by node.
"""

from __future__ import annotations

import json
from collections.abc import Iterator

import pytest

from hapx.api import plan_facts, translate
from hapx.planning.expand import plan_strong
from tests.conftest import contingent_dir
from tests.graph_worlds import judge_graph

HORIZON = 40


def paths() -> tuple[str, str]:
    d = contingent_dir() / "doors5"
    return str(d / "domain.pddl"), str(d / "problem.pddl")


@pytest.fixture(scope="module")
def reference() -> tuple[str, dict]:
    """doors5's facts and its plan from the process pool of two workers (before Ray
    starts: the pool forks this process)."""
    facts = translate(*paths())
    plan = plan_facts(facts, max_horizon=HORIZON, workers=2)
    assert plan["status"] == "plan"
    return facts, plan


@pytest.fixture(scope="module")
def ray_started(reference: tuple[str, dict]) -> Iterator[None]:
    """One local Ray for the module (a runner keeps a Ray that is already running, and
    leaves its idle actors to the next runner)."""
    import ray

    from hapx.raylayer import start_ray

    started = start_ray()
    yield
    if started:
        ray.shutdown()


def test_two_ray_workers_give_the_process_pool_plan(ray_started: None,
                                                    reference: tuple[str, dict],
                                                    capsys: pytest.CaptureFixture[str]) -> None:
    """``hapx plan --ray --workers 2 --json``: the pool's plan object, every key; the
    two actors it made are left idle for the next runner of this Ray."""
    from hapx.cli import main
    from hapx.raylayer import kept

    _, pooled = reference
    before = len(kept("tasks"))
    status = main(["plan", *paths(), "--max-horizon", str(HORIZON), "--ray", "--workers", "2",
                   "--json", "-q"])
    out, err = capsys.readouterr()
    assert status == 0, err
    assert json.loads(out) == pooled
    assert len(kept("tasks")) == max(before, 2)


def test_a_worker_killed_in_mid_task(ray_started: None, reference: tuple[str, dict],
                                     monkeypatch: pytest.MonkeyPatch) -> None:
    """The actor of the third task dies with its answer: the task runs again, on
    another actor, and the plan is the pool's; both actors (the new one among them)
    ran tasks, and every world walks the plan's graph to the goal."""
    from hapx.raylayer import CRASH_VARIABLE, RayRunner

    facts, pooled = reference
    monkeypatch.setenv(CRASH_VARIABLE, "3")
    runner = RayRunner(2)
    try:
        plan = plan_strong(facts, max_horizon=HORIZON, workers=2, pool=runner)
    finally:
        runner.close()
    assert runner.lost == 1
    assert len(runner.ran_on) >= 2 and sum(runner.ran_on.values()) >= 10, runner.ran_on
    assert plan == pooled
    report = judge_graph(facts, plan["graph"])
    assert report.ok, report.violations[:5]
    assert report.worlds > 1 and report.at_goal == report.worlds


def test_ray_options_are_refused_where_nothing_runs_on_ray(
        capsys: pytest.CaptureFixture[str]) -> None:
    """--ray and --address are the expansion's: with --one-shot or --timed, and a
    --workers below 1, a usage error (status 2) before anything is planned."""
    from hapx.cli import main

    cases = [["--ray", "--one-shot"], ["--address", "127.0.0.1:6379", "--timed"],
             ["--workers", "0"]]
    refused = 0
    for extra in cases:
        status = main(["plan", *paths(), "-q", *extra])
        err = capsys.readouterr().err
        assert status == 2 and "hapx plan: error:" in err, (extra, err)
        refused += 1
    assert refused == len(cases)
