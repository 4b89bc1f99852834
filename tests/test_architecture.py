"""Dependencies flow one way (DESIGN.md section 2); checked from the imports."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
ALLOWED = {
    "physics": {"physics"},
    "referee": {"referee", "physics"},
    "agents": {"agents", "physics"},
    "replays": {"replays"},
    "league": {"league", "physics", "agents", "referee", "replays"},
}
FORBIDDEN_IN_CORE = {"socket", "pygame", "cv2", "time", "random", "datetime", "threading"}


def imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module.split(".")[0])
    return names


@pytest.mark.parametrize("package", sorted(ALLOWED))
def test_packages_import_only_what_the_design_allows(package):
    ours = set(ALLOWED)
    for path in (ROOT / package).rglob("*.py"):
        bad = (imports(path) & ours) - ALLOWED[package]
        assert not bad, f"{path.relative_to(ROOT)} imports {bad}"


@pytest.mark.parametrize("package", ["physics", "referee"])
def test_core_has_no_sockets_windows_clocks_or_global_randomness(package):
    for path in (ROOT / package).rglob("*.py"):
        bad = imports(path) & FORBIDDEN_IN_CORE
        assert not bad, f"{path.relative_to(ROOT)} imports {bad}"


def test_replays_never_import_pymunk():
    for path in (ROOT / "replays").rglob("*.py"):
        assert "pymunk" not in imports(path), path


def test_commands_that_never_simulate_do_not_import_numba():
    """numba costs about 0.3 s to import; the CLI, the replay reader and the tree tools
    import it only once a World or a Camera is built."""
    import subprocess
    import sys

    code = (
        "import sys, league.cli, replays, agents.tree; league.cli.build_parser(); "
        "print('numba' in sys.modules)"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "False"
