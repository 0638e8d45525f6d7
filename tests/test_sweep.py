"""``hapx sweep`` (SPEC §6, hapx/sweep.py): online once per hidden state, on a real
local Ray (one for the module), through the command's ``main`` in this process.

doors5 (the shared benchmark) against four hidden states written here: the open door
of each of its two walls (its oneof groups).  A worker killed in the middle of a
state (the test hook HAPX_SWEEP_CRASH) gives a ``crashed`` record and the other
states still run; a re-run skips the states with a record unless --retry-failed.
"""

from __future__ import annotations

import json
import statistics
from collections.abc import Iterator
from pathlib import Path

import pytest

from hapx.cli import main
from tests.conftest import contingent_dir

#: The open door of wall 2 and of wall 4 in each hidden state.
DOORS = [(1, 5), (5, 1), (3, 3), (2, 4)]


@pytest.fixture(scope="module")
def ray_started() -> Iterator[None]:
    """One local Ray for the module's sweeps (hapx.sweep.start_ray: a sweep keeps a
    Ray that is already running)."""
    import ray

    from hapx.sweep import start_ray

    started = start_ray()
    yield
    if started:
        ray.shutdown()


@pytest.fixture
def doors5(tmp_path: Path) -> tuple[str, str, str]:
    d = contingent_dir() / "doors5"
    hidden = tmp_path / "hidden.pddl"
    hidden.write_text("".join(f"(:hidden (opened p2-{a}) (opened p4-{b}))\n" for a, b in DOORS))
    return str(d / "domain.pddl"), str(d / "problem.pddl"), str(hidden)


def sweep(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, list[dict], str]:
    """``hapx sweep ARGS``: its exit status, the JSON lines on stdout, stderr."""
    status = main(["sweep", *args])
    out, err = capsys.readouterr()
    return status, [json.loads(line) for line in out.splitlines()], err


def records(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines()]


def summary_of(recs: list[dict]) -> dict:
    seconds = [r["seconds"] for r in recs]
    return {"event": "sweep", "states": len(recs), "goal": sum(r["result"] == "goal" for r in recs),
            "median_s": round(statistics.median(seconds), 3),
            "mean_s": round(statistics.fmean(seconds), 3), "max_s": round(max(seconds), 3)}


def test_a_sweep_of_four_states_then_a_re_run(ray_started: None, doors5: tuple[str, str, str],
                                             tmp_path: Path,
                                             capsys: pytest.CaptureFixture[str]) -> None:
    domain, problem, hidden = doors5
    out, page = tmp_path / "results.jsonl", tmp_path / "sweep.html"
    args = [domain, problem, "--world", hidden, "--states", "1-4", "-o", str(out)]
    status, lines, err = sweep(capsys, *args, "--report", str(page))
    assert status == 0, err
    saved = records(out)
    assert sorted(r["state"] for r in saved) == [1, 2, 3, 4]
    for r in saved:
        assert r["result"] == "goal" and "reason" not in r, r
        assert r["steps"] > 0 and r["plans"] >= 1 and r["peak_mb"] > 0 and r["cpu_s"] > 0, r
    assert lines[:-1] == saved  # each record on stdout as it came, the summary last
    assert lines[-1] == summary_of(saved)
    assert err.count("sweep: ") == 4 and "sweep: 4/4 states, 4 goal" in err
    text = page.read_text()
    assert text.count('<td class="result-goal">goal</td>') == 4
    assert text.count("<svg") == 1 and "4 of 4 states reached the goal" in text

    # the same -o: nothing runs, the same summary
    status, again, err = sweep(capsys, *args)
    assert status == 0, err
    assert again == [lines[-1]]
    assert records(out) == saved

    # a state without its record runs again, alone; with no time for it, a timeout
    out.write_text("".join(json.dumps(r) + "\n" for r in saved if r["state"] != 3))
    status, third, err = sweep(capsys, *args, "--budget", "1e-6")
    assert status == 1, err
    assert [(r["state"], r["result"]) for r in third[:-1]] == [(3, "timeout")]
    assert third[0]["reason"].startswith("time budget exhausted")
    assert third[-1]["states"] == 4 and third[-1]["goal"] == 3
    assert sorted(r["state"] for r in records(out)) == [1, 2, 3, 4]


def test_a_worker_killed_in_mid_state(ray_started: None, doors5: tuple[str, str, str],
                                      tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                      monkeypatch: pytest.MonkeyPatch) -> None:
    """The worker of state 2 dies at its first action: state 2 is crashed, with the
    reason, and 1, 3 and 4 reach the goal on the workers after it.  A re-run skips
    the crashed state; with --retry-failed it runs it (no longer killed)."""
    domain, problem, hidden = doors5
    out = tmp_path / "results.jsonl"
    args = [domain, problem, "--world", hidden, "--states", "1-4", "-o", str(out)]
    monkeypatch.setenv("HAPX_SWEEP_CRASH", "2")
    status, lines, err = sweep(capsys, *args)
    assert status == 1, err
    by_state = {r["state"]: r for r in records(out)}
    assert sorted(by_state) == [1, 2, 3, 4]
    crashed = by_state.pop(2)
    assert crashed["result"] == "crashed" and "died" in crashed["reason"], crashed
    assert [r["result"] for r in by_state.values()] == ["goal"] * 3
    assert lines[-1]["states"] == 4 and lines[-1]["goal"] == 3

    monkeypatch.delenv("HAPX_SWEEP_CRASH")
    status, again, _ = sweep(capsys, *args)
    assert status == 1
    assert again == [lines[-1]]  # the crashed state has its record: skipped

    status, retried, err = sweep(capsys, *args, "--retry-failed")
    assert status == 0, err
    assert [(r["state"], r["result"]) for r in retried[:-1]] == [(2, "goal")]
    saved = records(out)
    assert len(saved) == 4 and all(r["result"] == "goal" for r in saved)
    assert retried[-1] == summary_of(saved)


def test_a_sweep_of_sampled_states(ray_started: None, capsys: pytest.CaptureFixture[str]) -> None:
    """--sample 2: two distinct states drawn from doors5's oneof groups."""
    d = contingent_dir() / "doors5"
    status, lines, err = sweep(capsys, str(d / "domain.pddl"), str(d / "problem.pddl"),
                               "--sample", "2")
    assert status == 0, err
    assert sorted((r["state"], r["result"]) for r in lines[:-1]) == [(1, "goal"), (2, "goal")]
    assert lines[-1] == summary_of(lines[:-1])


@pytest.mark.parametrize("states, message", [
    ("0-3", "--states 0-3: expected A-B with 1 <= A <= B"),
    ("3-1", "--states 3-1: expected A-B with 1 <= A <= B"),
    ("one", "--states one: expected A-B"),
    ("2-9", "--states 2-9: the file has 4 hidden state(s)"),
])
def test_bad_states_are_bad_input(doors5: tuple[str, str, str], tmp_path: Path,
                                  capsys: pytest.CaptureFixture[str], states: str,
                                  message: str) -> None:
    domain, problem, hidden = doors5
    out = tmp_path / "results.jsonl"
    status = main(["sweep", domain, problem, "--world", hidden, "--states", states,
                   "-o", str(out)])
    captured = capsys.readouterr()
    assert status == 2
    assert message in captured.err
    assert captured.out == "" and not out.exists()


def test_a_missing_world_file_is_bad_input(doors5: tuple[str, str, str], tmp_path: Path,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    domain, problem, _ = doors5
    missing = tmp_path / "nowhere.pddl"
    assert main(["sweep", domain, problem, "--world", str(missing)]) == 2
    assert f"{missing}:1:1: error: cannot read file" in capsys.readouterr().err


def test_a_worker_that_does_not_answer_is_killed(ray_started: None,
                                                 doors5: tuple[str, str, str],
                                                 capsys: pytest.CaptureFixture[str],
                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    """The driver's own limit on a state (its budget, a quarter more and HARD_GRACE),
    here made shorter than any run: the worker is killed and the state is a timeout."""
    import hapx.sweep

    monkeypatch.setattr(hapx.sweep, "HARD_GRACE", -1.0)  # 1.25 * 0.8 - 1: no time at all
    domain, problem, hidden = doors5
    status, lines, err = sweep(capsys, domain, problem, "--world", hidden, "--states", "2-3",
                               "--budget", "0.8")
    assert status == 1, err
    assert sorted((r["state"], r["result"]) for r in lines[:-1]) == [(2, "timeout"),
                                                                     (3, "timeout")]
    assert all(r["reason"].endswith("worker killed") for r in lines[:-1])
    assert lines[-1]["states"] == 2 and lines[-1]["goal"] == 0


def test_a_worker_is_replaced_after_restart_every_states(
        ray_started: None, doors5: tuple[str, str, str],
        capsys: pytest.CaptureFixture[str]) -> None:
    """--restart-every 2 with one worker: no worker runs more than two states, so the
    four states see at least two workers; each state's result, steps, actions and
    plans are those of a sweep whose worker is never replaced."""
    domain, problem, hidden = doors5
    args = [domain, problem, "--world", hidden, "--states", "1-4", "--workers", "1"]
    status, kept, err = sweep(capsys, *args, "--restart-every", "0")
    assert status == 0, err
    status, restarted, err = sweep(capsys, *args, "--restart-every", "2")
    assert status == 0, err
    pids = [r["pid"] for r in restarted[:-1]]
    assert all(isinstance(p, int) for p in pids), restarted
    assert len(set(pids)) >= 2 and max(pids.count(p) for p in pids) <= 2, pids

    def outcome(recs: list[dict]) -> dict[int, tuple]:
        return {r["state"]: (r["result"], r["steps"], r["actions"], r["plans"]) for r in recs}

    assert outcome(restarted[:-1]) == outcome(kept[:-1])
    assert all(r["actions"] > 0 for r in restarted[:-1]), restarted


def test_a_negative_restart_every_is_bad_input(doors5: tuple[str, str, str],
                                               capsys: pytest.CaptureFixture[str]) -> None:
    domain, problem, hidden = doors5
    assert main(["sweep", domain, problem, "--world", hidden, "--restart-every", "-1"]) == 2
    assert "--restart-every -1: expected a number >= 0" in capsys.readouterr().err


def test_the_help_names_only_the_options_of_sweep(capsys: pytest.CaptureFixture[str]) -> None:
    """--think's help in ``sweep --help`` does not send the reader to online's
    --act-seconds or --world-cmd, which sweep does not have."""
    with pytest.raises(SystemExit):
        main(["sweep", "--help"])
    text = capsys.readouterr().out
    assert "--think" in text and "--restart-every" in text
    assert "--act-seconds" not in text and "--world-cmd" not in text


def test_the_workers_of_a_local_ray_are_not_niced(ray_started: None) -> None:
    """hapx.sweep.start_ray's local Ray runs its workers at the driver's priority (Ray's
    default would nice them to 15, behind any other work on the host)."""
    import os

    import ray

    @ray.remote(num_cpus=0)
    def niceness() -> int:
        return os.nice(0)

    assert ray.get(niceness.remote()) == os.nice(0)
