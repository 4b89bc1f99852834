"""Referee: game state and play modes, one module per rule, and the referee combining them."""

from referee.actions import Action, PlaceForKickOff
from referee.events import Event
from referee.kickoff import kickoff_poses
from referee.referee import Referee
from referee.snapshot import Snapshot
from referee.state import GameState, PlayMode, RefereeConfig, RuleSpec

__all__ = [
    "Action",
    "Event",
    "GameState",
    "PlaceForKickOff",
    "PlayMode",
    "Referee",
    "RefereeConfig",
    "RuleSpec",
    "Snapshot",
    "kickoff_poses",
]
