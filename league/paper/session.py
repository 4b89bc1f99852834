"""One robot and a ball on the field, as in the paper's teaching and test runs.

The session wires a world and a camera (no referee, no other robots). The robot looks
around by panning its full range, performs macro actions of four walk cycles, and plays
trials with any Agent. Ground truth reaches the teacher through `truth()` only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from agents.api import Agent
from agents.macros import walk_for
from agents.percepts import Command, GameInfo, MacroAction, Observation, PlayerInfo
from agents.teacher import TeachingTruth
from agents.tree.quantise import ATTRIBUTES, MISSING, detection_direction, team_landmarks
from league.config import MatchConfig
from physics import Camera, World
from physics.camera import Detection

ACTION_PERIODS = 48  # 4.8 s at the 0.1 s control period
LOOK_STEP_RAD = math.radians(10.0)
LOOK_TILTS_RAD = (math.radians(-12.0), math.radians(-40.0))  # far, then near (the ball)
TARGET = "yellow"  # the session's robot attacks the +x goal


@dataclass
class LookAround:
    """What a full pan found: quantised direction and raw bearing (deg) per attribute."""

    directions: dict[str, str]
    bearings_deg: dict[str, float | None]
    pan_s: float


@dataclass
class Trial:
    """One tree-agent (or baseline) run from a start."""

    start: str
    steps: int = 0
    re_observations: int = 0
    goal: bool = False
    time_s: float = 0.0
    pan_s: float = 0.0
    agreement: list[bool] = field(default_factory=list)  # decision == teacher's order
    decisions: list[Any] = field(default_factory=list)


class Session:
    def __init__(self, config: MatchConfig, rng: np.random.Generator) -> None:
        self.config = config
        world_rng, self._camera_rng = rng.spawn(2)
        self.world = World(
            config.field, config.robot, config.ball, ("learner",), world_rng, config.dt_s
        )
        self.camera = Camera(config.camera, config.field, config.robot, config.ball, ("red",))
        self.names = team_landmarks(config.field, TARGET)
        self.goal_x = (
            config.field.half_length_m
            if config.field.positive_goal_colour == TARGET
            else -config.field.half_length_m
        )
        self.time_s = 0.0
        self.game = GameInfo("playing", 1, 0, 0, False, TARGET, config.field.negative_goal_colour)

    def place(
        self, x_m: float, y_m: float, angle_rad: float, ball_x_m: float, ball_y_m: float
    ) -> None:
        self.world.place_robot(0, x_m, y_m, angle_rad)
        self.world.place_ball(ball_x_m, ball_y_m)
        self.world.set_walk(0, 0.0, 0.0, 0.0)

    def truth(self) -> TeachingTruth:
        st = self.world.state()
        x, y, a = (float(v) for v in st.robots[0, :3])
        return TeachingTruth(x, y, a, float(st.ball[0]), float(st.ball[1]), self.goal_x)

    def scored(self) -> bool:
        b = self.world.state().ball
        return self.config.field.in_goal(float(b[0]), float(b[1]), self.config.ball.radius_m) != 0

    def observe(self) -> Observation:
        st = self.world.state()
        dets = self.camera.detect(st.robots, st.necks, st.ball, self._camera_rng)[0]
        odo = tuple(self.world.odometry[0].tolist())
        return Observation(self.time_s, dets, float(st.necks[0, 0]), float(st.necks[0, 1]), odo,
                           self.game, self.config.period_s)  # fmt: skip

    def _period(self) -> None:
        self.world.advance(self.config.control_period_ticks)
        self.time_s += self.config.period_s

    def look_around(self) -> LookAround:
        """Stand still and pan the full range at each tilt; keep the best view of each."""
        self.world.set_walk(0, 0.0, 0.0, 0.0)
        best: dict[str, tuple[Detection, float]] = {}
        start = self.time_s
        lo, hi = self.config.robot.pan_min_rad, self.config.robot.pan_max_rad
        for k, tilt in enumerate(LOOK_TILTS_RAD):
            pans = np.arange(lo, hi + 1e-9, LOOK_STEP_RAD)
            for pan in pans if k % 2 == 0 else pans[::-1]:
                self.world.set_neck(0, float(pan), tilt)
                self._period()
                obs = self.observe()
                for det in obs.detections:
                    attr = "ball" if det.name == "ball" else self.names.get(det.name)
                    if attr is not None and (
                        attr not in best or det.visible_fraction > best[attr][0].visible_fraction
                    ):
                        best[attr] = (det, obs.tilt_rad)
        directions, bearings = {}, {}
        for attr in ATTRIBUTES:
            if attr in best:
                det, tilt = best[attr]
                directions[attr] = detection_direction(attr, det, tilt)
                seen = directions[attr] != MISSING
                bearings[attr] = math.degrees(det.bearing_rad) if seen else None
            else:
                directions[attr], bearings[attr] = MISSING, None
        return LookAround(directions, bearings, self.time_s - start)

    def perform(self, action: str, periods: int = ACTION_PERIODS) -> None:
        """Walk one macro action while the neck watches the ball."""
        macro = MacroAction(action)
        for _ in range(periods):
            obs = self.observe()
            ball = obs.find("ball")
            pan = ball.bearing_rad if ball else 0.0
            tilt = (obs.tilt_rad + ball.elevation_rad) if ball else LOOK_TILTS_RAD[0]
            w = walk_for(macro, obs)
            self.world.set_walk(0, w.forward_mps, w.left_mps, w.turn_radps)
            self.world.set_neck(0, pan, tilt)
            self._period()
            if self.scored():
                break
        self.world.set_walk(0, 0.0, 0.0, 0.0)

    def trial(self, agent: Agent, start: str, max_steps: int, teacher: Any = None) -> Trial:
        """Let an agent play until a goal, `max_steps` decisions, or the time runs out."""
        agent.reset(PlayerInfo("home", 1, "red", getattr(agent, "role", "agent")))
        out = Trial(start)
        began = self.time_s
        limit_s = self.time_s + max_steps * (ACTION_PERIODS + 60) * self.config.period_s
        decisions_seen = 0
        while self.time_s < limit_s:
            obs = self.observe()
            cmd: Command = agent.act(obs)
            decisions = getattr(agent, "decisions", [])
            if len(decisions) > decisions_seen:
                d = decisions[-1]
                decisions_seen = len(decisions)
                out.steps += 1
                out.re_observations += int(d.re_observed)
                out.pan_s += d.pan_s
                out.decisions.append(d)
                if teacher is not None:
                    out.agreement.append(d.action == teacher.correct(self.truth()))
                if out.steps > max_steps:
                    break
            w = walk_for(cmd.walk, obs)
            self.world.set_walk(0, w.forward_mps, w.left_mps, w.turn_radps)
            self.world.set_neck(0, cmd.pan_rad, cmd.tilt_rad)
            self._period()
            if self.scored():
                out.goal = True
                break
        out.time_s = self.time_s - began
        return out
