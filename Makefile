# hapx: `make demo` and `make check` set everything up on a fresh clone.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python

.PHONY: venv demo report docs check test lint typecheck bench clean

venv: $(VENV)/.installed

# the pinned dependencies, then this checkout as an editable package (the `hapx`
# command; tools/run.py imports hapx from it)
$(VENV)/.installed: requirements.txt pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.txt
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	touch $@

# The seed's case study: Paul, the wheelchair, a broken door and Mary.
demo: venv
	$(PY) tools/run.py online domains/baall_seed/domain.pddl domains/baall_seed/problem.pddl \
	    --world domains/baall_seed/world.lp --concurrency 1

# The case study's run report (hapx/report.py) and its screenshot, shown in README.md.
report: venv
	$(PY) tools/run.py online domains/baall/domain.pddl domains/baall/problem.pddl \
	    --world domains/baall/world.lp --concurrency 1 --report docs/baall-report.html >/dev/null
	$(PY) -m hapx.report --screenshot docs/baall-report.html docs/baall-report.png

# docs/PREDICATES.md from the encodings' comments, and the multi-shot form of the
# encodings as the runner derives it (encodings/incremental/; tests/test_encdoc.py and
# tests/test_multishot.py check that both are current); the architecture picture; the
# JSON Schema of the events and plan objects from their types (tests/test_events.py
# checks it is current).
docs: venv
	dot -Tsvg docs/architecture.dot -o docs/architecture.svg
	$(PY) -m hapx.solver.encdoc > docs/PREDICATES.md
	$(PY) -m hapx.solver.incremental --write encodings/incremental
	$(PY) -m hapx.model.events > docs/events.schema.json

lint: venv
	$(PY) -m ruff check .

# mypy over hapx/ and translator/ (pyproject.toml's [tool.mypy]: default strictness, and
# the bodies of functions without annotations checked too)
typecheck: venv
	$(PY) -m mypy

# the tests on every core (pytest-xdist), a file's tests on one worker: its
# module-scoped fixtures (test_package's fresh venv, the case study's runs) are then
# built once, not once on each worker; no test depends on another's order or outcome.
# `$(PY) -m pytest` alone runs them one by one
test: venv
	$(PY) -m pytest -q -n auto --dist loadfile

check: lint typecheck test

# Byte-compiled first: the bench times child processes from their start, and an
# editable install is not compiled (nor is any module when PYTHONDONTWRITEBYTECODE is
# set, as on the bench machine): every child would compile hapx anew.
# bench/up_bench.py then prints the Unified Planning table (hapx plan against the
# engine, the plans judged by tests/reference.py).
bench: venv
	$(PY) -m compileall -q hapx translator bench tests
	$(PY) bench/run.py
	$(PY) bench/up_bench.py

clean:
	rm -rf $(VENV) .hypothesis .pytest_cache .mypy_cache
