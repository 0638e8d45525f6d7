# hapx: `make demo` and `make check` set everything up on a fresh clone.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python

.PHONY: venv demo check test lint bench clean

venv: $(VENV)/.installed

$(VENV)/.installed: requirements.txt
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.txt
	touch $@

demo: venv
	$(PY) tools/run.py plan domains/door/domain.pddl domains/door/problem.pddl --max-horizon 4

lint: venv
	$(PY) -m ruff check .

test: venv
	$(PY) -m pytest -q

check: lint test

clean:
	rm -rf $(VENV) .hypothesis .pytest_cache
