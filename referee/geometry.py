"""Field geometry the rules share: penalty areas, the carpet, free spots for the ball."""

from __future__ import annotations

import math

import numpy as np

from physics.field import FieldSpec


def in_penalty_area(field: FieldSpec, x_m: float, y_m: float, goal_side: int) -> bool:
    """Inside the penalty area in front of the goal at `goal_side` (+1: the +x goal)."""
    return (
        goal_side * x_m >= field.half_length_m - field.penalty_depth_m
        and abs(y_m) <= field.penalty_width_m / 2
    )


def on_carpet(field: FieldSpec, x_m: float, y_m: float, margin_m: float = 0.0) -> bool:
    return abs(x_m) <= field.half_length_m - margin_m and abs(y_m) <= field.half_width_m - margin_m


def in_goal_box(field: FieldSpec, x_m: float, y_m: float) -> bool:
    return (
        field.half_length_m <= abs(x_m) <= field.half_length_m + field.goal_depth_m
        and abs(y_m) <= field.goal_width_m / 2
    )


def nearest_inside(
    field: FieldSpec, x_m: float, y_m: float, margin_m: float
) -> tuple[float, float]:
    hl, hw = field.half_length_m - margin_m, field.half_width_m - margin_m
    return min(max(x_m, -hl), hl), min(max(y_m, -hw), hw)


# where a stuck ball may be put: a 5 x 3 grid of spots over the field
SPOTS = tuple((x, y) for x in (-0.9, -0.45, 0.0, 0.45, 0.9) for y in (-0.45, 0.0, 0.45))


def nearest_free_spot(
    x_m: float, y_m: float, robots: np.ndarray, clearance_m: float, exclude_near_m: float = 0.0
) -> tuple[float, float]:
    """The spot nearest the ball with no robot within `clearance_m` (and at least
    `exclude_near_m` from the ball itself, so a stuck ball really moves)."""
    best, best_d = SPOTS[len(SPOTS) // 2], math.inf
    for sx, sy in SPOTS:
        d = math.hypot(sx - x_m, sy - y_m)
        if d < exclude_near_m or d >= best_d:
            continue
        if robots.size and np.min(np.hypot(robots[:, 0] - sx, robots[:, 1] - sy)) < clearance_m:
            continue
        best, best_d = (sx, sy), d
    return best
