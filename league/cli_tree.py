"""`legged tree gains|build|stats|predict`: the paper's trees from the command line.

Every command prints one JSON object on stdout; bad input is one line on stderr, exit 2.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import Any

from agents.tree import METHODS, Tree, TreeFileError, build_tree, class_entropy, compensate, gains
from agents.tree.data import Dataset, DatasetError, read_csv
from agents.tree.gain import order_by_gain
from league.errors import CliError


def add_tree_parser(sub: Any) -> None:
    tree = sub.add_parser("tree", help="information gain and decision trees (the paper)")
    cmds = tree.add_subparsers(dest="tree_command", required=True)

    p = cmds.add_parser("gains", help="H0, each attribute's gain and the order by gain")
    _data_args(p)
    p.set_defaults(func=cmd_gains)

    p = cmds.add_parser("build", help="build a tree and save it as JSON")
    _data_args(p)
    p.add_argument("--method", choices=METHODS, default="fixed")
    p.add_argument("--out", type=Path, required=True)
    p.set_defaults(func=cmd_build)

    p = cmds.add_parser("stats", help="leaves, depths and attribute order of a tree")
    p.add_argument("tree", type=Path)
    p.set_defaults(func=cmd_stats)

    p = cmds.add_parser("predict", help="propagate attribute distributions (eq. 10)")
    p.add_argument("tree", type=Path)
    p.add_argument("--dist", type=Path, required=True, help='{"attr": {"value": p, ...}, ...}')
    p.set_defaults(func=cmd_predict)


def _data_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--data", type=Path, required=True, help="teaching data CSV")
    p.add_argument("--target", required=True, help="the class column")
    p.add_argument("--ignore", action="append", default=[], help="a column that is no attribute")


def _load(args: argparse.Namespace) -> tuple[Dataset, list[str], list[str]]:
    try:
        data = read_csv(args.data)
        attributes = data.attributes(args.target, tuple(args.ignore))
        labels = data.column(args.target)
    except DatasetError as exc:
        raise CliError(str(exc)) from None
    if not attributes:
        raise CliError(f"{args.data}: no attribute columns besides {args.target!r}")
    return data, attributes, labels


def _print(obj: Any) -> int:
    print(json.dumps(obj, ensure_ascii=False))
    return 0


def cmd_gains(args: argparse.Namespace) -> int:
    data, attributes, labels = _load(args)
    g = gains(data.columns(attributes), labels)
    return _print({"H0": class_entropy(labels), "gains": g, "order": order_by_gain(g)})


def cmd_build(args: argparse.Namespace) -> int:
    data, attributes, labels = _load(args)
    tree = build_tree(data.columns(attributes), labels, args.method, args.target)
    args.out.write_text(json.dumps(tree.to_json(), ensure_ascii=False, indent=1) + "\n")
    return _print({"out": str(args.out), "method": args.method, **tree.stats()})


def read_json(path: Path) -> Any:
    """A JSON file, or a CliError that names it."""
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise CliError(f"{path}: no such file") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise CliError(f"{path}: not JSON ({exc})") from None


def load_tree(path: Path) -> Tree:
    data = read_json(path)
    try:
        return Tree.from_json(data, str(path))
    except TreeFileError as exc:
        raise CliError(str(exc)) from None


def cmd_stats(args: argparse.Namespace) -> int:
    return _print(load_tree(args.tree).stats())


def read_distributions(path: Path, tree: Tree) -> dict[str, dict[str, float]]:
    """A DIST.json checked against the tree: every attribute the tree tests, p >= 0, sum 1."""
    raw = read_json(path)
    if not isinstance(raw, dict):
        raise CliError(f"{path}: expected an object {{attribute: {{value: probability}}}}")
    dists: dict[str, dict[str, float]] = {}
    for attr, dist in raw.items():
        if not isinstance(dist, dict) or not dist:
            raise CliError(f"{path}: {attr}: expected a non-empty object {{value: probability}}")
        for value, p in dist.items():
            if isinstance(p, bool) or not isinstance(p, int | float) or not math.isfinite(p):
                raise CliError(f"{path}: {attr}.{value}: expected a number, got {p!r}")
            if p < 0:
                raise CliError(f"{path}: {attr}.{value}: probability {p} is negative")
        total = sum(dist.values())
        if abs(total - 1.0) > 1e-6:
            raise CliError(f"{path}: {attr}: probabilities sum to {total:.6g}, expected 1")
        dists[str(attr)] = {str(v): float(p) for v, p in dist.items()}
    missing = sorted(set(tree.attributes) - set(dists))
    if missing:
        raise CliError(f"{path}: no distribution for attribute(s) {', '.join(missing)}")
    return dists


def cmd_predict(args: argparse.Namespace) -> int:
    tree = load_tree(args.tree)
    raw = tree.propagate(read_distributions(args.dist, tree))
    return _print({"raw": raw, "compensated": compensate(raw)})
