"""The nose camera: what each robot's 53 x 41 deg, 88 x 59 px camera detects.

Objects are the ball, both goals, the six poles and the other robots. For each camera and
object a fan of rays spans the object's angular extent; the visible fraction is the share
of rays inside the horizontal field of view and not blocked by a robot body, times the
share of the object's height inside the vertical field of view. All cameras are scanned in
one call of a compiled kernel (`physics._camera_kernel`); `occlusion_pymunk` casts the same
rays with pymunk segment queries, and the tests keep the two in agreement.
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


class RayFan(NamedTuple):
    """The rays of every candidate (camera, object) pair: P pairs with K rays each."""

    camera: np.ndarray  # (P,) camera (robot) index
    obj: np.ndarray  # (P,) object index into the scene
    origin: np.ndarray  # (P, 2) camera position
    angles: np.ndarray  # (P, K) world angle of each ray
    length: np.ndarray  # (P, K) distance along the ray to the object
    cam_rel: np.ndarray  # (P, K) angle relative to the camera axis
    blocked: np.ndarray  # (P, K) blocked by a robot other than the camera's or the target
    dist: np.ndarray  # (P,) distance camera -> object centre
    cam_centre: np.ndarray  # (P,) bearing of the object's centre from the camera axis
    half: np.ndarray  # (P,) half the object's angular extent
    visible_fraction: np.ndarray  # (P,) before the camera's minimum and its misses


class Camera:
    """Every camera's rays at once. Built once per match; `detect` per control period.

    The work is one call of the compiled `physics._camera_kernel.scan` (or, with
    `kernels="numpy"`, of `physics._camera_numpy.scan`) over buffers this object owns; `fan`
    exposes the rays of a scan for tests and the pymunk check.
    """

    def __init__(
        self,
        spec: CameraSpec,
        field: FieldSpec,
        robot: RobotSpec,
        ball: BallSpec,
        team_colours: tuple[str, ...],
        kernels: str | None = None,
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
        m = len(self.names)
        if m > 32:
            raise ValueError("at most 32 objects (a replay frame keeps a 32-bit mask per robot)")
        self.kind = np.array(
            [KIND_GOAL if lm.kind == "goal" else KIND_POLE for lm in static]
            + [KIND_BALL]
            + [KIND_ROBOT] * n
        )
        ranges = {
            KIND_BALL: spec.range_ball_m,
            KIND_POLE: spec.range_pole_m,
            KIND_GOAL: spec.range_goal_m,
            KIND_ROBOT: spec.range_robot_m,
        }
        goals = [lm for lm in static if lm.kind == "goal"]
        if any(lm.kind == "goal" for lm in static[len(goals) :]):
            raise ValueError("FieldSpec.landmarks() must list the goals first")
        z_top = np.array([lm.height_m for lm in static] + [2 * ball.radius_m] + [0.25] * n)
        k = spec.rays_per_object
        self.robot_index = np.array([-1] * (len(static) + 1) + list(range(n)), dtype=np.int64)
        self._scene = (
            np.array([(lm.x_m, lm.y_m) for lm in static], dtype=float).reshape(-1, 2),
            np.array(
                [(g.x_m, g.y_m + g.radius_m, g.x_m, g.y_m - g.radius_m) for g in goals],
                dtype=float,
            ).reshape(-1, 4),
            np.array([lm.radius_m for lm in static] + [ball.radius_m] + [robot.width_m / 2] * n),
            z_top - spec.height_m,
            np.array([ranges[int(kd)] for kd in self.kind], dtype=float),
            self.robot_index,
            (np.arange(k) + 0.5) / k * 2.0 - 1.0,  # centres of k sub-intervals of -1..1
            self._scalars(),
        )
        self._out = (
            np.zeros((n, m), dtype=np.bool_),  # candidate pairs
            np.zeros((n, m, k)),  # ray angles
            np.zeros((n, m, k)),  # ray lengths
            np.zeros((n, m, k)),  # ray angles from the camera axis
            np.zeros((n, m, k), dtype=np.bool_),  # blocked rays
            np.zeros((n, m, 7)),  # per pair figures
            np.zeros((n, 2)),  # camera positions
            np.zeros((n * m, 2), dtype=np.int64),
            np.zeros((n * m, 5)),
            np.zeros((n * m, 4), dtype=np.int64),
        )
        # bit k: object k detected by the last detect(); overwritten by the next one
        self.seen_mask = np.zeros(n, dtype=np.uint32)
        self._zero_noise = np.zeros((3, n, m))
        self._scratch_mask = np.zeros(n, dtype=np.uint32)
        self._all_present = np.ones(n, dtype=np.bool_)
        # imported here, not at the top: importing numba costs about 0.3 s, which commands
        # that never simulate (`legged --help`, `legged replay info`) should not pay
        from physics._jit import KERNELS

        self.kernels = kernels or KERNELS
        if self.kernels not in ("numba", "numpy"):
            raise ValueError(f"kernels: expected 'numba' or 'numpy', got {self.kernels!r}")
        if self.kernels == "numba":
            from physics._camera_kernel import scan
        else:
            from physics._camera_numpy import scan
        self._impl = scan

    def _scalars(self) -> np.ndarray:
        spec = self.spec
        tan_h, tan_v = math.tan(spec.fov_h_rad / 2), math.tan(spec.fov_v_rad / 2)
        w2, h2 = spec.width_px / 2, spec.height_px / 2
        return np.array(
            [
                self.robot.nose_offset_m,
                spec.fov_h_rad / 2,
                spec.fov_v_rad / 2,
                spec.height_m,
                self.robot.length_m / 2,
                self.robot.width_m / 2,
                _normal_quantile(1.0 - spec.miss_probability),
                max(spec.min_visible_fraction, 1e-9),
                spec.bearing_noise_rad,
                spec.distance_noise_frac,
                w2,
                h2,
                w2 / tan_h,
                h2 / tan_v,
            ]
        )

    def _scan(
        self,
        robots: np.ndarray,
        necks: np.ndarray,
        ball_xy: np.ndarray,
        noise: np.ndarray,
        seen: np.ndarray,
        present: np.ndarray | None,
    ) -> int:
        return int(
            self._impl(  # C-ordered arrays: one compiled signature for every caller
                np.ascontiguousarray(robots), np.ascontiguousarray(necks),
                float(ball_xy[0]), float(ball_xy[1]), noise,
                self._all_present if present is None else np.asarray(present, dtype=np.bool_),
                *self._scene, *self._out, seen,
            )
        )  # fmt: skip

    def detect(
        self,
        robots: np.ndarray,
        necks: np.ndarray,
        ball_xy: np.ndarray,
        rng: np.random.Generator,
        present: np.ndarray | None = None,
    ) -> list[tuple[Detection, ...]]:
        """Noisy detections for every camera, in object order.

        `present` (N,) marks the robots on the field; one taken off (penalised) neither sees,
        nor is seen, nor hides anything. Default: all present.
        """
        n, m = robots.shape[0], len(self.names)
        noise = rng.standard_normal((3, n, m))  # fixed-size draws keep the stream deterministic
        count = self._scan(robots, necks, ball_xy, noise, self.seen_mask, present)
        idx, val, box = self._out[7][:count].tolist(), self._out[8][:count].tolist(), self._out[9]
        boxes = box[:count].tolist()
        out: list[list[Detection]] = [[] for _ in range(n)]
        names = self.names
        for (cam, obj), (bearing, cbear, dist, elev, vis), (x0, y0, x1, y1) in zip(
            idx, val, boxes, strict=True
        ):
            box_px = (x0, y0, x1, y1)
            out[cam].append(Detection(names[obj], bearing, cbear, dist, elev, vis, box_px))
        return [tuple(d) for d in out]

    def fan(
        self,
        robots: np.ndarray,
        necks: np.ndarray,
        ball_xy: np.ndarray,
        present: np.ndarray | None = None,
    ) -> RayFan:
        """Every candidate pair's rays and which of them robots block (no noise drawn)."""
        scratch = self._scratch_mask  # seen_mask stays the last detect()'s
        self._scan(robots, necks, ball_xy, self._zero_noise, scratch, present)
        cand, angles, lengths, cam_rel, blocked, pair, cam_xy = self._out[:7]
        ci, oj = np.nonzero(cand)
        return RayFan(
            ci, oj, cam_xy[ci], angles[ci, oj], lengths[ci, oj], cam_rel[ci, oj],
            blocked[ci, oj], pair[ci, oj, 0], pair[ci, oj, 1], pair[ci, oj, 2], pair[ci, oj, 6],
        )  # fmt: skip

    def occlusion_pymunk(self, space: pymunk.Space, fan: RayFan) -> np.ndarray:
        """`fan.blocked` again, with one pymunk segment query per ray (slow; for checks)."""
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
