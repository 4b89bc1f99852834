"""The pymunk world: field walls, goal boxes, poles, the ball and the robots' bodies.

One `pymunk.Space` with a fixed step. Robots are dynamic bodies dragged by a kinematic
control body through force-limited joints (pymunk's top-down "tank" pattern), so a gait
can never exceed its force on the carpet and contacts push back for real. The ball's
rolling resistance is a force-limited joint to the static body. Nothing here reads the
clock or global random state: noise comes from the generator passed in.

Collision categories (pymunk ShapeFilter bits):

    bit  name   what
    0    WALL   the field walls (white, slanted; they return the ball)
    1    GOAL   goal side and back walls
    2    POLE   landmark poles
    3    BALL   the ball
    4    ROBOT  robot bodies (each robot has its own group, so a ray from its nose skips it)
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pymunk
import pymunk.batch

from physics.field import FieldSpec
from physics.robot import BallSpec, RobotSpec

CAT_WALL = 1 << 0
CAT_GOAL = 1 << 1
CAT_POLE = 1 << 2
CAT_BALL = 1 << 3
CAT_ROBOT = 1 << 4
GRAVITY_MPS2 = 9.81
COLLISION_SLOP_M = 0.0005
_BF = pymunk.batch.BodyFields
_READ_FIELDS = _BF.BODY_ID | _BF.ANGLE | _BF.POSITION | _BF.VELOCITY | _BF.ANGULAR_VELOCITY
_SET_FIELDS = _BF.VELOCITY | _BF.ANGULAR_VELOCITY
_AF = pymunk.batch.ArbiterFields
_CONTACT_FIELDS = _AF.BODY_A_ID | _AF.BODY_B_ID | _AF.TOTAL_IMPULSE


@dataclass(frozen=True, slots=True)
class WorldState:
    """Ground truth at one instant. Arrays are copies; rows follow `World.robot_names`.

    ball: (4,) x_m, y_m, vx_mps, vy_mps. robots: (N, 6) x_m, y_m, angle_rad, vx_mps,
    vy_mps, w_radps. necks: (N, 2) pan_rad, tilt_rad. tick: physics steps since start.
    """

    tick: int
    ball: np.ndarray
    robots: np.ndarray
    necks: np.ndarray


class World:
    """The physical match: owns the space, steps it, moves necks and integrates odometry."""

    def __init__(
        self,
        field: FieldSpec,
        robot: RobotSpec,
        ball: BallSpec,
        robot_names: tuple[str, ...],
        rng: np.random.Generator,
        dt_s: float = 0.01,
    ) -> None:
        if not dt_s > 0:
            raise ValueError(f"dt_s: expected > 0, got {dt_s!r}")
        self.field, self.robot_spec, self.ball_spec = field, robot, ball
        self.robot_names = robot_names
        self.dt_s = dt_s
        self.tick = 0
        self._rng = rng
        self.space = pymunk.Space()
        self.space.damping = 1.0 - ball.damping_per_s
        self.space.collision_slop = COLLISION_SLOP_M  # pymunk's default 0.1 is 10 cm here
        self._add_walls()
        self._add_poles()
        self.ball_body = self._add_ball()
        self.robot_bodies: list[pymunk.Body] = []
        self._controls: list[pymunk.Body] = []
        self.robot_shapes: list[pymunk.Poly] = []
        for i in range(len(robot_names)):
            self._add_robot(i)
        self._step = _direct_stepper(self.space)
        from physics import _world_kernel  # here: importing numba costs ~0.3 s (see Camera)

        self._control, self._gather = _world_kernel.control, _world_kernel.gather
        self._gait = np.array(  # relative std, then absolute std of forward, left, turn
            [robot.gait_noise_scale, robot.gait_noise_mps, robot.gait_noise_mps,
             robot.gait_noise_radps]
        )  # fmt: skip
        self._odo_scale = robot.odometry_noise_scale
        self._walk_lo = np.array(
            [-robot.max_backward_mps, -robot.max_sideways_mps, -robot.max_turn_radps]
        )
        self._walk_hi = np.array(
            [robot.max_forward_mps, robot.max_sideways_mps, robot.max_turn_radps]
        )
        self._neck_lo = np.array([robot.pan_min_rad, robot.tilt_min_rad])
        self._neck_hi = np.array([robot.pan_max_rad, robot.tilt_max_rad])
        n = len(robot_names)
        self._command = np.zeros((n, 5))  # walk (forward, left, turn), neck target (pan, tilt)
        self._command_lo = np.concatenate((self._walk_lo, self._neck_lo))
        self._command_hi = np.concatenate((self._walk_hi, self._neck_hi))
        self.walk_cmd = self._command[:, :3]  # forward_mps, left_mps, turn_radps (body frame)
        self.neck_target = self._command[:, 3:]  # pan_rad, tilt_rad
        self.neck = np.zeros((n, 2))  # pan_rad, tilt_rad
        self.odometry = np.zeros((n, 3))  # x_m, y_m, angle_rad in each robot's own frame
        self._buffer = pymunk.batch.Buffer()
        self._body_ids = np.zeros(0, dtype=np.int64)
        self._robot_rows = np.zeros(0, dtype=np.intp)  # set by the first read
        self._control_rows = np.zeros(0, dtype=np.intp)
        self._ball_row = 0
        self._rows = np.zeros((0, 6))  # the last batch read (valid while _cached is)
        self._velocities = np.zeros((0, 3))  # control-body velocities, bound to the buffer
        self._velocity_buffer = pymunk.batch.Buffer()
        self._cached: WorldState | None = None
        self._arbiter_buffer = pymunk.batch.Buffer()
        self._robot_index: dict[int, int] | None = None

    # -- construction -------------------------------------------------------------
    def _static_segment(self, a: tuple[float, float], b: tuple[float, float], cat: int) -> None:
        seg = pymunk.Segment(self.space.static_body, a, b, self.field.wall_thickness_m / 2)
        seg.elasticity, seg.friction = 0.7, 0.3
        seg.filter = pymunk.ShapeFilter(categories=cat)
        self.space.add(seg)

    def _add_walls(self) -> None:
        """Walls and goal boxes; each segment's inner face lies on the line it stands for."""
        f = self.field
        hl, hw, gw, gd = f.half_length_m, f.half_width_m, f.goal_width_m / 2, f.goal_depth_m
        t = f.wall_thickness_m / 2
        self._static_segment((-hl - t, hw + t), (hl + t, hw + t), CAT_WALL)
        self._static_segment((-hl - t, -hw - t), (hl + t, -hw - t), CAT_WALL)
        for sx in (-1.0, 1.0):
            x = sx * (hl + t)
            self._static_segment((x, hw + t), (x, gw + t), CAT_WALL)
            self._static_segment((x, -hw - t), (x, -gw - t), CAT_WALL)
            back = sx * (hl + gd + t)
            self._static_segment((sx * hl, gw + t), (back, gw + t), CAT_GOAL)
            self._static_segment((sx * hl, -gw - t), (back, -gw - t), CAT_GOAL)
            self._static_segment((back, gw + t), (back, -gw - t), CAT_GOAL)

    def _add_poles(self) -> None:
        for lm in self.field.landmarks():
            if lm.kind == "pole":
                c = pymunk.Circle(self.space.static_body, lm.radius_m, (lm.x_m, lm.y_m))
                c.elasticity, c.friction = 0.5, 0.5
                c.filter = pymunk.ShapeFilter(categories=CAT_POLE)
                self.space.add(c)

    def _add_ball(self) -> pymunk.Body:
        b = self.ball_spec
        body = pymunk.Body(b.mass_kg, pymunk.moment_for_circle(b.mass_kg, 0, b.radius_m))
        shape = pymunk.Circle(body, b.radius_m)
        shape.elasticity, shape.friction = b.elasticity, b.friction
        shape.filter = pymunk.ShapeFilter(categories=CAT_BALL)
        rolling = pymunk.PivotJoint(self.space.static_body, body, (0, 0), (0, 0))
        rolling.max_bias = 0
        rolling.max_force = b.rolling_resistance * b.mass_kg * GRAVITY_MPS2
        spin = pymunk.GearJoint(self.space.static_body, body, 0, 1)
        spin.max_bias = 0
        spin.max_force = rolling.max_force * b.radius_m
        self.space.add(body, shape, rolling, spin)
        return body

    def _add_robot(self, i: int) -> None:
        r = self.robot_spec
        body = pymunk.Body(r.mass_kg, r.moment)
        body.position = (0.0, 0.0)
        shape = pymunk.Poly.create_box(body, (r.length_m, r.width_m))
        shape.elasticity, shape.friction = r.elasticity, r.friction
        shape.filter = pymunk.ShapeFilter(group=i + 1, categories=CAT_ROBOT)
        control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        drive = pymunk.PivotJoint(control, body, (0, 0), (0, 0))
        drive.max_bias = 0
        drive.max_force = r.mass_kg * r.max_accel_mps2
        turn = pymunk.GearJoint(control, body, 0.0, 1.0)
        turn.max_bias = 0
        turn.max_force = r.moment * r.max_turn_accel_radps2
        self.space.add(body, shape, control, drive, turn)
        self.robot_bodies.append(body)
        self._controls.append(control)
        self.robot_shapes.append(shape)

    # -- commands -------------------------------------------------------------------
    def place_robot(self, i: int, x_m: float, y_m: float, angle_rad: float) -> None:
        """Put robot i at a pose, at rest (what an assistant referee does by hand)."""
        body = self.robot_bodies[i]
        body.position, body.angle = (x_m, y_m), angle_rad
        body.velocity, body.angular_velocity = (0.0, 0.0), 0.0
        self._controls[i].velocity, self._controls[i].angular_velocity = (0.0, 0.0), 0.0
        self.space.reindex_shapes_for_body(body)
        self._cached = None

    def place_ball(self, x_m: float, y_m: float) -> None:
        body = self.ball_body
        body.position, body.velocity, body.angular_velocity = (x_m, y_m), (0.0, 0.0), 0.0
        self.space.reindex_shapes_for_body(body)
        self._cached = None

    def set_walk(self, i: int, forward_mps: float, left_mps: float, turn_radps: float) -> None:
        """Request a body-frame walk; values beyond the robot's top speeds are clipped."""
        r = self.robot_spec
        self.walk_cmd[i] = (
            min(max(forward_mps, -r.max_backward_mps), r.max_forward_mps),
            min(max(left_mps, -r.max_sideways_mps), r.max_sideways_mps),
            min(max(turn_radps, -r.max_turn_radps), r.max_turn_radps),
        )

    def set_neck(self, i: int, pan_rad: float, tilt_rad: float) -> None:
        """Set the neck's target; it moves there at the neck's top speed, within its limits."""
        r = self.robot_spec
        self.neck_target[i] = (
            min(max(pan_rad, r.pan_min_rad), r.pan_max_rad),
            min(max(tilt_rad, r.tilt_min_rad), r.tilt_max_rad),
        )

    def set_commands(self, walks: np.ndarray, necks: np.ndarray) -> None:
        """Every robot's walk (N, 3) and neck target (N, 2) at once, clipped as above."""
        np.minimum(np.maximum(walks, self._walk_lo), self._walk_hi, out=self.walk_cmd)
        np.minimum(np.maximum(necks, self._neck_lo), self._neck_hi, out=self.neck_target)

    def set_command_rows(self, rows: np.ndarray) -> None:
        """Every robot's command as one (N, 5) array: forward, left, turn, pan, tilt."""
        np.minimum(np.maximum(rows, self._command_lo), self._command_hi, out=self._command)

    # -- time -----------------------------------------------------------------------
    def advance(self, ticks: int) -> None:
        """Run `ticks` physics steps with the current walk and neck commands.

        The gait noise and odometry noise of the period are drawn once, together; the gait,
        odometry and necks are one compiled call (physics/_world_kernel.py).
        """
        period_s = ticks * self.dt_s
        noise = self._rng.standard_normal((len(self.robot_bodies), 9))
        rows = self._rows if self._cached is not None else self._read_bodies()
        if self._velocities.shape[0] != rows.shape[0]:
            self._velocities = np.zeros((rows.shape[0], 3))
            self._velocity_buffer = pymunk.batch.Buffer()
            self._velocity_buffer.set_float_buf(self._velocities.reshape(-1))
        self._control(
            rows, self._robot_rows, self._control_rows, self.walk_cmd, noise, self._gait,
            self._odo_scale, period_s, self.robot_spec.neck_speed_radps * period_s,
            self._velocities, self.odometry, self.neck, self.neck_target,
        )  # fmt: skip
        pymunk.batch.set_space_bodies(self.space, _SET_FIELDS, self._velocity_buffer)
        self._cached = None
        step, dt = self._step, self.dt_s
        for _ in range(ticks):
            step(dt)
        self.tick += ticks

    # -- reading --------------------------------------------------------------------
    def _read_bodies(self) -> np.ndarray:
        """(bodies, 6) angle, x, y, vx, vy, w of every body in the space's native order."""
        buf = self._buffer
        buf.clear()
        pymunk.batch.get_space_bodies(self.space, _READ_FIELDS, buf)
        rows = np.frombuffer(buf.float_buf()).reshape(-1, 6).copy()  # the buffer is reused
        if len(self._body_ids) != rows.shape[0]:
            self._body_ids = np.frombuffer(buf.int_buf(), dtype=np.int64).copy()
            where = {int(bid): k for k, bid in enumerate(self._body_ids)}
            self._ball_row = where[self.ball_body.id]
            self._robot_rows = np.array([where[b.id] for b in self.robot_bodies], dtype=np.intp)
            self._control_rows = np.array([where[b.id] for b in self._controls], dtype=np.intp)
        self._rows = rows
        return rows

    def robot_contacts(self) -> tuple[tuple[int, int, float], ...]:
        """(i, j, |impulse| N s) for each pair of robot bodies touching in the last step."""
        buf = self._arbiter_buffer
        buf.clear()
        pymunk.batch.get_space_arbiters(self.space, _CONTACT_FIELDS, buf)
        ids = np.frombuffer(buf.int_buf(), dtype=np.int64).reshape(-1, 2)
        if not ids.size:
            return ()
        if self._robot_index is None:
            self._robot_index = {b.id: k for k, b in enumerate(self.robot_bodies)}
        robot_of = self._robot_index
        impulses = np.frombuffer(buf.float_buf()).reshape(-1, 2)
        out = []
        for k, (a, b) in enumerate(ids.tolist()):  # a handful of arbiters per step
            if a in robot_of and b in robot_of:
                i, j = sorted((robot_of[a], robot_of[b]))
                out.append((i, j, math.hypot(*impulses[k].tolist())))
        return tuple(out)

    def state(self) -> WorldState:
        """The ground truth now (cached until the world next changes; do not modify)."""
        if self._cached is not None:
            return self._cached
        rows = self._read_bodies()
        n = len(self.robot_bodies)
        ball, robots = np.empty(4), np.empty((n, 6))
        self._gather(rows, self._robot_rows, self._ball_row, ball, robots)
        self._cached = WorldState(self.tick, ball, robots, self.neck.copy())
        return self._cached


def _direct_stepper(space: pymunk.Space) -> Callable[[float], None]:
    """A step function for a space whose bodies are all added before the first step.

    `pymunk.Space.step` spends about 2.4 us of Python per call around Chipmunk's own step
    (deferred adds and removes, post-step callbacks), a third of a step here. The world
    adds nothing during a step and registers no callbacks, so after one ordinary step
    (which checks every body's mass) it calls Chipmunk directly. Falls back to
    `Space.step` if pymunk's internals are not as expected.
    """
    lib, handle = getattr(pymunk, "_chipmunk", None), getattr(space, "_space", None)
    if lib is None or handle is None or not hasattr(lib.lib, "cpSpaceStep"):
        return space.step
    raw = lib.lib.cpSpaceStep
    checked = False

    def step(dt: float) -> None:
        nonlocal checked
        if checked:
            raw(handle, dt)
        else:
            space.step(dt)
            checked = True

    return step
