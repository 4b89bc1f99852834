"""Route many observations through any tree at once (discrete or threshold nodes).

Columns are numpy arrays: strings for discrete attributes, floats for numeric ones with NaN
for "o" (not visible). Used to compare the fixed, ID3 and C4.5 trees on the same inputs.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from agents.tree.model import MISSING, Node, Tree


def route(tree: Tree, columns: Mapping[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """(N, classes) leaf ratios (zeros when off the tree) and (N,) depth (-1 when off)."""
    n = len(next(iter(columns.values())))
    ratios = np.zeros((n, len(tree.classes)))
    depth = np.full(n, -1, dtype=np.int64)
    class_id = {c: k for k, c in enumerate(tree.classes)}
    stack: list[tuple[Node, np.ndarray, int]] = [(tree.root, np.arange(n), 0)]
    while stack:
        node, idx, d = stack.pop()
        if idx.size == 0:
            continue
        if node.is_leaf:
            for c, r in node.ratios().items():
                ratios[idx, class_id[c]] = r
            depth[idx] = d
            continue
        assert node.attribute is not None
        col = columns[node.attribute][idx]
        if node.threshold is None:
            for value, child in node.children.items():
                stack.append((child, idx[col == value], d + 1))
            continue
        missing = np.isnan(col)
        parts = {
            "<=": ~missing & (col <= node.threshold),
            ">": ~missing & (col > node.threshold),
            MISSING: missing,
        }
        for key, mask in parts.items():
            if key in node.children:
                stack.append((node.children[key], idx[mask], d + 1))
    return ratios, depth
