"""Literals as printed: a fluent ``F`` or its negation ``neg(F)`` (SPEC §2)."""

from __future__ import annotations


def complement(literal: str) -> str:
    """``neg(F)`` for ``F`` and ``F`` for ``neg(F)``."""
    if literal.startswith("neg(") and literal.endswith(")"):
        return literal[4:-1]
    return f"neg({literal})"


def fluent_of(literal: str) -> str:
    """``F`` for ``F`` and for ``neg(F)``."""
    if literal.startswith("neg(") and literal.endswith(")"):
        return literal[4:-1]
    return literal
