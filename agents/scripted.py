"""Scripted players that use only their Observation: an attacker and a goalie.

Both keep a small memory of where the ball and goals were last seen, in their own body
frame, and carry it along with odometry while the objects are out of view.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from agents.percepts import Command, Observation, PlayerInfo, Walk
from physics.camera import Detection

SWEEP_PERIOD_S = 3.0
SEARCH_CYCLE_S = 6.0  # while the ball is lost: turn on the spot, then back off a little
BACK_OFF_S = 1.0


@dataclass
class Sighting:
    """Where an object was last seen, in the body frame at `time_s`, carried by odometry."""

    x_m: float
    y_m: float
    time_s: float

    @property
    def bearing_rad(self) -> float:
        return math.atan2(self.y_m, self.x_m)

    @property
    def distance_m(self) -> float:
        return math.hypot(self.x_m, self.y_m)


class Memory:
    """Body-frame sightings of named objects, moved by odometry increments."""

    def __init__(self) -> None:
        self.seen: dict[str, Sighting] = {}
        self._odo: tuple[float, float, float] | None = None

    def update(self, obs: Observation, names: tuple[str, ...]) -> None:
        if self._odo is not None:
            self._carry(self._odo, obs.odometry)
        self._odo = obs.odometry
        best: dict[str, Detection] = {}
        for d in obs.detections:  # one pass; the most visible sighting of each name wins
            if d.name in names and (
                d.name not in best or d.visible_fraction > best[d.name].visible_fraction
            ):
                best[d.name] = d
        for name, d in best.items():
            x = d.distance_m * math.cos(d.bearing_rad)
            y = d.distance_m * math.sin(d.bearing_rad)
            self.seen[name] = Sighting(x, y, obs.time_s)

    def _carry(self, old: tuple[float, float, float], new: tuple[float, float, float]) -> None:
        dxw, dyw, dth = new[0] - old[0], new[1] - old[1], new[2] - old[2]
        c, s = math.cos(old[2]), math.sin(old[2])
        dx, dy = c * dxw + s * dyw, -s * dxw + c * dyw  # motion in the old body frame
        ct, st = math.cos(dth), math.sin(dth)
        for sighting in self.seen.values():
            px, py = sighting.x_m - dx, sighting.y_m - dy
            sighting.x_m, sighting.y_m = ct * px + st * py, -st * px + ct * py

    def recent(self, name: str, now_s: float, max_age_s: float) -> Sighting | None:
        s = self.seen.get(name)
        return s if s is not None and now_s - s.time_s <= max_age_s else None


def look_at(
    target: Sighting | None, obs: Observation, camera_height_m: float = 0.2
) -> tuple[float, float]:
    """Neck angles toward a sighting, or a left-right sweep when there is none."""
    if target is None:  # sweep left-right, alternating a far and a near tilt
        phase = (obs.time_s % SWEEP_PERIOD_S) / SWEEP_PERIOD_S
        near = int(obs.time_s // SWEEP_PERIOD_S) % 2 == 1
        tilt = math.radians(-50.0 if near else -12.0)
        return math.radians(80.0) * math.sin(2 * math.pi * phase), tilt
    tilt = -math.atan2(camera_height_m, max(target.distance_m, 0.05))
    return target.bearing_rad, max(tilt, -math.pi / 2)


class Attacker:
    """Finds the ball, gets behind it on the line to the target goal and pushes it there."""

    role = "attacker"

    def __init__(self) -> None:
        self.memory = Memory()
        self.info: PlayerInfo | None = None
        self.opponent: str | None = None  # the opponents' detection name, once seen

    def reset(self, info: PlayerInfo) -> None:
        self.info, self.memory, self.opponent = info, Memory(), None

    def trace(self) -> dict[str, Any] | None:
        return None

    def act(self, obs: Observation) -> Command:
        goal_name, own_name = f"goal_{obs.game.target_goal}", f"goal_{obs.game.own_goal}"
        if self.opponent is None:
            self._learn_opponent(obs)
        self.memory.update(obs, ("ball", goal_name, own_name, self.opponent or ""))
        ball = self.memory.recent("ball", obs.time_s, 2.0)
        goal = self.memory.recent(goal_name, obs.time_s, TARGET_GOAL_MEMORY_S)
        glance = goal is None and ball is not None and (obs.time_s % 4.0) > 3.0
        pan, tilt = look_at(None if glance else ball, obs)
        if obs.game.play_mode != "playing" or obs.game.penalised:
            return Command(Walk(), pan, tilt)
        away = leave_own_area(self.memory.recent(own_name, obs.time_s, OWN_GOAL_MEMORY_S))
        if away is not None:  # only the goalie may stand in the own penalty area
            return Command(away, pan, tilt)
        near_goal = goal is None or goal.distance_m < KEEPER_ZONE_M  # unknown: be careful
        if near_goal and self._opponent_ahead(obs.time_s):
            return Command(Walk(-0.04, 0.0, 0.0), pan, tilt)  # walking into the keeper: charging
        if ball is None:
            lost_s = (
                obs.time_s - self.memory.seen["ball"].time_s if "ball" in self.memory.seen else 0
            )
            if lost_s % SEARCH_CYCLE_S > SEARCH_CYCLE_S - BACK_OFF_S:
                return Command(Walk(-0.08, 0.0, 0.0), pan, tilt)  # out of a scrum
            return Command(Walk(0.0, 0.0, 0.6), pan, tilt)
        walk = self._approach(ball, goal)
        if near_goal and ball.distance_m < DRIBBLE_M:  # a keeper may be just behind the ball
            walk = walk._replace(forward_mps=min(walk.forward_mps, CAREFUL_MPS))
        return Command(walk, pan, tilt)

    def _learn_opponent(self, obs: Observation) -> None:
        """The opponents' detection name (they share one): the first robot colour not ours."""
        own = f"robot_{self.info.colour}" if self.info else ""
        for d in obs.detections:
            if d.name.startswith("robot_") and d.name != own:
                self.opponent = d.name
                return

    def _opponent_ahead(self, now_s: float) -> bool:
        """An opponent seen in the last OPPONENT_MEMORY_S, carried by odometry, right in
        front: looking down at the ball, the camera often has it out of view."""
        if self.opponent is None:
            return False
        opp = self.memory.recent(self.opponent, now_s, OPPONENT_MEMORY_S)
        return opp is not None and opp.distance_m < 0.35 and abs(opp.bearing_rad) < 0.6

    @staticmethod
    def _approach(ball: Sighting, goal: Sighting | None) -> Walk:
        if goal is None:
            ux, uy = 1.0, 0.0
        else:
            gx, gy = goal.x_m - ball.x_m, goal.y_m - ball.y_m
            norm = math.hypot(gx, gy) or 1.0
            ux, uy = gx / norm, gy / norm
        behind = (ball.x_m - 0.18 * ux, ball.y_m - 0.18 * uy)
        aligned = ball.x_m * ux + ball.y_m * uy > 0.9 * ball.distance_m
        tx, ty = (ball.x_m, ball.y_m) if aligned else behind
        bearing = math.atan2(ty, tx)
        forward = 0.15 * max(0.0, math.cos(bearing))
        return Walk(forward, 0.5 * ty if not aligned else 0.0, 2.0 * bearing)


OWN_AREA_M = 0.65  # closer than this to the own goal's centre: leave (the area is 0.3 m deep)
OWN_GOAL_MEMORY_S = 20.0  # the own goal is behind while attacking: odometry carries it
KEEPER_ZONE_M = 0.7  # this close to the target goal, do not walk into an opponent (the keeper)
TARGET_GOAL_MEMORY_S = 8.0
OPPONENT_MEMORY_S = 2.0
DRIBBLE_M = 0.3  # the ball this close: pushing it
# Pushing the ball near the target goal (or with the goal out of memory) at most this fast,
# not the top 0.15 m/s: a keeper behind the ball is then rarely charged (0.08 m/s towards it
# in contact). Over the twelve full matches of seeds 6-17: charging 47 -> 8, goals 29 -> 26.
CAREFUL_MPS = 0.10


def leave_own_area(own_goal: Sighting | None) -> Walk | None:
    """A walk away from the own goal when a field player is about to enter its area."""
    if own_goal is None or own_goal.distance_m > OWN_AREA_M:
        return None
    away = math.remainder(own_goal.bearing_rad + math.pi, 2 * math.pi)  # bearing pointing away
    return Walk(0.12 * max(0.0, math.cos(away)), 0.0, 2.0 * away)


class Supporter(Attacker):
    """Follows the play from behind: keeps about 0.6 m behind the ball toward the own goal,
    out of the attacker's way and out of the own penalty area."""

    role = "supporter"

    @staticmethod
    def _approach(ball: Sighting, goal: Sighting | None) -> Walk:
        if ball.distance_m < SUPPORT_M:
            return Walk(-0.06, 0.0, 1.5 * ball.bearing_rad)  # give the attacker room
        bearing = ball.bearing_rad
        forward = 0.12 * max(0.0, math.cos(bearing)) * min(1.0, (ball.distance_m - SUPPORT_M) / 0.3)
        return Walk(forward, 0.0, 1.5 * bearing)


SUPPORT_M = 0.6


class Goalie:
    """Stays in its penalty area, between ball and goal, facing the field."""

    role = "goalie"

    def __init__(self, max_lateral_m: float = 0.40, max_forward_m: float = 0.25) -> None:
        self.max_lateral_m, self.max_forward_m = max_lateral_m, max_forward_m
        self.memory = Memory()
        self.home: tuple[float, float, float] | None = None

    def reset(self, info: PlayerInfo) -> None:
        self.memory, self.home = Memory(), None

    def trace(self) -> dict[str, Any] | None:
        return None

    def act(self, obs: Observation) -> Command:
        """Odometry since the last placement (taken as the goal spot) keeps it in its area."""
        if self.home is None or obs.game.play_mode != "playing":
            self.home = obs.odometry  # robots are placed on their spots before play starts
        self.memory.update(obs, ("ball",))
        ball = self.memory.recent("ball", obs.time_s, 3.0)
        pan, tilt = look_at(ball, obs)
        if obs.game.play_mode != "playing" or obs.game.penalised:
            return Command(Walk(), pan, tilt)
        hx, hy, ha = self.home
        ox, oy, oa = obs.odometry
        c, s = math.cos(ha), math.sin(ha)
        fx, fy = c * (ox - hx) + s * (oy - hy), -s * (ox - hx) + c * (oy - hy)  # in home frame
        heading = math.remainder(oa - ha, 2 * math.pi)
        want_y = 0.0
        if ball is not None:
            by = ball.distance_m * math.sin(ball.bearing_rad + heading)
            want_y = max(-self.max_lateral_m, min(self.max_lateral_m, fy + by))
        want_x = min(self.max_forward_m, 0.05)
        ex, ey = want_x - fx, want_y - fy
        c2, s2 = math.cos(heading), math.sin(heading)
        return Command(
            Walk(2.0 * (c2 * ex + s2 * ey), 2.0 * (-s2 * ex + c2 * ey), -1.5 * heading), pan, tilt
        )
