"""Walk velocities of the paper's macro actions (DESIGN.md section 4).

The paper gives only the forward action (about 0.45 m in 4.8 s); the others are our
estimates, written in docs/paper-notes.md. Track-ball turns toward the ball's last bearing.
"""

from __future__ import annotations

import math

from agents.percepts import MacroAction, Observation, Walk

ACTION_S = 4.8  # four walk cycles
FORWARD_MPS = 0.45 / ACTION_S
DIAGONAL_TURN_RADPS = math.radians(30.0) / ACTION_S  # left/right-forward: 30 deg per action
ROTATE_RADPS = math.radians(45.0) / ACTION_S  # rotate: 45 deg per action

MACRO_WALKS: dict[MacroAction, Walk] = {
    MacroAction.FORWARD: Walk(FORWARD_MPS, 0.0, 0.0),
    MacroAction.LEFT_FORWARD: Walk(0.8 * FORWARD_MPS, 0.0, DIAGONAL_TURN_RADPS),
    MacroAction.RIGHT_FORWARD: Walk(0.8 * FORWARD_MPS, 0.0, -DIAGONAL_TURN_RADPS),
    MacroAction.ROTATE_LEFT: Walk(0.0, 0.0, ROTATE_RADPS),
    MacroAction.ROTATE_RIGHT: Walk(0.0, 0.0, -ROTATE_RADPS),
    MacroAction.STOP: Walk(),
}


def walk_for(walk: Walk | MacroAction, obs: Observation) -> Walk:
    """The body-frame walk a command asks for, given what the robot sees now."""
    if isinstance(walk, Walk):
        return walk
    if walk is MacroAction.TRACK_BALL:
        ball = obs.find("ball")
        if ball is None:
            return Walk(0.0, 0.0, ROTATE_RADPS)
        turn = max(-0.5, min(0.5, 1.5 * ball.bearing_rad))
        return Walk(FORWARD_MPS * max(0.0, math.cos(ball.bearing_rad)), 0.0, turn)
    return MACRO_WALKS[walk]
