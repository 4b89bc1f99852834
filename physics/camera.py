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
from typing import Any, NamedTuple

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
        positive = ("fov_h_rad", "fov_v_rad", "height_m", "range_ball_m", "range_pole_m",
                    "range_goal_m", "range_robot_m")  # fmt: skip
        for name in positive:
            if not getattr(self, name) > 0:
                raise SpecError(f"camera.{name}: expected a value > 0, got {getattr(self, name)!r}")
        for name in ("fov_h_rad", "fov_v_rad"):
            if not getattr(self, name) < math.pi:
                raise SpecError(f"camera.{name}: expected a field of view below pi rad")
        for name in ("rays_per_object", "width_px", "height_px"):
            if getattr(self, name) < 1:
                raise SpecError(
                    f"camera.{name}: expected an integer >= 1, got {getattr(self, name)!r}"
                )
        for name in ("bearing_noise_rad", "distance_noise_frac"):
            if getattr(self, name) < 0:
                raise SpecError(
                    f"camera.{name}: expected a value >= 0, got {getattr(self, name)!r}"
                )
        if not 0 <= self.miss_probability < 1:
            raise SpecError(
                f"camera.miss_probability: expected 0 <= p < 1, got {self.miss_probability!r}"
            )
        if not 0 <= self.min_visible_fraction <= 1:
            raise SpecError("camera.min_visible_fraction: expected a value in [0, 1]")

    @classmethod
    def from_dict(cls, data: dict[str, Any], where: str = "camera") -> CameraSpec:
        return build_frozen(cls, data, where)


class Detection(NamedTuple):
    """One object as the camera reports it (noisy). Angles in rad, positive to the left/up."""

    name: str  # "ball", "goal_yellow", "pole_pink_green", "robot_red", ...
    bearing_rad: float  # relative to the body axis
    camera_bearing_rad: float  # relative to the camera axis
    distance_m: float
    elevation_rad: float  # of the object's centre, relative to the camera axis
    visible_fraction: float
    box_px: tuple[int, int, int, int]  # left, top, right, bottom in the 88 x 59 image


KIND_BALL, KIND_POLE, KIND_GOAL, KIND_ROBOT = 0, 1, 2, 3
# Added to ray directions so no component is exactly zero (no division by zero in the slab
# test); far below any direction component that matters (1e-300 on a unit vector).
_NUDGE = 1e-300 + 1e-300j


def wrap(angle: Any) -> Any:
    """Angles to [-pi, pi)."""
    return np.remainder(angle + np.pi, 2 * np.pi) - np.pi


class RayFan(NamedTuple):
    """The rays of every candidate (camera, object) pair: P pairs with K rays each."""

    camera: np.ndarray  # (P,) camera (robot) index
    obj: np.ndarray  # (P,) object index into the scene
    origin: np.ndarray  # (P,) camera position, complex x + iy
    angles: np.ndarray  # (P, K) world angle of each ray
    length: np.ndarray  # (P, K) distance along the ray to the object
    in_fov: np.ndarray  # (P, K) inside the horizontal field of view
    cam_rel: np.ndarray  # (P, K) angle relative to the camera axis
    dist: np.ndarray  # (P,) distance camera -> object centre
    cam_centre: np.ndarray  # (P,) bearing of the object's centre from the camera axis
    half: np.ndarray  # (P,) half the object's angular extent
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
        self.radius = np.array(
            [lm.radius_m for lm in static] + [ball.radius_m] + [robot.width_m / 2] * n
        )
        self.z_top = np.array([lm.height_m for lm in static] + [2 * ball.radius_m] + [0.25] * n)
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
        k = spec.rays_per_object
        self._fan = (np.arange(k) + 0.5) / k * 2.0 - 1.0  # centres of k sub-intervals of -1..1
        self._static_c = np.array([complex(lm.x_m, lm.y_m) for lm in static])
        goals = [lm for lm in static if lm.kind == "goal"]
        self._n_goals = len(goals)
        if any(lm.kind == "goal" for lm in static[self._n_goals :]):
            raise ValueError("FieldSpec.landmarks() must list the goals first")
        self._post_a = np.array([complex(lm.x_m, lm.y_m + lm.radius_m) for lm in goals])
        self._post_b = np.array([complex(lm.x_m, lm.y_m - lm.radius_m) for lm in goals])
        self._z_top_rel = self.z_top - spec.height_m
        self._goal_x = np.full(len(self.names), np.nan)
        self._goal_x[: self._n_goals] = self._static_c.real[: self._n_goals]
        self._zero_rays = np.zeros(spec.rays_per_object)
        self._box_ids = np.arange(n)
        if len(self.names) > 32:
            raise ValueError("at most 32 objects (a replay frame keeps a 32-bit mask per robot)")
        self.seen_mask = np.zeros(n, dtype=np.uint32)  # bit k: object k detected, last detect()
        own = np.flatnonzero(self.robot_index >= 0)
        self._own_rows, self._own_cols = self.robot_index[own], own
        self._half_h, self._half_v = spec.fov_h_rad / 2, spec.fov_v_rad / 2
        self._tan_h = math.tan(spec.fov_h_rad / 2)
        self._tan_v = math.tan(spec.fov_v_rad / 2)
        self._miss_z = _normal_quantile(1.0 - spec.miss_probability)
        self._min_frac = max(spec.min_visible_fraction, 1e-9)
        w2, h2 = spec.width_px / 2, spec.height_px / 2
        self._px_centre = np.array([[w2], [h2], [w2], [h2]])
        self._px_scale = np.array([[w2 / self._tan_h], [h2 / self._tan_v]] * 2)
        self._edge_limit = np.array([[self._half_h], [self._half_v]] * 2)

    def fan(self, robots: np.ndarray, necks: np.ndarray, ball_xy: np.ndarray) -> RayFan:
        """Rays for every (camera, object) pair that could be in view and in range.

        Points are complex numbers (x + iy) to keep the number of numpy calls small.
        """
        heading = robots[:, 2]
        pos = robots[:, 0] + 1j * robots[:, 1]
        cam = pos + self.robot.nose_offset_m * np.exp(1j * heading)
        xy = np.concatenate((self._static_c, (complex(ball_xy[0], ball_xy[1]),), pos))
        d = xy - cam[:, None]
        dist = np.abs(d)
        centre = np.arctan2(d.imag, d.real)
        half = np.arcsin(np.minimum(self.radius / np.maximum(dist, 1e-9), 1.0))
        g = self._n_goals  # goals come first; a goal's extent is the angle between its posts
        to_post_b = self._post_b - cam[:, None]
        rel_posts = (self._post_a - cam[:, None]) / to_post_b
        span = np.arctan2(rel_posts.imag, rel_posts.real)
        half[:, :g] = 0.5 * np.abs(span)
        centre[:, :g] = np.arctan2(to_post_b.imag, to_post_b.real) + 0.5 * span
        axis = heading + necks[:, 0]
        signed = wrap(centre - axis[:, None])  # bearing of each centre from the camera axis
        cand = (dist <= self.max_range) & (np.abs(signed) <= self._half_h + half)
        cand[self._own_rows, self._own_cols] = False  # a camera does not see its own robot
        ci, oj = np.nonzero(cand)
        cam_centre = signed[ci, oj]
        # |cam_rel| stays below 207 degrees, so the field-of-view test needs no wrapping
        cam_rel = cam_centre[:, None] + half[ci, oj, None] * self._fan
        angles = cam_rel + axis[ci, None]
        dist_p = dist[ci, oj]
        length = (dist_p - self.radius[oj])[:, None] + self._zero_rays
        if self._n_goals:  # rays to a goal end on its goal line
            # cos is never exactly 0 for a float angle, and NaN (not a goal) compares False
            t = (self._goal_x[oj, None] - cam.real[ci, None]) / np.cos(angles)
            length = np.where(t > 0, t, length)
        tilt = necks[ci, 1]
        e_lo = np.arctan2(-self.spec.height_m, dist_p) - tilt  # every object stands on the carpet
        e_hi = np.arctan2(self._z_top_rel[oj], dist_p) - tilt
        hv = self._half_v
        vert = np.maximum(np.minimum(e_hi, hv) - np.maximum(e_lo, -hv), 0.0) / (e_hi - e_lo)
        return RayFan(
            ci, oj, cam[ci], angles, length, np.abs(cam_rel) <= self._half_h, cam_rel,
            dist_p, cam_centre, half[ci, oj], e_lo, e_hi, vert,
        )  # fmt: skip

    def occlusion_numpy(self, robots: np.ndarray, fan: RayFan) -> np.ndarray:
        """(P, K) True where a ray is blocked by a robot other than the camera's or the target.

        An exact ray-box slab test of every ray against every robot body, in each box's frame.
        (Culling by bounding circles first was measured slower at 6 robots.)
        """
        rot = np.exp(-1j * robots[:, 2])  # (B,) into each box's frame
        centres = robots[:, 0] + 1j * robots[:, 1]
        local_o = ((fan.origin[:, None] - centres) * rot)[:, None, :]  # (P, 1, B)
        local_d = np.exp(1j * fan.angles)[..., None] * rot + _NUDGE  # (P, K, B), never 0 + 0j
        x_lo, x_hi = _slab(local_o.real, local_d.real, self.robot.length_m / 2)
        y_lo, y_hi = _slab(local_o.imag, local_d.imag, self.robot.width_m / 2)
        lo, hi = np.maximum(x_lo, y_lo), np.minimum(x_hi, y_hi)
        hit = (lo <= hi) & (hi >= 0) & (lo <= fan.length[..., None])
        skip = (self._box_ids == fan.camera[:, None]) | (
            self._box_ids == self.robot_index[fan.obj][:, None]
        )  # never its own body, and a robot does not hide itself
        hit &= ~skip[:, None, :]
        return hit.any(axis=2)

    def occlusion_pymunk(self, space: pymunk.Space, fan: RayFan) -> np.ndarray:
        """The same as `occlusion_numpy`, with one pymunk segment query per ray (slow)."""
        blocked = np.zeros(fan.angles.shape, dtype=bool)
        for p in range(fan.angles.shape[0]):
            start = (float(fan.origin[p].real), float(fan.origin[p].imag))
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
        k = fan.angles.shape[1]
        return (fan.in_fov & ~blocked).sum(axis=1) * (1.0 / k) * fan.vertical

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
        noise = rng.standard_normal((3, n, m))  # fixed-size draws keep the stream deterministic
        flat = fan.camera * m + fan.obj
        noise_b, noise_d = noise[0].ravel()[flat], noise[1].ravel()[flat]
        missed = noise[2].ravel()[flat] > self._miss_z  # P(z > miss_z) = miss_probability
        frac = self.visible_fraction(fan, blocked)
        keep = np.flatnonzero((frac >= self._min_frac) & ~missed)
        cams, objs = fan.camera[keep], fan.obj[keep]
        seen, rel = (fan.in_fov & ~blocked)[keep], fan.cam_rel[keep]
        step = fan.half[keep] / rel.shape[1]  # each ray stands for a sub-interval of 2 * step
        edges = np.empty((4, keep.size))  # angles of the left, top, right, bottom image edges
        edges[0] = np.where(seen, rel, -np.inf).max(axis=1) + step
        edges[1] = fan.e_hi[keep]
        edges[2] = np.where(seen, rel, np.inf).min(axis=1) - step
        edges[3] = fan.e_lo[keep]
        edges = np.minimum(np.maximum(edges, -self._edge_limit), self._edge_limit)
        px = self._px_centre - np.tan(edges) * self._px_scale
        px[:2] = np.floor(px[:2])
        px[2:] = np.ceil(px[2:])
        boxes = np.minimum(np.maximum(px, 0.0), 2 * self._px_centre).astype(int).T.tolist()
        values = np.empty((5, keep.size))  # bearing, camera bearing, distance, elevation, frac
        values[1] = fan.cam_centre[keep] + spec.bearing_noise_rad * noise_b[keep]
        values[0] = wrap(values[1] + necks[cams, 0])
        values[2] = fan.dist[keep] * np.maximum(0.05, 1 + spec.distance_noise_frac * noise_d[keep])
        values[3] = 0.5 * (fan.e_lo[keep] + fan.e_hi[keep])
        values[4] = frac[keep]
        rows = zip(cams.tolist(), objs.tolist(), values.T.tolist(), boxes, strict=True)
        bits = np.bincount(cams, weights=np.ldexp(1.0, objs), minlength=n)  # pairs are unique
        self.seen_mask = bits.astype(np.uint32)
        out: list[list[Detection]] = [[] for _ in range(n)]
        names = self.names
        for cam, obj, (bearing, cbear, dist, elev, vis), box in rows:
            out[cam].append(Detection(names[obj], bearing, cbear, dist, elev, vis, tuple(box)))
        return [tuple(d) for d in out]


def _normal_quantile(p: float) -> float:
    """z with P(Z <= z) = p for a standard normal (p in (0, 1]); bisection on erf."""
    if p >= 1.0:
        return math.inf
    lo, hi = -10.0, 10.0
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if 0.5 * (1 + math.erf(mid / math.sqrt(2))) < p:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def _slab(origin: np.ndarray, direction: np.ndarray, half: float) -> tuple[np.ndarray, np.ndarray]:
    """Entry and exit ray parameters of the slab |origin + t*direction| <= half.

    `direction` is never exactly 0 (see _NUDGE): a ray parallel to the slab gets huge
    parameters of the right signs, so it hits only when it runs inside the slab.
    """
    inv = 1.0 / direction
    t1 = (-half - origin) * inv
    t2 = (half - origin) * inv
    return np.minimum(t1, t2), np.maximum(t1, t2)
