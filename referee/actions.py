"""Referee decisions (imperative). Each checks its legality and returns the new state.

`PlaceForKickOff` also tells the match loop to put robots and ball on their kick-off spots;
the referee never touches the world itself.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import ClassVar

from referee.events import (
    Event,
    FullTimeReached,
    GoalScored,
    HalfTimeReached,
    KickOffAwarded,
    PlayStarted,
)
from referee.state import GameState, PlayMode, RefereeConfig, other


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


def _set_mode(state: GameState, mode: PlayMode, **changes: object) -> GameState:
    return dataclasses.replace(state, mode=mode, mode_s=0.0, **changes)  # type: ignore[arg-type]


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
        new = dataclasses.replace(state, home_score=home, away_score=away)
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
        new = _set_mode(state, PlayMode.SET, kicking_team=self.team)
        return new, [KickOffAwarded(state.time_s, self.team)]


@dataclass(frozen=True, slots=True)
class StartPlay(Action):
    priority: ClassVar[int] = 50

    def is_legal(self, state: GameState, config: RefereeConfig) -> bool:
        return state.mode is PlayMode.SET and state.mode_s >= config.set_s

    def execute(self, state: GameState, config: RefereeConfig) -> tuple[GameState, list[Event]]:
        return _set_mode(state, PlayMode.PLAYING), [PlayStarted(state.time_s)]


@dataclass(frozen=True, slots=True)
class EndHalf(Action):
    """Half time: ends are changed, the other team kicks off the next half."""

    priority: ClassVar[int] = 20

    def is_legal(self, state: GameState, config: RefereeConfig) -> bool:
        return state.half < config.halves and state.clock_s >= config.half_s

    def execute(self, state: GameState, config: RefereeConfig) -> tuple[GameState, list[Event]]:
        first = config.first_kickoff
        kicker = first if (state.half + 1) % 2 == 1 else other(first)
        new = dataclasses.replace(
            state, half=state.half + 1, clock_s=0.0, home_side=-state.home_side
        )
        placed, events = PlaceForKickOff(kicker).execute(
            dataclasses.replace(new, mode=PlayMode.READY), config
        )
        return placed, [HalfTimeReached(state.time_s, state.home_score, state.away_score), *events]


@dataclass(frozen=True, slots=True)
class EndMatch(Action):
    priority: ClassVar[int] = 20

    def is_legal(self, state: GameState, config: RefereeConfig) -> bool:
        return (
            state.half >= config.halves
            and state.clock_s >= config.half_s
            and state.mode is not PlayMode.FINISHED
        )

    def execute(self, state: GameState, config: RefereeConfig) -> tuple[GameState, list[Event]]:
        new = _set_mode(state, PlayMode.FINISHED)
        return new, [FullTimeReached(state.time_s, state.home_score, state.away_score)]
