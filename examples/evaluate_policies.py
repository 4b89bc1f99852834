"""Evaluate two policies on the PettingZoo env: random actions vs a ball-chasing heuristic.

    python examples/evaluate_policies.py [--episodes 2] [--cycles 600]

The heuristic reads only the observation vector (the ball slot: visible, bearing,
distance, ...), as a learned policy would. With SuperSuit installed, the same env can be
vectorised for a trainer: `supersuit.pettingzoo_env_to_vec_env_v1(parallel_env(...))`.
"""

from __future__ import annotations

import argparse

import numpy as np

from league.env import parallel_env


def chase_ball(obs: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    visible, bearing = obs[0], obs[1]  # slot 0 is the ball
    if visible:
        action = [0.15 * max(0.0, np.cos(bearing)), 0.0, 2.0 * bearing, bearing, -0.5]
    else:
        action = [0.0, 0.0, 0.6, 0.0, -0.3]
    return np.clip(np.array(action, dtype=np.float32), low, high)


def evaluate(policy: str, episodes: int, cycles: int) -> tuple[float, float]:
    env = parallel_env(max_cycles=cycles, reward_weights={"goal": 1.0, "ball_distance": 0.01})
    rng = np.random.default_rng(0)
    returns = []
    for episode in range(episodes):
        obs, _ = env.reset(seed=episode)
        total = 0.0
        while env.agents:
            actions = {}
            for a in env.agents:
                space = env.action_space(a)
                if policy == "random":
                    actions[a] = rng.uniform(space.low, space.high).astype(np.float32)
                else:
                    actions[a] = chase_ball(obs[a], space.low, space.high)
            obs, rewards, _, _, _ = env.step(actions)
            total += sum(v for k, v in rewards.items() if k.startswith("home"))
        returns.append(total)
    return float(np.mean(returns)), float(np.std(returns))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--episodes", type=int, default=2)
    parser.add_argument("--cycles", type=int, default=600)
    args = parser.parse_args()
    for policy in ("random", "chase_ball"):
        mean, std = evaluate(policy, args.episodes, args.cycles)
        print(
            f"{policy:>10}: home team return {mean:8.2f} +- {std:.2f} over {args.episodes} episodes"
        )


if __name__ == "__main__":
    main()
