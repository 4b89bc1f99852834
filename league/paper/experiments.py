"""`legged paper exp1|exp2`: teaching, trees and tables (III-X), tree-agent trials (VI),
probability pictures (Figures 10-12). Each writes DIR/report.md, DIR/results.json, PNGs."""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from agents.teacher import EXP1_ACTIONS, Teacher
from agents.tree.agent import TreeAgent, TreeAgentConfig
from agents.tree.data import Dataset
from agents.tree.prediction import TreeSet
from league.config import MatchConfig
from league.paper import published as P
from league.paper.report import STATS_HEADER, probability_figure, stats_rows, table
from league.paper.session import Session, Trial
from league.paper.teach import BALL_EXP1, STARTS_EXP1, teach
from league.paper.trees import action_rows, dataset, tree_set

TRIALS_EXP1 = {"center": 12, "left": 12, "right": 16}  # Table VI
Progress = Callable[[int, int], None] | None


def trees_report(data: Dataset, trees: TreeSet) -> dict[str, Any]:
    return {
        "data": len(data.rows),
        "action_data": len(action_rows(data)),
        "action_tree": trees.action.stats(),
        "prediction_trees": {a: t.stats() for a, t in trees.predictions.items()},
    }


def run_trials(
    trees: TreeSet,
    config: MatchConfig,
    seed: int,
    counts: dict[str, int],
    agent_config: TreeAgentConfig | None = None,
    max_steps: int = 12,
    progress: Progress = None,
) -> dict[str, list[Trial]]:
    """Tree-agent trials from each Experiment-1 start (robot placed by hand, ball fixed)."""
    rng = np.random.default_rng(seed)
    out: dict[str, list[Trial]] = {}
    total, done = sum(counts.values()), 0
    teacher = Teacher(EXP1_ACTIONS, 0.0, np.random.default_rng(0))
    for start, n in counts.items():
        out[start] = []
        for _ in range(n):
            session = Session(config, rng.spawn(1)[0])
            x, y = STARTS_EXP1[start]
            jitter = rng.normal(0.0, [0.03, 0.03, math.radians(5.0)])
            session.place(x + jitter[0], y + jitter[1], jitter[2], *BALL_EXP1)
            agent = TreeAgent(trees, config.field, agent_config)
            out[start].append(session.trial(agent, start, max_steps, teacher))
            done += 1
            if progress:
                progress(done, total)
    return out


def table_vi(trials: dict[str, list[Trial]]) -> dict[str, dict[str, Any]]:
    rows = {}
    for start, ts in trials.items():
        steps = sum(t.steps for t in ts)
        re_obs = sum(t.re_observations for t in ts)
        rows[start] = {
            "trials": len(ts),
            "steps": steps,
            "re_observations": re_obs,
            "rate": re_obs / steps if steps else 0.0,
            "goals": sum(t.goal for t in ts),
        }
    return rows


def exp1(
    seed: int, out_dir: Path, config: MatchConfig | None = None, progress: Progress = None
) -> dict:
    config = config or MatchConfig()
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = teach(1, out_dir / "exp1_data.csv", seed, config)
    data = dataset(rows, str(out_dir / "exp1_data.csv"))
    trees = tree_set(data, "fixed", {"experiment": 1, "seed": seed})
    trees.save(out_dir / "exp1_trees.json")
    trials = run_trials(trees, config, seed + 1, TRIALS_EXP1, progress=progress)
    vi = table_vi(trials)
    figures = []
    for k, start in enumerate(TRIALS_EXP1):
        first = trials[start][0]
        name = f"figure_{10 + k}_{start}.png"
        title = f"Experiment 1-{k + 1}: from the {start} mark"
        probability_figure(first.decisions, list(trees.action.classes), title, out_dir / name)
        figures.append(name)
    results = {"exp1": {**trees_report(data, trees), "table_vi": vi, "figures": figures}}
    (out_dir / "results.json").write_text(json.dumps(results, indent=1))
    (out_dir / "report.md").write_text(exp1_markdown(results["exp1"], trees, seed))
    return results


def tree_sections(
    r: dict[str, Any], trees: TreeSet, titles: tuple[str, str, str, str],
    paper_tree: dict[str, Any], paper_stats: dict[str, tuple], paper_order: list[str],
    paper_orders: dict[str, list[str]],
) -> list[str]:  # fmt: skip
    """The four tree tables both experiments print: action tree size, prediction tree
    sizes, the action tree's order and the prediction trees' orders, ours beside the paper's."""
    a, preds = r["action_tree"], r["prediction_trees"]
    keys = ("leaves", "min_depth", "mean_depth", "max_depth")
    size = [["ours", *(a[k] for k in keys)], ["paper", *(paper_tree[k] for k in keys)]]
    order = [["ours", " ".join(a["order"])], ["paper", " ".join(paper_order)]]
    orders = [
        [t, " ".join(trees.predictions[t].order), " ".join(paper_orders.get(t, []))] for t in preds
    ]
    return [
        f"## {titles[0]}\n" + table(["", "leaves", "min", "mean", "max"], size),
        f"## {titles[1]}\n" + table(STATS_HEADER, stats_rows(preds, paper_stats)),
        f"## {titles[2]}\n" + table(["", "order"], order),
        f"## {titles[3]}\n" + table(["tree", "ours", "paper"], orders),
    ]


def exp1_markdown(r: dict[str, Any], trees: TreeSet, seed: int) -> str:
    vi = r["table_vi"]
    vi_rows = [[s, v["trials"], v["steps"], v["re_observations"], v["rate"], v["goals"],
                *P.TABLE_VI[s]] for s, v in vi.items()]  # fmt: skip
    return "\n\n".join(
        [
            f"# Experiment 1 (seed {seed})",
            f"Teaching: {r['data']} data points from 3 starts x 5 teachings "
            f"(paper: about {P.EXP1_DATA}).",
            *tree_sections(
                r,
                trees,
                (
                    "Action decision tree",
                    "Table III: prediction trees",
                    "Table IV: order of the action decision tree",
                    "Table V: order of the prediction trees",
                ),
                P.EXP1_ACTION_TREE,
                P.TABLE_III,
                P.TABLE_IV,
                P.TABLE_V,
            ),
            "## Table VI: re-observations by the tree agent\n"
            + table(
                [
                    "start",
                    "trials",
                    "steps",
                    "re-obs",
                    "rate",
                    "goals",
                    "paper trials",
                    "paper steps",
                    "paper re-obs",
                    "paper rate",
                ],
                vi_rows,
            ),
            "## Figures 10-12\n" + "\n".join(f"![{f}]({f})" for f in r["figures"]),
            DISCUSSION_EXP1,
        ]
    )


DISCUSSION_EXP1 = """## Discussion
Our field, gait and camera are simulated, the teacher is a scripted rule (agents/teacher.py)
rather than a person, and the robot is placed with a few centimetres of hand-placement
noise, so the trees differ in detail from the paper's. What should carry over, and can be
checked above: the ball is at the root of the action tree, the target goal near it; the
prediction trees for landmarks mostly behind the robot (SW, SE) are small; and the tree
agent does not need to look around before every step (rate of re-observation well below 1).
The paper's Table III counts 52 leaves for a depth-2 ball tree built from the ball (11
values) and 3 actions, more than the 33 leaves such a tree can have; we count leaves."""


def exp2(
    seed: int, out_dir: Path, config: MatchConfig | None = None, progress: Progress = None
) -> dict:
    config = config or MatchConfig()
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = teach(2, out_dir / "exp2_data.csv", seed, config, progress)
    data = dataset(rows, str(out_dir / "exp2_data.csv"))
    trees = tree_set(data, "fixed", {"experiment": 2, "seed": seed})
    trees.save(out_dir / "exp2_trees.json")
    results = {"exp2": trees_report(data, trees)}
    (out_dir / "results.json").write_text(json.dumps(results, indent=1))
    (out_dir / "report.md").write_text(exp2_markdown(results["exp2"], trees, seed))
    return results


def exp2_markdown(r: dict[str, Any], trees: TreeSet, seed: int) -> str:
    return "\n\n".join(
        [
            f"# Experiment 2 (seed {seed})",
            f"Teaching: {r['data']} data points, {r['action_data']} kept for the action tree after "
            f"dropping the trainer's marked mistakes "
            f"(paper: {P.EXP2_DATA} and {P.EXP2_ACTION_DATA}).",
            *tree_sections(
                r,
                trees,
                (
                    "Table VII: action decision tree",
                    "Table VIII: prediction trees",
                    "Table IX: order of the action decision tree",
                    "Table X: order of the prediction trees",
                ),
                P.TABLE_VII,
                P.TABLE_VIII,
                P.TABLE_IX,
                P.TABLE_X,
            ),
            DISCUSSION_EXP2,
        ]
    )


DISCUSSION_EXP2 = """## Discussion
Placements cover the whole field at random, with six actions; the trainer's mistakes are
made at the rate that reproduces the paper's 856 of 1,364 data. The paper reports that with
more data the prediction trees put the predicted landmark itself first (Table X); check the
first column above. The paper's Table VIII gives 403 leaves for the ball tree, which with
11 ball values and 6 actions can have at most 66 leaves; we count leaves."""


def sweep(
    seed: int, out_dir: Path, trees_path: Path | None = None, config: MatchConfig | None = None,
    progress: Progress = None,
) -> dict:  # fmt: skip
    """Section 5 on the Experiment-2 trees (given, found in DIR, or taught now)."""
    from league.paper.report import bar_figure, grid_figure
    from league.paper.sweep import run_sweep

    config = config or MatchConfig()
    out_dir.mkdir(parents=True, exist_ok=True)
    path = trees_path or out_dir / "exp2_trees.json"
    if not path.exists():
        exp2(seed, out_dir, config, progress)
    trees = TreeSet.load(path)
    result = run_sweep(trees, config, progress)
    figures = {
        "figure_13.png": grid_figure(config, out_dir / "figure_13.png"),
        "figure_14.png": bar_figure(
            result["landmarks_needed"],
            "Figure 14: landmarks needed (ball included)",
            "share of decided observations",
            out_dir / "figure_14.png",
        ),
        "figure_15.png": bar_figure(
            result["prediction_success"],
            "Figure 15: prediction success by tree",
            "success rate",
            out_dir / "figure_15.png",
        ),
    }
    results = {"sweep": result, "trees": str(path)}
    (out_dir / "results.json").write_text(json.dumps(results, indent=1))
    (out_dir / "report.md").write_text(sweep_markdown(result, path, list(figures)))
    return results


def sweep_markdown(r: dict[str, Any], trees: Path, figures: list[str]) -> str:
    paper_cov = P.SWEEP_DECIDED / P.SWEEP_OBSERVATIONS
    return "\n\n".join(
        [
            "# Section 5: the sweep of simulated observations",
            f"Trees: `{trees}` (Experiment 2).",
            table(
                ["", "observations", "reached a leaf", "coverage"],
                [
                    ["ours", r["observations"], r["decided"], r["coverage"]],
                    ["paper", P.SWEEP_OBSERVATIONS, P.SWEEP_DECIDED, paper_cov],
                ],
            ),
            f"Of these, {r['decided_above_threshold']:,} also give one action more than 0.60. "
            f"Where a leaf is reached, its most probable action agrees with the trainer's order "
            f"in {r['teacher_agreement']:.0%} of the observations.",
            "## Figure 14: landmarks needed (ball included)\n"
            + table(["landmarks", "share"], [[k, v] for k, v in r["landmarks_needed"].items()]),
            "## Figure 15: prediction success\n"
            + table(["tree", "success"], [[k, v] for k, v in r["prediction_success"].items()]),
            "\n".join(f"![{f}]({f})" for f in figures),
            DISCUSSION_SWEEP,
        ]
    )


DISCUSSION_SWEEP = """## Discussion
The grid is derived so the count equals the paper's: 17 x 11 = 187 points 150 mm apart in
the central 2400 x 1500 mm, 24 headings 15 degrees apart, robot and ball never at the same
point: 187 x 186 x 24 = 834,768. (Figure 13's caption says 12 postures; only 24 gives the
paper's count.) Our coverage is higher than the paper's 39 %: our teaching data come from
the same simulated camera as the sweep (same ranges, no lighting changes), while the
paper taught a real robot and simulated the sweep, so its sweep observations were further
from its data. Prediction success is measured by applying the trainer's action
kinematically (no physics, the ball still) and comparing the tree's most probable
direction with the direction seen from the new pose; an observation that falls off a
prediction tree counts as a failure. Differences are reported, not tuned away."""
