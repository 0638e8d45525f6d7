"""hapx.planner.split_atom, the one reader of printed atoms, against clingo's own
reading of the same symbol (random terms: nested functions, tuples, negative numbers,
strings with commas, parentheses and escaped quotes)."""

import clingo
from hypothesis import given, settings
from hypothesis import strategies as st

from hapx.planner import split_atom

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
