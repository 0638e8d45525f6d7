"""Reading the atoms of a model: names and top-level arguments, once per symbol."""

from __future__ import annotations

from collections.abc import Iterable, Iterator

import clingo


def split_atom(text: str, arity: int = 0) -> tuple[str, list[str]]:
    """``"knows(open(d1),3,4,0)"`` -> ``("knows", ["open(d1)", "3", "4", "0"])``: the
    name and the top-level arguments of a printed atom.  The one reader of atoms in
    hapx: one C call per atom (``str``) instead of one per argument, since reading
    models is the inner loop of every controller and planner.  ``arity``: the number
    of arguments the atom has, when the caller knows it (a shown predicate of its own
    program) and all but the first are usually plain (steps, branches): they are then
    split off from the right in one call, and only an atom where that does not hold
    (a string, a compound argument after the first) is read character by character."""
    i = text.find("(")
    if i < 0:
        return text, []
    if arity > 1 and '"' not in text:
        args = text[i + 1:-1].rsplit(",", arity - 1)
        if len(args) == arity and not any("(" in a or ")" in a for a in args[1:]):
            return text[:i], args
    # commas and parentheses inside a string are not separators; \" does not end one
    args, depth, last, quoted, escaped = [], 0, i + 1, False, False
    for j in range(i + 1, len(text) - 1):
        c = text[j]
        if quoted:
            if escaped:
                escaped = False
            elif c == "\\":
                escaped = True
            elif c == '"':
                quoted = False
        elif c == '"':
            quoted = True
        elif c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
        elif c == "," and depth == 0:
            args.append(text[last:j])
            last = j + 1
    args.append(text[last:-1])
    return text[:i], args


#: Each atom read from a model, as split_atom reads it (name, arguments), by symbol:
#: clingo keeps a symbol for the whole process, and the models of one program repeat
#: the same atoms at every decision (a rolling program's steps are shifted), so an atom
#: is printed and split once, not once per model: a look-up by symbol costs two C calls
#: (hash, equality) against the four and the splitting of a print (a run reads the
#: same atoms many times over).  Cleared when it holds READ_CACHE
#: atoms, so that a run of ever new atoms (programs ground anew) does not keep them all.
_READ: dict[clingo.Symbol | str, tuple[str, list[str]]] = {}
READ_CACHE = 200_000


def shown_atoms(
    atoms: Iterable[clingo.Symbol | str], arities: dict[str, int]
) -> Iterator[tuple[str, list[str]]]:
    """``(name, arguments)`` of each atom whose name is in ``arities`` with that
    number of arguments, read with split_atom once per atom (_READ; the shown
    predicates of one of hapx's own programs, whose arity is known); the others are
    skipped.  The argument lists are shared between readers: do not change them."""
    for atom in atoms:
        read = _READ.get(atom)
        if read is None:
            text = str(atom)
            cut = text.find("(")
            read = split_atom(text, arities.get(text if cut < 0 else text[:cut], 0))
            if len(_READ) >= READ_CACHE:
                _READ.clear()
            _READ[atom] = read
        arity = arities.get(read[0])
        if arity is not None and len(read[1]) == arity:
            yield read
