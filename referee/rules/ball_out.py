"""Ball out: a ball that leaves the carpet (not into a goal) goes to the nearest point inside."""

from __future__ import annotations

from referee.actions import Action, RepositionBall
from referee.geometry import in_goal_box, nearest_inside, on_carpet
from referee.snapshot import Snapshot
from referee.state import GameState, PlayMode, RefereeConfig


def propose(state: GameState, snap: Snapshot, config: RefereeConfig) -> list[Action]:
    f, x, y = snap.field, snap.ball_x_m, snap.ball_y_m
    if state.mode is not PlayMode.PLAYING or on_carpet(f, x, y) or in_goal_box(f, x, y):
        return []
    nx, ny = nearest_inside(f, x, y, 2 * snap.ball_radius_m)
    return [RepositionBall(nx, ny, "out")]
