"""Direct teaching (paper section 4): place robot and ball, look around, the trainer
orders an action, the robot performs it (4.8 s), repeat. Sequences go to CSV.

Experiment 1: the ball before the target goal, the robot from one of three marks in
mid-field, five teachings per start (about 80 data). Experiment 2: six actions and many
placements over the field, 1,364 data, of which the trainer's mistakes are marked.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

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
    experiment: int
    actions: tuple[str, ...]
    mistake_rate: float
    max_steps: int  # per episode
    target_rows: int | None  # stop at this many data (experiment 2)
    per_start: int = 5


def plan(experiment: int) -> TeachingPlan:
    if experiment == 1:
        return TeachingPlan(1, EXP1_ACTIONS, 0.0, 8, None)
    if experiment == 2:
        return TeachingPlan(2, EXP2_ACTIONS, EXP2_MISTAKE_RATE, 6, 1364)
    raise ValueError(f"experiment: expected 1 or 2, got {experiment!r}")


def placements(p: TeachingPlan, rng: np.random.Generator):
    """(start name, robot pose, ball position) for each episode, without end for exp 2."""
    if p.experiment == 1:
        for name, (x, y) in STARTS_EXP1.items():
            for _ in range(p.per_start):
                jitter = rng.normal(0.0, [0.03, 0.03, math.radians(5.0)])  # placed by hand
                yield name, (x + jitter[0], y + jitter[1], jitter[2]), BALL_EXP1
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
) -> list[list[str]]:
    """Run the teaching of one experiment; returns the rows (and writes them as CSV)."""
    p = plan(experiment)
    rng = np.random.default_rng(seed)
    session_rng, teacher_rng, place_rng = rng.spawn(3)
    session = Session(config or MatchConfig(), session_rng)
    teacher = Teacher(p.actions, p.mistake_rate, teacher_rng)
    rows: list[list[str]] = []
    total = p.target_rows or len(STARTS_EXP1) * p.per_start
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
