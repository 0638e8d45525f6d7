"""Derive the multi-shot (incremental) form of an encoding from its one-shot form.

The encodings are written once, as one-shot programs over ``time(0..horizon)``
(see the header of ``encodings/hapx_base.lp``).  Every rule that depends on time
has exactly one body atom ``time(K)``, K being the step of its head; rules never
look at a later step than K.  That makes the incremental form mechanical:

* ``time(K)`` in a rule body  ->  the rule goes to ``#program step(t).`` with
  ``K = t`` in place of the atom (a slice after the first one, which is step 0
  unless the program starts from a knowledge state; clingo's ``incmode`` grounds
  ``step(t)`` for ``t >= 1``, so a slice of ``step(t)`` also requires ``t > start``);
  for ``incmode``, once more to ``#program base.`` with ``K = start``, the first
  slice;
* a rule that mentions the constant ``horizon``  ->  ``#program check(t).``,
  with ``horizon`` replaced by ``t`` and the body extended by the external
  ``query(t)``, exactly like clingo's ``examples/clingo/multishot/tohE.lp``;
* the same rules once more in ``#program upto(hi).`` with ``K = start..hi``: the
  slices from the first one to hi in one instance of each rule, as the one-shot
  grounder grounds them (``Planner.extend`` grounds the first slices so, with the
  base part: each instance of a rule indexes the whole domains of the atoms it
  reads, so one instance for ten slices costs far less than ten, and the rules of
  the first slice are not there twice, once at ``K = start`` and once for the
  slices after it; the ground program is the same);
* the fact ``time(0..horizon)`` and ``#const horizon`` are dropped;
* a part of the file's own (``#program took(t,b,d).``, for the controller to ground
  on demand) is kept as it is, after the three parts;
* everything else stays in ``#program base.``;
* a rule that can never fire in the combined files is left out (``dead_rules``): one
  that needs an atom that is a fact of the files to be false (``not assumeResults``
  once path.lp is loaded), or one that needs an atom of a predicate whose every rule
  is left out so (with path.lp: the branching rules of hapx_base.lp, ``split/3``,
  ``nextBr/3`` and what reads them).  The ground program is the same (gringo drops
  such rules too, but only after instantiating them at every step, so leaving them
  out spares the grounder that work at every step).  A predicate
  declared ``#defined`` may come from outside (facts, a narrative) and is not taken
  for empty, nor is one that no rule of the files defines, unless the caller says
  that nothing from outside names it (``absent``: hapx.planning.oneshot reads the names in
  the facts of the program, so that a problem without conditional effects loses the
  rules about conditions, one without exogenous actions those of explanation, and
  the grounder has less again to instantiate).

The result is ordinary ASP text: ``incremental_program(files)`` feeds the runner,
and ``tools/run.py incremental`` prints it with ``#include <incmode>.`` so that
plain ``clingo`` runs it too.
"""

from __future__ import annotations

import argparse
import functools
from collections.abc import Sequence
from pathlib import Path
from typing import NamedTuple

from clingo import ast
from clingo.symbol import SymbolType

from hapx.solver.encodings import MODES, encoding_files

TIME = "time"
#: The parts of the incremental form (an encoding may not name its own so).
PARTS = ("step", "upto", "check")
HORIZON = "horizon"
#: The input checks (encodings/errors.lp, which hapx_base.lp includes) are left out of
#: the multi-shot form: their rules read facts only, and every program of a run would
#: derive them again.  Without them inputError/0 is false, and a malformed fact set
#: gives no model, as the constraints of the model say; ``hapx check`` and
#: ``hapx.api.plan_facts`` check the facts once instead (hapx.model.errors).
CHECKS = "errors.lp"
START = "start"
QUERY = "query"


BODY_STATEMENTS = (
    ast.ASTType.Rule,
    ast.ASTType.Minimize,
    ast.ASTType.External,
    ast.ASTType.Heuristic,
    ast.ASTType.ShowTerm,  # #show t : body  (a time/1 atom in its body: shown per step)
)


class EncodingError(Exception):
    """An encoding breaks the one-time-atom convention."""


def _is_time_atom(lit: ast.AST) -> bool:
    return (
        lit.ast_type == ast.ASTType.Literal
        and lit.sign == ast.Sign.NoSign
        and lit.atom.ast_type == ast.ASTType.SymbolicAtom
        and lit.atom.symbol.ast_type == ast.ASTType.Function
        and lit.atom.symbol.name == TIME
        and len(lit.atom.symbol.arguments) == 1
    )


class _Replace(ast.Transformer):
    """Replace the constant ``horizon`` by a given term."""

    def __init__(self, term: ast.AST) -> None:
        self.term = term

    def visit_SymbolicTerm(self, node: ast.AST) -> ast.AST:  # noqa: N802
        if _is_horizon(node):
            return self.term
        return node


def _is_horizon(node: ast.AST) -> bool:
    sym = node.symbol
    return sym.type == SymbolType.Function and sym.name == HORIZON and not sym.arguments


class _Finder(ast.Transformer):
    def __init__(self) -> None:
        self.found = False

    def visit_SymbolicTerm(self, node: ast.AST) -> ast.AST:  # noqa: N802
        self.found = self.found or _is_horizon(node)
        return node


def _mentions_horizon(stm: ast.AST) -> bool:
    finder = _Finder()
    finder(stm)
    return finder.found


def split_parts(files: Sequence[str]) -> tuple[list[str], list[str], list[str]]:
    """Return the statements of base (with those of the first slice, as for incmode),
    step(t) and check(t), as ASP text."""
    base, step, check, _, start, _ = _split(files)
    return base + start, step, check


def _split(
    files: Sequence[str], eliminate: bool = True, absent: frozenset[str] = frozenset(),
) -> tuple[list[str], list[str], list[str], list[str], list[str], list[str]]:
    """base, step(t), check(t), the files' own parts (with their #program lines),
    start and upto(hi); without the rules that can never fire (dead_rules) when
    ``eliminate`` (the ground program is the same; tests/test_incremental.py compares
    the answer sets)."""
    parts = [_file_parts(path, _content(path)) for path in files]
    step_heads = set().union(*(part.step_heads for part in parts))
    for part in parts:  # a rule of one file may read what a slice of another defines
        _check_keys(part.base_reads, step_heads)
    dead = dead_rules([part.rules for part in parts], absent) if eliminate else set()

    def joined(field: str) -> list[str]:
        return [text for k, part in enumerate(parts) for i, text in getattr(part, field)
                if (k, i) not in dead]

    return (joined("base"), joined("step"), joined("check"), joined("own"), joined("start"),
            joined("upto"))


def _content(path: str) -> bytes | None:
    """The file's bytes; None when it cannot be read (clingo's parser then reports it,
    as for any program it cannot open)."""
    try:
        return Path(path).read_bytes()
    except OSError:
        return None


class _FileParts(NamedTuple):
    """One file's statements by part, the signatures its rules without time/1 read
    (where they are: file, line) and those its time-indexed rules define.  (Named
    tuples, not dataclasses: this module is imported on the way to a run's first
    plan, and making a dataclass costs far more than a named tuple.)"""

    base: tuple[tuple[int, str], ...]  # (statement number, text)
    step: tuple[tuple[int, str], ...]
    check: tuple[tuple[int, str], ...]
    own: tuple[tuple[int, str], ...]
    start: tuple[tuple[int, str], ...]  # the time-indexed statements at K = start
    upto: tuple[tuple[int, str], ...]  # ... at K = start..hi
    base_reads: tuple[tuple[str, int, frozenset[tuple[str, int]]], ...]
    step_heads: frozenset[tuple[str, int]]
    rules: RuleFacts  # what dead_rules needs to know of the file's statements


Signature = tuple[str, int]


class RuleFacts(NamedTuple):
    """Of the statements of one file (by number): the predicates each defines and
    reads (plain positive body literals), the ground atoms it needs false (``not a``),
    the ground facts, and the predicates declared ``#defined``."""

    heads: dict[int, frozenset[Signature]]
    reads: dict[int, frozenset[Signature]]
    needs_false: dict[int, frozenset[str]]
    facts: frozenset[str]
    declared: frozenset[Signature]


def dead_rules(files: Sequence[RuleFacts], absent: frozenset[str] = frozenset()
               ) -> set[tuple[int, int]]:
    """The statements (file number, statement number) of the combined files that can
    never fire: one that needs a fact of the files false, or that reads a predicate
    whose every defining statement is such a one (to a fixpoint).  A predicate that no
    statement defines, or that a file declares ``#defined``, may come from outside
    and is never empty, unless its name is in ``absent``: the caller knows that
    nothing from outside names it (hapx.planning.oneshot: the facts of the program do not)."""
    facts = frozenset().union(*(f.facts for f in files))
    declared = frozenset(sig for f in files for sig in f.declared if sig[0] not in absent)
    defining: dict[Signature, set[tuple[int, int]]] = {}
    for k, f in enumerate(files):
        for i, heads in f.heads.items():
            for sig in heads:
                defining.setdefault(sig, set()).add((k, i))
    # read by some statement, defined by none: from outside, or from nowhere
    reads = {sig for f in files for r in f.reads.values() for sig in r}
    outside = {sig for sig in reads if sig not in defining and sig[0] in absent}
    dead: set[tuple[int, int]] = set()
    empty: set[Signature] = set(outside)
    while True:
        for k, f in enumerate(files):
            for i, read in f.reads.items():  # every statement has reads and needs_false
                if (k, i) not in dead and (f.needs_false[i] & facts or read & empty):
                    dead.add((k, i))
        now = outside | {sig for sig, where in defining.items()
                         if sig not in declared and where <= dead}
        if now == empty:
            return dead
        empty = now


def input_names(files: Sequence[str]) -> frozenset[str]:
    """The names of the predicates that may come from outside the combined files: those
    a file declares ``#defined``, and those a statement reads that none defines.  Only
    these can be ``absent`` in dead_rules (hapx.planning.oneshot keeps them on disk with the
    multi-shot form, so that a new process does not parse the encodings for them)."""
    parts = [_file_parts(path, _content(path)) for path in files]
    defined = {sig for part in parts for heads in part.rules.heads.values() for sig in heads}
    read = {sig for part in parts for r in part.rules.reads.values() for sig in r}
    declared = {sig for part in parts for sig in part.rules.declared}
    return frozenset(name for name, _ in declared | (read - defined))


def _rule_facts(stm: ast.AST, i: int, heads: dict, reads: dict, needs_false: dict,
                facts: set[str]) -> None:
    """Record what dead_rules needs of statement ``i``."""
    kind = stm.ast_type
    head = getattr(stm, "head", None)
    defined: set[Signature] = set()
    if kind == ast.ASTType.Rule and head is not None:
        _head_signatures(head, defined)
    elif kind == ast.ASTType.External:
        _signatures(stm.atom, defined)
    heads[i] = frozenset(defined)
    pos: set[Signature] = set()
    neg: set[str] = set()
    for lit in getattr(stm, "body", ()):
        if lit.ast_type != ast.ASTType.Literal or lit.atom.ast_type != ast.ASTType.SymbolicAtom:
            continue  # conditional literals, aggregates, comparisons: no requirement here
        if lit.sign == ast.Sign.NoSign and not _is_time_atom(lit):
            _signatures(lit, pos)
        elif lit.sign == ast.Sign.Negation and _ground(lit.atom):
            neg.add(str(lit.atom))
    reads[i], needs_false[i] = frozenset(pos), frozenset(neg)
    if (kind == ast.ASTType.Rule and head is not None and not stm.body
            and head.ast_type == ast.ASTType.Literal
            and head.sign == ast.Sign.NoSign and head.atom.ast_type == ast.ASTType.SymbolicAtom
            and _ground(head.atom)):
        facts.add(str(head.atom))


def _ground(node: ast.AST) -> bool:
    """No variables, pools or intervals in ``node``."""

    class Find(ast.Transformer):
        found = False

        def visit_Variable(self, v: ast.AST) -> ast.AST:  # noqa: N802
            self.found = True
            return v

        def visit_Pool(self, v: ast.AST) -> ast.AST:  # noqa: N802
            self.found = True
            return v

        def visit_Interval(self, v: ast.AST) -> ast.AST:  # noqa: N802
            self.found = True
            return v

    finder = Find()
    finder(node)
    return not finder.found


@functools.lru_cache(maxsize=64)
def _file_parts(path: str, content: bytes | None) -> _FileParts:
    """The parts of one file (``content``: its bytes, so that an edited file is read
    again): each file is parsed once per process, however many programs combine it
    (hapx_base.lp is in every one)."""
    base: list[tuple[int, str]] = []
    own: list[tuple[int, str]] = []
    in_own = False
    step: list[tuple[int, str]] = []
    start: list[tuple[int, str]] = []
    upto: list[tuple[int, str]] = []
    check: list[tuple[int, str]] = []
    base_reads: list[tuple[str, int, frozenset[tuple[str, int]]]] = []
    step_heads: set[tuple[str, int]] = set()
    loc: ast.Location | None = None  # of the statement being read
    number = -1  # of the statement
    heads: dict[int, frozenset[Signature]] = {}
    reads: dict[int, frozenset[Signature]] = {}
    needs_false: dict[int, frozenset[str]] = {}
    facts: set[str] = set()
    declared: set[Signature] = set()

    def param(name: str) -> ast.AST:
        assert loc is not None  # a parameter stands in a statement
        return ast.Function(loc, name, [], False)

    def on_statement(stm: ast.AST) -> None:
        nonlocal loc, in_own, number
        loc = stm.location
        if Path(loc.begin.filename).name == CHECKS:
            return  # the input checks: see CHECKS
        kind = stm.ast_type
        number += 1
        if kind == ast.ASTType.Defined:
            declared.add((stm.name, stm.arity))
        elif not in_own and kind in BODY_STATEMENTS:
            _rule_facts(stm, number, heads, reads, needs_false, facts)
        if kind == ast.ASTType.Program:
            if stm.name in PARTS:
                raise EncodingError(
                    f"{loc.begin.filename}:{loc.begin.line}: #program {stm.name} is reserved"
                    " for the incremental form"
                )
            in_own = stm.name != "base"
            if in_own:
                own.append((number, str(stm)))
            return
        if in_own:
            own.append((number, str(stm)))
            return
        if kind == ast.ASTType.Definition and stm.name == HORIZON:
            return
        if kind == ast.ASTType.Comment:
            return
        if kind not in BODY_STATEMENTS:
            base.append((number, str(stm)))
            return
        head = getattr(stm, "head", None)
        if (
            head is not None
            and head.ast_type == ast.ASTType.Literal
            and head.atom.ast_type == ast.ASTType.SymbolicAtom
            and head.atom.symbol.ast_type == ast.ASTType.Function
            and head.atom.symbol.name == TIME
        ):
            return  # the one-shot time domain
        body = list(stm.body)
        times = [i for i, lit in enumerate(body) if _is_time_atom(lit)]
        if len(times) > 1:
            raise EncodingError(f"{loc.begin.filename}:{loc.begin.line}: more than one time/1 atom")
        if _mentions_horizon(stm):
            if times:
                raise EncodingError(
                    f"{loc.begin.filename}:{loc.begin.line}: rule uses both time/1 and horizon"
                )
            new = _Replace(param("t"))(stm)
            query = ast.Literal(
                loc,
                ast.Sign.NoSign,
                ast.SymbolicAtom(ast.Function(loc, QUERY, [param("t")], False)),
            )
            check.append((number, str(new.update(body=list(new.body) + [query]))))
            return
        if not times:
            base.append((number, str(stm)))
            used: set[tuple[str, int]] = set()
            for lit in stm.body:
                _signatures(lit, used)
            base_reads.append((loc.begin.filename, loc.begin.line, frozenset(used)))
            return
        if head is not None:
            _head_signatures(head, step_heads)
        elif kind == ast.ASTType.External:
            _signatures(stm.atom, step_heads)
        key = body[times[0]].atom.symbol.arguments[0]

        def compare(left: ast.AST, op: ast.ComparisonOperator, right: ast.AST) -> ast.AST:
            return ast.Literal(
                loc, ast.Sign.NoSign, ast.Comparison(left, [ast.Guard(op, right)])
            )

        def keyed(value: ast.AST, *extra: ast.AST) -> str:
            cmp = compare(key, ast.ComparisonOperator.Equal, value)
            new_body = [cmp, *extra] + body[: times[0]] + body[times[0] + 1 :]
            return str(stm.update(body=new_body))

        start.append((number, keyed(param(START))))
        # a slice after the first one (clingo's incmode grounds step(1), step(2), ...
        # also when the program starts at a later step)
        later = compare(param("t"), ast.ComparisonOperator.GreaterThan, param(START))
        step.append((number, keyed(param("t"), later)))
        # the slices start..hi at once
        upto.append((number, keyed(ast.Interval(loc, param(START), param("hi")))))

    ast.parse_files([path], on_statement)  # a file's own part ends with the file
    rules = RuleFacts(heads, reads, needs_false, frozenset(facts), frozenset(declared))
    return _FileParts(tuple(base), tuple(step), tuple(check), tuple(own), tuple(start),
                      tuple(upto),
                      tuple(base_reads), frozenset(step_heads), rules)


def _head_signatures(head: ast.AST, out: set[tuple[str, int]]) -> None:
    """The predicates a rule head defines: not those of a choice's conditions."""
    kind = head.ast_type
    if kind == ast.ASTType.Aggregate:  # { a(X) : cond(X) }
        for elem in head.elements:
            _signatures(elem.literal, out)
    elif kind == ast.ASTType.Disjunction:
        for elem in head.elements:
            _signatures(elem.literal, out)
    elif kind == ast.ASTType.Literal:
        _signatures(head, out)
    # theory atoms (&diff{...}) and #false define no predicate


def _signatures(node: ast.AST, out: set[tuple[str, int]]) -> None:
    """Collect the predicate signatures of the atoms in ``node``."""

    class Collect(ast.Transformer):
        def visit_SymbolicAtom(self, atom: ast.AST) -> ast.AST:  # noqa: N802
            sym = atom.symbol
            if sym.ast_type == ast.ASTType.Function:
                out.add((sym.name, len(sym.arguments)))
            elif sym.ast_type == ast.ASTType.SymbolicTerm:
                out.add((str(sym), 0))
            return atom

    Collect()(node)


def _check_keys(
    base_reads: Sequence[tuple[str, int, frozenset[tuple[str, int]]]],
    step_heads: set[tuple[str, int]],
) -> None:
    """A rule without time/1 must not read an atom that a time slice defines."""
    for filename, line, used in base_reads:
        bad = sorted(used & step_heads)
        if bad:
            names = ", ".join(f"{n}/{a}" for n, a in bad)
            raise EncodingError(
                f"{filename}:{line}: rule reads the time-indexed {names}"
                " but has no time/1 atom"
            )


def incremental_program(files: Sequence[str], incmode: bool = False,
                        eliminate: bool = True,
                        absent: frozenset[str] = frozenset()) -> str:
    """The multi-shot program: parts base, upto(hi) (the slices from the first one to
    hi at once; upto(start) is the first slice alone), step(t) (a slice after the
    first) and check(t); with ``incmode`` (for clingo's incmode, which grounds base
    and step(t)): base with the first slice, step(t) and check(t).  ``eliminate``:
    leave out the dead rules (dead_rules)."""
    base, step, check, own, start, upto = _split(files, eliminate, absent)
    out = []
    if incmode:
        out.append("#include <incmode>.")
    out.append("#program base.")
    out.append("#defined inputError/0.")  # CHECKS: no input checks here
    out += base
    if incmode:
        out += start
    else:  # upto(start) is the first slice alone
        out.append("#program upto(hi).")
        out += upto
    out.append("#program step(t).")
    out += step
    out.append("#program check(t).")
    out.append(f"#external {QUERY}(t).")
    out += check
    out += own
    return "\n".join(out) + "\n"


#: The multi-shot programs committed under encodings/incremental/ for a reviewer to
#: read (``make docs`` writes them, tests/test_multishot.py checks they are current):
#: name -> the encodings, as hapx loads them for that purpose.
COMMITTED = {
    "hapx_base": MODES["plan"],
    "paths": MODES["path"],
    "update": MODES["update"],
}


def committed_text(name: str) -> str:
    """The committed multi-shot form ``name`` (COMMITTED), for clingo's incmode."""
    files = COMMITTED[name]
    head = (f"% The multi-shot form of {', '.join(f + '.lp' for f in files)}, as\n"
            "% hapx.solver.incremental derives it (``make docs`` writes this file; do not edit).\n"
            "% Run it with: clingo THIS_FILE FACTS -c imax=N\n")
    return head + incremental_program(encoding_files(files), incmode=True, eliminate=False)


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m hapx.solver.incremental --write DIR``: the committed multi-shot forms."""
    parser = argparse.ArgumentParser(prog="python -m hapx.solver.incremental")
    parser.add_argument("--write", metavar="DIR", required=True)
    args = parser.parse_args(argv)
    out = Path(args.write)
    out.mkdir(parents=True, exist_ok=True)
    for name in COMMITTED:
        (out / f"{name}.lp").write_text(committed_text(name))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
