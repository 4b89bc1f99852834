"""Referee decisions (imperative). Each checks its legality and returns the new state.

`PlaceForKickOff` also tells the match loop to put robots and ball on their kick-off spots;
the referee never touches the world itself.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import ClassVar

from referee.events import (
    BallRepositioned,
    Event,
    FullTimeReached,
    GoalScored,
    HalfTimeReached,
    KickOffAwarded,
    PenaltyEnded,
    PlayStarted,
    RobotPenalised,
)
from referee.state import TIME_EPS_S, GameState, PlayMode, RefereeConfig, evolve, other


@dataclass(frozen=True, slots=True)
class Action:
    """Base: `priority` orders simultaneous actions (lower first), independent of rule order."""

    priority: ClassVar[int] = 100

    def is_legal(self, state: GameState, config: RefereeConfig) -> bool:
        raise NotImplementedError

    def execute(self, state: GameState, config: RefereeConfig) -> tuple[GameState, list[Event]]:
        raise NotImplementedError

    @property
    def name(self) -> str:
        return type(self).__name__

    def to_dict(self) -> dict[str, object]:
        return {"action": self.name, **dataclasses.asdict(self)}


def _set_mode(state: GameState, mode: PlayMode, **changes: object) -> GameState:
    return evolve(state, mode=mode, mode_s=0.0, **changes)  # type: ignore[arg-type]


@dataclass(frozen=True, slots=True)
class AwardGoal(Action):
    """Count a goal for `team`; the team that conceded kicks off."""

    priority: ClassVar[int] = 10
    team: str

    def is_legal(self, state: GameState, config: RefereeConfig) -> bool:
        return state.mode is PlayMode.PLAYING

    def execute(self, state: GameState, config: RefereeConfig) -> tuple[GameState, list[Event]]:
        home = state.home_score + (self.team == "home")
        away = state.away_score + (self.team == "away")
        new = evolve(state, home_score=home, away_score=away)
        placed, events = PlaceForKickOff(other(self.team)).execute(new, config)
        return placed, [GoalScored(state.time_s, self.team, home, away), *events]


@dataclass(frozen=True, slots=True)
class PlaceForKickOff(Action):
    """Robots and ball to kick-off spots; SET until play resumes."""

    priority: ClassVar[int] = 30
    team: str

    def is_legal(self, state: GameState, config: RefereeConfig) -> bool:
        return state.mode in (PlayMode.INITIAL, PlayMode.PLAYING, PlayMode.READY)

    def execute(self, state: GameState, config: RefereeConfig) -> tuple[GameState, list[Event]]:
        new = _set_mode(
            state,
            PlayMode.SET,
            kicking_team=self.team,
            ball_anchor=(0.0, 0.0, state.time_s),
            push_s=tuple(0.0 for _ in state.push_s),
            defend_s=tuple(0.0 for _ in state.defend_s),
        )
        return new, [KickOffAwarded(state.time_s, self.team)]


@dataclass(frozen=True, slots=True)
class StartPlay(Action):
    priority: ClassVar[int] = 50

    def is_legal(self, state: GameState, config: RefereeConfig) -> bool:
        return state.mode is PlayMode.SET and state.mode_s >= config.set_s - TIME_EPS_S

    def execute(self, state: GameState, config: RefereeConfig) -> tuple[GameState, list[Event]]:
        return _set_mode(state, PlayMode.PLAYING), [PlayStarted(state.time_s)]


@dataclass(frozen=True, slots=True)
class EndHalf(Action):
    """Half time: ends are changed, the other team kicks off the next half."""

    priority: ClassVar[int] = 20

    def is_legal(self, state: GameState, config: RefereeConfig) -> bool:
        return state.half < config.halves and state.clock_s >= config.half_s - TIME_EPS_S

    def execute(self, state: GameState, config: RefereeConfig) -> tuple[GameState, list[Event]]:
        first = config.first_kickoff
        kicker = first if (state.half + 1) % 2 == 1 else other(first)
        new = evolve(state, half=state.half + 1, clock_s=0.0, home_side=-state.home_side)
        placed, events = PlaceForKickOff(kicker).execute(evolve(new, mode=PlayMode.READY), config)
        return placed, [HalfTimeReached(state.time_s, state.home_score, state.away_score), *events]


@dataclass(frozen=True, slots=True)
class EndMatch(Action):
    priority: ClassVar[int] = 20

    def is_legal(self, state: GameState, config: RefereeConfig) -> bool:
        return (
            state.half >= config.halves
            and state.clock_s >= config.half_s - TIME_EPS_S
            and state.mode is not PlayMode.FINISHED
        )

    def execute(self, state: GameState, config: RefereeConfig) -> tuple[GameState, list[Event]]:
        new = _set_mode(state, PlayMode.FINISHED)
        return new, [FullTimeReached(state.time_s, state.home_score, state.away_score)]


def _set_robot(values: tuple, robot: int, value: object) -> tuple:
    return tuple(value if k == robot else v for k, v in enumerate(values))


@dataclass(frozen=True, slots=True)
class PenaliseRobot(Action):
    """Remove a robot for `RefereeConfig.penalty_s`; it returns at a legal spot."""

    priority: ClassVar[int] = 40
    robot: int
    reason: str

    def is_legal(self, state: GameState, config: RefereeConfig) -> bool:
        return state.mode is PlayMode.PLAYING and not state.penalised[self.robot]

    def execute(self, state: GameState, config: RefereeConfig) -> tuple[GameState, list[Event]]:
        new = evolve(
            state,
            penalised=_set_robot(state.penalised, self.robot, True),
            penalty_s=_set_robot(state.penalty_s, self.robot, config.penalty_s),
            push_s=_set_robot(state.push_s, self.robot, 0.0),
            defend_s=_set_robot(state.defend_s, self.robot, 0.0),
        )
        event = RobotPenalised(
            state.time_s, self.robot, state.team_of(self.robot), self.reason, config.penalty_s
        )
        return new, [event]


@dataclass(frozen=True, slots=True)
class ReleaseRobot(Action):
    """A penalised robot whose time is up returns to the field."""

    priority: ClassVar[int] = 45
    robot: int

    def is_legal(self, state: GameState, config: RefereeConfig) -> bool:
        return state.penalised[self.robot] and state.penalty_s[self.robot] <= TIME_EPS_S

    def execute(self, state: GameState, config: RefereeConfig) -> tuple[GameState, list[Event]]:
        new = evolve(state, penalised=_set_robot(state.penalised, self.robot, False))
        return new, [PenaltyEnded(state.time_s, self.robot, state.team_of(self.robot))]


@dataclass(frozen=True, slots=True)
class RepositionBall(Action):
    """Move the ball to a spot (stuck ball, ball out of the field)."""

    priority: ClassVar[int] = 47
    x_m: float
    y_m: float
    reason: str

    def is_legal(self, state: GameState, config: RefereeConfig) -> bool:
        return state.mode is PlayMode.PLAYING

    def execute(self, state: GameState, config: RefereeConfig) -> tuple[GameState, list[Event]]:
        new = evolve(state, ball_anchor=(self.x_m, self.y_m, state.time_s))
        return new, [BallRepositioned(state.time_s, self.x_m, self.y_m, self.reason)]
