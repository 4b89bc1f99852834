"""The trainer of the paper's direct teaching: orders one macro action from ground truth.

It sees the truth through its own explicit channel (`TeachingTruth`), never an agent's
Observation, and orders the action a human trainer would to push the ball into the target
goal. A configurable share of orders are mistakes (a random other action), marked so they
can be dropped from the action tree's data as in the paper.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

EXP1_ACTIONS = ("forward", "left_forward", "right_forward")
EXP2_ACTIONS = (*EXP1_ACTIONS, "rotate_left", "rotate_right", "track_ball")
STRAIGHT_RAD = math.radians(12.0)  # within this, walk straight
ALIGNED_RAD = math.radians(40.0)  # robot -> ball within this of ball -> goal: behind the ball
ROTATE_RAD = math.radians(60.0)  # beyond this, turn on the spot (experiment 2)
BEHIND_M = 0.25  # aim point behind the ball while going around it
DRIBBLE_M = 0.5  # track the ball when behind it and this close (experiment 2)
FLANK_M = 0.3  # pass the ball this far to its side when in front of it


@dataclass(frozen=True, slots=True)
class TeachingTruth:
    """Ground truth for the trainer: robot pose, ball, the target goal's centre. SI units."""

    x_m: float
    y_m: float
    angle_rad: float
    ball_x_m: float
    ball_y_m: float
    goal_x_m: float
    goal_y_m: float = 0.0


def _wrap(a: float) -> float:
    return math.remainder(a, 2 * math.pi)


class Teacher:
    """Orders one of `actions` (experiment 1's three or experiment 2's six)."""

    def __init__(
        self, actions: tuple[str, ...], mistake_rate: float, rng: np.random.Generator
    ) -> None:
        if not 0.0 <= mistake_rate < 1.0:
            raise ValueError(f"mistake_rate: expected 0 <= p < 1, got {mistake_rate!r}")
        unknown = set(actions) - set(EXP2_ACTIONS)
        if unknown or not set(EXP1_ACTIONS) <= set(actions):
            raise ValueError(f"actions: expected experiment 1 or 2 actions, got {actions!r}")
        self.actions, self.mistake_rate, self.rng = tuple(actions), mistake_rate, rng

    def correct(self, t: TeachingTruth) -> str:
        """The right order for this situation."""
        to_ball = math.atan2(t.ball_y_m - t.y_m, t.ball_x_m - t.x_m)
        dist = math.hypot(t.ball_x_m - t.x_m, t.ball_y_m - t.y_m)
        to_goal = math.atan2(t.goal_y_m - t.ball_y_m, t.goal_x_m - t.ball_x_m)
        aligned = abs(_wrap(to_ball - to_goal)) < ALIGNED_RAD
        if aligned:
            target = to_ball
        else:  # go around: behind the ball on the ball-goal line, past its flank if in front
            ux, uy = math.cos(to_goal), math.sin(to_goal)
            rx, ry = t.x_m - t.ball_x_m, t.y_m - t.ball_y_m
            px, py = t.ball_x_m - BEHIND_M * ux, t.ball_y_m - BEHIND_M * uy
            if rx * ux + ry * uy > -FLANK_M / 2:
                side = 1.0 if ux * ry - uy * rx >= 0 else -1.0
                px, py = t.ball_x_m - side * FLANK_M * uy, t.ball_y_m + side * FLANK_M * ux
            target = math.atan2(py - t.y_m, px - t.x_m)
        bearing = _wrap(target - t.angle_rad)
        six = "rotate_left" in self.actions
        if six and abs(bearing) > ROTATE_RAD:
            return "rotate_left" if bearing > 0 else "rotate_right"
        if six and aligned and dist < DRIBBLE_M and abs(bearing) < ALIGNED_RAD:
            return "track_ball"
        if abs(bearing) < STRAIGHT_RAD:
            return "forward"
        return "left_forward" if bearing > 0 else "right_forward"

    def order(self, t: TeachingTruth) -> tuple[str, bool]:
        """(action, mistake): the right order, or with `mistake_rate` a random other one."""
        right = self.correct(t)
        if self.rng.random() < self.mistake_rate:
            others = [a for a in self.actions if a != right]
            return others[int(self.rng.integers(len(others)))], True
        return right, False


def correct_many(
    x: np.ndarray,
    y: np.ndarray,
    angle: np.ndarray,
    ball_x: np.ndarray,
    ball_y: np.ndarray,
    goal_x: float,
    actions: tuple[str, ...],
    goal_y: float = 0.0,
) -> np.ndarray:
    """`Teacher.correct` for many situations at once: indices into `actions`."""
    to_ball = np.arctan2(ball_y - y, ball_x - x)
    dist = np.hypot(ball_x - x, ball_y - y)
    to_goal = np.arctan2(goal_y - ball_y, goal_x - ball_x)
    aligned = np.abs(np.remainder(to_ball - to_goal + np.pi, 2 * np.pi) - np.pi) < ALIGNED_RAD
    ux, uy = np.cos(to_goal), np.sin(to_goal)
    rx, ry = x - ball_x, y - ball_y
    side = np.where(ux * ry - uy * rx >= 0, 1.0, -1.0)
    in_front = rx * ux + ry * uy > -FLANK_M / 2
    px = np.where(in_front, ball_x - side * FLANK_M * uy, ball_x - BEHIND_M * ux)
    py = np.where(in_front, ball_y + side * FLANK_M * ux, ball_y - BEHIND_M * uy)
    target = np.where(aligned, to_ball, np.arctan2(py - y, px - x))
    bearing = np.remainder(target - angle + np.pi, 2 * np.pi) - np.pi
    index = {a: k for k, a in enumerate(actions)}
    out = np.where(
        np.abs(bearing) < STRAIGHT_RAD,
        index["forward"],
        np.where(bearing > 0, index["left_forward"], index["right_forward"]),
    )
    if "rotate_left" in index:
        dribble = aligned & (dist < DRIBBLE_M) & (np.abs(bearing) < ALIGNED_RAD)
        out = np.where(dribble, index["track_ball"], out)
        rotate = np.where(bearing > 0, index["rotate_left"], index["rotate_right"])
        out = np.where(np.abs(bearing) > ROTATE_RAD, rotate, out)
    return out
