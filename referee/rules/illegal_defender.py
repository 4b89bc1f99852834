"""Illegal defender: a field player (not the goalie) standing in its own penalty area for
more than `defender_grace_s` is penalised (only the goalie may defend there)."""

from __future__ import annotations

from typing import Any

from referee.actions import Action, PenaliseRobot
from referee.geometry import in_penalty_area
from referee.snapshot import Snapshot
from referee.state import TIME_EPS_S, GameState, PlayMode, RefereeConfig


def _defending(state: GameState, snap: Snapshot) -> set[int]:
    """Field players (not number 0) on the field and inside their own penalty area."""
    out = set()
    size = state.team_size
    for k, (x, y) in enumerate(snap.robots[:, :2].tolist()):  # floats once
        if k % size == 0 or state.penalised[k]:
            continue
        own_goal = -state.home_side if k < size else state.home_side  # -attack side
        if in_penalty_area(snap.field, x, y, own_goal):
            out.add(k)
    return out


def track(state: GameState, snap: Snapshot, dt_s: float, config: RefereeConfig) -> dict[str, Any]:
    if state.mode is not PlayMode.PLAYING or not state.defend_s:
        return {}
    inside = _defending(state, snap)
    if not inside and not any(state.defend_s):
        return {}  # nothing to count and nothing to reset
    return {
        "defend_s": tuple(t + dt_s if k in inside else 0.0 for k, t in enumerate(state.defend_s))
    }


def propose(state: GameState, snap: Snapshot, config: RefereeConfig) -> list[Action]:
    if state.mode is not PlayMode.PLAYING:
        return []
    return [
        PenaliseRobot(k, "illegal_defender")
        for k, t in enumerate(state.defend_s)
        if t >= config.defender_grace_s - TIME_EPS_S
    ]
