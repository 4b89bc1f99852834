"""`legged paper compare`: beyond the paper, on the same taught data.

A. fixed order vs ID3 vs C4.5 action trees (Experiment-2 data) on the section 5 sweep:
   coverage, agreement with the trainer, landmarks needed.
B. Seeded trials from the Experiment-1 starts (Experiment-1 trees): the tree agent at
   thresholds 0.5-0.9, left-to-right vs peak-direction search, and two baselines: look
   everywhere before every step, and self-localisation (Monte Carlo) with the trainer's
   policy on the estimated pose. Observation time per decision, re-observation rate,
   agreement with the trainer, goals and time to goal.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from pathlib import Path

import numpy as np

from agents.baselines import LocalisingAgent, LookEverywhereAgent
from agents.teacher import EXP1_ACTIONS, EXP2_ACTIONS, Teacher, correct_many
from agents.tree.agent import TreeAgent, TreeAgentConfig
from agents.tree.quantise import ATTRIBUTES, values_of
from agents.tree.route import route
from league.config import MatchConfig
from league.paper.report import bar_figure, table
from league.paper.session import Session, Trial
from league.paper.sweep import Grid, direction_codes, raw_columns
from league.paper.teach import BALL_EXP1, STARTS_EXP1, teach
from league.paper.trees import action_tree, dataset, tree_set

THRESHOLDS = (0.5, 0.6, 0.7, 0.8, 0.9)
Progress = Callable[[int, int], None] | None


def compare_trees(data, config: MatchConfig) -> dict[str, dict[str, float]]:
    grid = Grid.paper()
    codes = direction_codes(config, grid.x, grid.y, grid.heading, grid.ball_x, grid.ball_y)
    letters = {a: np.array(values_of(a))[codes[:, k]] for k, a in enumerate(ATTRIBUTES)}
    raw = raw_columns(config, grid)
    acts = correct_many(grid.x, grid.y, grid.heading, grid.ball_x, grid.ball_y,
                        config.field.half_length_m, EXP2_ACTIONS)  # fmt: skip
    out = {}
    for method in ("fixed", "id3", "c45"):
        tree = action_tree(data, method)
        ratios, depth = route(tree, raw if method == "c45" else letters)
        reached = depth >= 0
        index = np.array([EXP2_ACTIONS.index(c) for c in tree.classes])
        chosen = index[ratios.argmax(axis=1)]
        out[method] = {
            "leaves": tree.stats()["leaves"],
            "coverage": float(reached.mean()),
            "agreement": float((chosen == acts)[reached].mean()) if reached.any() else 0.0,
            "landmarks_needed_mean": float(depth[reached].mean()) if reached.any() else 0.0,
        }
    return out


def _agents(kind: str, trees, config: MatchConfig, seed: int):
    if kind == "look_everywhere":
        return LookEverywhereAgent(trees, config.field)
    if kind == "localising":
        return LocalisingAgent(config.field, EXP1_ACTIONS, seed)
    threshold, search = kind.split("@")
    return TreeAgent(
        trees, config.field, TreeAgentConfig(threshold=float(threshold), search=search)
    )


def compare_agents(
    trees, config: MatchConfig, seed: int, per_start: int, progress: Progress
) -> dict:
    kinds = [f"{t}@left_to_right" for t in THRESHOLDS] + [
        "0.6@peak",
        "look_everywhere",
        "localising",
    ]
    teacher = Teacher(EXP1_ACTIONS, 0.0, np.random.default_rng(0))
    out: dict[str, dict[str, float]] = {}
    total, done = len(kinds) * per_start * len(STARTS_EXP1), 0
    for kind in kinds:
        rng = np.random.default_rng(seed)  # the same placements for every agent
        trials: list[Trial] = []
        for start, (x, y) in STARTS_EXP1.items():
            for _ in range(per_start):
                session = Session(config, rng.spawn(1)[0])
                jitter = rng.normal(0.0, [0.03, 0.03, math.radians(5.0)])
                session.place(x + jitter[0], y + jitter[1], jitter[2], *BALL_EXP1)
                agent = _agents(kind, trees, config, int(rng.integers(1 << 30)))
                trials.append(session.trial(agent, start, 12, teacher))
                done += 1
                if progress:
                    progress(done, total)
        out[kind] = summarise(trials)
    return out


def summarise(trials: list[Trial]) -> dict[str, float]:
    steps = sum(t.steps for t in trials)
    goals = [t for t in trials if t.goal]
    agree = [a for t in trials for a in t.agreement]
    return {
        "trials": len(trials),
        "decisions": steps,
        "pan_s_per_decision": sum(t.pan_s for t in trials) / max(steps, 1),
        "re_observation_rate": sum(t.re_observations for t in trials) / max(steps, 1),
        "agreement": sum(agree) / max(len(agree), 1),
        "goals": len(goals),
        "time_to_goal_s": float(np.mean([t.time_s for t in goals])) if goals else float("nan"),
    }


def compare(seed: int, out_dir: Path, config: MatchConfig | None = None, per_start: int = 6,
            progress: Progress = None) -> dict:  # fmt: skip
    config = config or MatchConfig()
    out_dir.mkdir(parents=True, exist_ok=True)
    exp2_data = dataset(teach(2, out_dir / "exp2_data.csv", seed, config), "exp2")
    trees_part = compare_trees(exp2_data, config)
    exp1_trees = tree_set(dataset(teach(1, out_dir / "exp1_data.csv", seed, config), "exp1"))
    agents_part = compare_agents(exp1_trees, config, seed + 1, per_start, progress)
    results = {"compare": {"trees": trees_part, "agents": agents_part}}
    (out_dir / "results.json").write_text(json.dumps(results, indent=1))
    pan_time = {
        k.replace("@left_to_right", ""): v["pan_s_per_decision"] for k, v in agents_part.items()
    }
    bar_figure(
        pan_time, "observation time per decision", "seconds", out_dir / "observation_time.png"
    )
    (out_dir / "report.md").write_text(markdown(trees_part, agents_part, seed, per_start))
    return results


def markdown(trees: dict, agents: dict, seed: int, per_start: int) -> str:
    tree_rows = [[m, v["leaves"], v["coverage"], v["agreement"], v["landmarks_needed_mean"]]
                 for m, v in trees.items()]  # fmt: skip
    keys = (
        "decisions",
        "pan_s_per_decision",
        "re_observation_rate",
        "agreement",
        "goals",
        "time_to_goal_s",
    )
    agent_rows = [[k, *(v[key] for key in keys)] for k, v in agents.items()]
    return "\n\n".join(
        [
            f"# Beyond the paper (seed {seed})",
            "## A. Action trees on the sweep (Experiment-2 data)\n"
            + table(["method", "leaves", "coverage", "agreement", "landmarks needed"], tree_rows),
            "Coverage: share of the 834,768 sweep observations that reach a leaf. Agreement: "
            "where a leaf is reached, its most probable action is the trainer's order. "
            "Landmarks needed: attributes tested on the way (the ball included). C4.5 splits "
            "raw bearings (degrees) by gain ratio instead of the hand-made bins.",
            f"## B. Agents from the Experiment-1 starts ({per_start} trials per start, same "
            "placements for every agent)\n"
            + table(
                [
                    "agent",
                    "decisions",
                    "pan s / decision",
                    "re-observation",
                    "agreement",
                    "goals",
                    "time to goal s",
                ],
                agent_rows,
            ),
            "`T@left_to_right` is the tree agent at threshold T with the paper's search; "
            "`0.6@peak` uses the peak-direction search the paper proposes. The baselines pan "
            "their full range before every decision.",
            "![observation time](observation_time.png)",
        ]
    )
