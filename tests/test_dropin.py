"""The encodings as drop-in files, with no Python in the solving (SPEC §3).

``clingo encodings/hapx_base.lp FACTS -c horizon=N`` (Debian's clingo 5.4 and the
venv's ``python -m clingo``) and Debian's separate ``gringo | clasp`` (5.4 / 3.3)
must agree on satisfiability, the number of models and the optimum.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
ENC = REPO / "encodings"
BASE = str(ENC / "hapx_base.lp")
QUALITY = str(ENC / "quality.lp")
DOOR = ["domains/door/domain.pddl", "domains/door/problem.pddl"]

GRINGO = shutil.which("gringo")
CLASP = shutil.which("clasp")
DEBIAN_CLINGO = "/usr/bin/clingo" if Path("/usr/bin/clingo").exists() else shutil.which("clingo")

pytestmark = pytest.mark.skipif(
    GRINGO is None or CLASP is None, reason="Debian's gringo and clasp are not installed"
)
needs_clingo = pytest.mark.skipif(DEBIAN_CLINGO is None, reason="clingo is not installed")

CLASP_EXIT = {10, 20, 30}  # SAT, UNSAT, SAT + optimum (exhausted)
# ``python -m clingo`` (the venv's clingo module) exits 0 whatever the result
PYCLINGO = [sys.executable, "-m", "clingo"]


def translate(domain: str, problem: str, path: Path) -> Path:
    proc = subprocess.run(
        [sys.executable, "tools/run.py", "translate", domain, problem, "-o", str(path)],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 0, proc.stderr
    return path


@pytest.fixture(scope="module")
def door_facts(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return translate(*DOOR, tmp_path_factory.mktemp("door") / "facts.lp")


@pytest.fixture(scope="module")
def blocks2_facts(tmp_path_factory: pytest.TempPathFactory, contingent: Path) -> Path:
    return translate(
        str(contingent / "blocks2" / "domain.pddl"),
        str(contingent / "blocks2" / "problem.pddl"),
        tmp_path_factory.mktemp("blocks2") / "facts.lp",
    )


def clingo_commands() -> list[tuple[str, list[str]]]:
    commands = [("python -m clingo", PYCLINGO)]
    if DEBIAN_CLINGO is not None:
        commands.insert(0, ("clingo", [DEBIAN_CLINGO]))
    return commands


def run_clingo(command: list[str], args: list[str]) -> subprocess.CompletedProcess[str]:
    proc = subprocess.run([*command, *args], cwd=REPO, capture_output=True, text=True, timeout=120)
    allowed = CLASP_EXIT | {0} if command == PYCLINGO else CLASP_EXIT
    assert proc.returncode in allowed, (proc.returncode, proc.stdout, proc.stderr)
    return proc


def run_gringo_clasp(
    gringo_args: list[str], clasp_args: list[str]
) -> subprocess.CompletedProcess[str]:
    ground = subprocess.run(
        [GRINGO, *gringo_args], cwd=REPO, capture_output=True, text=True, timeout=120
    )
    assert ground.returncode == 0, ground.stderr
    proc = subprocess.run(
        [CLASP, *clasp_args], input=ground.stdout, capture_output=True, text=True, timeout=120
    )
    assert proc.returncode in CLASP_EXIT, (proc.returncode, proc.stdout, proc.stderr)
    return proc


def result_line(out: str) -> str:
    for line in out.splitlines():
        if line.strip() in ("SATISFIABLE", "UNSATISFIABLE", "OPTIMUM FOUND", "UNKNOWN"):
            return line.strip()
    raise AssertionError(f"no result line in:\n{out}")


def summary(out: str, key: str, default: str | None = None) -> str:
    """The value of a summary line such as ``Models       : 4`` (the last one)."""
    found = re.findall(rf"^\s*{key}\s*:\s*(.*?)\s*$", out, re.MULTILINE)
    if not found and default is not None:
        return default
    assert found, f"no {key!r} line in:\n{out}"
    return found[-1]


def solvers(files: list[str], horizon: int, solve: list[str]) -> dict[str, str]:
    """Output of every clingo and of gringo | clasp, by name."""
    program = [*files, "-c", f"horizon={horizon}"]
    outs = {name: run_clingo(cmd, [*program, *solve]).stdout for name, cmd in clingo_commands()}
    outs["gringo | clasp"] = run_gringo_clasp(program, solve).stdout
    return outs


# -- satisfiability and number of models -------------------------------------------------


def test_door_horizon_2_same_models(door_facts: Path) -> None:
    outs = solvers([BASE, str(door_facts)], 2, ["0"])
    for name, out in outs.items():
        assert result_line(out) == "SATISFIABLE", name
    models = {name: summary(out, "Models") for name, out in outs.items()}
    assert len(set(models.values())) == 1, models
    count = next(iter(models.values()))
    assert count.isdigit() and int(count) >= 1, models  # all enumerated (no "+")


@pytest.mark.parametrize("horizon", [0, 1])
def test_door_short_horizon_unsatisfiable(door_facts: Path, horizon: int) -> None:
    outs = solvers([BASE, str(door_facts)], horizon, ["0"])
    for name, out in outs.items():
        assert result_line(out) == "UNSATISFIABLE", name
        assert summary(out, "Models") == "0", name


# -- optimisation --------------------------------------------------------------------------


def optimum(files: list[str], horizon: int) -> dict[str, tuple[str, str, str]]:
    outs = solvers(files, horizon, ["--opt-mode=optN", "0", "-q"])
    result = {}
    for name, out in outs.items():
        assert result_line(out) == "OPTIMUM FOUND", (name, out)
        result[name] = (
            summary(out, "Optimization"),
            summary(out, "Optimal", default="1"),  # printed only when more than one
            summary(out, "Optimum"),
        )
    return result


def test_door_same_optimum(door_facts: Path) -> None:
    found = optimum([BASE, QUALITY, str(door_facts)], 2)
    assert len(set(found.values())) == 1, found
    costs, _, proved = next(iter(found.values()))
    # strength 50 (maximised, so negated) @3, m-value 0 @2, two actions @1
    assert costs.split() == ["-50", "0", "2"], found
    assert proved == "yes"


def test_door_same_optimum_opt_mode_opt(door_facts: Path) -> None:
    outs = solvers([BASE, QUALITY, str(door_facts)], 2, ["--opt-mode=opt"])
    values = {name: summary(out, "Optimization") for name, out in outs.items()}
    assert len(set(values.values())) == 1, values
    for name, out in outs.items():
        assert result_line(out) == "OPTIMUM FOUND", name


def test_blocks2_same_optimum(blocks2_facts: Path) -> None:
    found = optimum([BASE, QUALITY, str(blocks2_facts)], 3)
    assert len(set(found.values())) == 1, found


# -- no undefined atoms --------------------------------------------------------------------

COMBINATIONS = [
    ["hapx_base"],
    ["hapx_base", "quality"],
    ["hapx_base", "online"],
    ["hapx_base", "online", "explain"],
    ["hapx_base", "online", "explain", "quality"],
]


@pytest.mark.parametrize("names", COMBINATIONS, ids=["+".join(c) for c in COMBINATIONS])
def test_no_undefined_atoms(door_facts: Path, names: list[str]) -> None:
    files = [str(ENC / f"{name}.lp") for name in names]
    for name, cmd in clingo_commands():
        proc = run_clingo(cmd, [*files, str(door_facts), "-c", "horizon=2"])
        undefined = [line for line in proc.stderr.splitlines() if "does not occur" in line]
        assert not undefined, (name, proc.stderr)
        assert "warning" not in proc.stderr.lower(), (name, proc.stderr)
    ground = subprocess.run(
        [GRINGO, *files, str(door_facts), "-c", "horizon=2"],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert ground.returncode == 0, ground.stderr
    assert "does not occur" not in ground.stderr, ground.stderr


def test_no_script_in_encodings() -> None:
    for path in ENC.glob("*.lp"):
        text = path.read_text()
        assert "#script" not in text, path
        assert not re.search(r"@\w+\(", text), path


# -- the incremental form ------------------------------------------------------------------


@needs_clingo
def test_incremental_with_debian_clingo(door_facts: Path, tmp_path: Path) -> None:
    proc = subprocess.run(
        [sys.executable, "tools/run.py", "incremental"],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 0, proc.stderr
    assert "#include <incmode>." in proc.stdout
    inc = tmp_path / "inc.lp"
    inc.write_text(proc.stdout)
    out = run_clingo([DEBIAN_CLINGO], [str(inc), str(door_facts)]).stdout
    assert result_line(out) == "SATISFIABLE", out
    assert summary(out, "Calls") == "3", out  # horizons 0, 1 and 2
    assert "occ(doopen(d1),0,0)" in out.split()


# -- path plans from a knowledge state (path.lp, state.lp), drop-in too ----------------------


def test_path_plans_from_a_state_same_models(door_facts: Path, tmp_path: Path) -> None:
    """hapx_base.lp + path.lp + state.lp: a path from the state at step 3 (door closed),
    the same models everywhere; without the state there is no plan at that horizon."""
    state = tmp_path / "state.lp"
    state.write_text("state(neg(open(d1)),3). state(neg(open(d1)),2).\n")
    files = [BASE, str(ENC / "path.lp"), str(ENC / "state.lp"), str(door_facts), str(state)]
    consts = ["-c", "start=3", "-c", "past_window=2", "-c", "max_branch=0", "-c",
              "strong_goals=0"]
    outs = solvers([*files, *consts], 5, ["0"])
    for name, out in outs.items():
        assert result_line(out) == "SATISFIABLE", name
    models = {name: summary(out, "Models") for name, out in outs.items()}
    assert len(set(models.values())) == 1, models
