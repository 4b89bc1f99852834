"""The field: carpet, walls, goals, penalty areas and landmark poles (RoboCup 1999 defaults).

All figures are SI (metres). The field frame has its origin at the centre spot, +x toward
the goal at the positive end (the one the home team attacks in the first half), +y to the
left of +x. Values the 1999 rule text would fix are best estimates and configurable.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from physics._validate import SpecError, build_frozen


@dataclass(frozen=True, slots=True)
class Landmark:
    """A fixed, coloured object the cameras can see: a pole or a goal."""

    name: str  # stable id, e.g. "pole_pink_yellow", "goal_yellow"
    kind: str  # "pole" or "goal"
    x_m: float
    y_m: float
    radius_m: float  # half the visible width seen from the front
    height_m: float


@dataclass(frozen=True, slots=True)
class FieldSpec:
    """Fixed description of the field. Every figure in metres."""

    length_m: float = 2.80  # carpet inside the walls, along x
    width_m: float = 1.80  # carpet inside the walls, along y
    wall_height_m: float = 0.10
    wall_thickness_m: float = 0.02
    goal_width_m: float = 0.60  # mouth, along y
    goal_height_m: float = 0.30
    goal_depth_m: float = 0.25  # behind the goal line, along x
    penalty_depth_m: float = 0.30  # in front of the goal line
    penalty_width_m: float = 0.90
    pole_x_m: float = 1.50  # poles at x = 0, +-pole_x_m
    pole_y_m: float = 1.00  # and y = +-pole_y_m
    pole_radius_m: float = 0.05
    pole_height_m: float = 0.40
    positive_goal_colour: str = "yellow"  # the goal at +x
    negative_goal_colour: str = "skyblue"

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if f.name.endswith("_m") and not value > 0:
                raise SpecError(f"field.{f.name}: expected a length > 0, got {value!r}")
        if self.goal_width_m >= self.width_m:
            raise SpecError("field.goal_width_m: must be less than field.width_m")
        if self.penalty_width_m >= self.width_m:
            raise SpecError("field.penalty_width_m: must be less than field.width_m")
        if self.penalty_depth_m >= self.length_m / 2:
            raise SpecError("field.penalty_depth_m: must be less than half the field length")
        if self.positive_goal_colour == self.negative_goal_colour:
            raise SpecError("field.negative_goal_colour: the two goals need different colours")

    @property
    def half_length_m(self) -> float:
        return self.length_m / 2

    @property
    def half_width_m(self) -> float:
        return self.width_m / 2

    def goal_colour(self, side: int) -> str:
        """Colour of the goal at +x (side=+1) or -x (side=-1)."""
        return self.positive_goal_colour if side > 0 else self.negative_goal_colour

    def landmarks(self) -> tuple[Landmark, ...]:
        """The two goals and six poles, in a fixed order.

        Corner poles are pink plus the colour of the nearer goal, centre poles pink plus
        green; the two poles of a pair have their colours in opposite order (top colour
        first in the name), so all six are unique.
        """
        px, py = self.pole_x_m, self.pole_y_m
        pos, neg = self.positive_goal_colour, self.negative_goal_colour
        poles = [
            (f"pole_pink_{pos}", px, py),
            (f"pole_{pos}_pink", px, -py),
            ("pole_pink_green", 0.0, py),
            ("pole_green_pink", 0.0, -py),
            (f"pole_pink_{neg}", -px, py),
            (f"pole_{neg}_pink", -px, -py),
        ]
        goal_x = self.half_length_m
        goals = [
            Landmark(f"goal_{pos}", "goal", goal_x, 0.0, self.goal_width_m / 2, self.goal_height_m),
            Landmark(
                f"goal_{neg}", "goal", -goal_x, 0.0, self.goal_width_m / 2, self.goal_height_m
            ),
        ]
        return (
            *goals,
            *(
                Landmark(n, "pole", x, y, self.pole_radius_m, self.pole_height_m)
                for n, x, y in poles
            ),
        )

    def in_goal(self, x_m: float, y_m: float, radius_m: float) -> int:
        """+1 or -1 when a circle is wholly over that goal line inside the mouth, else 0."""
        if abs(y_m) + radius_m > self.goal_width_m / 2:
            return 0
        if x_m - radius_m > self.half_length_m:
            return 1
        if x_m + radius_m < -self.half_length_m:
            return -1
        return 0

    @classmethod
    def from_dict(cls, data: dict[str, Any], where: str = "field") -> FieldSpec:
        """Build from a plain mapping (a TOML table); unknown keys and wrong types are refused."""
        return build_frozen(cls, data, where)
