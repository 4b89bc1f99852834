"""Kick-off at the start, resuming play after SET, half time with ends changed, full time."""

from __future__ import annotations

from referee.actions import Action, EndHalf, EndMatch, PlaceForKickOff, StartPlay
from referee.snapshot import Snapshot
from referee.state import TIME_EPS_S, GameState, PlayMode, RefereeConfig


def propose(state: GameState, snap: Snapshot, config: RefereeConfig) -> list[Action]:
    if state.mode is PlayMode.INITIAL:
        return [PlaceForKickOff(config.first_kickoff)]
    actions: list[Action] = []
    if state.mode is PlayMode.SET and state.mode_s >= config.set_s - TIME_EPS_S:
        actions.append(StartPlay())
    if state.clock_s >= config.half_s - TIME_EPS_S:
        actions.append(EndHalf() if state.half < config.halves else EndMatch())
    return actions
