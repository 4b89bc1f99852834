"""The world's compiled per-period bookkeeping: gait, odometry, necks and state reads.

What `World.advance` and `World.state` did with a score of numpy calls on arrays of six
rows is done here in two calls (numba, no fastmath: IEEE arithmetic in program order, the
same bits on one machine; cached on disk). See physics/_camera_kernel.py for why.
"""

from __future__ import annotations

import math

import numpy as np

from physics._jit import jit


@jit
def control(
    rows: np.ndarray,  # (bodies, 6) angle, x, y, vx, vy, w in the space's order
    robot_rows: np.ndarray,  # (n,) row of each robot body
    control_rows: np.ndarray,  # (n,) row of each robot's kinematic control body
    cmd: np.ndarray,  # (n, 3) commanded forward, left, turn (body frame)
    noise: np.ndarray,  # (n, 9) standard normals: gait relative, gait absolute, odometry
    gait: np.ndarray,  # (4,) relative std, absolute std forward, left, turn
    odo_scale: float,  # relative std of odometry increments
    period_s: float,
    neck_step: float,  # the most a neck joint moves in a period
    velocities: np.ndarray,  # out (bodies, 3): vx, vy, w of every body
    odometry: np.ndarray,  # in/out (n, 3) x, y, angle of each robot's odometry
    neck: np.ndarray,  # in/out (n, 2) pan, tilt
    neck_target: np.ndarray,  # (n, 2)
) -> None:
    """Control-body velocities for the period, odometry and necks moved on by one period.

    The body-frame walk, with gait noise (relative on every component, absolute on moving
    ones), is turned into a world-frame velocity at the mid-period heading. Odometry adds
    the commanded motion with its own noise, also at its mid-period heading.
    """
    for b in range(rows.shape[0]):
        velocities[b, 0], velocities[b, 1], velocities[b, 2] = rows[b, 3], rows[b, 4], rows[b, 5]
    for i in range(cmd.shape[0]):
        f, s, t = cmd[i, 0], cmd[i, 1], cmd[i, 2]
        af = f * (1.0 + gait[0] * noise[i, 0]) + (gait[1] * noise[i, 3] if f != 0.0 else 0.0)
        al = s * (1.0 + gait[0] * noise[i, 1]) + (gait[2] * noise[i, 4] if s != 0.0 else 0.0)
        at = t * (1.0 + gait[0] * noise[i, 2]) + (gait[3] * noise[i, 5] if t != 0.0 else 0.0)
        heading = rows[robot_rows[i], 0] + 0.5 * at * period_s
        c, sn = math.cos(heading), math.sin(heading)
        k = control_rows[i]
        velocities[k, 0] = af * c - al * sn
        velocities[k, 1] = af * sn + al * c
        velocities[k, 2] = at
        df = f * period_s * (1.0 + odo_scale * noise[i, 6])
        dl = s * period_s * (1.0 + odo_scale * noise[i, 7])
        dt = t * period_s * (1.0 + odo_scale * noise[i, 8])
        oh = odometry[i, 2] + 0.5 * dt
        c, sn = math.cos(oh), math.sin(oh)
        odometry[i, 0] += df * c - dl * sn
        odometry[i, 1] += df * sn + dl * c
        odometry[i, 2] = (odometry[i, 2] + dt + math.pi) % (2.0 * math.pi) - math.pi
        for j in range(2):
            neck[i, j] += min(max(neck_target[i, j] - neck[i, j], -neck_step), neck_step)


@jit
def gather(
    rows: np.ndarray,  # (bodies, 6) angle, x, y, vx, vy, w
    robot_rows: np.ndarray,
    ball_row: int,
    ball: np.ndarray,  # out (4,) x, y, vx, vy
    robots: np.ndarray,  # out (n, 6) x, y, angle, vx, vy, w
) -> None:
    """The ball's and robots' rows of a batch read, in WorldState's column order."""
    ball[0], ball[1], ball[2], ball[3] = (
        rows[ball_row, 1], rows[ball_row, 2], rows[ball_row, 3], rows[ball_row, 4],
    )  # fmt: skip
    for i in range(robot_rows.shape[0]):
        r = robot_rows[i]
        robots[i, 0], robots[i, 1], robots[i, 2] = rows[r, 1], rows[r, 2], rows[r, 0]
        robots[i, 3], robots[i, 4], robots[i, 5] = rows[r, 3], rows[r, 4], rows[r, 5]
