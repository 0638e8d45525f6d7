"""pytest: make the repository root importable (translator, hapx, tests)."""
