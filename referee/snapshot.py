"""The plain view of the world the referee decides from (no pymunk objects)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from physics.field import FieldSpec


@dataclass(frozen=True, slots=True)
class Snapshot:
    """Ground truth the rules need. robots: (N, 6) x_m, y_m, angle_rad, vx_mps, vy_mps,
    w_radps in the match's robot order; contacts: (i, j, impulse_ns) robot pairs touching."""

    field: FieldSpec
    ball_x_m: float
    ball_y_m: float
    ball_radius_m: float
    robots: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros((0, 6)))
    contacts: tuple[tuple[int, int, float], ...] = ()
    robot_length_m: float = 0.27
