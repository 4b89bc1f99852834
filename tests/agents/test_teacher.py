"""The trainer: sensible orders, mistakes at the configured rate, scalar = vectorised."""

from __future__ import annotations

import math

import numpy as np
import pytest

from agents.teacher import EXP1_ACTIONS, EXP2_ACTIONS, Teacher, TeachingTruth, correct_many


def teacher(actions=EXP2_ACTIONS, rate=0.0, seed=0) -> Teacher:
    return Teacher(actions, rate, np.random.default_rng(seed))


def test_behind_the_ball_facing_the_goal_means_forward():
    t = TeachingTruth(0.0, 0.0, 0.0, 0.8, 0.0, 1.4)
    assert teacher(EXP1_ACTIONS).correct(t) == "forward"


def test_ball_to_the_left_means_left_forward_and_far_behind_means_rotate():
    t = TeachingTruth(0.0, 0.0, 0.0, 0.8, 0.3, 1.4)
    assert teacher(EXP1_ACTIONS).correct(t) == "left_forward"
    behind = TeachingTruth(0.0, 0.0, math.pi, 0.8, 0.0, 1.4)
    assert teacher(EXP2_ACTIONS).correct(behind) in ("rotate_left", "rotate_right")


def test_close_behind_the_ball_tracks_it_in_experiment_2():
    t = TeachingTruth(0.6, 0.0, 0.0, 0.9, 0.05, 1.4)
    assert teacher().correct(t) == "track_ball"


def test_in_front_of_the_ball_goes_around_it():
    # robot between ball and goal: it must not walk straight at the ball
    t = TeachingTruth(1.0, 0.0, math.pi, 0.5, 0.0, 1.4)
    assert teacher(EXP1_ACTIONS).correct(t) in ("left_forward", "right_forward")


def test_mistakes_come_at_the_configured_rate_and_are_marked():
    tch = teacher(EXP2_ACTIONS, 0.3, seed=2)
    t = TeachingTruth(0.0, 0.0, 0.0, 0.8, 0.0, 1.4)
    orders = [tch.order(t) for _ in range(2000)]
    mistakes = [a for a, m in orders if m]
    assert 0.26 < len(mistakes) / 2000 < 0.34
    assert all(a != tch.correct(t) for a in mistakes)
    assert all(a == tch.correct(t) for a, m in orders if not m)


@pytest.mark.parametrize("actions", [EXP1_ACTIONS, EXP2_ACTIONS])
def test_vectorised_orders_equal_the_scalar_ones(actions):
    rng = np.random.default_rng(4)
    n = 3000
    x, y = rng.uniform(-1.3, 1.3, n), rng.uniform(-0.8, 0.8, n)
    a = rng.uniform(-math.pi, math.pi, n)
    bx, by = rng.uniform(-1.3, 1.3, n), rng.uniform(-0.8, 0.8, n)
    fast = correct_many(x, y, a, bx, by, 1.4, actions)
    tch = teacher(actions)
    slow = [
        actions.index(tch.correct(TeachingTruth(*v, 1.4)))
        for v in zip(x, y, a, bx, by, strict=True)
    ]
    assert (fast == np.array(slow)).mean() > 0.999  # only exact ties on a boundary may differ


def test_bad_teacher_settings_are_refused():
    with pytest.raises(ValueError, match="mistake_rate"):
        Teacher(EXP1_ACTIONS, 1.5, np.random.default_rng(0))
    with pytest.raises(ValueError, match="actions"):
        Teacher(("forward", "jump"), 0.0, np.random.default_rng(0))
