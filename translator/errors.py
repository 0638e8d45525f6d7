"""The one exception of the translator: bad input, with file, line and column."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Pos:
    """A place in an input file (line and column count from 1)."""

    file: str
    line: int
    column: int


class InputError(Exception):
    """Bad input; ``str(e)`` is ``"FILE:LINE:COL: error: MESSAGE"``."""

    def __init__(self, file: str, line: int, column: int, message: str) -> None:
        super().__init__(f"{file}:{line}:{column}: error: {message}")
        self.file = file
        self.line = line
        self.column = column
        self.message = message

    @classmethod
    def at(cls, pos: Pos, message: str) -> InputError:
        return cls(pos.file, pos.line, pos.column, message)
