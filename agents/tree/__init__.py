"""The paper's method: information gain, fixed-order / ID3 / C4.5 trees, prediction trees,
probability propagation (eq. 10) and the Figure 6 decision loop."""

from agents.tree.build import METHODS, build_tree
from agents.tree.gain import class_entropy, conditional_entropy, entropy, gain, gains, order_by_gain
from agents.tree.model import MISSING, Node, Tree, TreeFileError, compensate

__all__ = [
    "METHODS",
    "MISSING",
    "Node",
    "Tree",
    "TreeFileError",
    "build_tree",
    "class_entropy",
    "compensate",
    "conditional_entropy",
    "entropy",
    "gain",
    "gains",
    "order_by_gain",
]
