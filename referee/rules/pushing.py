"""Pushing and charging: a robot in contact with an opponent, walking into it, for `push_s`
is penalised for pushing; walking into the goalie inside its own penalty area faster than
`charge_speed_mps` is charging, penalised at once. Contacts and impulses come from physics."""

from __future__ import annotations

import math
from typing import Any

from referee.actions import Action, PenaliseRobot
from referee.geometry import in_penalty_area
from referee.snapshot import Snapshot
from referee.state import TIME_EPS_S, GameState, PlayMode, RefereeConfig

_last: list = [None, None, None]  # snapshot, key, result: track and propose share one look


def _pushes(state: GameState, snap: Snapshot, config: RefereeConfig) -> tuple[set[int], set[int]]:
    """Robots pushing an opponent now, and robots charging a goalie now."""
    key = (state.penalised, state.home_side, id(config))
    if _last[0] is snap and _last[1] == key:
        return _last[2]
    if not snap.contacts:  # the common case: nobody touches anybody
        result: tuple[set[int], set[int]] = (set(), set())
        _last[:] = [snap, key, result]
        return result
    result = _look(state, snap, config)
    _last[:] = [snap, key, result]
    return result


def _look(state: GameState, snap: Snapshot, config: RefereeConfig) -> tuple[set[int], set[int]]:
    pushing: set[int] = set()
    charging: set[int] = set()
    for i, j, impulse in snap.contacts:
        if state.team_of(i) == state.team_of(j) or impulse < config.push_impulse_ns:
            continue
        for a, b in ((i, j), (j, i)):
            if state.penalised[a] or state.penalised[b]:
                continue
            dx, dy = snap.robots[b, 0] - snap.robots[a, 0], snap.robots[b, 1] - snap.robots[a, 1]
            norm = math.hypot(dx, dy) or 1.0
            approach = (snap.robots[a, 3] * dx + snap.robots[a, 4] * dy) / norm
            if approach < config.push_speed_mps:
                continue
            pushing.add(a)
            goal_side = -state.attack_side(state.team_of(b))
            keeper = state.number_of(b) == 0
            if (
                keeper
                and approach >= config.charge_speed_mps
                and in_penalty_area(snap.field, snap.robots[b, 0], snap.robots[b, 1], goal_side)
            ):
                charging.add(a)
    return pushing, charging


def track(state: GameState, snap: Snapshot, dt_s: float, config: RefereeConfig) -> dict[str, Any]:
    if state.mode is not PlayMode.PLAYING or not state.push_s:
        return {}
    pushing, _ = _pushes(state, snap, config)
    if not pushing and not any(state.push_s):
        return {}  # nothing to count and nothing to reset
    return {"push_s": tuple(t + dt_s if k in pushing else 0.0 for k, t in enumerate(state.push_s))}


def propose(state: GameState, snap: Snapshot, config: RefereeConfig) -> list[Action]:
    if state.mode is not PlayMode.PLAYING or not state.push_s:
        return []
    _, charging = _pushes(state, snap, config)
    out: list[Action] = [PenaliseRobot(k, "charging_goalie") for k in sorted(charging)]
    out += [
        PenaliseRobot(k, "pushing")
        for k, t in enumerate(state.push_s)
        if t >= config.push_s - TIME_EPS_S and k not in charging
    ]
    return out
