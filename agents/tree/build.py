"""Tree builders on the same data: the paper's fixed order, per-subtree ID3, C4.5-style.

- fixed: one global attribute order by gain (paper section 3.2); depth d always tests the
  d-th attribute; a node stops when pure or when the attributes run out. A value never seen
  under a node has no branch.
- id3: Quinlan's ID3, the best attribute by gain chosen again in every subtree.
- c45: numeric attributes split by a threshold (gain ratio), "o" (not visible) as its own
  branch, other attributes multi-way; the quantisation is learned instead of hand-made.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Mapping, Sequence

from agents.tree.gain import entropy, gains, order_by_gain
from agents.tree.model import MISSING, Node, Tree

METHODS = ("fixed", "id3", "c45")
MAX_DEPTH = 64


def build_tree(
    columns: Mapping[str, Sequence[str]], labels: Sequence[str], method: str, target: str
) -> Tree:
    """Build a tree of `method` from attribute columns and class labels."""
    if method not in METHODS:
        raise ValueError(f"method {method!r}: expected one of {', '.join(METHODS)}")
    if not labels:
        raise ValueError("no training data")
    attributes = list(columns)
    order = order_by_gain(gains(columns, labels))
    rows = list(range(len(labels)))
    classes = sorted(set(labels))
    values = {a: sorted(set(columns[a])) for a in attributes}
    if method == "fixed":
        root = _grow_fixed(columns, labels, rows, order, 0)
    elif method == "id3":
        root = _grow_id3(columns, labels, rows, attributes)
    else:
        numeric = {a for a in attributes if _is_numeric(columns[a])}
        root = _grow_c45(columns, labels, rows, attributes, numeric, 0)
    return Tree(method, target, attributes, order, classes, root, values)


def _counts(labels: Sequence[str], rows: list[int]) -> dict[str, int]:
    return dict(sorted(Counter(labels[i] for i in rows).items()))


def _partition(column: Sequence[str], rows: list[int]) -> dict[str, list[int]]:
    parts: dict[str, list[int]] = {}
    for i in rows:
        parts.setdefault(column[i], []).append(i)
    return dict(sorted(parts.items()))


def _grow_fixed(
    columns: Mapping[str, Sequence[str]],
    labels: Sequence[str],
    rows: list[int],
    order: list[str],
    d: int,
) -> Node:
    counts = _counts(labels, rows)
    if len(counts) == 1 or d == len(order):
        return Node(counts)
    attribute = order[d]
    children = {
        v: _grow_fixed(columns, labels, part, order, d + 1)
        for v, part in _partition(columns[attribute], rows).items()
    }
    return Node(counts, attribute, None, children)


def _grow_id3(
    columns: Mapping[str, Sequence[str]],
    labels: Sequence[str],
    rows: list[int],
    remaining: list[str],
) -> Node:
    counts = _counts(labels, rows)
    if len(counts) == 1:
        return Node(counts)
    candidates = [a for a in remaining if len({columns[a][i] for i in rows}) > 1]
    if not candidates:
        return Node(counts)
    sub_labels = [labels[i] for i in rows]
    sub = {a: [columns[a][i] for i in rows] for a in candidates}
    attribute = order_by_gain(gains(sub, sub_labels))[0]
    rest = [a for a in remaining if a != attribute]
    children = {
        v: _grow_id3(columns, labels, part, rest)
        for v, part in _partition(columns[attribute], rows).items()
    }
    return Node(counts, attribute, None, children)


def _is_numeric(column: Sequence[str]) -> bool:
    seen = False
    for v in column:
        if v == MISSING or v == "":
            continue
        try:
            float(v)
        except ValueError:
            return False
        seen = True
    return seen


def _grow_c45(
    columns: Mapping[str, Sequence[str]],
    labels: Sequence[str],
    rows: list[int],
    attributes: list[str],
    numeric: set[str],
    depth: int,
) -> Node:
    counts = _counts(labels, rows)
    if len(counts) == 1 or len(rows) < 2 or depth >= MAX_DEPTH:
        return Node(counts)
    best: tuple[float, str, float | None, dict[str, list[int]]] | None = None
    for a in attributes:
        split: tuple[float, float | None, dict[str, list[int]]] | None = None
        if a in numeric:
            split = _best_numeric_split(columns[a], labels, rows)
        if a not in numeric:
            parts = _partition(columns[a], rows)
            split = (_gain_ratio(labels, rows, parts), None, parts) if len(parts) > 1 else None
        if split is not None and (best is None or split[0] > best[0] + 1e-12):
            best = (split[0], a, split[1], split[2])
    if best is None or best[0] <= 1e-12:
        return Node(counts)
    _, attribute, threshold, parts = best
    children = {
        key: _grow_c45(columns, labels, part, attributes, numeric, depth + 1)
        for key, part in parts.items()
    }
    return Node(counts, attribute, threshold, children)


def _gain_ratio(labels: Sequence[str], rows: list[int], parts: dict[str, list[int]]) -> float:
    n = len(rows)
    h = entropy(Counter(labels[i] for i in rows))
    after = sum(len(p) / n * entropy(Counter(labels[i] for i in p)) for p in parts.values())
    split_info = entropy([len(p) for p in parts.values()])
    return (h - after) / split_info if split_info > 0 else 0.0


def _best_numeric_split(
    column: Sequence[str], labels: Sequence[str], rows: list[int]
) -> tuple[float, float, dict[str, list[int]]] | None:
    """Best threshold by gain ratio; a cut between every pair of adjacent distinct values
    whose classes differ (Fayyad and Irani's boundary points)."""
    missing = [i for i in rows if column[i] in (MISSING, "")]
    present = sorted(
        (float(column[i]), labels[i], i) for i in rows if column[i] not in (MISSING, "")
    )
    if len(present) < 2:
        return None
    n = len(rows)
    h = entropy(Counter(labels[i] for i in rows))
    miss_counts = Counter(labels[i] for i in missing)
    left: Counter[str] = Counter()
    right = Counter(y for _, y, _ in present)
    best: tuple[float, float, int] | None = None
    for k in range(len(present) - 1):
        x, y, _ = present[k]
        left[y] += 1
        right[y] -= 1
        nxt = present[k + 1]
        if x == nxt[0] or y == nxt[1]:
            continue
        sizes = [k + 1, len(present) - k - 1] + ([len(missing)] if missing else [])
        after = (k + 1) / n * entropy(left) + (len(present) - k - 1) / n * entropy(right)
        after += len(missing) / n * entropy(miss_counts) if missing else 0.0
        split_info = entropy(sizes)
        ratio = (h - after) / split_info if split_info > 0 else 0.0
        if best is None or ratio > best[0] + 1e-12:
            best = (ratio, 0.5 * (x + nxt[0]), k)
    if best is None:
        return None
    ratio, threshold, k = best
    parts = {"<=": [i for _, _, i in present[: k + 1]], ">": [i for _, _, i in present[k + 1 :]]}
    if missing:
        parts[MISSING] = missing
    if not math.isfinite(threshold):
        return None
    return ratio, threshold, parts
