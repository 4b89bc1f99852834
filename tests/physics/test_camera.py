"""Camera geometry on hand-made scenes, numpy rays against pymunk queries, mirror symmetry."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from physics import BallSpec, Camera, CameraSpec, FieldSpec, RobotSpec, World

FIELD, ROBOT, BALL = FieldSpec(), RobotSpec(), BallSpec()
EXACT = CameraSpec(bearing_noise_rad=0.0, distance_noise_frac=0.0, miss_probability=0.0)


def camera(n: int, spec: CameraSpec = EXACT) -> Camera:
    return Camera(spec, FIELD, ROBOT, BALL, ("red",) * n)


def robots(*poses: tuple[float, float, float]) -> np.ndarray:
    out = np.zeros((len(poses), 6))
    out[:, :3] = poses
    return out


def necks(n: int, pan: float = 0.0, tilt: float = -0.3) -> np.ndarray:
    return np.tile([pan, tilt], (n, 1)).astype(float)


def seen(cam: Camera, r: np.ndarray, nk: np.ndarray, ball: tuple[float, float], i: int = 0):
    dets = cam.detect(r, nk, np.array(ball), np.random.default_rng(0))[i]
    return {d.name: d for d in dets}


def test_ball_straight_ahead_is_seen_at_its_bearing_and_distance():
    r = robots((0.0, 0.0, 0.0))
    d = seen(camera(1), r, necks(1), (0.8, 0.0))["ball"]
    assert d.bearing_rad == pytest.approx(0.0, abs=1e-9)
    assert d.distance_m == pytest.approx(0.8 - ROBOT.nose_offset_m)
    assert d.visible_fraction == pytest.approx(1.0)
    left, top, right, bottom = d.box_px
    assert left < 44 < right and 0 <= top < bottom <= 59


def test_ball_outside_the_horizontal_field_of_view_is_not_seen():
    r = robots((0.0, 0.0, 0.0))
    # 45 deg to the left: outside +-26.5 deg with the neck straight, inside when panned
    assert "ball" not in seen(camera(1), r, necks(1), (0.6, 0.6))
    d = seen(camera(1), r, necks(1, pan=math.radians(45)), (0.6, 0.6))["ball"]
    assert d.bearing_rad == pytest.approx(math.atan2(0.6, 0.6 - ROBOT.nose_offset_m), abs=1e-9)
    assert d.camera_bearing_rad == pytest.approx(d.bearing_rad - math.radians(45), abs=1e-9)


def test_ball_beyond_range_is_not_seen():
    r = robots((-1.2, 0.0, 0.0))
    assert "ball" in seen(camera(1), r, necks(1), (-1.2 + 0.135 + 1.75, 0.0))
    assert "ball" not in seen(camera(1), r, necks(1), (-1.2 + 0.135 + 1.85, 0.0))


def test_tilt_decides_vertical_visibility():
    r = robots((0.0, 0.0, 0.0))
    near_ball = (0.135 + 0.12, 0.0)  # just in front of the nose, far below a level camera
    assert "ball" not in seen(camera(1), r, necks(1, tilt=math.radians(5)), near_ball)
    assert "ball" in seen(camera(1), r, necks(1, tilt=math.radians(-55)), near_ball)


def test_robot_in_between_occludes_the_ball():
    r = robots((-0.6, 0.0, 0.0), (0.0, 0.0, math.pi / 2))
    assert "ball" not in seen(camera(2), r, necks(2), (0.5, 0.0))
    assert "robot_red" in seen(camera(2), r, necks(2), (0.5, 0.0))


def test_partly_occluded_ball_has_a_fraction_between_zero_and_one():
    # a robot turned across the line of sight, its edge on that line, covers half the ball
    ball = (0.6, 0.0)
    r = robots((-0.6, 0.0, 0.0), (0.0, ROBOT.length_m / 2, math.pi / 2))
    full = seen(camera(2), robots((-0.6, 0.0, 0.0), (0.0, 1.0, 0.0)), necks(2), ball)["ball"]
    part = seen(
        camera(2, CameraSpec(min_visible_fraction=0.0, miss_probability=0.0)), r, necks(2), ball
    )
    assert full.visible_fraction == pytest.approx(1.0)
    assert part["ball"].visible_fraction == pytest.approx(0.5, abs=0.12)


def test_camera_never_sees_its_own_robot():
    r = robots((0.0, 0.0, 0.0), (0.7, 0.0, 0.0))
    names = [
        d.name
        for d in camera(2).detect(r, necks(2), np.array((5.0, 5.0)), np.random.default_rng(0))[0]
    ]
    assert names.count("robot_red") == 1


def test_goal_is_seen_with_the_angle_between_its_posts():
    r = robots((0.5, 0.0, 0.0))
    d = seen(camera(1), r, necks(1, tilt=0.0), (-1.0, 0.5))["goal_yellow"]
    cam_x = 0.5 + ROBOT.nose_offset_m
    assert d.bearing_rad == pytest.approx(0.0, abs=1e-9)
    assert d.distance_m == pytest.approx(FIELD.half_length_m - cam_x)
    half_angle = math.atan2(FIELD.goal_width_m / 2, FIELD.half_length_m - cam_x)
    left, _, right, _ = d.box_px
    expected_px = 2 * 44 * math.tan(half_angle) / math.tan(EXACT.fov_h_rad / 2)
    assert right - left == pytest.approx(expected_px, abs=2)


def test_noise_and_misses_come_from_the_generator_only():
    spec = CameraSpec(miss_probability=0.3)
    r = robots((0.0, 0.0, 0.0))
    a = camera(1, spec).detect(r, necks(1), np.array((0.8, 0.0)), np.random.default_rng(5))
    b = camera(1, spec).detect(r, necks(1), np.array((0.8, 0.0)), np.random.default_rng(5))
    assert a == b
    seen_count = sum(
        "ball" in {d.name for d in camera(1, spec).detect(r, necks(1), np.array((0.8, 0.0)), g)[0]}
        for g in (np.random.default_rng(s) for s in range(400))
    )
    assert 0.6 < seen_count / 400 < 0.8


def mirrored(poses: list[tuple[float, float, float]]) -> list[tuple[float, float, float]]:
    return [(x, -y, -a) for x, y, a in poses]


MIRROR_NAME = {
    "pole_pink_yellow": "pole_yellow_pink",
    "pole_yellow_pink": "pole_pink_yellow",
    "pole_pink_green": "pole_green_pink",
    "pole_green_pink": "pole_pink_green",
    "pole_pink_skyblue": "pole_skyblue_pink",
    "pole_skyblue_pink": "pole_pink_skyblue",
}

pose = st.tuples(st.floats(-1.3, 1.3), st.floats(-0.8, 0.8), st.floats(-math.pi, math.pi))


@settings(max_examples=60, deadline=None)
@given(st.lists(pose, min_size=1, max_size=6), st.floats(-1.5, 1.5), st.floats(-1.0, 0.1),
       st.tuples(st.floats(-1.3, 1.3), st.floats(-0.8, 0.8)))  # fmt: skip
def test_mirrored_scene_gives_mirrored_detections(poses, pan, tilt, ball):
    cam = camera(len(poses))
    nk = necks(len(poses), pan, tilt)
    nk_m = necks(len(poses), -pan, tilt)
    a = cam.detect(robots(*poses), nk, np.array(ball), np.random.default_rng(0))
    b = cam.detect(
        robots(*mirrored(poses)), nk_m, np.array((ball[0], -ball[1])), np.random.default_rng(0)
    )
    for da, db in zip(a, b, strict=True):
        ma = sorted((MIRROR_NAME.get(d.name, d.name), round(-d.bearing_rad, 6)) for d in da)
        mb = sorted((d.name, round(d.bearing_rad, 6)) for d in db)
        assert ma == mb


@settings(max_examples=40, deadline=None)
@given(st.lists(pose, min_size=2, max_size=6), st.floats(-1.5, 1.5),
       st.tuples(st.floats(-1.3, 1.3), st.floats(-0.8, 0.8)))  # fmt: skip
def test_compiled_rays_agree_with_pymunk_segment_queries(poses, pan, ball):
    apart = all(
        math.hypot(p[0] - q[0], p[1] - q[1]) > 0.32 for k, p in enumerate(poses) for q in poses[:k]
    )
    assume(apart)  # bodies never overlap in a match; a ray starting inside one is moot
    names = tuple(f"r{i}" for i in range(len(poses)))
    world = World(FIELD, ROBOT, BALL, names, np.random.default_rng(0))
    for i, (x, y, a) in enumerate(poses):
        world.place_robot(i, x, y, a)
    world.place_ball(*ball)
    cam = camera(len(poses))
    state = world.state()
    fan = cam.fan(state.robots, necks(len(poses), pan), state.ball)
    fast = fan.blocked
    slow = cam.occlusion_pymunk(world.space, fan)
    # rays grazing a box corner may differ by rounding; anything else is a bug
    assert (fast != slow).sum() <= max(1, fast.size // 500)


@settings(max_examples=25, deadline=None)
@given(st.lists(pose, min_size=1, max_size=6), st.floats(-1.5, 1.5), st.floats(-1.2, 0.1),
       st.tuples(st.floats(-1.5, 1.5), st.floats(-1.0, 1.0)), st.integers(0, 2**32 - 1),
       )  # fmt: skip
def test_compiled_scan_equals_the_same_code_run_by_python(poses, pan, tilt, ball, seed):
    """numba must not change what the kernel means (modulo, integer bits, min/max, floor)."""
    from physics._camera_kernel import scan

    if not hasattr(scan, "py_func"):
        pytest.skip("the kernels run as Python here (LEGGED_KERNELS=numpy or no numba)")
    compiled, python = (run_scan(fn, poses, pan, tilt, ball, seed) for fn in (scan, scan.py_func))
    (count_c, out_c, seen_c), (count_p, out_p, seen_p) = compiled, python
    assert count_c == count_p
    np.testing.assert_array_equal(seen_c, seen_p)
    cand = out_c[0]
    np.testing.assert_array_equal(cand, out_p[0])
    for a, b in zip(out_c[1:6], out_p[1:6], strict=True):  # per-pair figures where cast
        np.testing.assert_allclose(a[cand], b[cand], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(out_c[7][:count_c], out_p[7][:count_p])
    np.testing.assert_allclose(out_c[8][:count_c], out_p[8][:count_p], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(out_c[9][:count_c], out_p[9][:count_p])


def run_scan(fn, poses, pan, tilt, ball, seed):
    spec = CameraSpec(miss_probability=0.2)  # noise and misses on
    cam = Camera(spec, FIELD, ROBOT, BALL, ("red",) * len(poses))
    noise = np.random.default_rng(seed).standard_normal((3, len(poses), len(cam.names)))
    present = np.random.default_rng(seed + 1).random(len(poses)) > 0.2
    count = fn(robots(*poses), necks(len(poses), pan, tilt), float(ball[0]), float(ball[1]),
               noise, present, *cam._scene, *cam._out, cam.seen_mask)  # fmt: skip
    return count, [a.copy() for a in cam._out], cam.seen_mask.copy()


@settings(max_examples=40, deadline=None)
@given(st.lists(pose, min_size=1, max_size=6), st.floats(-1.5, 1.5), st.floats(-1.2, 0.1),
       st.tuples(st.floats(-1.5, 1.5), st.floats(-1.0, 1.0)), st.integers(0, 2**32 - 1),
       )  # fmt: skip
def test_numpy_scan_agrees_with_the_kernel(poses, pan, tilt, ball, seed):
    """Two independent codings of the camera (vectorised complex numpy, scalar loops) give
    the same candidates, rays, occlusion, fractions, detections and boxes, to rounding."""
    from physics import _camera_kernel, _camera_numpy

    assume(all(math.hypot(p[0] - q[0], p[1] - q[1]) > 0.32 for k, p in enumerate(poses)
               for q in poses[:k]))  # fmt: skip  # bodies never overlap in a match
    k_count, k_out, k_seen = run_scan(_camera_kernel.scan, poses, pan, tilt, ball, seed)
    n_count, n_out, n_seen = run_scan(_camera_numpy.scan, poses, pan, tilt, ball, seed)
    cand = k_out[0]
    assert (cand != n_out[0]).sum() <= 1  # a pair exactly on a range or view limit may flip
    both = cand & n_out[0]
    for a, b in zip(k_out[1:4], n_out[1:4], strict=True):  # angles, lengths, camera angles
        np.testing.assert_allclose(a[both], b[both], rtol=0, atol=1e-9)
    blocked_k, blocked_n = k_out[4][both], n_out[4][both]
    assert (blocked_k != blocked_n).sum() <= max(1, blocked_k.size // 500)  # grazing rays
    np.testing.assert_allclose(k_out[5][both][:, :6], n_out[5][both][:, :6], rtol=0, atol=1e-9)
    if (blocked_k == blocked_n).all() and (cand == n_out[0]).all():
        np.testing.assert_allclose(k_out[5][both][:, 6], n_out[5][both][:, 6], atol=1e-9)
        k_det = {
            tuple(r): (v, b)
            for r, v, b in zip(
                k_out[7][:k_count].tolist(), k_out[8][:k_count], k_out[9][:k_count], strict=True
            )
        }
        n_det = {
            tuple(r): (v, b)
            for r, v, b in zip(
                n_out[7][:n_count].tolist(), n_out[8][:n_count], n_out[9][:n_count], strict=True
            )
        }
        # a fraction exactly on the reporting threshold may flip; nothing else may
        assert len(set(k_det) ^ set(n_det)) <= 1
        if set(k_det) == set(n_det):
            np.testing.assert_array_equal(k_seen, n_seen)
        for key in set(k_det) & set(n_det):
            np.testing.assert_allclose(k_det[key][0], n_det[key][0], rtol=0, atol=1e-9)
            assert np.abs(k_det[key][1] - n_det[key][1]).max() <= 1  # floor/ceil at an edge


def test_fan_leaves_the_last_detections_seen_mask_alone():
    cam = camera(2)
    r = robots((0.0, 0.0, 0.0), (0.5, 0.5, 1.0))
    cam.detect(r, necks(2), np.array((0.5, 0.0)), np.random.default_rng(0))
    before = cam.seen_mask.copy()
    assert before[0] & (1 << cam.names.index("ball"))
    cam.fan(robots((0.0, 0.0, math.pi), (0.5, 0.5, 1.0)), necks(2), np.array((0.5, 0.0)))
    np.testing.assert_array_equal(cam.seen_mask, before)


def test_a_robot_off_the_field_is_not_seen_hides_nothing_and_sees_nothing():
    cam = camera(3)
    # robot 1 stands between robot 0 and the ball; robot 2 is in robot 0's view
    r = robots((0.0, 0.0, 0.0), (0.55, 0.0, 0.0), (0.8, 0.25, 0.0))
    ball = np.array((0.9, 0.0))
    everyone = cam.detect(r, necks(3), ball, np.random.default_rng(0))
    assert "ball" not in {d.name for d in everyone[0]}  # hidden by robot 1
    assert [d.name for d in everyone[0]].count("robot_red") == 2
    benched = np.array([True, False, True])
    dets = cam.detect(r, necks(3), ball, np.random.default_rng(0), benched)
    names = [d.name for d in dets[0]]
    assert "ball" in names and names.count("robot_red") == 1  # robot 2 only
    assert dets[1] == () and cam.seen_mask[1] == 0
