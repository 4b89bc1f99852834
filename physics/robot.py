"""Robot, ball and gait figures: the Sony ERS-110 as the 1999 league used it.

A robot's walk is a commanded body-frame velocity (forward, left, turn) bounded by top
speeds; the gait reaches it through force-limited contacts with the carpet, so robots push
the ball and each other through real contacts. Noise is per control period and seeded.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from physics._validate import SpecError, build_frozen


@dataclass(frozen=True, slots=True)
class RobotSpec:
    """Fixed description of one legged robot. SI units."""

    length_m: float = 0.27
    width_m: float = 0.16
    mass_kg: float = 1.6
    max_forward_mps: float = 0.15  # est.: the paper's forward action is 0.45 m / 4.8 s
    max_backward_mps: float = 0.08
    max_sideways_mps: float = 0.08
    max_turn_radps: float = 0.8
    max_accel_mps2: float = 0.6  # bounds the gait's force on the carpet: F = m * a
    max_turn_accel_radps2: float = 10.0
    gait_noise_scale: float = 0.10  # relative std of each velocity component, per period
    gait_noise_mps: float = 0.005  # absolute std added to linear components
    gait_noise_radps: float = 0.02  # absolute std added to the turn rate
    odometry_noise_scale: float = 0.03  # relative std of odometry increments
    pan_min_rad: float = -math.pi / 2
    pan_max_rad: float = math.pi / 2
    tilt_min_rad: float = -math.pi / 2
    tilt_max_rad: float = math.radians(10.0)
    neck_speed_radps: float = 2.0  # est.: top angular speed of pan and tilt
    elasticity: float = 0.2
    friction: float = 0.3

    def __post_init__(self) -> None:
        for name in (
            "length_m",
            "width_m",
            "mass_kg",
            "max_forward_mps",
            "max_backward_mps",
            "max_sideways_mps",
            "max_turn_radps",
            "max_accel_mps2",
            "max_turn_accel_radps2",
            "neck_speed_radps",
        ):
            if not getattr(self, name) > 0:
                raise SpecError(f"robot.{name}: expected a value > 0, got {getattr(self, name)!r}")
        for name in (
            "gait_noise_scale",
            "gait_noise_mps",
            "gait_noise_radps",
            "odometry_noise_scale",
        ):
            if getattr(self, name) < 0:
                raise SpecError(f"robot.{name}: expected a value >= 0, got {getattr(self, name)!r}")
        if not self.pan_min_rad < self.pan_max_rad:
            raise SpecError("robot.pan_max_rad: expected pan_min_rad < pan_max_rad")
        if not self.tilt_min_rad < self.tilt_max_rad:
            raise SpecError("robot.tilt_max_rad: expected tilt_min_rad < tilt_max_rad")

    @property
    def moment(self) -> float:
        return self.mass_kg * (self.length_m**2 + self.width_m**2) / 12.0

    @property
    def nose_offset_m(self) -> float:
        """Distance from the body centre to the camera in the nose, along the body axis."""
        return self.length_m / 2

    @classmethod
    def from_dict(cls, data: dict[str, Any], where: str = "robot") -> RobotSpec:
        return build_frozen(cls, data, where)


@dataclass(frozen=True, slots=True)
class BallSpec:
    """The orange ball. SI units."""

    radius_m: float = 0.04
    mass_kg: float = 0.04
    rolling_resistance: float = 0.06  # dimensionless coefficient: decel = c * g
    elasticity: float = 0.7
    friction: float = 0.3
    damping_per_s: float = 0.3  # fraction of speed lost per second to air and carpet drag

    def __post_init__(self) -> None:
        for name in ("radius_m", "mass_kg"):
            if not getattr(self, name) > 0:
                raise SpecError(f"ball.{name}: expected a value > 0, got {getattr(self, name)!r}")
        if not 0 <= self.damping_per_s < 1:
            raise SpecError(
                f"ball.damping_per_s: expected 0 <= value < 1, got {self.damping_per_s!r}"
            )
        if self.rolling_resistance < 0:
            raise SpecError("ball.rolling_resistance: expected a value >= 0")

    @classmethod
    def from_dict(cls, data: dict[str, Any], where: str = "ball") -> BallSpec:
        return build_frozen(cls, data, where)
