"""Trees from teaching data: the action tree (mistakes dropped) and the prediction trees."""

from __future__ import annotations

from agents.tree.build import build_tree
from agents.tree.data import Dataset
from agents.tree.model import Tree
from agents.tree.prediction import TreeSet, build_prediction_trees
from agents.tree.quantise import ATTRIBUTES
from league.paper.teach import HEADER, RAW_COLUMNS


def dataset(rows: list[list[str]], name: str = "teaching") -> Dataset:
    return Dataset(name, list(HEADER), rows)


def action_rows(data: Dataset) -> list[list[str]]:
    """Rows the action tree learns from: the trainer's mistakes removed."""
    k = data.header.index("mistake")
    return [r for r in data.rows if r[k] != "1"]


def action_tree(data: Dataset, method: str = "fixed") -> Tree:
    rows = action_rows(data)
    clean = Dataset(data.path, data.header, rows)
    attrs = [*RAW_COLUMNS] if method == "c45" else list(ATTRIBUTES)
    return build_tree(clean.columns(attrs), clean.column("action"), method, "action")


def tree_set(data: Dataset, method: str = "fixed", meta: dict | None = None) -> TreeSet:
    """What the tree agent plays with (fixed or id3; C4.5 trees need raw angles)."""
    preds = build_prediction_trees(
        data, list(ATTRIBUTES), "action", method if method != "c45" else "fixed"
    )
    return TreeSet(action_tree(data, method if method != "c45" else "fixed"), preds, meta or {})
