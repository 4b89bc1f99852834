"""`legged paper sweep` (section 5, Figures 13-15): simulated observations on a grid.

Robot and ball at every 150 mm of the central 1500 x 2400 mm area (11 x 17 = 187 points),
the robot's heading every 15 degrees (24), robot and ball never at the same point:
187 x 186 x 24 = 834,768 observations, the paper's count. Each observation is what the robot
would see looking in every direction: a landmark is in its direction bin when within +-90
degrees of the body axis and in range, else "o"; no other robots. Then:

- coverage: the share that reaches a leaf of the Experiment-2 action tree (paper: 39 %);
- Figure 14: among those, how many attributes (the ball included) the path tests;
- Figure 15: each prediction tree's success: the trainer's action is applied kinematically
  (the macro action's walk for 4.8 s, the ball still) and the tree's most probable next
  direction is compared with the one observed from the new pose.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from agents.macros import ACTION_S, FORWARD_MPS, MACRO_WALKS
from agents.percepts import MacroAction
from agents.teacher import EXP2_ACTIONS, correct_many
from agents.tree.prediction import ACTION_ATTRIBUTE, TreeSet
from agents.tree.propagate import CompiledTree
from agents.tree.quantise import (
    ATTRIBUTES,
    BALL_EDGES_DEG,
    LANDMARK_EDGES_DEG,
    NEAR_DEPRESSION_DEG,
    team_landmarks,
    values_of,
)
from league.config import MatchConfig

STEP_M, HALF_X_M, HALF_Y_M, HEADINGS = 0.15, 1.2, 0.75, 24
TARGET = "yellow"


@dataclass(frozen=True)
class Grid:
    """The sweep's observations as flat arrays, one entry per observation."""

    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    ball_x: np.ndarray
    ball_y: np.ndarray

    @classmethod
    def paper(cls) -> Grid:
        xs = np.round(np.arange(-HALF_X_M, HALF_X_M + 1e-9, STEP_M), 6)
        ys = np.round(np.arange(-HALF_Y_M, HALF_Y_M + 1e-9, STEP_M), 6)
        px, py = (a.ravel() for a in np.meshgrid(xs, ys, indexing="ij"))
        r, b = np.nonzero(~np.eye(px.size, dtype=bool))  # robot and ball never at one point
        h = np.arange(HEADINGS) * (2 * math.pi / HEADINGS)
        ri, hi = np.repeat(r, HEADINGS), np.tile(np.arange(HEADINGS), r.size)
        bi = np.repeat(b, HEADINGS)
        return cls(px[ri], py[ri], h[hi], px[bi], py[bi])

    def __len__(self) -> int:
        return self.x.size


def sight_lines(
    config: MatchConfig,
    x: np.ndarray,
    y: np.ndarray,
    heading: np.ndarray,
    ball_x: np.ndarray,
    ball_y: np.ndarray,
) -> dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Per attribute: body-relative bearing (deg), visible (within +-90 deg and in range),
    and depression below the horizontal (deg), seen from each pose's camera."""
    f, cam = config.field, config.camera
    nose = config.robot.nose_offset_m
    cx, cy = x + nose * np.cos(heading), y + nose * np.sin(heading)
    names = team_landmarks(f, TARGET)
    where = {names[lm.name]: lm for lm in f.landmarks()}
    out = {}
    for attr in ATTRIBUTES:
        tx: np.ndarray | float
        ty: np.ndarray | float
        if attr == "ball":
            tx, ty, reach, z = ball_x, ball_y, cam.range_ball_m, config.ball.radius_m
        else:
            lm = where[attr]
            tx, ty, z = lm.x_m, lm.y_m, lm.height_m / 2
            reach = cam.range_goal_m if lm.kind == "goal" else cam.range_pole_m
        dist = np.hypot(tx - cx, ty - cy)
        bearing = np.degrees(
            np.remainder(np.arctan2(ty - cy, tx - cx) - heading + np.pi, 2 * np.pi) - np.pi
        )
        visible = (np.abs(bearing) <= 90.0) & (dist <= reach)
        out[attr] = (bearing, visible, np.degrees(np.arctan2(cam.height_m - z, dist)))
    return out


def direction_codes(
    config: MatchConfig,
    x: np.ndarray,
    y: np.ndarray,
    heading: np.ndarray,
    ball_x: np.ndarray,
    ball_y: np.ndarray,
) -> np.ndarray:
    """(N, 9) indices into values_of(attr) for ATTRIBUTES, seen from each pose."""
    lines = sight_lines(config, x, y, heading, ball_x, ball_y)
    out = np.empty((x.size, len(ATTRIBUTES)), dtype=np.int16)
    for k, attr in enumerate(ATTRIBUTES):
        bearing, visible, depression = lines[attr]
        missing = len(values_of(attr)) - 1  # "o" is last
        if attr == "ball":
            k_bin = sum((bearing <= e).astype(np.int16) for e in BALL_EDGES_DEG)
            k_bin = np.where(depression > NEAR_DEPRESSION_DEG, k_bin, k_bin + 5)
        else:
            k_bin = sum((bearing <= e).astype(np.int16) for e in LANDMARK_EDGES_DEG)
        out[:, k] = np.where(visible, k_bin, missing)
    return out


def raw_columns(config: MatchConfig, grid: Grid) -> dict[str, np.ndarray]:
    """The C4.5 tree's inputs: `{attr}_deg` bearings (NaN: not visible) and `ball_near`."""
    lines = sight_lines(config, grid.x, grid.y, grid.heading, grid.ball_x, grid.ball_y)
    out = {f"{a}_deg": np.where(v, b, np.nan) for a, (b, v, _) in lines.items()}
    _b, v, depression = lines["ball"]
    out["ball_near"] = np.where(v, (depression > NEAR_DEPRESSION_DEG).astype(float), np.nan)
    return out


def move(grid: Grid, actions: np.ndarray, names: tuple[str, ...]) -> tuple[np.ndarray, ...]:
    """Pose after each action, walked kinematically for 4.8 s (the ball does not move)."""
    x, y, h = grid.x.copy(), grid.y.copy(), grid.heading.copy()
    for k, name in enumerate(names):
        sel = actions == k
        macro = MacroAction(name)
        if macro is MacroAction.TRACK_BALL:
            b = np.arctan2(grid.ball_y[sel] - y[sel], grid.ball_x[sel] - x[sel]) - h[sel]
            b = np.remainder(b + np.pi, 2 * np.pi) - np.pi
            turn = np.clip(b, -0.5 * ACTION_S, 0.5 * ACTION_S)
            dist = FORWARD_MPS * ACTION_S * np.maximum(0.0, np.cos(b))
            mid = h[sel] + turn / 2
            x[sel] += dist * np.cos(mid)
            y[sel] += dist * np.sin(mid)
            h[sel] += turn
            continue
        w = MACRO_WALKS[macro]
        turn = w.turn_radps * ACTION_S
        if abs(turn) < 1e-12:
            fx, fy = w.forward_mps * ACTION_S, 0.0
        else:  # a circular arc
            radius = w.forward_mps / w.turn_radps
            fx, fy = radius * math.sin(turn), radius * (1 - math.cos(turn))
        c, s = np.cos(h[sel]), np.sin(h[sel])
        x[sel] += fx * c - fy * s
        y[sel] += fx * s + fy * c
        h[sel] += turn
    return x, y, h


def _tree_codes(tree: CompiledTree, columns: dict[str, np.ndarray]) -> np.ndarray:
    """Translate global value indices into the tree's own value indices (-1: unseen)."""
    out = np.empty((len(next(iter(columns.values()))), len(tree.attributes)), dtype=np.int64)
    for k, attr in enumerate(tree.attributes):
        col = columns[attr]
        if attr == ACTION_ATTRIBUTE:
            table = np.array([tree.value_index[attr].get(a, -1) for a in EXP2_ACTIONS])
        else:
            table = np.array([tree.value_index[attr].get(v, -1) for v in values_of(attr)])
        out[:, k] = table[col]
    return out


def run_sweep(
    trees: TreeSet,
    config: MatchConfig | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> dict[str, Any]:
    config = config or MatchConfig()
    grid = Grid.paper()
    n = len(grid)
    steps = 3 + len(trees.predictions)
    tick = (lambda k: progress(k, steps)) if progress else (lambda k: None)
    now = direction_codes(config, grid.x, grid.y, grid.heading, grid.ball_x, grid.ball_y)
    tick(1)
    columns = {a: now[:, k] for k, a in enumerate(ATTRIBUTES)}
    action = CompiledTree(trees.action)
    codes = _tree_codes(action, columns)
    depth = action.depth_reached(codes)
    ratios = action.lookup(codes)
    decided = depth >= 0
    tick(2)
    goal_x = config.field.half_length_m
    acts = correct_many(
        grid.x, grid.y, grid.heading, grid.ball_x, grid.ball_y, goal_x, EXP2_ACTIONS
    )
    nx, ny, nh = move(grid, acts, EXP2_ACTIONS)
    nxt = direction_codes(config, nx, ny, nh, grid.ball_x, grid.ball_y)
    tick(3)
    columns[ACTION_ATTRIBUTE] = acts
    success = {}
    for k, (attr, tree) in enumerate(trees.predictions.items()):
        compiled = CompiledTree(tree)
        pred = compiled.lookup(_tree_codes(compiled, columns))
        fell_off = pred.sum(axis=1) == 0
        guess = np.array([values_of(attr).index(c) for c in compiled.classes])[pred.argmax(axis=1)]
        actual = nxt[:, ATTRIBUTES.index(attr)]
        success[attr] = float(np.mean((guess == actual) & ~fell_off))
        tick(4 + k)
    needed = np.bincount(depth[decided], minlength=len(ATTRIBUTES) + 1)
    total = max(int(decided.sum()), 1)
    agree = np.flatnonzero(decided)
    action_index = np.array(
        [EXP2_ACTIONS.index(c) if c in EXP2_ACTIONS else -1 for c in action.classes]
    )
    chosen = action_index[ratios[agree].argmax(axis=1)]
    return {
        "observations": n,
        "decided": int(decided.sum()),
        "coverage": float(decided.mean()),
        "decided_above_threshold": int((ratios.max(axis=1) > 0.6).sum()),
        "landmarks_needed": {
            str(k): float(needed[k] / total) for k in range(1, len(needed)) if needed[k]
        },
        "prediction_success": success,
        "teacher_agreement": float(np.mean(chosen == acts[agree])) if agree.size else 0.0,
    }
