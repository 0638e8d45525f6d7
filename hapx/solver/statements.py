"""ASP files read by clingo's parser, with errors at their file, line and column.

World files and narratives are ASP facts; ``parse_statements`` reads them with
clingo's parser and turns a syntax error into a ``translator.InputError`` at clingo's
line and column; ``ascii_facts`` refuses what clingo's parser cannot report safely.
"""

from __future__ import annotations

import re

import clingo
import clingo.ast as cast

from translator import InputError

_LOG_POS = re.compile(r":(\d+):(\d+)(?:-[\d:]+)?:\s*(?:error|info|warning):\s*(.*)", re.S)


_CONTROL = re.compile(r"[\x00-\x08\x0e-\x1f\x7f]")


def ascii_facts(text: str, file: str) -> str:
    """``text`` made safe for clingo's parser: InputError for binary data and for a
    character beyond ASCII outside a ``%`` comment (facts of hapx terms are ASCII; clingo
    5.8 aborts the process on a message that quotes a cut UTF-8 character), and each
    such character inside a comment replaced by a blank (columns stay true)."""
    lines = text.removeprefix("\ufeff").split("\n")
    for number, line in enumerate(lines, start=1):
        bad = _CONTROL.search(line)
        if bad:
            raise InputError(file, number, bad.start() + 1,
                             f"binary data: control character U+{ord(bad.group()):04X}")
        if line.isascii():
            continue
        comment = line.find("%")
        for column, char in enumerate(line, start=1):
            if not char.isascii() and (comment < 0 or column - 1 < comment):
                raise InputError(file, number, column, f"character {char!r} is not ASCII "
                                 "(ASP facts of hapx terms are ASCII; others only in % comments)")
        lines[number - 1] = "".join(c if c.isascii() else " " for c in line)
    return "\n".join(lines)


def parse_statements(text: str, file: str, what: str = "world file") -> list[cast.AST]:
    """The statements of an ASP file (a world, a narrative), read by clingo's parser;
    a syntax error is an InputError at clingo's line and column.  Statements are
    checked by the caller afterwards: an exception raised inside clingo's callback
    would not come out as itself."""
    text = ascii_facts(text, file)
    stmts: list[cast.AST] = []
    messages: list[str] = []

    def logger(_code: clingo.MessageCode, message: str) -> None:
        messages.append(message)

    try:
        cast.parse_string(text, stmts.append, logger=logger)
    except RuntimeError as exc:
        for msg in messages:
            m = _LOG_POS.search(msg)
            if m:
                raise InputError(
                    file, int(m.group(1)), int(m.group(2)), m.group(3).strip()
                ) from None
        raise InputError(file, 1, 1, f"cannot parse {what}: {exc}") from None
    return stmts
