"""Tree method figures: build time on 1,364 x 10 and propagation of 834,768 inputs."""

from __future__ import annotations

import time

import numpy as np

from agents.tree.build import build_tree
from agents.tree.propagate import CompiledTree

VALUES = list("abcdefgo")


def teaching_like(n: int, n_attrs: int, seed: int = 0) -> tuple[dict[str, list[str]], list[str]]:
    """Rows whose class depends on the first attributes, with noise, like taught data."""
    rng = np.random.default_rng(seed)
    codes = rng.integers(0, len(VALUES), size=(n, n_attrs))
    codes[:, 0] = rng.integers(0, 3, size=n)  # a dominant, low-entropy attribute (the ball)
    score = codes[:, 0] * 3 + codes[:, 1] + (rng.random(n) < 0.1)
    actions = np.array(
        ["forward", "left_forward", "right_forward", "rotate_left", "rotate_right", "track_ball"]
    )
    labels = actions[score % 6].tolist()
    cols = {f"L{k}": [VALUES[c] for c in codes[:, k]] for k in range(n_attrs)}
    return cols, labels


def bench_trees() -> None:
    cols, labels = teaching_like(1364, 10)
    times = []
    for _ in range(7):
        start = time.perf_counter()
        tree = build_tree(cols, labels, "fixed", "action")
        times.append(time.perf_counter() - start)
    stats = tree.stats()
    print(
        f"tree build, fixed order, 1364 x 10: {min(times) * 1e3:.1f} ms "
        f"({stats['leaves']} leaves, mean depth {stats['mean_depth']:.2f})"
    )
    fast = CompiledTree(tree)
    n, chunk = 834_768, 131_072
    rng = np.random.default_rng(1)
    start = time.perf_counter()
    codes = rng.integers(0, len(VALUES), size=(n, len(fast.attributes)))
    fast.lookup(codes)
    t_lookup = time.perf_counter() - start
    total = 0.0
    for lo in range(0, n, chunk):
        m = min(chunk, n - lo)
        inputs = {}
        for a in fast.attributes:
            arr = np.zeros((m, len(fast.value_index[a])), dtype=np.float32)
            arr[np.arange(m), rng.integers(0, arr.shape[1], size=m)] = 1.0
            inputs[a] = arr
        # two attributes uncertain between two directions, as in the decision loop
        for a in fast.attributes[1:3]:
            arr = inputs[a]
            arr[:] = 0.0
            k = rng.integers(0, arr.shape[1] - 1, size=m)
            arr[np.arange(m), k] = 0.5
            arr[np.arange(m), k + 1] = 0.5
        start = time.perf_counter()
        fast.propagate(inputs)
        total += time.perf_counter() - start
    print(f"tree lookup, {n:,} one-hot inputs: {t_lookup:.3f} s")
    print(f"tree propagation (eq. 10), {n:,} inputs, 2 uncertain attributes each: {total:.3f} s")


def bench_sweep() -> None:
    """The whole section 5 sweep on Experiment-2 trees (teaching them is not timed)."""
    from league.paper.sweep import run_sweep
    from league.paper.teach import teach
    from league.paper.trees import dataset, tree_set

    trees = tree_set(dataset(teach(2, None, seed=0)))
    times = []
    for _ in range(2):
        start = time.perf_counter()
        result = run_sweep(trees)
        times.append(time.perf_counter() - start)
    print(
        f"sweep: {result['observations']:,} observations simulated and run through 10 trees "
        f"in {min(times):.1f} s (coverage {result['coverage']:.2f})"
    )
