#!/usr/bin/env python3
"""hapx command line (SPEC §3): the same as the ``hapx`` console script (hapx/cli.py).

Needs hapx importable: ``make venv`` installs the checkout into .venv (editable), or
run it as ``PYTHONPATH=. python tools/run.py ...`` in a checkout.
"""

from hapx.cli import script

if __name__ == "__main__":
    script()  # main(), then hapx.cli.exit_now: flushed output, no teardown
