"""Referee rules as tables: (initial state, ball position, time step) -> (state, events)."""

from __future__ import annotations

import numpy as np
import pytest

from physics import FieldSpec
from referee import PlayMode, Referee, RefereeConfig, Snapshot, kickoff_poses
from referee.state import evolve

FIELD = FieldSpec()
CONFIG = RefereeConfig(half_s=600.0, set_s=2.0)
START = Referee(CONFIG).initial_state(6)
PLAYING = evolve(
    START,
    mode=PlayMode.PLAYING,
    clock_s=100.0,
    time_s=110.0,
    mode_s=50.0,
    ball_anchor=(0.0, 0.0, 105.0),
)
# robots well apart, in their own halves, outside the penalty areas
SPREAD = np.array(
    [[-1.3, 0.0, 0, 0, 0, 0], [-0.5, 0.5, 0, 0, 0, 0], [-0.5, -0.5, 0, 0, 0, 0],
     [1.3, 0.0, np.pi, 0, 0, 0], [0.5, 0.5, np.pi, 0, 0, 0], [0.5, -0.5, np.pi, 0, 0, 0]]
)  # fmt: skip


def snap(x: float = 0.0, y: float = 0.0, robots: np.ndarray = SPREAD, contacts=()) -> Snapshot:
    return Snapshot(FIELD, x, y, 0.04, robots, tuple(contacts))


CASES = [
    # name, state, ball, dt, expected changes, expected event kinds
    ("start places for kick-off", START, (0, 0), 0.0,
     {"mode": PlayMode.SET, "kicking_team": "home"}, ["kick_off"]),
    ("set waits", evolve(PLAYING, mode=PlayMode.SET, mode_s=0.5), (0, 0), 0.1,
     {"mode": PlayMode.SET}, []),
    ("set ends", evolve(PLAYING, mode=PlayMode.SET, mode_s=1.95), (0, 0), 0.1,
     {"mode": PlayMode.PLAYING, "mode_s": 0.0}, ["play_started"]),
    ("home scores at +x", PLAYING, (1.46, 0.1), 0.1,
     {"home_score": 1, "mode": PlayMode.SET, "kicking_team": "away"}, ["goal", "kick_off"]),
    ("away scores at -x", PLAYING, (-1.46, -0.1), 0.1,
     {"away_score": 1, "mode": PlayMode.SET, "kicking_team": "home"}, ["goal", "kick_off"]),
    ("after ends change home scores at -x", evolve(PLAYING, half=2, home_side=-1),
     (-1.5, 0.0), 0.1, {"home_score": 1, "kicking_team": "away"}, ["goal", "kick_off"]),
    ("ball on the line is no goal", PLAYING, (1.41, 0.0), 0.1, {"home_score": 0}, []),
    ("ball beside the mouth is no goal but out", PLAYING, (1.45, 0.35), 0.1, {"home_score": 0},
     ["ball_repositioned"]),
    ("no goal outside playing", evolve(PLAYING, mode=PlayMode.SET, mode_s=0.0),
     (1.5, 0), 0.1,
     {"home_score": 0}, []),
    ("clock runs in playing", PLAYING, (0, 0), 0.1, {"clock_s": pytest.approx(100.1)}, []),
    ("clock stopped in set", evolve(PLAYING, mode=PlayMode.SET, mode_s=0.0),
     (0, 0), 0.1,
     {"clock_s": 100.0, "time_s": pytest.approx(110.1)}, []),
    ("half time changes ends, away kicks off", evolve(PLAYING, clock_s=599.95),
     (0, 0), 0.1, {"half": 2, "home_side": -1, "clock_s": 0.0, "mode": PlayMode.SET,
                   "kicking_team": "away"}, ["half_time", "kick_off"]),
    ("full time", evolve(PLAYING, half=2, clock_s=599.95), (0, 0), 0.1,
     {"mode": PlayMode.FINISHED}, ["full_time"]),
    ("goal at the final whistle counts", evolve(PLAYING, half=2, clock_s=599.95),
     (1.5, 0.0), 0.1, {"home_score": 1, "mode": PlayMode.FINISHED},
     ["goal", "kick_off", "full_time"]),
    ("finished stays finished", evolve(PLAYING, mode=PlayMode.FINISHED, half=2,
     clock_s=600.0), (1.5, 0.0), 0.1, {"mode": PlayMode.FINISHED, "home_score": 0}, []),
]  # fmt: skip


@pytest.mark.parametrize(("name", "state", "ball", "dt", "expected", "kinds"), CASES)
def test_rule_table(name, state, ball, dt, expected, kinds):
    new, events, _ = Referee(CONFIG).step(state, snap(*ball), dt)
    for key, value in expected.items():
        assert getattr(new, key) == value, f"{name}: {key}"
    assert [e.kind for e in events] == kinds, name


def test_actions_are_applied_by_priority_not_by_rule_order():
    state = evolve(PLAYING, half=2, clock_s=599.95)
    _, _, actions = Referee(CONFIG).step(state, snap(1.5, 0.0), 0.1)
    assert [a.name for a in actions] == ["AwardGoal", "EndMatch"]


def test_mirrored_goal_gives_the_mirrored_decision():
    home, _, _ = Referee(CONFIG).step(PLAYING, snap(1.5, 0.1), 0.1)
    away, _, _ = Referee(CONFIG).step(evolve(PLAYING, home_side=-1), snap(-1.5, -0.1), 0.1)
    assert (home.home_score, home.away_score) == (away.home_score, away.away_score) == (1, 0)


@pytest.mark.parametrize("side", [1, -1])
@pytest.mark.parametrize("kicking", [True, False])
def test_kickoff_poses_are_in_the_own_half_facing_the_target(side, kicking):
    poses = kickoff_poses(FIELD, 3, side, kicking)
    assert len(poses) == 3
    for x, y, angle in poses:
        assert x * side < 0  # own half
        assert abs(y) < FIELD.half_width_m and abs(x) < FIELD.half_length_m
        assert (angle == 0.0) == (side > 0)
    if not kicking:  # outside the centre circle area around the ball
        assert all(abs(x) >= 0.4 or abs(y) >= 0.4 for x, y, _ in poses)
