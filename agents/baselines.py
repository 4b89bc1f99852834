"""Baselines for the paper's method, as Agents that decide once per 4.8 s action.

- `LookEverywhereAgent`: pans its full range before every decision, then decides with the
  same action tree on what it saw (no prediction trees, no early stop).
- `LocalisingAgent`: Monte Carlo localisation from the same camera and odometry, on a map
  of the landmarks; it pans its full range before every decision, then applies the
  trainer's policy to its estimated pose and the ball it saw.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from agents.percepts import Command, MacroAction, Observation, PlayerInfo, Walk
from agents.teacher import Teacher, TeachingTruth
from agents.tree.agent import Decision
from agents.tree.model import compensate
from agents.tree.prediction import TreeSet
from agents.tree.quantise import ATTRIBUTES, MISSING, detection_direction, team_landmarks
from physics.field import FieldSpec

_FAR, _NEAR, _LEFT = math.radians(-12.0), math.radians(-40.0), math.radians(90.0)
SWEEP = ((_LEFT, _FAR), (-_LEFT, _FAR), (-_LEFT, _NEAR), (_LEFT, _NEAR))  # pan, tilt targets


class _SweepThenAct:
    """Stand and pan the full range (two tilts), decide, walk one action; repeat."""

    role = "baseline"

    def __init__(self, action_periods: int = 48) -> None:
        self.action_periods = action_periods
        self.decisions: list[Decision] = []
        self._plan: list[tuple[float, float]] = []
        self._walking: str | None = None
        self._left = 0
        self._pan_s = 0.0
        self._ball: tuple[float, float] | None = None

    def reset(self, info: PlayerInfo) -> None:
        self.decisions, self._plan, self._walking, self._left = [], [], None, 0

    def trace(self) -> dict[str, Any] | None:
        return None

    def see(self, obs: Observation) -> None:  # while sweeping
        raise NotImplementedError

    def choose(self, obs: Observation) -> tuple[str, dict[str, float]]:
        raise NotImplementedError

    def act(self, obs: Observation) -> Command:
        ball = obs.find("ball")
        if ball is not None:
            self._ball = (ball.bearing_rad, obs.tilt_rad + ball.elevation_rad)
        if obs.game.play_mode != "playing":
            return Command(Walk(), 0.0, 0.0)
        if self._walking is not None:
            self._left -= 1
            if self._left > 0:
                return self._watch(MacroAction(self._walking))
            self._walking = None
            self._plan, self._pan_s = list(SWEEP), 0.0
        if not self._plan and not self.decisions:
            self._plan, self._pan_s = list(SWEEP), 0.0
        self.see(obs)
        if self._plan:
            target = self._plan[0]
            if abs(obs.pan_rad - target[0]) < math.radians(1.0) and abs(
                obs.tilt_rad - target[1]
            ) < math.radians(1.0):
                self._plan.pop(0)
            if self._plan:
                self._pan_s += obs.period_s
                return Command(Walk(), *self._plan[0])
        action, probs = self.choose(obs)
        self.decisions.append(
            Decision(obs.time_s, action, probs, {}, [], list(ATTRIBUTES), self._pan_s, True)
        )
        self._walking, self._left = action, self.action_periods
        return self._watch(MacroAction(action))

    def _watch(self, walk: MacroAction) -> Command:
        if self._ball is None:
            return Command(walk, 0.0, math.radians(-12.0))
        return Command(walk, self._ball[0], max(-math.pi / 2, min(self._ball[1], 0.17)))


class LookEverywhereAgent(_SweepThenAct):
    """Observes every landmark at every step, then follows the action tree."""

    role = "look_everywhere"

    def __init__(self, trees: TreeSet, field: FieldSpec, action_periods: int = 48) -> None:
        super().__init__(action_periods)
        self.trees, self.field = trees, field
        self._seen: dict[str, str] = {}

    def see(self, obs: Observation) -> None:
        if not self._plan:
            return
        if self._pan_s == 0.0:
            self._seen = {}
        names = team_landmarks(self.field, obs.game.target_goal)
        for det in obs.detections:
            attr = "ball" if det.name == "ball" else names.get(det.name)
            if attr is not None and attr not in self._seen:
                value = detection_direction(attr, det, obs.tilt_rad)
                if value != MISSING:
                    self._seen[attr] = value

    def choose(self, obs: Observation) -> tuple[str, dict[str, float]]:
        dists = {a: {self._seen.get(a, MISSING): 1.0} for a in ATTRIBUTES}
        raw = self.trees.action.propagate(dists)
        probs = compensate({a: raw.get(a, 0.0) for a in self.trees.action.classes})
        return max(probs, key=lambda a: probs[a]), probs


class LocalisingAgent(_SweepThenAct):
    """Monte Carlo localisation (particles over x, y, heading), then the trainer's policy."""

    role = "localising"

    def __init__(
        self,
        field: FieldSpec,
        actions: tuple[str, ...],
        seed: int = 0,
        particles: int = 400,
        action_periods: int = 48,
    ) -> None:
        super().__init__(action_periods)
        self.field, self.actions, self.n = field, actions, particles
        self.rng = np.random.default_rng(seed)
        self.teacher = Teacher(actions, 0.0, np.random.default_rng(seed))
        self.map = {lm.name: (lm.x_m, lm.y_m) for lm in field.landmarks()}
        self._odo: tuple[float, float, float] | None = None
        self._ball_rel: tuple[float, float] | None = None
        self._spread()

    def _spread(self) -> None:
        hl, hw = self.field.half_length_m, self.field.half_width_m
        self.p = np.column_stack(
            (self.rng.uniform(-hl, hl, self.n), self.rng.uniform(-hw, hw, self.n),
             self.rng.uniform(-math.pi, math.pi, self.n))
        )  # fmt: skip
        self.w = np.full(self.n, 1.0 / self.n)

    def reset(self, info: PlayerInfo) -> None:
        super().reset(info)
        self._odo, self._ball_rel = None, None
        self._spread()

    def _motion(self, odo: tuple[float, float, float]) -> None:
        if self._odo is not None:
            ox, oy, oa = self._odo
            c, s = math.cos(oa), math.sin(oa)
            dx, dy = c * (odo[0] - ox) + s * (odo[1] - oy), -s * (odo[0] - ox) + c * (odo[1] - oy)
            da = math.remainder(odo[2] - oa, 2 * math.pi)
            if dx or dy or da:
                n = self.n
                dx_n = dx + self.rng.normal(0, 0.02 + 0.1 * abs(dx), n)
                dy_n = dy + self.rng.normal(0, 0.02 + 0.1 * abs(dy), n)
                da_n = da + self.rng.normal(0, 0.02 + 0.1 * abs(da), n)
                cos, sin = np.cos(self.p[:, 2]), np.sin(self.p[:, 2])
                self.p[:, 0] += cos * dx_n - sin * dy_n
                self.p[:, 1] += sin * dx_n + cos * dy_n
                self.p[:, 2] += da_n
        self._odo = odo

    def _measure(self, obs: Observation) -> None:
        logw = np.log(np.maximum(self.w, 1e-300))
        used = False
        for det in obs.detections:
            if det.name not in self.map:
                continue
            lx, ly = self.map[det.name]
            dx, dy = lx - self.p[:, 0], ly - self.p[:, 1]
            bearing = (
                np.remainder(np.arctan2(dy, dx) - self.p[:, 2] - det.bearing_rad + np.pi, 2 * np.pi)
                - np.pi
            )
            dist = np.hypot(dx, dy)
            logw += -0.5 * (bearing / math.radians(6.0)) ** 2
            logw += -0.5 * ((dist - det.distance_m) / (0.15 * det.distance_m + 0.05)) ** 2
            used = True
        if not used:
            return
        logw -= logw.max()
        w = np.exp(logw)
        self.w = w / w.sum()
        if 1.0 / np.sum(self.w**2) < self.n / 2:  # systematic resampling
            positions = (self.rng.random() + np.arange(self.n)) / self.n
            idx = np.minimum(np.searchsorted(np.cumsum(self.w), positions), self.n - 1)
            self.p = self.p[idx].copy()
            self.w = np.full(self.n, 1.0 / self.n)

    def see(self, obs: Observation) -> None:
        self._motion(obs.odometry)
        self._measure(obs)
        ball = obs.find("ball")
        if ball is not None:
            self._ball_rel = (
                ball.distance_m * math.cos(ball.bearing_rad),
                ball.distance_m * math.sin(ball.bearing_rad),
            )

    def act(self, obs: Observation) -> Command:
        if self._walking is not None:  # keep the filter running while walking
            self._motion(obs.odometry)
            self._measure(obs)
        return super().act(obs)

    def estimate(self) -> tuple[float, float, float]:
        x, y = float(np.sum(self.w * self.p[:, 0])), float(np.sum(self.w * self.p[:, 1]))
        a = math.atan2(
            float(np.sum(self.w * np.sin(self.p[:, 2]))),
            float(np.sum(self.w * np.cos(self.p[:, 2]))),
        )
        return x, y, a

    def choose(self, obs: Observation) -> tuple[str, dict[str, float]]:
        x, y, a = self.estimate()
        side = 1.0 if obs.game.target_goal == self.field.positive_goal_colour else -1.0
        if self._ball_rel is None:
            return "left_forward", {}
        bx = x + math.cos(a) * self._ball_rel[0] - math.sin(a) * self._ball_rel[1]
        by = y + math.sin(a) * self._ball_rel[0] + math.cos(a) * self._ball_rel[1]
        truth = TeachingTruth(x, y, a, bx, by, side * self.field.half_length_m)
        return self.teacher.correct(truth), {}
