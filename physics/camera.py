"""The nose camera: what each robot's 53 x 41 deg, 88 x 59 px camera detects.

Objects are the ball, both goals, the six poles and the other robots. For each camera and
object a fan of rays spans the object's angular extent; the visible fraction is the share
of rays inside the horizontal field of view and not blocked by a robot body, times the
share of the object's height inside the vertical field of view. Rays are cast with
vectorised numpy over all cameras at once; `occlusion_pymunk` casts the same rays with
pymunk segment queries, and the tests keep the two in agreement.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import pymunk

from physics._validate import SpecError, build_frozen
from physics.field import FieldSpec
from physics.robot import BallSpec, RobotSpec
from physics.world import CAT_ROBOT


@dataclass(frozen=True, slots=True)
class CameraSpec:
    """Fixed description of the camera and its image processing. SI units."""

    fov_h_rad: float = math.radians(53.0)
    fov_v_rad: float = math.radians(41.0)
    width_px: int = 88
    height_px: int = 59
    height_m: float = 0.20  # est.: camera above the carpet
    range_ball_m: float = 1.8
    range_pole_m: float = 1.8
    range_goal_m: float = 3.5  # est.: goals are large and seen further
    range_robot_m: float = 1.5  # est.
    rays_per_object: int = 9
    min_visible_fraction: float = 0.15  # below this a blob is too small to report
    bearing_noise_rad: float = math.radians(1.5)
    distance_noise_frac: float = 0.08
    miss_probability: float = 0.03

    def __post_init__(self) -> None:
        for name in ("fov_h_rad", "fov_v_rad", "height_m", "range_ball_m", "range_pole_m"):
            if not getattr(self, name) > 0:
                raise SpecError(f"camera.{name}: expected a value > 0, got {getattr(self, name)!r}")
        if not 0 < self.fov_h_rad < math.pi or not 0 < self.fov_v_rad < math.pi:
            raise SpecError("camera.fov_h_rad: fields of view must be between 0 and pi")
        if self.rays_per_object < 1 or self.width_px < 1 or self.height_px < 1:
            raise SpecError("camera.rays_per_object: rays and image sizes must be >= 1")
        if not 0 <= self.miss_probability < 1:
            raise SpecError(
                f"camera.miss_probability: expected 0 <= p < 1, got {self.miss_probability!r}"
            )
        if not 0 <= self.min_visible_fraction <= 1:
            raise SpecError("camera.min_visible_fraction: expected a value in [0, 1]")

    @classmethod
    def from_dict(cls, data: dict[str, Any], where: str = "camera") -> CameraSpec:
        return build_frozen(cls, data, where)


@dataclass(frozen=True, slots=True)
class Detection:
    """One object as the camera reports it (noisy). Angles in rad, positive to the left/up."""

    name: str  # "ball", "goal_yellow", "pole_pink_green", "robot_red", ...
    bearing_rad: float  # relative to the body axis
    camera_bearing_rad: float  # relative to the camera axis
    distance_m: float
    elevation_rad: float  # of the object's centre, relative to the camera axis
    visible_fraction: float
    box_px: tuple[int, int, int, int]  # left, top, right, bottom in the 88 x 59 image


KIND_BALL, KIND_POLE, KIND_GOAL, KIND_ROBOT = 0, 1, 2, 3


def wrap(angle: np.ndarray | float) -> Any:
    """Angles to [-pi, pi)."""
    return np.remainder(np.asarray(angle) + np.pi, 2 * np.pi) - np.pi


@dataclass(frozen=True, slots=True)
class RayFan:
    """The rays of every candidate (camera, object) pair: P pairs with K rays each."""

    camera: np.ndarray  # (P,) camera (robot) index
    obj: np.ndarray  # (P,) object index into the scene
    origin: np.ndarray  # (P, 2) camera position
    angles: np.ndarray  # (P, K) world angle of each ray
    length: np.ndarray  # (P, K) distance along the ray to the object
    in_fov: np.ndarray  # (P, K) inside the horizontal field of view
    cam_rel: np.ndarray  # (P, K) angle relative to the camera axis
    dist: np.ndarray  # (P,) distance camera -> object centre
    centre: np.ndarray  # (P,) world bearing of the object's centre
    e_lo: np.ndarray  # (P,) elevation of the object's bottom, relative to the camera axis
    e_hi: np.ndarray  # (P,) elevation of its top
    vertical: np.ndarray  # (P,) share of its height inside the vertical field of view


class Camera:
    """Casts every camera's rays at once. Built once per match; `detect` per control period."""

    def __init__(
        self,
        spec: CameraSpec,
        field: FieldSpec,
        robot: RobotSpec,
        ball: BallSpec,
        team_colours: tuple[str, ...],
    ) -> None:
        self.spec, self.field, self.robot, self.ball = spec, field, robot, ball
        self.team_colours = team_colours  # one per robot
        static = field.landmarks()
        n = len(team_colours)
        self.names = (
            *(lm.name for lm in static),
            "ball",
            *(f"robot_{c}" for c in team_colours),
        )
        self.kind = np.array(
            [KIND_GOAL if lm.kind == "goal" else KIND_POLE for lm in static]
            + [KIND_BALL]
            + [KIND_ROBOT] * n
        )
        self._static_xy = np.array([(lm.x_m, lm.y_m) for lm in static], dtype=float)
        self.radius = np.array(
            [lm.radius_m for lm in static] + [ball.radius_m] + [robot.width_m / 2] * n
        )
        self.z_top = np.array([lm.height_m for lm in static] + [2 * ball.radius_m] + [0.25] * n)
        self.z_bottom = np.zeros(len(self.names))
        self.robot_index = np.array([-1] * (len(static) + 1) + list(range(n)))
        self.max_range = np.array(
            [
                {
                    KIND_BALL: spec.range_ball_m,
                    KIND_POLE: spec.range_pole_m,
                    KIND_GOAL: spec.range_goal_m,
                    KIND_ROBOT: spec.range_robot_m,
                }[int(k)]
                for k in self.kind
            ]
        )
        self._goal = self.kind == KIND_GOAL
        k = spec.rays_per_object
        self._fan = (np.arange(k) + 0.5) / k * 2.0 - 1.0  # centres of k sub-intervals of -1..1
        self._tan_h = math.tan(spec.fov_h_rad / 2)
        self._tan_v = math.tan(spec.fov_v_rad / 2)

    def object_xy(self, ball_xy: np.ndarray, robots: np.ndarray) -> np.ndarray:
        """(M, 2) centres of all objects: landmarks, ball, robots."""
        return np.concatenate((self._static_xy, ball_xy[None, :2], robots[:, :2]))

    def fan(self, robots: np.ndarray, necks: np.ndarray, ball_xy: np.ndarray) -> RayFan:
        """Rays for every (camera, object) pair that could be in view and in range."""
        spec, xy = self.spec, self.object_xy(ball_xy, robots)
        heading = robots[:, 2]
        cam = robots[:, :2] + self.robot.nose_offset_m * np.stack(
            (np.cos(heading), np.sin(heading)), axis=1
        )
        d = xy[None, :, :] - cam[:, None, :]
        dist = np.hypot(d[..., 0], d[..., 1])
        centre = np.arctan2(d[..., 1], d[..., 0])
        half = np.arcsin(np.clip(self.radius[None, :] / np.maximum(dist, 1e-9), 0.0, 1.0))
        if self._goal.any():  # a goal's extent is the angle between its two posts
            gx, gy = xy[self._goal, 0][None, :], self.radius[self._goal][None, :]
            a1 = np.arctan2(gy - cam[:, 1:2], gx - cam[:, 0:1])
            a2 = np.arctan2(-gy - cam[:, 1:2], gx - cam[:, 0:1])
            span = wrap(a1 - a2)
            half[:, self._goal] = 0.5 * np.abs(span)
            centre[:, self._goal] = wrap(a2 + 0.5 * span)
        axis = heading + necks[:, 0]
        rel = np.abs(wrap(centre - axis[:, None]))
        tilt = necks[:, 1:2]
        e_lo = np.arctan2(self.z_bottom[None, :] - spec.height_m, dist) - tilt
        e_hi = np.arctan2(self.z_top[None, :] - spec.height_m, dist) - tilt
        hv = spec.fov_v_rad / 2
        vert = np.clip(np.minimum(e_hi, hv) - np.maximum(e_lo, -hv), 0.0, None)
        vert = vert / np.maximum(e_hi - e_lo, 1e-9)
        cand = (dist <= self.max_range[None, :]) & (rel <= spec.fov_h_rad / 2 + half) & (vert > 0)
        own = np.flatnonzero(self.robot_index >= 0)
        cand[self.robot_index[own], own] = False  # a camera does not see its own robot
        ci, oj = np.nonzero(cand)
        angles = centre[ci, oj, None] + half[ci, oj, None] * self._fan
        cam_rel = wrap(angles - axis[ci, None])
        length = np.repeat(
            np.maximum(dist[ci, oj] - self.radius[oj], 1e-6)[:, None], len(self._fan), 1
        )
        goal_rows = self._goal[oj]
        if goal_rows.any():  # rays to a goal end on its goal line
            with np.errstate(divide="ignore", invalid="ignore"):
                t = (xy[oj[goal_rows], 0][:, None] - cam[ci[goal_rows], 0][:, None]) / np.cos(
                    angles[goal_rows]
                )
            length[goal_rows] = np.where(np.isfinite(t) & (t > 0), t, length[goal_rows])
        return RayFan(
            ci, oj, cam[ci], angles, length, np.abs(cam_rel) <= spec.fov_h_rad / 2, cam_rel,
            dist[ci, oj], centre[ci, oj], e_lo[ci, oj], e_hi[ci, oj], vert[ci, oj],
        )  # fmt: skip

    def occlusion_numpy(self, robots: np.ndarray, fan: RayFan) -> np.ndarray:
        """(P, K) True where a ray is blocked by a robot body other than the camera's or the target's."""
        c, s = np.cos(robots[:, 2]), np.sin(robots[:, 2])  # (B,)
        ox = fan.origin[:, 0, None] - robots[None, :, 0]  # (P, B)
        oy = fan.origin[:, 1, None] - robots[None, :, 1]
        lox, loy = (c * ox + s * oy)[:, None, :], (-s * ox + c * oy)[:, None, :]  # (P, 1, B)
        dx, dy = np.cos(fan.angles)[..., None], np.sin(fan.angles)[..., None]  # (P, K, 1)
        ldx, ldy = c * dx + s * dy, -s * dx + c * dy  # (P, K, B)
        x_lo, x_hi = _slab(lox, ldx, self.robot.length_m / 2)
        y_lo, y_hi = _slab(loy, ldy, self.robot.width_m / 2)
        lo, hi = np.maximum(x_lo, y_lo), np.minimum(x_hi, y_hi)
        hit = (lo <= hi) & (hi >= 0) & (lo <= fan.length[..., None])
        b = np.arange(robots.shape[0])
        skip = (b[None, :] == fan.camera[:, None]) | (
            b[None, :] == self.robot_index[fan.obj][:, None]
        )
        return (hit & ~skip[:, None, :]).any(axis=2)

    def occlusion_pymunk(self, space: pymunk.Space, fan: RayFan) -> np.ndarray:
        """The same as `occlusion_numpy`, with one pymunk segment query per ray (slow)."""
        blocked = np.zeros(fan.angles.shape, dtype=bool)
        for p in range(fan.angles.shape[0]):
            start = (float(fan.origin[p, 0]), float(fan.origin[p, 1]))
            query_filter = pymunk.ShapeFilter(group=int(fan.camera[p]) + 1, mask=CAT_ROBOT)
            target_group = int(self.robot_index[fan.obj[p]]) + 1
            for r in range(fan.angles.shape[1]):
                a, t = float(fan.angles[p, r]), float(fan.length[p, r])
                end = (start[0] + t * math.cos(a), start[1] + t * math.sin(a))
                hits = space.segment_query(start, end, 0.0, query_filter)
                blocked[p, r] = any(h.shape.filter.group != target_group for h in hits)
        return blocked

    def visible_fraction(self, fan: RayFan, blocked: np.ndarray) -> np.ndarray:
        """(P,) share of rays in view and unblocked, times the share of height in view."""
        return (fan.in_fov & ~blocked).mean(axis=1) * fan.vertical

    def detect(
        self, robots: np.ndarray, necks: np.ndarray, ball_xy: np.ndarray, rng: np.random.Generator
    ) -> list[tuple[Detection, ...]]:
        """Noisy detections for every camera, in object order."""
        fan = self.fan(robots, necks, ball_xy)
        return self.report(robots, necks, fan, self.occlusion_numpy(robots, fan), rng)

    def report(
        self,
        robots: np.ndarray,
        necks: np.ndarray,
        fan: RayFan,
        blocked: np.ndarray,
        rng: np.random.Generator,
    ) -> list[tuple[Detection, ...]]:
        """Turn ray geometry into noisy detections (misses, noise, image boxes)."""
        spec = self.spec
        n, m = robots.shape[0], len(self.names)
        noise = rng.standard_normal((n, m, 2))[fan.camera, fan.obj]  # fixed draw: deterministic
        missed = (rng.random((n, m)) < spec.miss_probability)[fan.camera, fan.obj]
        frac = self.visible_fraction(fan, blocked)
        keep = np.flatnonzero((frac >= max(spec.min_visible_fraction, 1e-9)) & ~missed)
        seen = (fan.in_fov & ~blocked)[keep]
        rel = fan.cam_rel[keep]
        w, h, hv = spec.width_px, spec.height_px, spec.fov_v_rad / 2
        left = np.floor(
            w / 2 * (1 - np.tan(np.where(seen, rel, -np.inf).max(axis=1)) / self._tan_h)
        )
        right = np.ceil(w / 2 * (1 - np.tan(np.where(seen, rel, np.inf).min(axis=1)) / self._tan_h))
        top = np.floor(h / 2 * (1 - np.tan(np.minimum(fan.e_hi[keep], hv)) / self._tan_v))
        bottom = np.ceil(h / 2 * (1 - np.tan(np.maximum(fan.e_lo[keep], -hv)) / self._tan_v))
        pans = necks[fan.camera[keep], 0]
        cam_bearing = wrap(fan.centre[keep] - robots[fan.camera[keep], 2] - pans)
        cam_bearing = cam_bearing + spec.bearing_noise_rad * noise[keep, 0]
        distance = fan.dist[keep] * np.maximum(0.05, 1 + spec.distance_noise_frac * noise[keep, 1])
        rows = zip(
            fan.camera[keep].tolist(),
            fan.obj[keep].tolist(),
            wrap(cam_bearing + pans).tolist(),
            cam_bearing.tolist(),
            distance.tolist(),
            (0.5 * (fan.e_lo[keep] + fan.e_hi[keep])).tolist(),
            frac[keep].tolist(),
            np.clip(left, 0, w).astype(int).tolist(),
            np.clip(top, 0, h).astype(int).tolist(),
            np.clip(right, 0, w).astype(int).tolist(),
            np.clip(bottom, 0, h).astype(int).tolist(),
            strict=True,
        )
        out: list[list[Detection]] = [[] for _ in range(n)]
        for cam, obj, bearing, cbear, dist, elev, vis, x0, y0, x1, y1 in rows:
            out[cam].append(
                Detection(self.names[obj], bearing, cbear, dist, elev, vis, (x0, y0, x1, y1))
            )
        return [tuple(d) for d in out]


def _slab(origin: np.ndarray, direction: np.ndarray, half: float) -> tuple[np.ndarray, np.ndarray]:
    """Entry and exit ray parameters of the slab |origin + t*direction| <= half."""
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / direction
        t1 = (-half - origin) * inv
        t2 = (half - origin) * inv
    lo, hi = np.minimum(t1, t2), np.maximum(t1, t2)
    parallel = direction == 0
    inside = np.abs(origin) <= half
    lo = np.where(parallel, np.where(inside, -np.inf, np.inf), lo)
    hi = np.where(parallel, np.where(inside, np.inf, -np.inf), hi)
    return lo, hi
