"""Eq. 10, vectorised: propagate many inputs at once through a discrete tree.

Each input gives every attribute an independent distribution over the tree's known values
(`Tree.values[attr]` order). A frontier of (input, node, path probability) triples moves
down one level per iteration, keeping only branches with positive probability, so one-hot
inputs cost a plain lookup and general inputs the exact sum over reachable leaves. Results
are deterministic: the same inputs give the same floats.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from agents.tree.model import Node, Tree


class CompiledTree:
    """A discrete tree (fixed or ID3) as arrays for vectorised propagation."""

    def __init__(self, tree: Tree) -> None:
        self.tree = tree
        self.attributes = list(tree.attributes)
        self.classes = list(tree.classes)
        attr_id = {a: k for k, a in enumerate(self.attributes)}
        self.value_index = {
            a: {v: k for k, v in enumerate(tree.values[a])} for a in self.attributes
        }
        q = max((len(v) for v in tree.values.values()), default=1)
        nodes: list[Node] = [tree.root]
        node_attr: list[int] = []
        children: list[list[int]] = []
        k = 0
        while k < len(nodes):  # breadth first: ids follow levels
            node = nodes[k]
            row = [-1] * q
            if node.is_leaf:
                node_attr.append(-1)
            else:
                if node.threshold is not None or node.attribute is None:
                    raise ValueError("vectorised propagation needs a discrete tree (fixed or id3)")
                node_attr.append(attr_id[node.attribute])
                index = self.value_index[node.attribute]
                for value, child in node.children.items():
                    row[index[value]] = len(nodes)
                    nodes.append(child)
            children.append(row)
            k += 1
        self.node_attr = np.array(node_attr, dtype=np.int64)
        self.child = np.array(children, dtype=np.int64).reshape(len(nodes), q)
        class_id = {c: j for j, c in enumerate(self.classes)}
        self.ratio = np.zeros((len(nodes), len(self.classes)))
        for n_id, node in enumerate(nodes):
            if node.is_leaf:
                for c, r in node.ratios().items():
                    self.ratio[n_id, class_id[c]] = r

    def encode(self, dists: Sequence[Mapping[str, Mapping[str, float]]]) -> dict[str, np.ndarray]:
        """Per-attribute (n, q_a) arrays from a list of {attr: {value: p}} (unknown values drop)."""
        out = {}
        for a in self.attributes:
            index = self.value_index[a]
            arr = np.zeros((len(dists), len(index)))
            for i, d in enumerate(dists):
                for v, p in d.get(a, {}).items():
                    if v in index:
                        arr[i, index[v]] += p
            out[a] = arr
        return out

    def propagate(self, inputs: Mapping[str, np.ndarray]) -> np.ndarray:
        """(n, classes) raw class probabilities (before the missing-mass compensation)."""
        n = len(next(iter(inputs.values()))) if inputs else 0
        out = np.zeros((n, len(self.classes)))
        inp = np.arange(n)
        node = np.zeros(n, dtype=np.int64)
        prob = np.ones(n)
        arrays = [inputs.get(a) for a in self.attributes]
        while inp.size:
            attr = self.node_attr[node]
            leaf = attr < 0
            if leaf.any():
                weights = prob[leaf, None] * self.ratio[node[leaf]]
                for j in range(len(self.classes)):
                    out[:, j] += np.bincount(inp[leaf], weights=weights[:, j], minlength=n)
            parts = []
            for a in np.unique(attr[~leaf]):
                sel = np.flatnonzero(attr == a)
                arr = arrays[a]
                if arr is None:
                    raise KeyError(f"no distribution for attribute {self.attributes[a]!r}")
                p = arr[inp[sel]]
                ch = self.child[node[sel], : p.shape[1]]
                f, v = np.nonzero((p > 0) & (ch >= 0))
                parts.append((inp[sel][f], ch[f, v], prob[sel][f] * p[f, v]))
            if not parts:
                break
            inp = np.concatenate([x[0] for x in parts])
            node = np.concatenate([x[1] for x in parts])
            prob = np.concatenate([x[2] for x in parts])
        return out

    def lookup(self, codes: np.ndarray) -> np.ndarray:
        """(n, classes) leaf ratios for one-hot inputs given as value indices (n, attributes);
        -1 (or a value without a branch) falls off the tree and gives a row of zeros."""
        n = codes.shape[0]
        node = np.zeros(n, dtype=np.int64)
        alive = np.ones(n, dtype=bool)
        for _ in range(len(self.attributes) + 1):
            attr = self.node_attr[node]
            inner = alive & (attr >= 0)
            if not inner.any():
                break
            rows = np.flatnonzero(inner)
            value = codes[rows, attr[rows]]
            nxt = np.where(value >= 0, self.child[node[rows], np.maximum(value, 0)], -1)
            alive[rows[nxt < 0]] = False
            node[rows[nxt >= 0]] = nxt[nxt >= 0]
        out = self.ratio[node]
        out[~alive] = 0.0
        return out

    def depth_reached(self, codes: np.ndarray) -> np.ndarray:
        """Branch nodes passed on the way to the leaf (landmarks needed), -1 if off the tree."""
        n = codes.shape[0]
        node = np.zeros(n, dtype=np.int64)
        depth = np.zeros(n, dtype=np.int64)
        alive = np.ones(n, dtype=bool)
        for _ in range(len(self.attributes) + 1):
            attr = self.node_attr[node]
            rows = np.flatnonzero(alive & (attr >= 0))
            if rows.size == 0:
                break
            value = codes[rows, attr[rows]]
            nxt = np.where(value >= 0, self.child[node[rows], np.maximum(value, 0)], -1)
            alive[rows[nxt < 0]] = False
            ok = rows[nxt >= 0]
            node[ok] = nxt[nxt >= 0]
            depth[ok] += 1
        depth[~alive] = -1
        return depth
