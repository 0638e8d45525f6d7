"""hapx as a library: the checkout installed into a fresh venv (pyproject.toml).

Only what the package needs is copied (pyproject.toml, README.md, hapx/, translator/,
encodings/), installed with ``pip install --no-deps --no-build-isolation --no-index``
into a venv made with ``python -m venv --without-pip``; the dependencies (clingo,
lark, graphviz, and pip and setuptools to install with) come from the venv that runs
the tests, through a ``.pth`` file, so the test is fast and needs no network.  Then
``hapx`` runs from another directory, where no checkout is.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
PACKAGE_FILES = ("pyproject.toml", "README.md", "hapx", "translator", "encodings")


def run(*cmd: str | Path, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(c) for c in cmd], cwd=cwd, capture_output=True, text=True,
                          timeout=300)


def bare_venv(venv: Path) -> Path:
    """A fresh venv without pip whose dependencies (pip and setuptools among them) are
    the packages of the venv that runs the tests, through a .pth file."""
    proc = run(sys.executable, "-m", "venv", "--without-pip", venv, cwd=venv.parent)
    assert proc.returncode == 0, proc.stderr
    site = run(venv / "bin" / "python", "-c",
               "import sysconfig; print(sysconfig.get_paths()['purelib'])", cwd=venv.parent)
    (Path(site.stdout.strip()) / "hapx-deps.pth").write_text(sysconfig.get_paths()["purelib"])
    return venv


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """(the fresh venv's bin directory, a directory with no checkout in it)."""
    tmp = tmp_path_factory.mktemp("package")
    src = tmp / "src"
    for name in PACKAGE_FILES:
        item = REPO / name
        if item.is_dir():
            shutil.copytree(item, src / name, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            src.mkdir(exist_ok=True)
            shutil.copy(item, src / name)
    venv = bare_venv(tmp / "venv")
    python = venv / "bin" / "python"
    proc = run(python, "-m", "pip", "install", "--quiet", "--disable-pip-version-check",
               "--no-deps", "--no-build-isolation", "--no-index", src, cwd=tmp)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    shutil.rmtree(src)  # nothing of the checkout is left to find
    elsewhere = tmp / "elsewhere"
    elsewhere.mkdir()
    return venv / "bin", elsewhere


def test_hapx_help(installed: tuple[Path, Path]) -> None:
    bin_dir, elsewhere = installed
    proc = run(bin_dir / "hapx", "--help", cwd=elsewhere)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("usage: hapx")
    for command in ("translate", "plan", "explain", "online", "incremental", "encodings"):
        assert command in proc.stdout


def test_hapx_plan_from_another_directory(installed: tuple[Path, Path]) -> None:
    bin_dir, elsewhere = installed
    shutil.copytree(REPO / "domains" / "door", elsewhere / "door", dirs_exist_ok=True)
    proc = run(bin_dir / "hapx", "plan", "door/domain.pddl", "door/problem.pddl", "--json",
               "-q", cwd=elsewhere)
    assert proc.returncode == 0, proc.stderr
    plan = json.loads(proc.stdout)
    assert plan["status"] == "plan" and plan["horizon"] == 2
    assert [o["action"] for o in plan["occurrences"]] == ["doopen(d1)", "senseopen(d1)"]


def test_the_installed_package_is_used(installed: tuple[Path, Path]) -> None:
    bin_dir, elsewhere = installed
    where = run(bin_dir / "python", "-c", "import hapx, translator; "
                "print(hapx.__file__); print(translator.__file__)", cwd=elsewhere)
    assert where.returncode == 0, where.stderr
    venv = bin_dir.parent
    assert all(Path(line).is_relative_to(venv) for line in where.stdout.split()), where.stdout


def test_hapx_encodings_prints_the_installed_drop_in_files(installed: tuple[Path, Path]) -> None:
    bin_dir, elsewhere = installed
    proc = run(bin_dir / "hapx", "encodings", cwd=elsewhere)
    assert proc.returncode == 0, proc.stderr
    encodings = Path(proc.stdout.strip())
    assert encodings.is_relative_to(bin_dir.parent)  # package data, not the checkout
    names = {p.name for p in encodings.glob("*.lp")}
    assert names == {p.name for p in (REPO / "encodings").glob("*.lp")}
    # the drop-in call of the README: clingo $(hapx encodings)/hapx_base.lp FACTS
    facts = run(bin_dir / "hapx", "translate", REPO / "domains/door/domain.pddl",
                REPO / "domains/door/problem.pddl", "-o", elsewhere / "facts.lp", cwd=elsewhere)
    assert facts.returncode == 0, facts.stderr
    proc = run(bin_dir / "python", "-m", "clingo", encodings / "hapx_base.lp", "facts.lp",
               "-c", "horizon=2", cwd=elsewhere)
    assert proc.returncode in (0, 10), proc.stdout + proc.stderr  # python -m clingo: 0
    assert "\nSATISFIABLE" in proc.stdout
    assert "occ(doopen(d1),0,0)" in proc.stdout and "occ(senseopen(d1),1,0)" in proc.stdout


def test_a_checkout_runs_without_an_install(tmp_path: Path) -> None:
    """tools/run.py with PYTHONPATH=CHECKOUT and only the dependencies installed."""
    python = bare_venv(tmp_path / "venv") / "bin" / "python"
    env = {"PATH": os.environ.get("PATH", ""), "PYTHONPATH": str(REPO)}
    base = [str(python), str(REPO / "tools" / "run.py")]
    proc = subprocess.run([*base, "encodings"], cwd=tmp_path, env=env, capture_output=True,
                          text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert Path(proc.stdout.strip()) == REPO / "encodings"
    door = [str(REPO / "domains/door/domain.pddl"), str(REPO / "domains/door/problem.pddl")]
    proc = subprocess.run([*base, "plan", *door, "--json", "-q"], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["horizon"] == 2
