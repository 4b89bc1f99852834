"""Decision trees as the paper uses them: nodes test one attribute, leaves hold class counts.

One `Tree` type serves the three builders (fixed order, ID3, C4.5) so they compare on the
same interface. A discrete node has one child per value seen under it; a threshold node
(C4.5) has children "<=", ">" and, where data was not visible, "o". A leaf keeps the class
counts of its training data, so conflicting observations give class ratios.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

MISSING = "o"  # the paper's "not visible" value
TREE_FORMAT = "legged-league-tree"
TREE_VERSION = 1


class TreeFileError(ValueError):
    """A tree file is not a tree, is of another version, or is malformed."""


@dataclass
class Node:
    counts: dict[str, int]  # class -> training data reaching this node
    attribute: str | None = None  # None: a leaf
    threshold: float | None = None  # C4.5 threshold nodes only
    children: dict[str, Node] = field(default_factory=dict)

    @property
    def is_leaf(self) -> bool:
        return self.attribute is None

    def ratios(self) -> dict[str, float]:
        total = sum(self.counts.values())
        return {c: n / total for c, n in self.counts.items() if n} if total else {}

    def branch(self, value: str) -> str | None:
        """Which child a single observed value goes to (None: no branch for it)."""
        if self.threshold is None:
            return value if value in self.children else None
        if value == MISSING:
            return MISSING if MISSING in self.children else None
        try:
            x = float(value)
        except ValueError:
            return None
        return "<=" if x <= self.threshold else ">"


@dataclass
class Tree:
    method: str  # "fixed", "id3" or "c45"
    target: str
    attributes: list[str]  # every attribute the tree was built from, in column order
    order: list[str]  # attributes by decreasing gain on the whole data (the paper's order)
    classes: list[str]
    root: Node
    values: dict[str, list[str]] = field(default_factory=dict)  # seen values per attribute

    # -- use ---------------------------------------------------------------------------
    def classify(self, row: Mapping[str, str]) -> dict[str, float]:
        """Class ratios of the leaf an observation reaches; {} when it falls off the tree."""
        node = self.root
        while not node.is_leaf:
            assert node.attribute is not None
            key = node.branch(str(row[node.attribute]))
            if key is None:
                return {}
            node = node.children[key]
        return node.ratios()

    def propagate(self, dists: Mapping[str, Mapping[str, float]]) -> dict[str, float]:
        """Eq. 10: sum over leaves of the product of the path's probabilities times the
        leaf's class ratio, each attribute given as an independent distribution."""
        out = dict.fromkeys(self.classes, 0.0)
        self._propagate(self.root, 1.0, dists, out)
        return out

    def _propagate(
        self, node: Node, p: float, dists: Mapping[str, Mapping[str, float]], out: dict[str, float]
    ) -> None:
        if p == 0.0:
            return
        if node.is_leaf:
            for c, r in node.ratios().items():
                out[c] += p * r
            return
        assert node.attribute is not None
        mass: dict[str, float] = {}
        for value, q in dists[node.attribute].items():
            key = node.branch(value)
            if key is not None:
                mass[key] = mass.get(key, 0.0) + q
        for key, q in mass.items():
            self._propagate(node.children[key], p * q, dists, out)

    # -- statistics (Tables III, VII, VIII) -------------------------------------------
    def leaf_depths(self) -> list[int]:
        """Depth of every leaf: branch nodes from the root to it."""
        depths: list[int] = []
        stack = [(self.root, 0)]
        while stack:
            node, d = stack.pop()
            if node.is_leaf:
                depths.append(d)
            else:
                stack.extend((child, d + 1) for child in node.children.values())
        return depths

    def stats(self) -> dict[str, Any]:
        depths = self.leaf_depths()
        return {
            "leaves": len(depths),
            "min_depth": min(depths),
            "mean_depth": sum(depths) / len(depths),
            "max_depth": max(depths),
            "order": list(self.order),
        }

    # -- files ----------------------------------------------------------------------
    def to_json(self) -> dict[str, Any]:
        return {
            "format": TREE_FORMAT,
            "version": TREE_VERSION,
            "method": self.method,
            "target": self.target,
            "attributes": self.attributes,
            "order": self.order,
            "classes": self.classes,
            "values": self.values,
            "root": _node_json(self.root),
        }

    @classmethod
    def from_json(cls, data: Any, where: str = "tree") -> Tree:
        if not isinstance(data, dict) or data.get("format") != TREE_FORMAT:
            raise TreeFileError(f"{where}: not a legged-league tree file")
        if data.get("version") != TREE_VERSION:
            raise TreeFileError(
                f"{where}: tree file version {data.get('version')!r}; "
                f"this program reads version {TREE_VERSION}"
            )
        try:
            return cls(
                str(data["method"]),
                str(data["target"]),
                [str(a) for a in data["attributes"]],
                [str(a) for a in data["order"]],
                [str(c) for c in data["classes"]],
                _node_from(data["root"]),
                {str(k): [str(v) for v in vs] for k, vs in data.get("values", {}).items()},
            )
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            raise TreeFileError(f"{where}: malformed tree file ({exc!r})") from None


def _node_json(node: Node) -> dict[str, Any]:
    out: dict[str, Any] = {"counts": node.counts}
    if not node.is_leaf:
        out["attribute"] = node.attribute
        if node.threshold is not None:
            out["threshold"] = node.threshold
        out["children"] = {k: _node_json(c) for k, c in node.children.items()}
    return out


def _node_from(data: dict[str, Any]) -> Node:
    counts = {str(k): int(v) for k, v in data["counts"].items()}
    if "attribute" not in data:
        return Node(counts)
    threshold = data.get("threshold")
    if threshold is not None and not math.isfinite(float(threshold)):
        raise ValueError("threshold must be finite")
    children = {str(k): _node_from(v) for k, v in data["children"].items()}
    return Node(
        counts, str(data["attribute"]), None if threshold is None else float(threshold), children
    )


def compensate(raw: Mapping[str, float]) -> dict[str, float]:
    """The paper's missing-mass compensation: add (1 - sum p) / N to each of the N classes."""
    n = len(raw)
    if n == 0:
        return {}
    extra = (1.0 - sum(raw.values())) / n
    return {c: p + extra for c, p in raw.items()}
