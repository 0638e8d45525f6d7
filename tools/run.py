#!/usr/bin/env python3
"""hapx command line (SPEC §3): the same as the ``hapx`` console script (hapx/cli.py).

Needs hapx importable: ``make venv`` installs the checkout into .venv (editable), or
run it as ``PYTHONPATH=. python tools/run.py ...`` in a checkout.
"""

import sys

from hapx.cli import main

if __name__ == "__main__":
    sys.exit(main())
