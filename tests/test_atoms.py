"""hapx.solver.atoms.split_atom, the one reader of printed atoms, against clingo's own
reading of the same symbol (random terms: nested functions, tuples, negative numbers,
strings with commas, parentheses and escaped quotes)."""

import clingo
from hypothesis import given, settings
from hypothesis import strategies as st

from hapx.solver.atoms import split_atom

names = st.sampled_from(["a", "knows", "neg", "f_1", "open"])
strings = st.text(alphabet='ab,()" \\x', max_size=6).map(clingo.String)
leaves = st.one_of(
    st.integers(-50, 50).map(clingo.Number),
    names.map(lambda n: clingo.Function(n)),
    strings,
)
terms = st.recursive(
    leaves,
    lambda inner: st.one_of(
        st.tuples(names, st.lists(inner, min_size=1, max_size=3)).map(
            lambda p: clingo.Function(p[0], p[1])),
        st.lists(inner, min_size=2, max_size=3).map(lambda a: clingo.Tuple_(a)),
    ),
    max_leaves=8,
)


@settings(max_examples=300, deadline=None, database=None, derandomize=True)
@given(names, st.lists(terms, max_size=4))
def test_split_atom_reads_what_clingo_prints(name: str, args: list) -> None:
    atom = clingo.Function(name, args)
    got_name, got_args = split_atom(str(atom))
    assert got_name == name
    assert got_args == [str(a) for a in args]


@settings(max_examples=300, deadline=None, database=None, derandomize=True)
@given(names, terms, st.lists(st.one_of(terms, st.integers(0, 20).map(clingo.Number)),
                              min_size=1, max_size=3))
def test_split_atom_with_its_arity_reads_the_same(name: str, first, rest: list) -> None:
    # the shortcut for atoms whose arguments after the first are plain (knows(L,T,T1,B)),
    # also when they are not: then it reads the atom as without the arity
    args = [first, *rest]
    atom = clingo.Function(name, args)
    assert split_atom(str(atom), len(args)) == (name, [str(a) for a in args])
