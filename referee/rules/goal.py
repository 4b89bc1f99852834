"""Goal: the whole ball over the goal line inside the mouth."""

from __future__ import annotations

from referee.actions import Action, AwardGoal
from referee.snapshot import Snapshot
from referee.state import GameState, PlayMode


def propose(state: GameState, snap: Snapshot) -> list[Action]:
    if state.mode is not PlayMode.PLAYING:
        return []
    side = snap.field.in_goal(snap.ball_x_m, snap.ball_y_m, snap.ball_radius_m)
    if side == 0:
        return []
    # the goal at `side` is attacked by the team whose attack side equals it
    scorer = "home" if state.attack_side("home") == side else "away"
    return [AwardGoal(scorer)]
