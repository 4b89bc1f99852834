"""The scripted players on hand-made observations: memory, pushing, care near the keeper."""

from __future__ import annotations

import math

import pytest

from agents.percepts import GameInfo, Observation, PlayerInfo, Walk
from agents.scripted import (
    CAREFUL_MPS,
    OPPONENT_MEMORY_S,
    Attacker,
    Goalie,
    Memory,
    Supporter,
)
from physics.camera import Detection

PLAYING = GameInfo("playing", 1, 0, 0, False, "yellow", "skyblue")


def det(name: str, bearing: float, distance: float, fraction: float = 1.0) -> Detection:
    return Detection(name, bearing, bearing, distance, -0.3, fraction, (0, 0, 10, 10))


def obs(t: float, *dets: Detection, odo=(0.0, 0.0, 0.0), game=PLAYING) -> Observation:
    return Observation(t, tuple(dets), 0.0, -0.3, odo, game)


def attacker(kind=Attacker) -> Attacker:
    a = kind()
    a.reset(PlayerInfo("home", 1, "red", "attacker"))
    return a


def test_memory_carries_a_sighting_with_odometry():
    m = Memory()
    m.update(obs(0.0, det("ball", 0.0, 1.0)), ("ball",))
    m.update(obs(0.1, odo=(0.4, 0.0, 0.0)), ("ball",))  # walked 0.4 m straight at it
    ball = m.recent("ball", 0.1, 2.0)
    assert (ball.x_m, ball.y_m) == pytest.approx((0.6, 0.0))
    m.update(obs(0.2, odo=(0.4, 0.0, math.pi / 2)), ("ball",))  # then turned left 90 deg
    ball = m.recent("ball", 0.2, 2.0)
    assert (ball.x_m, ball.y_m) == pytest.approx((0.0, -0.6))  # now on the right
    assert m.recent("ball", 2.5, 2.0) is None  # too old


def test_memory_keeps_the_most_visible_of_several_sightings():
    m = Memory()
    m.update(obs(0.0, det("robot_blue", 0.5, 1.0, 0.3), det("robot_blue", -0.2, 0.4, 0.9)),
             ("robot_blue",))  # fmt: skip
    assert m.recent("robot_blue", 0.0, 1.0).distance_m == pytest.approx(0.4)


def test_attacker_pushes_a_ball_at_a_far_goal_at_top_speed():
    a = attacker()
    cmd = a.act(obs(1.0, det("ball", 0.0, 0.2), det("goal_yellow", 0.0, 1.5)))
    assert isinstance(cmd.walk, Walk)
    assert cmd.walk.forward_mps == pytest.approx(0.15)


def test_attacker_pushes_carefully_near_the_target_goal_and_when_it_has_lost_the_goal():
    near = attacker().act(obs(1.0, det("ball", 0.0, 0.2), det("goal_yellow", 0.0, 0.5)))
    lost = attacker().act(obs(1.0, det("ball", 0.0, 0.2)))
    for cmd in (near, lost):
        assert 0 < cmd.walk.forward_mps <= CAREFUL_MPS < 0.15


def test_attacker_backs_off_an_opponent_it_saw_ahead_a_moment_ago():
    a = attacker()
    goal = det("goal_yellow", 0.0, 0.5)
    a.act(obs(1.0, det("ball", 0.0, 0.25), goal, det("robot_blue", 0.1, 0.3)))
    later = a.act(obs(1.5, det("ball", 0.0, 0.25), goal))  # the keeper now out of view
    assert later.walk.forward_mps < 0
    much_later = a.act(obs(1.6 + OPPONENT_MEMORY_S, det("ball", 0.0, 0.25), goal))
    assert much_later.walk.forward_mps > 0  # forgotten: it pushes again


def test_a_teammate_is_not_taken_for_an_opponent():
    a = attacker()
    goal = det("goal_yellow", 0.0, 0.5)
    cmd = a.act(obs(1.0, det("ball", 0.0, 0.25), goal, det("robot_red", 0.1, 0.3)))
    assert cmd.walk.forward_mps > 0 and a.opponent is None


def test_field_players_leave_their_own_penalty_area():
    for kind in (Attacker, Supporter):
        cmd = attacker(kind).act(obs(1.0, det("ball", 0.0, 0.5), det("goal_skyblue", 0.0, 0.4)))
        assert cmd.walk.forward_mps == 0 and abs(cmd.walk.turn_radps) > 1  # turn away first
        behind = attacker(kind).act(obs(1.0, det("goal_skyblue", math.pi, 0.4)))
        assert behind.walk.forward_mps > 0  # the goal behind: walk on, away from it


@pytest.mark.parametrize("mode", ["initial", "set", "finished"])
def test_everyone_stands_still_outside_playing(mode):
    game = PLAYING._replace(play_mode=mode)
    for player in (attacker(), attacker(Supporter), Goalie()):
        player.reset(PlayerInfo("home", 0, "red"))
        cmd = player.act(obs(1.0, det("ball", 0.3, 0.5), game=game))
        assert cmd.walk == Walk()


def test_goalie_steps_sideways_toward_the_ball_and_stays_in_its_area():
    g = Goalie(max_lateral_m=0.4)
    g.reset(PlayerInfo("home", 0, "red", "goalie"))
    g.act(obs(0.0, game=PLAYING._replace(play_mode="set")))  # home spot taken in SET
    left = g.act(obs(0.1, det("ball", math.radians(60), 1.0)))
    assert left.walk.left_mps > 0
    far = g.act(obs(0.2, det("ball", 0.0, 1.0), odo=(0.0, 0.45, 0.0)))  # past its lateral limit
    assert far.walk.left_mps < 0
