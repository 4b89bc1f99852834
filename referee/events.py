"""Facts the referee observed or caused (past tense). Each has a snake_case `kind`."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any, ClassVar


@dataclass(frozen=True, slots=True)
class Event:
    kind: ClassVar[str] = "event"
    time_s: float

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, **asdict(self)}


@dataclass(frozen=True, slots=True)
class GoalScored(Event):
    kind: ClassVar[str] = "goal"
    team: str
    home_score: int
    away_score: int


@dataclass(frozen=True, slots=True)
class KickOffAwarded(Event):
    kind: ClassVar[str] = "kick_off"
    team: str


@dataclass(frozen=True, slots=True)
class PlayStarted(Event):
    kind: ClassVar[str] = "play_started"


@dataclass(frozen=True, slots=True)
class HalfTimeReached(Event):
    kind: ClassVar[str] = "half_time"
    home_score: int
    away_score: int


@dataclass(frozen=True, slots=True)
class FullTimeReached(Event):
    kind: ClassVar[str] = "full_time"
    home_score: int
    away_score: int


@dataclass(frozen=True, slots=True)
class RobotPenalised(Event):
    kind: ClassVar[str] = "penalty"
    robot: int
    team: str
    reason: str  # "pushing", "charging_goalie", "illegal_defender"
    seconds: float


@dataclass(frozen=True, slots=True)
class PenaltyEnded(Event):
    kind: ClassVar[str] = "penalty_over"
    robot: int
    team: str


@dataclass(frozen=True, slots=True)
class BallRepositioned(Event):
    kind: ClassVar[str] = "ball_repositioned"
    x_m: float
    y_m: float
    reason: str  # "stuck" or "out"
