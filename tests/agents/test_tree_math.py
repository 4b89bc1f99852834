"""The paper's method by computation: worked examples (Tables I, II; eq. 10), properties."""

from __future__ import annotations

import itertools
import math
import random

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from agents.tree import (
    Node,
    Tree,
    build_tree,
    class_entropy,
    compensate,
    conditional_entropy,
    gain,
    gains,
    order_by_gain,
)
from agents.tree.propagate import CompiledTree

TABLE_I = (
    {"A": ["α", "α", "β", "β"], "B": ["β", "α", "α", "α"], "C": ["α", "β", "α", "β"]},
    ["x", "x", "y", "z"],
)
TABLE_II = (
    {
        "A": ["α", "β", "γ", "α", "α"],
        "B": ["α", "α", "β", "γ", "β"],
        "C": ["α", "α", "α", "α", "β"],
    },
    ["x", "y", "y", "z", "z"],
)


def test_table_i_entropy_and_gains_as_printed():
    cols, y = TABLE_I
    assert class_entropy(y) == pytest.approx(1.5)  # eq. 8
    assert conditional_entropy(cols["A"], y) == pytest.approx(0.5)  # eq. 9, H_A
    g = gains(cols, y)
    assert g["A"] == pytest.approx(1.0)  # eq. 9 prints I_A = H_A - H_0; H_0 - H_A is meant
    assert g["B"] == pytest.approx(0.311, abs=5e-4)  # printed 0.3
    assert g["C"] == pytest.approx(0.5)
    sub = {a: v[2:] for a, v in cols.items()}
    assert gains(sub, y[2:]) == pytest.approx({"A": 0.0, "B": 0.0, "C": 1.0})


def test_table_i_tree_is_figure_3():
    tree = build_tree(*TABLE_I, "id3", "class")
    root = tree.root
    assert root.attribute == "A" and root.children["α"].counts == {"x": 2}
    beta = root.children["β"]
    assert beta.attribute == "C"
    assert beta.children["α"].counts == {"y": 1} and beta.children["β"].counts == {"z": 1}
    assert build_tree(*TABLE_I, "fixed", "class").to_json()["root"] == tree.to_json()["root"]


def test_table_ii_gains_by_definition():
    cols, y = TABLE_II
    assert class_entropy(y) == pytest.approx(1.52, abs=5e-3)
    g = gains(cols, y)
    assert g["A"] == pytest.approx(0.97, abs=5e-3)
    assert g["B"] == pytest.approx(0.72, abs=5e-3)
    # printed as .52; the definitions give H_C = 4/5 * 1.5 = 1.2, so I_C = 0.32 (paper-notes)
    assert g["C"] == pytest.approx(1.5219280948873621 - 1.2)
    assert order_by_gain(g) == ["A", "B", "C"]


def test_table_ii_fixed_tree_is_figure_4():
    tree = build_tree(*TABLE_II, "fixed", "action")
    r = tree.root
    assert r.attribute == "A"
    assert r.children["β"].counts == {"y": 1} and r.children["γ"].counts == {"y": 1}
    a = r.children["α"]
    assert a.attribute == "B"
    assert {v: c.counts for v, c in a.children.items()} == {
        "α": {"x": 1},
        "β": {"z": 1},
        "γ": {"z": 1},
    }
    assert tree.stats() == {
        "leaves": 5,
        "min_depth": 1,
        "mean_depth": pytest.approx(1.6),
        "max_depth": 2,
        "order": ["A", "B", "C"],
    }


def figure_5() -> Tree:
    """The prediction tree for landmark A that eq. 10 reads from (Figure 5)."""

    def leaf(**counts: int) -> Node:
        return Node(dict(counts))

    b_after_a_beta = Node(
        {"α": 3, "γ": 8},
        "B",
        None,
        {
            "α": Node({"γ": 1}, "C", None, {"γ": leaf(γ=1)}),
            "β": leaf(α=3, γ=7),
        },
    )
    b_after_a_alpha = Node({"β": 1}, "B", None, {"α": Node({"β": 1}, "C", None, {"β": leaf(β=1)})})
    root = Node(
        {"α": 3, "β": 1, "γ": 8},
        "act",
        None,
        {"x": Node({}, "A", None, {"α": b_after_a_alpha, "β": b_after_a_beta})},
    )
    values = {"act": ["x", "y"], "A": ["α", "β", "γ"], "B": ["α", "β", "γ"], "C": ["α", "β", "γ"]}
    return Tree("fixed", "A_next", ["act", "A", "B", "C"], ["act", "A", "B", "C"],
                ["α", "β", "γ"], root, values)  # fmt: skip


def random_dist(rng: random.Random, values: list[str]) -> dict[str, float]:
    w = [rng.random() + 0.01 for _ in values]
    return {v: x / sum(w) for v, x in zip(values, w, strict=True)}


@pytest.mark.parametrize("seed", range(5))
def test_propagation_reproduces_equation_10(seed):
    tree = figure_5()
    rng = random.Random(seed)
    p = {a: random_dist(rng, vs) for a, vs in tree.values.items()}
    x, a, b, c = p["act"]["x"], p["A"], p["B"], p["C"]
    expected = {
        "α": x * a["β"] * b["β"] * 0.3,
        "β": x * a["α"] * b["α"] * c["β"],
        "γ": x * a["β"] * b["α"] * c["γ"] + x * a["β"] * b["β"] * 0.7,
    }
    got = tree.propagate(p)
    assert got == pytest.approx(expected, rel=1e-12)
    fast = CompiledTree(tree)
    vec = fast.propagate(fast.encode([p]))[0]
    assert vec == pytest.approx([expected[k] for k in fast.classes], rel=1e-12)


def test_compensation_adds_the_missing_mass_equally():
    raw = {"F": 0.5, "L": 0.2, "R": 0.0}
    out = compensate(raw)
    assert sum(out.values()) == pytest.approx(1.0)
    assert out == pytest.approx({"F": 0.6, "L": 0.3, "R": 0.1})
    assert compensate({"F": 0.0, "L": 0.0}) == {"F": 0.5, "L": 0.5}  # fell off: uniform


# -- properties ------------------------------------------------------------------------
VALUES = ["a", "b", "c", "o"]
CLASSES = ["F", "L", "R"]


@st.composite
def datasets(draw, max_attrs: int = 4, max_rows: int = 30):
    n_attrs = draw(st.integers(1, max_attrs))
    n = draw(st.integers(1, max_rows))
    cols = {
        f"L{k}": draw(st.lists(st.sampled_from(VALUES), min_size=n, max_size=n))
        for k in range(n_attrs)
    }
    labels = draw(st.lists(st.sampled_from(CLASSES), min_size=n, max_size=n))
    return cols, labels


@settings(max_examples=150, deadline=None)
@given(datasets())
def test_gain_is_between_zero_and_h0(data):
    cols, y = data
    h0 = class_entropy(y)
    for g in gains(cols, y).values():
        assert -1e-12 <= g <= h0 + 1e-12


@settings(max_examples=100, deadline=None)
@given(datasets(), st.sampled_from(VALUES))
def test_a_constant_attribute_gains_nothing(data, value):
    _, y = data
    assert gain([value] * len(y), y) == 0.0


@settings(max_examples=100, deadline=None)
@given(datasets(), st.permutations(VALUES))
def test_relabelling_values_changes_no_gain(data, perm):
    cols, y = data
    rename = dict(zip(VALUES, perm, strict=True))
    renamed = {a: [rename[v] for v in col] for a, col in cols.items()}
    assert gains(renamed, y) == pytest.approx(gains(cols, y), abs=1e-12)


@settings(max_examples=100, deadline=None)
@given(datasets(), st.sampled_from(["fixed", "id3"]), st.data())
def test_one_hot_propagation_equals_a_plain_lookup(data, method, draw):
    cols, y = data
    tree = build_tree(cols, y, method, "action")
    fast = CompiledTree(tree)
    row = {a: draw.draw(st.sampled_from(VALUES)) for a in cols}
    one_hot = {a: {v: 1.0} for a, v in row.items()}
    assert tree.propagate(one_hot) == pytest.approx(
        {c: tree.classify(row).get(c, 0.0) for c in tree.classes}
    )
    codes = np.array([[fast.value_index[a].get(row[a], -1) for a in fast.attributes]])
    assert fast.lookup(codes)[0] == pytest.approx(fast.propagate(fast.encode([one_hot]))[0])


@settings(max_examples=60, deadline=None)
@given(datasets(max_attrs=3, max_rows=20), st.sampled_from(["fixed", "id3"]), st.randoms())
def test_general_propagation_equals_enumerating_the_joint_distribution(data, method, rnd):
    cols, y = data
    tree = build_tree(cols, y, method, "action")
    dists = {a: random_dist(rnd, VALUES) for a in cols}
    brute = dict.fromkeys(tree.classes, 0.0)
    for combo in itertools.product(VALUES, repeat=len(cols)):
        row = dict(zip(cols, combo, strict=True))
        weight = math.prod(dists[a][v] for a, v in row.items())
        for c, r in tree.classify(row).items():
            brute[c] += weight * r
    assert tree.propagate(dists) == pytest.approx(brute, abs=1e-12)
    fast = CompiledTree(tree)
    vec = fast.propagate(fast.encode([dists]))[0]
    assert dict(zip(fast.classes, vec, strict=True)) == pytest.approx(brute, abs=1e-12)


@settings(max_examples=60, deadline=None)
@given(datasets(), st.sampled_from(["fixed", "id3", "c45"]))
def test_every_tree_classifies_its_own_consistent_training_data(data, method):
    cols, y = data
    tree = build_tree(cols, y, method, "action")
    for i, label in enumerate(y):
        ratios = tree.classify({a: col[i] for a, col in cols.items()})
        assert ratios.get(label, 0.0) > 0  # the datum's own class is in its leaf
    assert Tree.from_json(tree.to_json()).to_json() == tree.to_json()


def test_fixed_order_tree_tests_the_dth_attribute_at_depth_d():
    rng = random.Random(1)
    cols = {f"L{k}": [rng.choice(VALUES) for _ in range(60)] for k in range(4)}
    y = [rng.choice(CLASSES) for _ in range(60)]
    tree = build_tree(cols, y, "fixed", "action")
    stack = [(tree.root, 0)]
    while stack:
        node, d = stack.pop()
        if not node.is_leaf:
            assert node.attribute == tree.order[d]
            stack.extend((c, d + 1) for c in node.children.values())


def test_c45_learns_a_threshold_on_raw_angles():
    angles = [-80, -60, -50, -30, -10, 5, 20, 35, 60, 85]
    cols = {"ball": [str(a) for a in angles], "goal": ["o"] * 5 + ["10"] * 5}
    y = ["R" if a < -20 else ("F" if a < 30 else "L") for a in angles]
    tree = build_tree(cols, y, "c45", "action")
    assert tree.root.attribute == "ball" and tree.root.threshold is not None
    for a, label in zip(angles, y, strict=True):
        assert tree.classify({"ball": str(a), "goal": "o"}) == {label: 1.0}
    assert tree.classify({"ball": "o", "goal": "o"}) == {}
