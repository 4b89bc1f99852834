"""Physics invariants over many seeded full-length scripted matches (slow)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from league.config import MatchConfig
from league.match import Match
from physics import FieldSpec, RobotSpec
from replays import read_replay

FIELD, ROBOT = FieldSpec(), RobotSpec()


def check_frames(frames) -> None:
    hl, hw, gd = FIELD.half_length_m, FIELD.half_width_m, FIELD.goal_depth_m
    r_ball, slack = 0.04, 0.01
    poles = np.array([(lm.x_m, lm.y_m) for lm in FIELD.landmarks() if lm.kind == "pole"])
    for f in frames:
        x, y = float(f.ball[0]), float(f.ball[1])
        in_goal_box = abs(y) <= FIELD.goal_width_m / 2 and abs(x) <= hl + gd
        assert in_goal_box or (abs(x) <= hl - r_ball + slack and abs(y) <= hw - r_ball + slack), (
            f"ball escaped at tick {f.tick}: {x, y}"
        )
        pos = f.robots[:, :2].astype(float)
        on_field = np.abs(pos[:, 1]) <= hw - ROBOT.width_m / 2 + slack
        benched = np.abs(pos[:, 1]) >= hw + 0.2  # penalised robots wait beside the side wall
        assert np.all(on_field | benched), f"a robot inside a wall at tick {f.tick}"
        assert np.all(np.abs(pos[:, 0]) <= hl + gd), f"tick {f.tick}"
        for a, b in itertools.combinations(range(len(pos)), 2):
            gap = np.hypot(*(pos[a] - pos[b]))
            assert gap >= ROBOT.width_m - slack, f"robots {a},{b} overlap at tick {f.tick}"
        d_poles = np.hypot(*(pos[:, None, :] - poles[None, :, :]).transpose(2, 0, 1))
        assert np.all(d_poles >= FIELD.pole_radius_m + ROBOT.width_m / 2 - slack)


@pytest.mark.slow
@pytest.mark.parametrize("seed", [11, 12, 13, 14])
def test_ball_stays_in_and_robots_never_pass_through_each_other(tmp_path, seed):
    out = tmp_path / "m.replay"
    result = Match(MatchConfig(seed=seed, half_s=150.0)).run(out)
    replay = read_replay(out)
    check_frames(replay.frames)
    goals = [e for e in replay.events if e["kind"] == "goal"]
    assert len(goals) == result.home_score + result.away_score
    kinds = [e["kind"] for e in replay.events]
    for i, kind in enumerate(kinds):
        if kind == "goal":
            assert kinds[i + 1] == "kick_off"  # every goal is followed by a kick-off
    assert kinds.count("half_time") == 1 and kinds.count("full_time") == 1
    check_penalties(replay)


def check_penalties(replay) -> None:
    """A penalised robot is off the field for its whole time, then comes back."""
    times, frames = replay.times, replay.table
    hw = FIELD.half_width_m
    for e in replay.events:
        if e["kind"] != "penalty":
            continue
        over = [o for o in replay.events if o["kind"] == "penalty_over" and o["robot"] == e["robot"]
                and o["time_s"] > e["time_s"]]  # fmt: skip
        end = over[0]["time_s"] if over else replay.duration_s
        if over:
            assert end - e["time_s"] >= e["seconds"] - 1e-6
        inside = (times > e["time_s"] + 1e-6) & (times < end - 1e-6)
        ys = frames["robots"][inside, e["robot"], 1]
        assert np.all(np.abs(ys) > hw), f"robot {e['robot']} back on the field during its penalty"


@pytest.mark.slow
def test_a_full_default_match_has_goals_and_both_halves():
    result = Match(MatchConfig(seed=0)).run(None)
    assert result.events["half_time"] == 1 and result.events["full_time"] == 1
    assert result.sim_seconds >= 1200.0
    assert result.home_score + result.away_score > 0
