"""Prediction trees (paper section 3.2) and the tree set an agent plays with.

For landmark L the class is L's direction at the next step; the attributes are every
landmark's direction now and the action taken now ("act"). The ball's tree uses only the
ball and the action, since the ball moves. Sequences come from the episode/step columns.
"""

from __future__ import annotations

import itertools
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from agents.tree.build import build_tree
from agents.tree.data import Dataset, DatasetError
from agents.tree.model import Tree, TreeFileError

ACTION_ATTRIBUTE = "act"
TREESET_FORMAT = "legged-league-treeset"
TREESET_VERSION = 1


def transitions(
    data: Dataset, attributes: list[str], target: str
) -> list[tuple[list[str], list[str]]]:
    """Consecutive (now, next) pairs within each episode, each as [attributes..., action]."""
    for col in ("episode", "step"):
        if col not in data.header:
            raise DatasetError(f"{data.path}: prediction trees need an {col!r} column")
    ep, st = data.header.index("episode"), data.header.index("step")
    idx = [data.header.index(a) for a in [*attributes, target]]
    try:
        keyed = sorted((r[ep], int(r[st]), k) for k, r in enumerate(data.rows))
    except ValueError:
        raise DatasetError(f"{data.path}: the step column must hold integers") from None
    pairs = []
    for (e0, s0, k0), (e1, s1, k1) in itertools.pairwise(keyed):
        if e0 == e1 and s1 == s0 + 1:
            pairs.append(([data.rows[k0][i] for i in idx], [data.rows[k1][i] for i in idx]))
    return pairs


def build_prediction_trees(
    data: Dataset, attributes: list[str], target: str, method: str = "fixed", ball: str = "ball"
) -> dict[str, Tree]:
    """One prediction tree per attribute: a landmark's from every landmark's direction and
    the action, the ball's from the ball and the action only (the ball moves)."""
    pairs = transitions(data, attributes, target)
    if not pairs:
        raise DatasetError(f"{data.path}: no consecutive steps to learn predictions from")
    trees = {}
    for k, attr in enumerate(attributes):
        inputs = [ball] if attr == ball else [a for a in attributes if a != ball]
        cols = {a: [now[attributes.index(a)] for now, _ in pairs] for a in inputs}
        cols[ACTION_ATTRIBUTE] = [now[-1] for now, _ in pairs]
        labels = [nxt[k] for _, nxt in pairs]
        trees[attr] = build_tree(cols, labels, method, f"{attr}_next")
    return trees


@dataclass
class TreeSet:
    """An action decision tree and its prediction trees: what the tree agent plays with."""

    action: Tree
    predictions: dict[str, Tree]
    meta: dict[str, Any]

    def to_json(self) -> dict[str, Any]:
        return {
            "format": TREESET_FORMAT,
            "version": TREESET_VERSION,
            "meta": self.meta,
            "action": self.action.to_json(),
            "predictions": {a: t.to_json() for a, t in self.predictions.items()},
        }

    def save(self, path: str | Path) -> None:
        Path(path).write_text(
            json.dumps(self.to_json(), ensure_ascii=False) + "\n", encoding="utf-8"
        )

    @classmethod
    def load(cls, path: str | Path) -> TreeSet:
        where = str(path)
        try:
            data = json.loads(Path(path).read_text(encoding="utf-8"))
        except FileNotFoundError:
            raise TreeFileError(f"{where}: no such file") from None
        except (json.JSONDecodeError, UnicodeDecodeError) as exc:
            raise TreeFileError(f"{where}: not JSON ({exc})") from None
        if not isinstance(data, dict) or data.get("format") != TREESET_FORMAT:
            raise TreeFileError(f"{where}: not a legged-league tree set")
        if data.get("version") != TREESET_VERSION:
            raise TreeFileError(f"{where}: tree set version {data.get('version')!r}; expected 1")
        preds = data.get("predictions", {})
        return cls(
            Tree.from_json(data.get("action"), f"{where}: action"),
            {str(a): Tree.from_json(t, f"{where}: {a}") for a, t in preds.items()},
            dict(data.get("meta", {})),
        )
