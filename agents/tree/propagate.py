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
        single = (self.ratio == 1.0).sum(axis=1) == 1
        self.pure_class = np.where(single, self.ratio.argmax(axis=1), -1)  # leaves of one class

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
        n_classes = len(self.classes)
        flat_out = np.zeros(n * n_classes)
        out = np.zeros((n, n_classes))
        inp = np.arange(n)
        node = np.zeros(n, dtype=np.int64)
        prob = np.ones(n)
        arrays = [inputs.get(a) for a in self.attributes]
        while inp.size:
            attr = self.node_attr[node]
            leaf = attr < 0
            if leaf.any():
                self._deposit(inp[leaf], node[leaf], prob[leaf], flat_out, out)
                inner = ~leaf
                inp, node, prob, attr = inp[inner], node[inner], prob[inner], attr[inner]
            if not inp.size:
                break
            present = np.flatnonzero(np.bincount(attr, minlength=len(self.attributes)))
            parts = [self._expand(inp, node, prob, attr, int(a), arrays) for a in present]
            inp = np.concatenate([x[0] for x in parts])
            node = np.concatenate([x[1] for x in parts])
            prob = np.concatenate([x[2] for x in parts])
        return out + flat_out.reshape(n, n_classes)

    def _expand(
        self,
        inp: np.ndarray,
        node: np.ndarray,
        prob: np.ndarray,
        attr: np.ndarray,
        a: int,
        arrays: list[np.ndarray | None],
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Children of the frontier entries at nodes testing attribute `a`."""
        arr = arrays[a]
        if arr is None:
            raise KeyError(f"no distribution for attribute {self.attributes[a]!r}")
        if len(arrays) > 1 and not (attr == a).all():
            sel = np.flatnonzero(attr == a)
            inp, node, prob = inp[sel], node[sel], prob[sel]
        p = arr[inp]
        nz = np.flatnonzero(p)  # 1-D search is several times faster than 2-D nonzero
        q = p.shape[1]
        f, v = nz // q, nz % q
        child = self.child[node[f], v]
        keep = np.flatnonzero(child >= 0)  # a value never seen under a node has no branch
        f = f[keep]
        return inp[f], child[keep], prob[f] * p.ravel()[nz[keep]]

    def _deposit(
        self, inp: np.ndarray, node: np.ndarray, prob: np.ndarray, flat: np.ndarray, out: np.ndarray
    ) -> None:
        """Add path probability times leaf ratio; pure leaves take one bincount."""
        n_classes = len(self.classes)
        cls = self.pure_class[node]
        pure = cls >= 0
        if pure.any():
            flat += np.bincount(
                inp[pure] * n_classes + cls[pure], weights=prob[pure], minlength=flat.size
            )
        if not pure.all():
            mixed = ~pure
            rows, weights = inp[mixed], prob[mixed, None] * self.ratio[node[mixed]]
            for j in range(n_classes):
                out[:, j] += np.bincount(rows, weights=weights[:, j], minlength=out.shape[0])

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
