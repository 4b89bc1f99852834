"""Penalty time: a penalised robot's time runs down while play runs; then it returns."""

from __future__ import annotations

from typing import Any

from referee.actions import Action, ReleaseRobot
from referee.snapshot import Snapshot
from referee.state import TIME_EPS_S, GameState, PlayMode, RefereeConfig


def track(state: GameState, snap: Snapshot, dt_s: float, config: RefereeConfig) -> dict[str, Any]:
    if state.mode is not PlayMode.PLAYING or not any(state.penalised):
        return {}
    return {
        "penalty_s": tuple(
            max(0.0, t - dt_s) if p else t
            for p, t in zip(state.penalised, state.penalty_s, strict=True)
        )
    }


def propose(state: GameState, snap: Snapshot, config: RefereeConfig) -> list[Action]:
    if not any(state.penalised):
        return []
    return [
        ReleaseRobot(k)
        for k, (p, t) in enumerate(zip(state.penalised, state.penalty_s, strict=True))
        if p and t <= TIME_EPS_S
    ]
