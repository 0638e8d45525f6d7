"""S-expressions of the input files: a lark grammar, trees that keep positions.

Names are lower-cased here (PDDL is case-insensitive). Trees are built by an
inline transformer during the LALR parse, so building them never recurses;
nesting deeper than ``MAX_DEPTH`` is refused with a clean error, which keeps
the later (recursive) interpretation safe.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from lark import Lark, Token, Transformer
from lark.exceptions import UnexpectedCharacters, UnexpectedToken

from .errors import InputError

MAX_DEPTH = 100

GRAMMAR = r"""
start: _item*
_item: sexpr | SYMBOL
sexpr: LPAR _item* RPAR
LPAR: "("
RPAR: ")"
SYMBOL: /[^\s();]+/
COMMENT: /;[^\n]*/
WS: /\s+/
%ignore WS
%ignore COMMENT
"""

# Control characters other than tab, newline, vertical tab, form feed, return.
_BINARY = re.compile(r"[\x00-\x08\x0e-\x1f\x7f]")


@dataclass(frozen=True)
class Symbol:
    """A name, variable (``?x``), keyword (``:effect``) or ``-``; lower-cased."""

    name: str
    line: int
    column: int


@dataclass(frozen=True)
class SList:
    """A parenthesised list; ``depth`` is 1 for a list without sub-lists."""

    items: tuple[Node, ...]
    line: int
    column: int
    depth: int

    def head(self) -> str | None:
        """The name of the first item if it is a symbol."""
        first = self.items[0] if self.items else None
        return first.name if isinstance(first, Symbol) else None


Node = Symbol | SList


class _TooDeepError(Exception):
    def __init__(self, line: int, column: int) -> None:
        self.line, self.column = line, column


def _node(item: Token | SList) -> Node:
    if isinstance(item, Token):
        return Symbol(str(item).lower(), item.line or 1, item.column or 1)
    return item


class _Build(Transformer):
    def sexpr(self, children: list) -> SList:
        lpar = children[0]
        items = tuple(_node(c) for c in children[1:-1])
        depth = 1 + max((i.depth for i in items if isinstance(i, SList)), default=0)
        if depth > MAX_DEPTH:
            raise _TooDeepError(lpar.line, lpar.column)
        return SList(items, lpar.line, lpar.column, depth)

    def start(self, children: list) -> list[Node]:
        return [_node(c) for c in children]


# cache=True: lark keeps the analysed grammar in a temporary file (keyed by the
# grammar and lark version), so a new process starts sooner: it does not analyse the
# grammar again.
_PARSER = Lark(GRAMMAR, parser="lalr", lexer="basic", transformer=_Build(), cache=True)


def _line_col(text: str, offset: int) -> tuple[int, int]:
    line = text.count("\n", 0, offset) + 1
    return line, offset - (text.rfind("\n", 0, offset) + 1) + 1


def read_source(path: str | Path) -> str:
    """The text of an input file; missing files and binary data are errors."""
    file = str(path)
    try:
        data = Path(path).read_bytes()
    except OSError as e:
        raise InputError(file, 1, 1, f"cannot read file: {e.strerror or e}") from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        prefix = data[: e.start].decode("utf-8")
        raise InputError(file, *_line_col(prefix, len(prefix)),
                         "binary data: the file is not UTF-8 text") from None


def parse(text: str, file: str) -> list[Node]:
    """The top-level S-expressions of ``text``."""
    text = text.removeprefix("\ufeff")  # a byte-order mark is no content
    bad = _BINARY.search(text)
    if bad:
        raise InputError(file, *_line_col(text, bad.start()),
                         f"binary data: control character U+{ord(bad.group()):04X}")
    try:
        # lark types parse() as returning a Tree; with a transformer it returns what the
        # transformer makes of the tree (_Build: the list of top-level nodes)
        return _PARSER.parse(text)  # type: ignore[return-value]
    except _TooDeepError as e:
        raise InputError(file, e.line, e.column,
                         f"parentheses nested deeper than {MAX_DEPTH} levels") from None
    except UnexpectedToken as e:
        if e.token.type == "$END":
            line, column = _unclosed(text)
            raise InputError(file, line, column,
                             "unbalanced parentheses: this '(' is never closed") from None
        raise InputError(file, e.line, e.column,
                         "unbalanced parentheses: unexpected ')'") from None
    except UnexpectedCharacters as e:  # not reachable with this grammar; kept safe
        raise InputError(file, e.line, e.column, "unexpected character") from None


def _unclosed(text: str) -> tuple[int, int]:
    """Position of the innermost '(' still open at the end of ``text``."""
    open_parens: list[Token] = []
    for tok in _PARSER.lex(text):
        if tok.type == "LPAR":
            open_parens.append(tok)
        elif tok.type == "RPAR" and open_parens:
            open_parens.pop()
    last = open_parens[-1] if open_parens else None
    return (last.line or 1, last.column or 1) if last else _line_col(text, len(text))
