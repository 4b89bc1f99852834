"""Game state: play mode, half, clock, score, kicking team, and which end each team attacks."""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Any, NamedTuple


class PlayMode(enum.Enum):
    INITIAL = "initial"
    READY = "ready"
    SET = "set"
    PLAYING = "playing"
    FINISHED = "finished"


TEAMS = ("home", "away")
# Game time adds up in float steps; comparisons allow this much so that a limit is reached
# at the same game time however the time is chopped (0.1 s steps or 0.05 s steps).
TIME_EPS_S = 1e-6


def other(team: str) -> str:
    return "away" if team == "home" else "home"


@dataclass(frozen=True, slots=True)
class RuleSpec:
    """Rule figures. SI units; game time. Values the 1999 rule text would fix are
    documented estimates (docs/rules.md). A match config sets them in its [referee] table."""

    penalty_s: float = 30.0  # a penalised robot is off the field this long (playing time)
    stuck_s: float = 20.0  # ball stuck: no progress for this long ...
    stuck_progress_m: float = 0.15  # ... where progress is moving this far
    stuck_restart: str = "reposition"  # or "kick_off"
    push_s: float = 2.0  # pushing: pushing an opponent this long
    push_speed_mps: float = 0.03  # towards the opponent, in contact, at least this fast
    push_impulse_ns: float = 0.002  # and with at least this contact impulse per physics step
    charge_speed_mps: float = 0.08  # charging the goalie in its penalty area: at once
    defender_grace_s: float = 1.0  # illegal defender: a field player in its own area this long

    def __post_init__(self) -> None:
        if self.stuck_restart not in ("reposition", "kick_off"):
            expected = "'reposition' or 'kick_off'"
            raise ValueError(
                f"referee.stuck_restart: expected {expected}, got {self.stuck_restart!r}"
            )
        for name in ("penalty_s", "stuck_s", "stuck_progress_m", "push_s", "defender_grace_s"):
            if getattr(self, name) < 0:
                raise ValueError(
                    f"referee.{name}: expected a value >= 0, got {getattr(self, name)!r}"
                )


@dataclass(frozen=True, slots=True)
class RefereeConfig(RuleSpec):
    """The rule figures plus the match's timing."""

    half_s: float = 600.0  # two 10-minute halves
    halves: int = 2
    set_s: float = 2.0  # robots stand still in SET before play resumes; clock stopped
    first_kickoff: str = "home"


class GameState(NamedTuple):
    """The referee's ground truth about the game (immutable; `evolve` makes a changed copy).

    A named tuple rather than a frozen dataclass: the referee makes up to two new states
    every control period, and `_replace` is about twice as fast as a field-by-field copy.
    """

    mode: PlayMode = PlayMode.INITIAL
    half: int = 1
    clock_s: float = 0.0  # game time played in this half (stopped outside PLAYING)
    time_s: float = 0.0  # match time since start, always running
    mode_s: float = 0.0  # time spent in the current mode
    home_score: int = 0
    away_score: int = 0
    kicking_team: str = "home"
    home_side: int = 1  # +1: home attacks the +x goal; -1 after ends are changed
    # per robot, in the match's robot order (home_0.., away_0..):
    penalised: tuple[bool, ...] = ()
    penalty_s: tuple[float, ...] = ()  # remaining penalty time
    push_s: tuple[float, ...] = ()  # time spent pushing an opponent, continuously
    defend_s: tuple[float, ...] = ()  # time a field player has stood in its own penalty area
    ball_anchor: tuple[float, float, float] = (0.0, 0.0, 0.0)  # x, y, time of last progress

    @property
    def team_size(self) -> int:
        return len(self.penalised) // 2

    def team_of(self, robot: int) -> str:
        return "home" if robot < self.team_size else "away"

    def number_of(self, robot: int) -> int:
        return robot % self.team_size

    def score(self, team: str) -> int:
        return self.home_score if team == "home" else self.away_score

    def attack_side(self, team: str) -> int:
        """+1 when `team` attacks the +x goal now."""
        return self.home_side if team == "home" else -self.home_side


def evolve(state: GameState, **changes: Any) -> GameState:
    """A copy of `state` with `changes` (an unknown field name raises ValueError)."""
    return state._replace(**changes)
