"""``python -m translator DOMAIN PROBLEM [--closed-init | --open-init] [-o FILE]``."""

from __future__ import annotations

import argparse
import sys

from . import InputError, translate_files


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m translator",
        description="Translate a PDDL-like domain and problem into hapx facts (SPEC §2).")
    parser.add_argument("domain")
    parser.add_argument("problem")
    parser.add_argument("--closed-init", action="store_true", default=None,
                        help="unlisted fluents are false initially (default: for "
                             "contingent PDDL: a domain with :contingent, a problem with "
                             "oneof, or, unknown or :hidden)")
    parser.add_argument("--open-init", dest="closed_init", action="store_const", const=False,
                        help="unlisted fluents are unknown initially, also in contingent PDDL")
    parser.add_argument("-o", "--output", metavar="FILE", help="write the facts to FILE")
    args = parser.parse_args(argv)
    try:
        translation = translate_files(args.domain, args.problem, args.closed_init)
    except InputError as e:
        print(e, file=sys.stderr)
        return 2
    for warning in translation.warnings:
        print(warning, file=sys.stderr)
    program = translation.program
    if args.output is None:
        sys.stdout.write(program)
        return 0
    try:
        with open(args.output, "w", encoding="utf-8") as out:
            out.write(program)
    except OSError as e:
        print(f"{args.output}:1:1: error: cannot write file: {e.strerror or e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
