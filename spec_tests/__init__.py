"""Declarative answer-set tests for the hapx encodings.

The cases are TOML files in ``spec_tests/cases/``; ``spec_tests/README.md``
describes the format and ``spec_tests/runner.py`` reads and checks them
(through ``casefile``, ``solving`` and ``checking``).
"""
