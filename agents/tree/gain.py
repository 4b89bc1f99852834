"""Information gain (paper eqs. 1-7): entropy in bits, each attribute's gain, their order.

Columns are sequences of hashable values, one per training datum. Entropies are in bits.
Eq. 6 is printed with a minus sign and eq. 9 as `H_A - H_0`; the definitions that give the
paper's own numbers are H_i = sum_j p_ij h_ij and I_i = H_0 - H_i (docs/paper-notes.md).
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Hashable, Mapping, Sequence
from typing import Any


def entropy(counts: Sequence[float] | Mapping[Any, float]) -> float:
    """Entropy in bits of a distribution given by (unnormalised) counts (eqs. 1-2)."""
    values = list(counts.values()) if isinstance(counts, Mapping) else list(counts)
    total = float(sum(values))
    if total <= 0:
        return 0.0
    h = 0.0
    for c in values:
        if c > 0:
            p = c / total
            h -= p * math.log2(p)
    return max(h, 0.0)


def class_entropy(labels: Sequence[Hashable]) -> float:
    """H_0: entropy of the class (action) frequencies."""
    return entropy(Counter(labels))


def conditional_entropy(values: Sequence[Hashable], labels: Sequence[Hashable]) -> float:
    """H_i = sum_j p_ij h_ij: expected class entropy once the attribute is known (eqs. 3-6)."""
    if len(values) != len(labels):
        raise ValueError(f"attribute has {len(values)} values for {len(labels)} labels")
    by_value: dict[Hashable, Counter[Hashable]] = {}
    for v, y in zip(values, labels, strict=True):
        by_value.setdefault(v, Counter())[y] += 1
    n = len(labels)
    return sum(sum(c.values()) / n * entropy(c) for c in by_value.values()) if n else 0.0


def gain(values: Sequence[Hashable], labels: Sequence[Hashable]) -> float:
    """I_i = H_0 - H_i (eq. 7), clamped at 0 against rounding."""
    return max(class_entropy(labels) - conditional_entropy(values, labels), 0.0)


def gains(
    columns: Mapping[str, Sequence[Hashable]], labels: Sequence[Hashable]
) -> dict[str, float]:
    """The gain of every attribute column, in the columns' order."""
    return {name: gain(col, labels) for name, col in columns.items()}


def order_by_gain(gain_of: Mapping[str, float]) -> list[str]:
    """Attributes by decreasing gain; ties keep the columns' order (stable)."""
    names = list(gain_of)
    return sorted(names, key=lambda a: (-round(gain_of[a], 12), names.index(a)))
