"""Where the encodings are, and which of them each kind of program loads.

``MODES`` is the one registry of the programs hapx solves: each is hapx_base.lp (the
h-approximation) with the modules of encodings/ its purpose needs; ``program(mode,
...)`` adds the optional modules (quality.lp for ``--optimize``, time.lp for
durations and deadlines, goalstep.lp for the shortest-path schedule).
"""

from __future__ import annotations

from collections.abc import Iterable
from importlib import resources
from pathlib import Path


def encodings_dir() -> Path:
    """The directory of the drop-in encodings (``hapx encodings`` prints it).

    Installed, they are the package data ``hapx.encodings`` (pyproject.toml maps the
    checkout's top-level ``encodings/`` there), found with importlib.resources; in a
    checkout that is not installed, the ``encodings/`` next to the package.
    """
    try:
        base = resources.files("hapx.encodings").joinpath("hapx_base.lp")
        with resources.as_file(base) as path:
            if path.is_file():
                return path.parent
    except ModuleNotFoundError:
        pass
    return Path(__file__).resolve().parents[2] / "encodings"


ENCODINGS = encodings_dir()
BASE = ENCODINGS / "hapx_base.lp"


def encoding_files(names: Iterable[str] = ("hapx_base",)) -> list[str]:
    return [str(ENCODINGS / f"{name}.lp") for name in names]


#: mode -> the encodings (names under encodings/) its programs load.
MODES: dict[str, tuple[str, ...]] = {
    # offline conditional plans (hapx plan); with requestable actions, their bound
    "plan": ("hapx_base",),
    "plan-requests": ("hapx_base", "explain", "request"),
    # a narrative's postdictions and explanations (hapx explain)
    "explain": ("hapx_base", "online", "explain"),
    # the tree controller: plans over the whole narrative
    "tree": ("hapx_base", "online", "explain", "request"),
    # a path from a knowledge state (path.lp: a sensing action assumes its result)
    "path": ("hapx_base", "path", "state", "request", "pathexo"),
    "rolling-path": ("hapx_base", "path", "state", "request", "pathexo", "rolling", "hint"),
    # the state update of the lived path; of the initial state (no step before it to
    # abduce, sense or request at, no state to start from)
    "update": ("hapx_base", "online", "explain", "state", "path", "update", "request"),
    "rolling-update": ("hapx_base", "online", "explain", "state", "path", "update", "request",
                       "rolling"),
    "initial": ("hapx_base", "online", "update"),
    # errors in a fact set (SPEC §6)
    "errors": ("errors",),
}


def program(mode: str, *, optimize: bool = False, timed: bool = False,
            shortest: bool = False) -> list[str]:
    """The encoding files of a ``mode`` (MODES) program: with quality.lp
    (``optimize``), time.lp (``timed``), goalstep.lp (``shortest``)."""
    names = [*MODES[mode]]
    names += ["quality"] if optimize else []
    names += ["time"] if timed else []
    names += ["goalstep"] if shortest else []
    return encoding_files(names)
