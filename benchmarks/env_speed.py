"""PettingZoo parallel steps per second, ours (6 learning agents) beside mpe2 simple_spread N=6."""

from __future__ import annotations

import time
import warnings

import numpy as np


def steps_per_second(make, steps: int = 3000, seed: int = 0) -> float:
    """env.step calls per second. Random actions are drawn before the clock starts, from
    each agent's own action space, so the figure is the environment's alone (a Box sample
    costs about ten times a Discrete one, and the two environments use different spaces)."""
    env = make()
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    pool = 64
    actions = {}
    for a in env.possible_agents:
        space = env.action_space(a)
        space.seed(int(rng.integers(1 << 30)))
        actions[a] = [space.sample() for _ in range(pool)]
    done, start = 0, time.perf_counter()
    while done < steps:
        if not env.agents:
            env.reset(seed=seed + done)
        k = done % pool
        env.step({a: actions[a][k] for a in env.agents})
        done += 1
    return done / (time.perf_counter() - start)


def bench_env() -> None:
    from league.env import parallel_env

    ours = max(steps_per_second(lambda: parallel_env(max_cycles=1000)) for _ in range(2))
    line = f"PettingZoo parallel steps/s, 6 agents: legged_league {ours:,.0f}"
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            from mpe2 import simple_spread_v3
        theirs = max(
            steps_per_second(lambda: simple_spread_v3.parallel_env(N=6, max_cycles=1000))
            for _ in range(2)
        )
        line += f", mpe2 simple_spread N=6 {theirs:,.0f} (ratio {ours / theirs:.2f})"
    except ImportError:
        line += " (pip install mpe2 to compare with simple_spread)"
    print(line)
