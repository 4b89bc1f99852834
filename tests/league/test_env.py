"""The PettingZoo API, checked by PettingZoo's own tests over every configuration."""

from __future__ import annotations

import numpy as np
import pytest
from pettingzoo.test import api_test, parallel_api_test, parallel_seed_test, render_test, seed_test

from league.env import env, parallel_env

CONFIGS = {
    "default": {},
    "quantised": {"observation": "quantised"},
    "macro": {"action": "macro"},
    "one_learner": {"learners": ["home_1"], "observation": "quantised", "action": "macro"},
}
SHORT = {"half_s": 15.0, "max_cycles": 150}


@pytest.mark.parametrize("name", CONFIGS)
def test_parallel_api(name):
    parallel_api_test(parallel_env(**SHORT, **CONFIGS[name]), num_cycles=200)


@pytest.mark.parametrize("name", CONFIGS)
def test_aec_api(name):
    api_test(env(**SHORT, **CONFIGS[name]), num_cycles=200)


@pytest.mark.parametrize("name", ["default", "quantised"])
def test_seed_tests(name):
    parallel_seed_test(lambda: parallel_env(**SHORT, **CONFIGS[name]), num_cycles=100)
    seed_test(lambda: env(**SHORT, **CONFIGS[name]), num_cycles=100)


@pytest.mark.parametrize("name", ["default", "quantised"])
def test_render(name):
    render_test(lambda render_mode=None: env(**SHORT, **CONFIGS[name], render_mode=render_mode))


def rollout(seed: int, steps: int) -> list[bytes]:
    e = parallel_env(half_s=60.0, max_cycles=steps)
    obs, _ = e.reset(seed=seed)
    rng = np.random.default_rng(123)
    out = []
    while e.agents:
        actions = {}
        for a in e.agents:
            space = e.action_space(a)
            actions[a] = rng.uniform(space.low, space.high).astype(np.float32)
        obs, rewards, _, _, _ = e.step(actions)
        out.append(b"".join(obs[a].tobytes() for a in sorted(obs)))
        out.append(np.array([rewards[a] for a in sorted(rewards)]).tobytes())
    return out


def test_two_seeded_runs_agree_over_a_long_episode():
    # PettingZoo's seed test has been known to compare a single step only
    a, b, c = rollout(5, 600), rollout(5, 600), rollout(6, 600)
    assert len(a) == len(b) == 2 * 600
    assert a == b
    assert a != c


def test_goal_rewards_match_the_score_and_ground_truth_is_only_in_infos():
    e = parallel_env(half_s=300.0, max_cycles=3000, learners=["home_0"])
    obs, infos = e.reset(seed=0)
    assert "ground_truth" in infos["home_0"] and obs["home_0"].dtype == np.float32
    total = 0.0
    last = None
    while e.agents:
        obs, rewards, _, _, infos = e.step({"home_0": e.action_space("home_0").sample() * 0})
        total += rewards["home_0"]
        last = infos["home_0"]
    score = last["ground_truth"]["score"]
    assert total == score["home"] - score["away"]


def test_rgb_array_is_an_image():
    e = parallel_env(**SHORT, render_mode="rgb_array")
    e.reset(seed=1)
    frame = e.render()
    assert frame.ndim == 3 and frame.shape[2] == 3 and frame.dtype == np.uint8
    assert frame.mean() > 10


@pytest.mark.parametrize(
    ("kwargs", "needle"),
    [
        ({"observation": "pixels"}, "observation"),
        ({"action": "torque"}, "action"),
        ({"learners": ["home_9"]}, "unknown agents"),
        ({"reward_weights": {"style": 1.0}}, "unknown terms"),
    ],
)
def test_bad_options_are_refused(kwargs, needle):
    with pytest.raises(ValueError, match=needle):
        parallel_env(**kwargs)


def test_the_documented_example_runs():
    import subprocess
    import sys
    from pathlib import Path

    script = Path(__file__).resolve().parents[2] / "examples" / "evaluate_policies.py"
    done = subprocess.run(
        [sys.executable, str(script), "--episodes", "1", "--cycles", "50"],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert "chase_ball" in done.stdout and "random" in done.stdout


def test_learners_are_driven_by_their_actions_and_the_rest_by_their_scripted_players():
    e = parallel_env(learners=["home_1"], action="macro")
    e.reset(seed=3)
    calls = {name: 0 for name in e.match.names}

    def counting(name, act):
        def wrapped(obs):
            calls[name] += 1
            return act(obs)

        return wrapped

    for name, player in zip(e.match.names, e.match.players, strict=True):
        player.act = counting(name, player.act)
    for _ in range(5):
        e.step({"home_1": 0})  # forward
    assert calls.pop("home_1") == 0  # a learner's scripted stand-in is never consulted
    assert set(calls.values()) == {5}
