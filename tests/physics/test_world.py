"""Physics: gait limits, contacts, the ball kept in by walls, goals, spec validation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from physics import BallSpec, FieldSpec, RobotSpec, SpecError, World

FIELD, ROBOT, BALL = FieldSpec(), RobotSpec(gait_noise_scale=0.0, gait_noise_mps=0.0,
                                            gait_noise_radps=0.0), BallSpec()  # fmt: skip


def world(n: int = 1, robot: RobotSpec = ROBOT, seed: int = 0) -> World:
    return World(FIELD, robot, BALL, tuple(f"r{i}" for i in range(n)), np.random.default_rng(seed))


def test_walk_reaches_the_commanded_speed_and_never_exceeds_the_top_speed():
    w = world()
    w.place_robot(0, -1.0, 0.0, 0.0)
    w.place_ball(1.0, 0.8)
    w.set_walk(0, 10.0, 0.0, 0.0)  # clipped to max_forward_mps
    speeds = []
    for _ in range(30):
        w.advance(10)
        speeds.append(math.hypot(*w.state().robots[0, 3:5]))
    assert max(speeds) <= ROBOT.max_forward_mps + 1e-9
    assert speeds[-1] == pytest.approx(ROBOT.max_forward_mps, rel=1e-3)
    # acceleration is bounded: 0.15 m/s at 0.6 m/s^2 takes 0.25 s
    assert speeds[0] < ROBOT.max_forward_mps


def test_turning_in_place_turns_at_the_commanded_rate():
    w = world()
    w.place_robot(0, 0.0, 0.0, 0.0)
    w.place_ball(1.0, 0.8)
    w.set_walk(0, 0.0, 0.0, 0.5)
    w.advance(200)
    assert w.state().robots[0, 2] == pytest.approx(0.5 * 2.0, abs=0.05)


def test_a_walking_robot_pushes_the_ball_through_contact():
    w = world()
    w.place_robot(0, -0.5, 0.0, 0.0)
    w.place_ball(-0.25, 0.0)
    w.set_walk(0, 0.15, 0.0, 0.0)
    w.advance(400)
    assert w.state().ball[0] > 0.0


@pytest.mark.parametrize("speed", [0.5, 1.0, 3.0])
def test_ball_kicked_at_a_wall_bounces_back_and_stays_inside(speed):
    w = world()
    w.place_robot(0, 1.0, -0.7, 0.0)
    w.place_ball(0.0, 0.75)
    w.ball_body.velocity = (0.1 * speed, speed)
    overlap = speed * w.dt_s  # a discrete step may overlap the wall by one step's travel
    returned = False
    for _ in range(300):
        w.advance(1)
        x, y, _, vy = w.state().ball
        assert abs(y) <= FIELD.half_width_m - BALL.radius_m + overlap
        assert abs(x) <= FIELD.half_length_m + FIELD.goal_depth_m
        returned |= vy < 0
    assert returned


def test_ball_rolled_into_the_goal_mouth_counts_and_stays_in_the_goal_box():
    w = world()
    w.place_robot(0, 0.0, 0.7, 0.0)
    w.place_ball(1.0, 0.0)
    w.ball_body.velocity = (1.5, 0.0)
    scored = False
    for _ in range(400):
        w.advance(1)
        x, y = w.state().ball[:2]
        scored |= FIELD.in_goal(x, y, BALL.radius_m) == 1
        assert x <= FIELD.half_length_m + FIELD.goal_depth_m
    assert scored


def test_rolling_resistance_stops_a_free_ball():
    w = world()
    w.place_robot(0, 0.0, 0.7, 0.0)
    w.place_ball(-0.5, 0.0)
    w.ball_body.velocity = (0.4, 0.0)
    w.advance(500)
    assert math.hypot(*w.state().ball[2:4]) < 1e-3


def test_robots_pushing_each_other_never_overlap():
    w = world(2)
    w.place_robot(0, -0.3, 0.0, 0.0)
    w.place_robot(1, 0.3, 0.02, math.pi)
    w.place_ball(0.0, 0.7)
    w.set_walk(0, 0.15, 0.0, 0.0)
    w.set_walk(1, 0.15, 0.0, 0.0)
    for _ in range(60):
        w.advance(10)
        r = w.state().robots
        assert math.hypot(r[0, 0] - r[1, 0], r[0, 1] - r[1, 1]) > ROBOT.width_m - 0.01


def test_neck_moves_at_its_top_speed_within_its_limits():
    w = world()
    w.set_neck(0, 3.0, -3.0)  # beyond both limits
    w.advance(10)
    assert w.neck[0, 0] == pytest.approx(ROBOT.neck_speed_radps * 0.1)
    w.advance(200)
    assert w.neck[0, 0] == pytest.approx(ROBOT.pan_max_rad)
    assert w.neck[0, 1] == pytest.approx(ROBOT.tilt_min_rad)


def test_odometry_is_noisy_and_not_the_true_pose():
    w = world(robot=RobotSpec())
    w.place_robot(0, -1.0, 0.0, 0.0)
    w.place_ball(1.0, 0.8)
    w.set_walk(0, 0.1, 0.0, 0.2)
    w.advance(300)
    odo = w.odometry[0]
    true = w.state().robots[0]
    moved = math.hypot(true[0] + 1.0, true[1])
    assert moved > 0.2
    assert math.hypot(odo[0] - (true[0] + 1.0), odo[1] - true[1]) > 1e-4


def test_same_seed_same_world_bit_for_bit_and_another_seed_differs():
    def run(seed: int) -> bytes:
        w = world(2, RobotSpec(), seed)
        w.place_robot(0, -0.5, 0.0, 0.0)
        w.place_robot(1, 0.5, 0.0, math.pi)
        w.place_ball(0.0, 0.0)
        w.set_walk(0, 0.15, 0.0, 0.1)
        w.set_walk(1, 0.15, 0.0, -0.1)
        for _ in range(50):
            w.advance(10)
        s = w.state()
        return s.robots.tobytes() + s.ball.tobytes()

    assert run(1) == run(1)
    assert run(1) != run(2)


def test_field_landmarks_are_unique_and_placed_as_designed():
    lms = FIELD.landmarks()
    names = [lm.name for lm in lms]
    assert len(set(names)) == 8
    assert {lm.name for lm in lms if lm.kind == "goal"} == {"goal_yellow", "goal_skyblue"}
    pos = {lm.name: (lm.x_m, lm.y_m) for lm in lms}
    assert pos["pole_pink_yellow"] == (1.5, 1.0) and pos["pole_yellow_pink"] == (1.5, -1.0)
    assert pos["pole_pink_green"] == (0.0, 1.0) and pos["pole_skyblue_pink"] == (-1.5, -1.0)


@pytest.mark.parametrize(
    ("x", "y", "side"),
    [(1.45, 0.0, 1), (1.43, 0.0, 0), (-1.5, 0.2, -1), (1.5, 0.28, 0), (0.0, 0.0, 0)],
)
def test_goal_needs_the_whole_ball_over_the_line_inside_the_mouth(x, y, side):
    assert FIELD.in_goal(x, y, BALL.radius_m) == side


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"length_m": -1.0}, "field.length_m"),
        ({"goal_width_m": 5.0}, "field.goal_width_m"),
        ({"lenght_m": 3.0}, "field.lenght_m: unknown key"),
        ({"length_m": "long"}, "field.length_m: expected a number"),
    ],
)
def test_bad_field_figures_are_refused_with_the_key_named(data, message):
    with pytest.raises(SpecError, match=message):
        FieldSpec.from_dict(data)


def test_noise_free_odometry_follows_the_commanded_arc():
    """Odometry adds each period's commanded step at the period's mid heading (the midpoint
    rule): on an arc that lands at delta / (2 sin(delta / 2)) times the exact arc's point,
    delta being the turn of one period."""
    w = world(robot=RobotSpec(odometry_noise_scale=0.0))
    v, turn, periods = 0.1, 0.3, 40  # 4 s: a 1.2 rad arc of radius v / turn
    w.set_walk(0, v, 0.0, turn)
    for _ in range(periods):
        w.advance(10)
    heading, radius, delta = turn * periods * 0.1, v / turn, turn * 0.1
    midpoint = delta / (2 * math.sin(delta / 2))
    assert w.odometry[0, 2] == pytest.approx(heading, abs=1e-12)
    assert w.odometry[0, 0] == pytest.approx(midpoint * radius * math.sin(heading), rel=1e-9)
    assert w.odometry[0, 1] == pytest.approx(midpoint * radius * (1 - math.cos(heading)), rel=1e-9)


def test_compiled_world_bookkeeping_equals_the_same_code_run_by_python():
    from physics._world_kernel import control

    if not hasattr(control, "py_func"):
        pytest.skip("the kernels run as Python here (LEGGED_KERNELS=numpy or no numba)")
    rng = np.random.default_rng(7)
    n, bodies = 6, 13
    args = [
        rng.normal(size=(bodies, 6)), rng.permutation(bodies)[:n], rng.permutation(bodies)[:n],
        rng.normal(size=(n, 3)) * (rng.random((n, 3)) > 0.3), rng.normal(size=(n, 9)),
        np.array([0.1, 0.005, 0.005, 0.02]), 0.03, 0.1, 0.35,
    ]  # fmt: skip
    results = []
    for fn in (control, control.py_func):
        same = np.random.default_rng(8)  # the same in/out arrays for both runs
        state = [np.zeros((bodies, 3)), same.normal(size=(n, 3)), same.normal(size=(n, 2)),
                 same.normal(size=(n, 2))]  # fmt: skip
        fn(*args, *state)
        results.append(state)
    for a, b in zip(*results, strict=True):
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-12)
