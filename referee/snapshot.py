"""The plain view of the world the referee decides from (no pymunk objects)."""

from __future__ import annotations

from dataclasses import dataclass

from physics.field import FieldSpec


@dataclass(frozen=True, slots=True)
class Snapshot:
    field: FieldSpec
    ball_x_m: float
    ball_y_m: float
    ball_radius_m: float
