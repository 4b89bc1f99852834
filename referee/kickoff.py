"""Legal kick-off spots for every robot and the ball (what assistant referees did by hand)."""

from __future__ import annotations

import math

from physics.field import FieldSpec


def kickoff_poses(
    field: FieldSpec, team_size: int, attack_side: int, kicking: bool
) -> list[tuple[float, float, float]]:
    """Poses (x_m, y_m, angle_rad) for one team's robots: goalie first, then field players.

    The goalie stands on its goal line; the kicking team's first field player behind the
    ball, the others spread in their own half, all facing the goal they attack.
    """
    own = -attack_side
    facing = 0.0 if attack_side > 0 else math.pi
    hl = field.half_length_m
    poses = [(own * (hl - 0.12), 0.0, facing)]
    spots = [(0.25, 0.0), (0.55, 0.45), (0.55, -0.45), (0.85, 0.0), (0.85, 0.6)]
    if not kicking:
        spots = [(0.45, 0.0), (0.55, 0.45), (0.55, -0.45), (0.85, 0.0), (0.85, 0.6)]
    for depth, y in spots[: team_size - 1]:
        poses.append((own * depth, y * attack_side, facing))
    return poses
