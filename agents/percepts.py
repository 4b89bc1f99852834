"""What a robot senses (Observation) and what it asks for (Command).

An Observation holds only the robot's own senses: camera detections, neck angles, its own
odometry, and the game state as a robot hears it from the referee. Never the ground truth.
Per-period messages are immutable named tuples (cheap to make ten times a second per robot);
descriptions that live longer are frozen dataclasses.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import NamedTuple

from physics.camera import Detection


class MacroAction(enum.Enum):
    """The paper's actions; each lasts four walk cycles (4.8 s) when held."""

    FORWARD = "forward"
    LEFT_FORWARD = "left_forward"
    RIGHT_FORWARD = "right_forward"
    ROTATE_LEFT = "rotate_left"
    ROTATE_RIGHT = "rotate_right"
    TRACK_BALL = "track_ball"
    STOP = "stop"


class Walk(NamedTuple):
    """A body-frame walk request; the gait clips it to the robot's top speeds."""

    forward_mps: float = 0.0
    left_mps: float = 0.0
    turn_radps: float = 0.0


class Command(NamedTuple):
    """One control period's request: a walk (or a macro action) and a neck target."""

    walk: Walk | MacroAction = Walk()
    pan_rad: float = 0.0
    tilt_rad: float = 0.0


class GameInfo(NamedTuple):
    """The game state as a robot hears it (the referee's broadcast)."""

    play_mode: str  # "initial", "ready", "set", "playing", "finished"
    half: int  # 1 or 2
    score_own: int
    score_opponent: int
    kicking_off: bool  # this robot's team has the current kick-off
    target_goal: str  # colour of the goal this robot's team attacks now
    own_goal: str
    penalised: bool = False
    secs_remaining: float = 0.0


class Observation(NamedTuple):
    """Everything one robot knows at the start of a control period."""

    time_s: float  # game time since the match began, as the robot's clock has it
    detections: tuple[Detection, ...]
    pan_rad: float
    tilt_rad: float
    odometry: tuple[float, float, float]  # x_m, y_m, angle_rad since start, own frame
    game: GameInfo
    period_s: float = 0.1

    def find(self, name: str) -> Detection | None:
        """The most visible detection of an object, or None."""
        best = None
        for d in self.detections:
            if d.name == name and (best is None or d.visible_fraction > best.visible_fraction):
                best = d
        return best


@dataclass(frozen=True, slots=True)
class PlayerInfo:
    """Who a player is, given at reset."""

    team: str  # "home" or "away"
    number: int  # 0-based; 0 is the goalie by convention
    colour: str  # uniform colour, "red" or "blue"
    role: str = "attacker"
    seed: int = 0
    extra: dict[str, str] = field(default_factory=dict)
