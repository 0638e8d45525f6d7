"""Where the encodings are, and the files a program is made of."""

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
