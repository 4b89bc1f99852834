"""The `legged match` command as a user runs it."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from league.cli import main
from league.match import environment
from league.verify import verify_replay
from replays import read_replay

LEGGED = [sys.executable, "-m", "league"]


def test_match_json_reports_score_time_and_event_counts(tmp_path, capsys):
    out = tmp_path / "m.replay"
    assert main(["match", "--seed", "2", "--duration", "20", "--out", str(out), "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["seed"] == 2 and result["replay"] == str(out) and out.exists()
    assert set(result["score"]) == {"home", "away"}
    assert result["sim_seconds"] >= 20 and result["realtime_factor"] > 0
    assert result["events"]["full_time"] == 1 and result["events"]["kick_off"] >= 2
    goals = result["events"].get("goal", 0)
    assert goals == result["score"]["home"] + result["score"]["away"]


def test_match_without_arguments_writes_a_replay_in_the_current_folder(tmp_path):
    # a full match takes a few seconds; --duration keeps this one short
    done = subprocess.run(
        [*LEGGED, "match", "--duration", "10"], cwd=tmp_path, capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "match-0.replay").exists()
    assert "replay:" in done.stdout


def test_bad_config_exits_2_with_one_line_no_traceback_and_no_replay(tmp_path):
    cfg = tmp_path / "bad.toml"
    cfg.write_text("seed = 1\nspeed = 3\n")
    done = subprocess.run(
        [*LEGGED, "match", "--config", str(cfg)], cwd=tmp_path, capture_output=True, text=True
    )
    assert done.returncode == 2
    assert "Traceback" not in done.stderr
    assert str(cfg) in done.stderr and "speed: unknown key" in done.stderr
    assert not list(tmp_path.glob("*.replay*"))


def test_unknown_player_spec_exits_2(tmp_path, capsys):
    assert main(["match", "--home", "goalie,striker,idle", "--no-replay"]) == 2
    assert "striker" in capsys.readouterr().err


def test_numpy_kernels_play_the_same_kind_of_match_deterministically(tmp_path):
    """LEGGED_KERNELS=numpy (numba missing or unwanted): the match runs, is reproducible,
    says so in its replay, and a numba re-simulation names the environment change."""
    env = {**os.environ, "LEGGED_KERNELS": "numpy"}
    outs = []
    for name in ("a.replay", "b.replay"):
        done = subprocess.run(
            [*LEGGED, "match", "--seed", "5", "--duration", "20", "--out", name, "--json"],
            cwd=tmp_path, capture_output=True, text=True, env=env,
        )  # fmt: skip
        assert done.returncode == 0, done.stderr
        outs.append((tmp_path / name).read_bytes())
    assert outs[0] == outs[1]
    replay = read_replay(tmp_path / "a.replay")
    assert replay.header["environment"]["kernels"] == "numpy"
    assert replay.header["environment"]["numba"] == ""
    if environment()["kernels"] == "numba":
        result = verify_replay(replay)
        assert result.ok or "kernels numpy -> numba" in result.message


def test_an_unknown_kernels_choice_is_refused(tmp_path):
    env = {**os.environ, "LEGGED_KERNELS": "cuda"}
    done = subprocess.run(
        [*LEGGED, "match", "--duration", "5"], cwd=tmp_path, capture_output=True, text=True,
        env=env,
    )  # fmt: skip
    assert done.returncode == 2
    assert done.stderr.startswith("legged: error: environment variable LEGGED_KERNELS")
    assert "cuda" in done.stderr and "Traceback" not in done.stderr


def test_a_match_runs_where_numba_can_cache_nowhere(tmp_path):
    """A read-only install with no writable cache folder: numba refuses cache=True; the
    kernels are then compiled in the process and the match is the same."""
    if environment()["kernels"] != "numba":
        pytest.skip("the kernels run as Python here")
    env = {**os.environ, "NUMBA_CACHE_LOCATOR_CLASSES": "IPythonCacheLocator"}  # finds none
    outs = []
    for name, extra in (("nocache.replay", env), ("cached.replay", dict(os.environ))):
        done = subprocess.run(
            [*LEGGED, "match", "--seed", "1", "--duration", "6", "--out", name],
            cwd=tmp_path, capture_output=True, text=True, env=extra,
        )  # fmt: skip
        assert done.returncode == 0, done.stderr
        outs.append((tmp_path / name).read_bytes())
    assert outs[0] == outs[1]


def test_a_paced_match_is_the_same_match(tmp_path):
    fast, paced = tmp_path / "fast.replay", tmp_path / "paced.replay"
    args = ["match", "--seed", "3", "--duration", "3", "--json"]
    assert main([*args, "--out", str(fast)]) == 0
    assert main([*args, "--out", str(paced), "--realtime", "8"]) == 0
    assert fast.read_bytes() == paced.read_bytes()  # pacing only waits


def test_pacing_waits_for_the_wall_clock():
    from league.config import MatchConfig
    from league.match import Match

    result = Match(MatchConfig(seed=1, half_s=1.0)).run(None, realtime=10.0)
    assert result.wall_seconds >= result.sim_seconds / 10.0 - 0.1  # the last period's wait
    assert result.realtime_factor <= 10.0 * 1.2


def test_a_bad_pace_is_refused(capsys):
    assert main(["match", "--duration", "2", "--realtime", "-1", "--no-replay"]) == 2
    assert "--realtime: expected a factor > 0" in capsys.readouterr().err
