"""The packages of hapx depend on each other one way (docs/ARCHITECTURE.md).

The interfaces (the top-level modules: cli, api, report, ...) may use everything;
control uses planning and worlds; planning and worlds use only the model and solver
layer.  An import against that order (a function-local one too) fails here, with the
module and the import that breaks it.
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1] / "hapx"

#: package -> the packages its modules may import from (besides their own)
ALLOWED = {
    "solver": {"model"},
    "model": {"solver"},
    "planning": {"model", "solver"},
    "worlds": {"model", "solver"},
    "control": {"planning", "worlds", "model", "solver"},
}
PACKAGES = set(ALLOWED)


def _package(module: str) -> str:
    """``hapx.planning.paths`` -> ``planning``; a top-level module or a package of the
    interfaces (hapx.up) -> ``interfaces``."""
    parts = module.split(".")
    if len(parts) >= 2 and parts[1] in PACKAGES:
        return parts[1]
    return "interfaces"


def _imports(path: Path) -> list[tuple[int, str]]:
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "hapx":
            if node.module == "hapx":
                found += [(node.lineno, f"hapx.{a.name}") for a in node.names]
            else:
                found.append((node.lineno, node.module))
        elif isinstance(node, ast.Import):
            found += [(node.lineno, a.name) for a in node.names if a.name.split(".")[0] == "hapx"]
    return found


def test_packages_depend_one_way() -> None:
    wrong, checked = [], 0
    for path in sorted(ROOT.rglob("*.py")):
        module = ".".join(path.relative_to(ROOT.parent).with_suffix("").parts)
        own = _package(module)
        for line, target in _imports(path):
            checked += 1
            other = _package(target)
            if own != "interfaces" and other != own and other not in ALLOWED[own]:
                wrong.append(f"{path.relative_to(ROOT.parent)}:{line}: {own} imports {target}")
    assert checked >= 100, checked  # the walk saw the package's imports
    assert not wrong, "imports against the layers:\n" + "\n".join(wrong)


def test_the_ros_bridge_imports_nothing_of_hapx() -> None:
    """It runs under Debian's Python, which has rospy and not hapx (docs/ROS.md)."""
    assert _imports(ROOT / "ros_bridge.py") == []
