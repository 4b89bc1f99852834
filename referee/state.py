"""Game state: play mode, half, clock, score, kicking team, and which end each team attacks."""

from __future__ import annotations

import enum
from dataclasses import dataclass


class PlayMode(enum.Enum):
    INITIAL = "initial"
    READY = "ready"
    SET = "set"
    PLAYING = "playing"
    FINISHED = "finished"


TEAMS = ("home", "away")


def other(team: str) -> str:
    return "away" if team == "home" else "home"


@dataclass(frozen=True, slots=True)
class RefereeConfig:
    """Rule figures. SI units; game time."""

    half_s: float = 600.0  # two 10-minute halves
    halves: int = 2
    set_s: float = 2.0  # robots stand still in SET before play resumes; clock stopped
    first_kickoff: str = "home"


@dataclass(frozen=True, slots=True)
class GameState:
    """The referee's ground truth about the game."""

    mode: PlayMode = PlayMode.INITIAL
    half: int = 1
    clock_s: float = 0.0  # game time played in this half (stopped outside PLAYING)
    time_s: float = 0.0  # match time since start, always running
    mode_s: float = 0.0  # time spent in the current mode
    home_score: int = 0
    away_score: int = 0
    kicking_team: str = "home"
    home_side: int = 1  # +1: home attacks the +x goal; -1 after ends are changed

    def score(self, team: str) -> int:
        return self.home_score if team == "home" else self.away_score

    def attack_side(self, team: str) -> int:
        """+1 when `team` attacks the +x goal now."""
        return self.home_side if team == "home" else -self.home_side
