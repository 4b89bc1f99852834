"""Direct teaching (paper section 4): place robot and ball, look around, the trainer
orders an action, the robot performs it (4.8 s), repeat. Sequences go to CSV.

Experiment 1: the ball before the target goal, the robot from one of three marks in
mid-field, five teachings per start (about 80 data). Experiment 2: six actions and many
placements over the field, 1,364 data, of which the trainer's mistakes are marked.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from agents.teacher import EXP1_ACTIONS, EXP2_ACTIONS, Teacher
from agents.tree.data import write_csv
from agents.tree.quantise import ATTRIBUTES
from league.config import MatchConfig
from league.paper.session import Session

BALL_EXP1 = (1.0, 0.0)  # the circle before the target goal
STARTS_EXP1 = {"center": (0.0, 0.0), "left": (0.0, 0.45), "right": (0.0, -0.45)}
RAW_COLUMNS = [f"{a}_deg" for a in ATTRIBUTES] + ["ball_near"]
HEADER = ["episode", "step", *ATTRIBUTES, "action", "mistake", *RAW_COLUMNS]
EXP2_MISTAKE_RATE = 1.0 - 856 / 1364  # the paper kept 856 of 1,364 data for the action tree


@dataclass(frozen=True)
class TeachingPlan:
    """Where and how long to teach; `legged teach --placements FILE.toml` overrides it."""

    experiment: int
    actions: tuple[str, ...]
    mistake_rate: float
    max_steps: int  # per episode
    target_rows: int | None  # stop at this many data (experiment 2)
    per_start: int = 5
    ball: tuple[float, float] = BALL_EXP1  # experiment 1: the ball before the target goal
    starts: tuple[tuple[str, float, float], ...] = tuple((k, *v) for k, v in STARTS_EXP1.items())
    jitter_m: float = 0.03  # hand-placement noise (std), position
    jitter_deg: float = 5.0  # and heading


PLACEMENT_KEYS = ("ball", "starts", "per_start", "max_steps", "mistake_rate", "target_rows",
                  "jitter_m", "jitter_deg")  # fmt: skip


def plan(
    experiment: int, overrides: dict[str, Any] | None = None, where: str = "placements"
) -> TeachingPlan:
    """The paper's plan for an experiment, with a placements table's changes validated."""
    if experiment == 1:
        base = TeachingPlan(1, EXP1_ACTIONS, 0.0, 8, None)
    elif experiment == 2:
        base = TeachingPlan(2, EXP2_ACTIONS, EXP2_MISTAKE_RATE, 6, 1364)
    else:
        raise ValueError(f"experiment: expected 1 or 2, got {experiment!r}")
    changes: dict[str, Any] = {}
    for key, value in (overrides or {}).items():
        if key not in PLACEMENT_KEYS:
            raise ValueError(
                f"{where}: {key}: unknown key (expected one of {', '.join(PLACEMENT_KEYS)})"
            )
        changes[key] = _placement_value(key, value, where)
    return dataclasses.replace(base, **changes)


def _placement_value(key: str, value: Any, where: str) -> Any:
    def point(v: Any, name: str) -> tuple[float, float]:
        ok = isinstance(v, list) and len(v) == 2 and all(isinstance(c, int | float) for c in v)
        if not ok or abs(v[0]) > 1.4 or abs(v[1]) > 0.9:
            raise ValueError(f"{where}: {name}: expected [x_m, y_m] on the carpet, got {v!r}")
        return float(v[0]), float(v[1])

    if key == "ball":
        return point(value, key)
    if key == "starts":
        if not isinstance(value, dict) or not value:
            raise ValueError(f"{where}: starts: expected a table of name = [x_m, y_m]")
        return tuple((str(k), *point(v, f"starts.{k}")) for k, v in value.items())
    if key in ("per_start", "max_steps", "target_rows"):
        if not isinstance(value, int) or isinstance(value, bool) or value < 1:
            raise ValueError(f"{where}: {key}: expected an integer >= 1, got {value!r}")
        return value
    if not isinstance(value, int | float) or isinstance(value, bool) or value < 0:
        raise ValueError(f"{where}: {key}: expected a number >= 0, got {value!r}")
    if key == "mistake_rate" and value >= 1:
        raise ValueError(f"{where}: mistake_rate: expected 0 <= p < 1, got {value!r}")
    return float(value)


def placements(p: TeachingPlan, rng: np.random.Generator):
    """(start name, robot pose, ball position) for each episode, without end for exp 2."""
    if p.experiment == 1:
        for name, x, y in p.starts:
            for _ in range(p.per_start):
                jitter = rng.normal(0.0, [p.jitter_m, p.jitter_m, math.radians(p.jitter_deg)])
                yield name, (x + jitter[0], y + jitter[1], jitter[2]), p.ball
        return
    while True:
        rx, ry = rng.uniform(-1.2, 1.2), rng.uniform(-0.75, 0.75)
        bx, by = rng.uniform(-1.1, 1.1), rng.uniform(-0.7, 0.7)
        if math.hypot(rx - bx, ry - by) < 0.3:
            continue
        yield "field", (rx, ry, rng.uniform(-math.pi, math.pi)), (bx, by)


def teach(
    experiment: int,
    out: str | Path | None,
    seed: int = 0,
    config: MatchConfig | None = None,
    progress: Callable[[int, int], None] | None = None,
    teaching: TeachingPlan | None = None,
) -> list[list[str]]:
    """Run the teaching of one experiment; returns the rows (and writes them as CSV)."""
    p = teaching or plan(experiment)
    rng = np.random.default_rng(seed)
    session_rng, teacher_rng, place_rng = rng.spawn(3)
    session = Session(config or MatchConfig(), session_rng)
    teacher = Teacher(p.actions, p.mistake_rate, teacher_rng)
    rows: list[list[str]] = []
    total = p.target_rows or len(p.starts) * p.per_start
    for episode, (_, pose, ball) in enumerate(placements(p, place_rng)):
        session.place(*pose, *ball)
        for step in range(p.max_steps):
            look = session.look_around()
            action, mistake = teacher.order(session.truth())
            rows.append(_row(episode, step, look, action, mistake))
            session.perform(action)
            if session.scored() or (p.target_rows and len(rows) >= p.target_rows):
                break
        if progress:
            progress(len(rows) if p.target_rows else episode + 1, total)
        if p.target_rows and len(rows) >= p.target_rows:
            break
    if out is not None:
        write_csv(out, HEADER, rows)
    return rows


def _row(episode: int, step: int, look, action: str, mistake: bool) -> list[str]:
    raw = []
    for a in ATTRIBUTES:
        b = look.bearings_deg[a]
        raw.append("o" if b is None else f"{b:.2f}")
    ball = look.directions["ball"]
    near = "o" if ball == "o" else ("1" if ball in "abcde" else "0")
    return [str(episode), str(step), *(look.directions[a] for a in ATTRIBUTES), action,
            str(int(mistake)), *raw, near]  # fmt: skip
