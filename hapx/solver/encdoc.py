"""The encodings' documentation, read from their comments, and a check that it is true.

Every ``encodings/*.lp`` opens with a header block (``%* ... *%``) whose lines
``Input predicates:``, ``Used predicates:``, ``Output predicates:`` and
``Defined predicates:`` name predicates as ``name/arity``.  Predicates and
constants are documented mkdoclingo-style::

    %*! knows(L,T,T1,B)
    At step T1 in branch B it is known that literal L held at step T.
    Args:
      - L: a literal, F or neg(F)
      ...
    *%

``problems(encodings)`` lists where the comments do not match the rules (the
rules read with clingo's own parser, ``clingo.ast``):

* an *output* predicate must be defined in its file (a rule head, a fact, a
  choice, an ``#external``) and shown there (``#show p/n.`` or ``#show p(..) : ..``);
* a *defined* predicate (defined here for other encodings or the Python, not part
  of the shown output) must be defined in its file;
* an *input* predicate must be read in its file (a rule body) or declared
  ``#external`` there;
* a *used* predicate must be read in its file and defined by some encoding (or be
  an input of one);
* every predicate named as input or output has a docstring (in some encoding)
  with one ``Args:`` line per argument;
* every predicate docstring names a predicate of its file, with that arity;
* a docstring of a predicate with parameters has an ``Args:`` list with one line a
  parameter, in the order of the parameters;
* every predicate (name/arity) and every constant has one docstring in all the
  encodings: in the file that defines it (an input predicate: where it is declared or
  read first); another file that mentions it says so in a plain ``%`` comment.

``markdown(encodings)`` is docs/PREDICATES.md (``make docs`` writes it; a test
checks that it is up to date): ``python -m hapx.solver.encdoc [DIR]`` prints it.
"""

from __future__ import annotations

import re
import sys
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import clingo.ast as ast
from clingo.ast import ASTType

Signature = tuple[str, int]

#: The header lines that name predicates, and what the check asks of each.
ROLES = ("Input predicates", "Used predicates", "Output predicates", "Defined predicates")

_SIG = re.compile(r"\b([a-z_][A-Za-z0-9_']*)/(\d+)")
_DOC = re.compile(r"%\*!\s*([a-z_][A-Za-z0-9_']*)(?:\(([^)]*)\))?[ \t]*\n(.*?)\*%", re.S)
_INCLUDE = re.compile(r'^#include\s+"([^"]*)"\s*\.', re.M)
_FIELD = re.compile(r"^([A-Z][A-Za-z ()-]*?):\s*(.*)$")


@dataclass
class Doc:
    """One ``%*! name(Params)`` docstring."""

    name: str
    params: list[str]  # [] for a constant or a 0-ary predicate
    text: str
    args: list[tuple[str, str]]  # (parameter, description) from the Args: lines
    line: int
    is_const: bool = False

    @property
    def signature(self) -> Signature:
        return (self.name, len(self.params))

    @property
    def title(self) -> str:
        return self.name + (f"({','.join(self.params)})" if self.params else "")


@dataclass
class Encoding:
    path: Path
    fields: dict[str, str] = field(default_factory=dict)  # header: label -> text
    docs: list[Doc] = field(default_factory=list)
    defined: set[Signature] = field(default_factory=set)  # heads, facts, #external
    externals: set[Signature] = field(default_factory=set)
    shown: set[Signature] = field(default_factory=set)
    read: set[Signature] = field(default_factory=set)  # bodies, conditions
    declared: set[Signature] = field(default_factory=set)  # #defined
    consts: set[str] = field(default_factory=set)
    includes: list[str] = field(default_factory=list)  # the files it #includes

    @property
    def name(self) -> str:
        return self.path.name

    def role(self, label: str) -> list[Signature]:
        return [(n, int(a)) for n, a in _SIG.findall(self.fields.get(label, ""))]


# -- reading -----------------------------------------------------------------------------
def _header(text: str) -> dict[str, str]:
    """The labelled lines of the header block (a line indented deeper continues one)."""
    m = re.match(r"\s*%\*(?!!)(.*?)\*%", text, re.S)
    if not m:
        return {}
    fields: dict[str, str] = {}
    label = None
    for line in m.group(1).splitlines():
        f = _FIELD.match(line)
        if f:
            label = f.group(1)
            fields[label] = f.group(2).strip()
        elif label is not None and line.startswith(" ") and line.strip():
            fields[label] += " " + line.strip()
        else:
            label = None
    return fields


def _docs(text: str) -> list[Doc]:
    docs = []
    for m in _DOC.finditer(text):
        name, params, body = m.group(1), m.group(2), m.group(3)
        params_list = [p.strip() for p in params.split(",")] if params else []
        desc, _, arg_text = body.partition("\nArgs:")
        if body.startswith("Args:"):
            desc, arg_text = "", body[len("Args:"):]
        args = re.findall(r"^\s*-\s*([A-Za-z0-9_']+)\s*:\s*(.*(?:\n\s{4,}.*)*)", arg_text, re.M)
        args = [(a, " ".join(d.split())) for a, d in args]
        line = text.count("\n", 0, m.start()) + 1
        after = text[m.end():].lstrip()
        docs.append(Doc(name, params_list, " ".join(desc.split()), args, line,
                        is_const=after.startswith("#const")))
    return docs


def _atoms(node: object) -> Iterator[Signature]:
    """The predicate signatures of every symbolic atom below ``node``."""
    if isinstance(node, ast.AST):
        if node.ast_type == ASTType.SymbolicAtom:
            sym = node.symbol
            if sym.ast_type == ASTType.UnaryOperation:  # classical negation -p(X)
                sym = sym.argument
            if sym.ast_type == ASTType.Function:
                yield (sym.name, len(sym.arguments))
            return
        for key in node.child_keys:
            yield from _atoms(getattr(node, key))
    elif isinstance(node, (list, tuple, ast.ASTSequence)):
        for child in node:
            yield from _atoms(child)


def _head(head: ast.AST, enc: Encoding) -> None:
    t = head.ast_type
    if t == ASTType.Literal:
        enc.defined.update(_atoms(head))
    elif t in (ASTType.Aggregate, ASTType.Disjunction):
        for e in head.elements:
            enc.defined.update(_atoms(e.literal))
            enc.read.update(_atoms(e.condition))
    elif t == ASTType.HeadAggregate:
        for e in head.elements:
            enc.defined.update(_atoms(e.condition.literal))
            enc.read.update(_atoms(e.condition.condition))


def read_encoding(path: str | Path) -> Encoding:
    path = Path(path)
    text = path.read_text(encoding="utf-8")
    enc = Encoding(path, _header(text), _docs(text))

    def statement(s: ast.AST) -> None:
        t = s.ast_type
        if t == ASTType.Rule:
            _head(s.head, enc)
            enc.read.update(_atoms(s.body))
        elif t == ASTType.External:
            sigs = set(_atoms(s.atom))
            enc.defined |= sigs
            enc.externals |= sigs
            enc.read.update(_atoms(s.body))
        elif t == ASTType.ShowSignature:
            enc.shown.add((s.name, s.arity))
        elif t == ASTType.ShowTerm:
            if s.term.ast_type == ASTType.Function:
                enc.shown.add((s.term.name, len(s.term.arguments)))
            enc.read.update(_atoms(s.body))
        elif t == ASTType.Defined:
            enc.declared.add((s.name, s.arity))
        elif t == ASTType.Definition:
            enc.consts.add(s.name)
        elif t in (ASTType.Minimize, ASTType.Heuristic):
            enc.read.update(_atoms(s))

    # a file it includes (errors.lp, show.lp) is read as a file of its own
    enc.includes = [m.group(1) for m in _INCLUDE.finditer(text)]
    ast.parse_string(_INCLUDE.sub("", text), statement)
    return enc


def read_encodings(directory: str | Path) -> list[Encoding]:
    return [read_encoding(p) for p in sorted(Path(directory).glob("*.lp"))]


# -- checking ----------------------------------------------------------------------------
def _sig(s: Signature) -> str:
    return f"{s[0]}/{s[1]}"


def problems(encodings: Sequence[Encoding]) -> list[str]:
    """Where the headers and docstrings do not match the rules (empty: they match)."""
    out: list[str] = []
    defined_anywhere = set().union(*(e.defined for e in encodings))
    inputs = {s for e in encodings for s in e.role("Input predicates")}
    documented = {d.signature for e in encodings for d in e.docs
                  if not d.is_const and len(d.args) == len(d.params)}
    first: dict[tuple[str, int, bool], str] = {}  # the first docstring of each: file:line
    by_name = {e.name: e for e in encodings}  # an output may be shown by an included file
    for enc in encodings:
        for d in enc.docs:
            first.setdefault((d.name, len(d.params), d.is_const), f"{enc.name}:{d.line}")
    for enc in encodings:
        where = enc.name
        if not enc.fields:
            out.append(f"{where}: no header block (%* Purpose: ... *%)")
            continue
        shown = enc.shown.union(*(by_name[f].shown for f in enc.includes if f in by_name))
        for s in enc.role("Output predicates"):
            if s not in enc.defined:
                out.append(f"{where}: output {_sig(s)} is not defined there")
            if s not in shown:
                out.append(f"{where}: output {_sig(s)} is not shown there (#show, also in a "
                           "file it includes)")
        for s in enc.role("Defined predicates"):
            if s not in enc.defined:
                out.append(f"{where}: {_sig(s)} is said to be defined there but is not")
        for s in enc.role("Input predicates"):
            if s not in enc.read and s not in enc.externals:
                out.append(f"{where}: input {_sig(s)} is neither read nor #external there")
        for s in enc.role("Used predicates"):
            if s not in enc.read:
                out.append(f"{where}: used {_sig(s)} is not read there")
            if s not in defined_anywhere and s not in inputs:
                out.append(f"{where}: used {_sig(s)} is defined by no encoding and no input")
        for s in enc.role("Input predicates") + enc.role("Output predicates"):
            if s not in documented:
                out.append(f"{where}: {_sig(s)} has no docstring with one Args: line an "
                           "argument (%*! name(Args) ... Args: ... *%)")
        for d in enc.docs:
            here = f"{where}:{d.line}"
            there = first[(d.name, len(d.params), d.is_const)]
            if there != here:
                what = f"the constant {d.name}" if d.is_const else _sig(d.signature)
                out.append(f"{here}: a second docstring of {what} (the first is at {there}):"
                           " document it once, elsewhere a plain % comment")
            if d.is_const:
                if d.name not in enc.consts:
                    out.append(f"{where}:{d.line}: docstring of an unknown constant {d.name}")
                continue
            known = enc.defined | enc.read | enc.declared | enc.shown
            if d.signature not in known:
                out.append(f"{where}:{d.line}: docstring of {d.title}, but {_sig(d.signature)}"
                           " does not occur there")
            if d.params and not d.args:
                out.append(f"{where}:{d.line}: the docstring of {d.title} has no Args: "
                           "(one line an argument: '  - X: ...')")
            elif [a for a, _ in d.args] != d.params:
                out.append(f"{where}:{d.line}: the Args: of {d.title} are "
                           f"{[a for a, _ in d.args]}, not its parameters")
    return out


# -- the documentation -------------------------------------------------------------------
def _best_docs(encodings: Sequence[Encoding]) -> dict[Signature, tuple[Doc, str]]:
    """Each predicate's docstring: the first with Args, else the first one."""
    best: dict[Signature, tuple[Doc, str]] = {}
    for enc in encodings:
        for d in enc.docs:
            if d.is_const:
                continue
            old = best.get(d.signature)
            if old is None or (d.args and not old[0].args):
                best[d.signature] = (d, enc.name)
    return best


def markdown(encodings: Sequence[Encoding]) -> str:
    """docs/PREDICATES.md: every encoding's header, its constants and its predicates."""
    docs = _best_docs(encodings)
    lines = [
        "# The encodings: files, constants, predicates",
        "",
        "Generated from the comments of `encodings/*.lp` by `make docs`",
        "(`python -m hapx.solver.encdoc`); `make check` fails when it is out of date or when a",
        "header names a predicate that its file does not define, show or read as it claims",
        "(hapx/solver/encdoc.py).  Do not edit by hand.",
        "",
    ]
    shown = {x for enc in encodings for x in enc.shown if x[0]}  # not `#show.` itself
    lines += ["## The output contract", "",
              "What each file shows (`#show`, itself or by a file it includes): exactly what",
              "other files, programs and the Python side read of an answer set.",
              "These predicates are the API; the internal ones further below may change.", "",
              "| file | shows |", "|---|---|"]
    for enc in encodings:
        by_name = {e.name: e for e in encodings}
        own = sorted(x for x in enc.shown.union(
            *(by_name[f].shown for f in enc.includes if f in by_name)) if x[0])
        if own:
            lines.append(f"| {enc.name} | " + ", ".join(f"`{_sig(x)}`" for x in own) + " |")
    lines.append("")
    for enc in encodings:
        lines += [f"## {enc.name}", ""]
        for label, text in enc.fields.items():
            if label in ROLES:
                sigs = ", ".join(f"`{_sig(s)}`" for s in enc.role(label))
                lines.append(f"* **{label}:** {sigs or text.strip('()')}")
            else:
                lines.append(f"* **{label}:** {text}")
        consts = [d for d in enc.docs if d.is_const]
        if consts:
            lines += ["", "Constants:", ""]
            lines += [f"* `{d.name}`: {d.text}" for d in consts]
        lines.append("")
    definers: dict[Signature, list[str]] = {}
    for enc in encodings:
        for s in sorted(enc.defined - enc.externals):
            definers.setdefault(s, []).append(enc.name)
        for s in sorted(enc.externals):
            definers.setdefault(s, []).append(f"{enc.name} (#external)")
    def kind(sig: Signature) -> int:
        return 0 if sig in shown else 1 if not definers.get(sig) else 2

    headings = ("## Shown predicates: the API",
                "## Input predicates: the facts and the narrative",
                "## Internal predicates")
    notes = ("What the files show; the programs and the Python side read nothing else.",
             "What the translator and the controllers give the encodings.",
             "Derived for the other rules; read by no program outside the encodings.")
    last = -1
    for sig in sorted(docs, key=lambda s: (kind(s), s[0].lower(), s[1])):
        if kind(sig) != last:
            last = kind(sig)
            lines += [headings[last], "", notes[last], ""]
        d, where = docs[sig]
        by = definers.get(sig)
        origin = ("defined in " + ", ".join(by)) if by else "input (facts)"
        if not by or not any(b.startswith(where) for b in by):
            origin += f"; documented in {where}"
        lines += [f"### `{d.title}`", "", f"{d.text} *({origin})*"]
        if d.args:
            lines.append("")
            lines += [f"* `{a}`: {text}" for a, text in d.args]
        lines.append("")
    return "\n".join(lines).rstrip("\n") + "\n"


if __name__ == "__main__":  # python -m hapx.solver.encdoc [DIR]: docs/PREDICATES.md on stdout
    from hapx.solver.encodings import ENCODINGS

    directory = Path(sys.argv[1]) if len(sys.argv) > 1 else ENCODINGS
    sys.stdout.write(markdown(read_encodings(directory)))
