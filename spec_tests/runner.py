"""Read the TOML spec cases and check them against clingo's answer sets.

A case names a logic program (encoding files, an optional PDDL domain and
problem run through the translator, inline facts, a narrative) and lists
expectations about its answer sets; ``README.md`` in this directory gives the
format.  The work is split by stage:

* ``spec_tests.casefile``: the TOML files, read into ``Case`` and ``Expect``;
* ``spec_tests.solving``: the case's program, ground and solved with every answer
  set enumerated;
* ``spec_tests.checking``: each expectation decided by a clintest test, and the
  report of a failure.

The public functions, importable from here:

* ``load_cases(path)``: the cases of one TOML file, or ``CaseError``;
* ``parse_file(path)``: the same, one entry per case, a broken case as its
  ``CaseError`` (so one bad case does not hide the good ones);
* ``check_case(case)``: solve and check; ``AssertionError`` with a readable
  report when an expectation fails.
"""

from __future__ import annotations

from spec_tests.casefile import Case, CaseError, load_cases, parse_file
from spec_tests.checking import check_case

__all__ = ["Case", "CaseError", "check_case", "load_cases", "parse_file"]
