"""Ball stuck: no progress (the ball staying within `stuck_progress_m`) for `stuck_s` of
play -> the ball to the nearest free spot, or a kick-off restart (configurable)."""

from __future__ import annotations

import math
from typing import Any

from referee.actions import Action, PlaceForKickOff, RepositionBall
from referee.geometry import nearest_free_spot
from referee.snapshot import Snapshot
from referee.state import TIME_EPS_S, GameState, PlayMode, RefereeConfig, other


def track(state: GameState, snap: Snapshot, dt_s: float, config: RefereeConfig) -> dict[str, Any]:
    ax, ay, _ = state.ball_anchor
    if state.mode is not PlayMode.PLAYING:
        return {"ball_anchor": (snap.ball_x_m, snap.ball_y_m, state.time_s)}
    if math.hypot(snap.ball_x_m - ax, snap.ball_y_m - ay) > config.stuck_progress_m:
        return {"ball_anchor": (snap.ball_x_m, snap.ball_y_m, state.time_s)}
    return {}


def propose(state: GameState, snap: Snapshot, config: RefereeConfig) -> list[Action]:
    if (
        state.mode is not PlayMode.PLAYING
        or state.time_s - state.ball_anchor[2] < config.stuck_s - TIME_EPS_S
    ):
        return []
    if config.stuck_restart == "kick_off":
        return [PlaceForKickOff(other(state.kicking_team))]
    active = snap.robots[[not p for p in state.penalised]] if len(state.penalised) else snap.robots
    x, y = nearest_free_spot(
        snap.ball_x_m, snap.ball_y_m, active, 0.35, 2 * config.stuck_progress_m
    )
    return [RepositionBall(x, y, "stuck")]
