"""`legged tree ...`: the paper's trees from the command line (filled by the tree issue)."""

from __future__ import annotations

from typing import Any


def add_tree_parser(sub: Any, error: type[Exception]) -> None:
    return None
