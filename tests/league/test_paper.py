"""The paper's experiments: teaching data, the sweep geometry and count, commands."""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest

from agents.baselines import LocalisingAgent, LookEverywhereAgent
from agents.teacher import EXP1_ACTIONS
from agents.tree.quantise import ATTRIBUTES, ball_direction, landmark_direction, values_of
from league.cli import main
from league.config import MatchConfig
from league.paper import published
from league.paper.session import Session
from league.paper.sweep import Grid, direction_codes, move
from league.paper.teach import BALL_EXP1, HEADER, teach
from league.paper.trees import dataset, tree_set

CONFIG = MatchConfig()


def test_sweep_grid_has_the_papers_count_and_never_puts_robot_on_ball():
    grid = Grid.paper()
    assert len(grid) == published.SWEEP_OBSERVATIONS == 834_768
    assert not np.any((grid.x == grid.ball_x) & (grid.y == grid.ball_y))
    assert np.allclose(np.unique(grid.x), np.round(np.arange(-1.2, 1.21, 0.15), 6))
    assert len(np.unique(grid.heading)) == 24


@pytest.mark.parametrize(
    ("pose", "ball"),
    [
        ((0.0, 0.0, 0.0), (0.6, 0.2)),
        ((-0.9, 0.3, 2.0), (-0.6, 0.5)),
        ((1.0, -0.6, -1.0), (0.2, 0.0)),
    ],
)
def test_sweep_directions_follow_the_quantisation_rules(pose, ball):
    x, y, a = pose
    arrays = (np.array([v]) for v in (x, y, a, ball[0], ball[1]))
    codes = direction_codes(CONFIG, *arrays)[0]
    cx, cy = x + 0.135 * math.cos(a), y + 0.135 * math.sin(a)
    d = math.hypot(ball[0] - cx, ball[1] - cy)
    bearing = math.remainder(math.atan2(ball[1] - cy, ball[0] - cx) - a, 2 * math.pi)
    depression = math.atan2(0.2 - 0.04, d)
    expected = ball_direction(bearing, depression) if d <= 1.8 else "o"
    assert values_of("ball")[codes[0]] == expected
    gx, gy = 1.4, 0.0  # TG, the yellow goal
    tg_bearing = math.remainder(math.atan2(gy - cy, gx - cx) - a, 2 * math.pi)
    visible = math.hypot(gx - cx, gy - cy) <= 3.5
    assert values_of("TG")[codes[1]] == (landmark_direction(tg_bearing) if visible else "o")


def test_kinematic_forward_walks_the_papers_045_m():
    grid = Grid(np.zeros(2), np.zeros(2), np.array([0.0, math.pi / 2]), np.ones(2), np.ones(2))
    x, y, h = move(
        grid, np.array([0, 3]), ("forward", "left_forward", "right_forward", "rotate_left")
    )
    assert x[0] == pytest.approx(0.45) and y[0] == pytest.approx(0.0)
    assert h[1] == pytest.approx(math.pi / 2 + math.radians(45)) and x[1] == 0.0


def test_experiment_1_teaching_writes_sequences_with_every_column(tmp_path):
    out = tmp_path / "exp1.csv"
    rows = teach(1, out, seed=3)
    with open(out, newline="") as f:
        read = list(csv.reader(f))
    assert read[0] == HEADER and len(read) - 1 == len(rows)
    assert 50 <= len(rows) <= 120  # the paper: about 80
    episodes = {r[0] for r in rows}
    assert len(episodes) == 15  # three starts, five teachings each
    assert {r[HEADER.index("action")] for r in rows} <= set(EXP1_ACTIONS)
    assert all(r[HEADER.index("mistake")] == "0" for r in rows)
    assert rows[0][HEADER.index("ball")] != "o"  # the ball before the goal is seen from mid-field
    trees = tree_set(dataset(rows))
    assert trees.action.order[0] == "ball"  # the paper's Table IV: the ball at the root
    assert set(trees.predictions) == set(ATTRIBUTES)
    assert trees.predictions["ball"].attributes == ["ball", "act"]


def test_teaching_is_deterministic_per_seed():
    assert teach(1, None, seed=5) == teach(1, None, seed=5)
    assert teach(1, None, seed=5) != teach(1, None, seed=6)


def test_look_everywhere_baseline_pans_then_decides():
    rows = teach(1, None, seed=1)
    trees = tree_set(dataset(rows))
    session = Session(CONFIG, np.random.default_rng(0))
    session.place(0.0, 0.0, 0.0, *BALL_EXP1)
    trial = session.trial(LookEverywhereAgent(trees, CONFIG.field), "center", 2)
    assert trial.steps >= 2 and trial.re_observations == trial.steps
    assert trial.pan_s / trial.steps > 2.0  # two full sweeps of the neck


def test_monte_carlo_localisation_finds_the_robot():
    session = Session(CONFIG, np.random.default_rng(2))
    session.place(-0.3, 0.2, 0.4, *BALL_EXP1)
    agent = LocalisingAgent(CONFIG.field, EXP1_ACTIONS, seed=1)
    session.trial(agent, "center", 1)
    x, y, a = agent.estimate()
    truth = session.truth()
    # after one look around and one action, the estimate is within a robot length
    assert math.hypot(x - truth.x_m, y - truth.y_m) < 0.3
    assert abs(math.remainder(a - truth.angle_rad, 2 * math.pi)) < 0.5


def test_teach_command_reports_rows(tmp_path, capsys):
    out = tmp_path / "d.csv"
    assert main(["teach", "--exp", "1", "--out", str(out), "--seed", "2"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["rows"] > 0 and out.exists()


@pytest.mark.slow
def test_paper_exp1_writes_report_figures_and_results(tmp_path):
    assert main(["paper", "exp1", "--out", str(tmp_path), "--seed", "1"]) == 0
    results = json.loads((tmp_path / "results.json").read_text())["exp1"]
    assert set(results["table_vi"]) == {"center", "left", "right"}
    assert [v["trials"] for v in results["table_vi"].values()] == [12, 12, 16]
    for v in results["table_vi"].values():
        assert 0.0 < v["rate"] < 1.0  # re-observes at some steps, not at all of them
    report = (tmp_path / "report.md").read_text()
    assert "Table VI" in report and "| paper |" in report
    assert all((tmp_path / f).exists() for f in results["figures"])


@pytest.mark.slow
def test_paper_exp2_and_sweep(tmp_path):
    assert main(["paper", "exp2", "--out", str(tmp_path), "--seed", "1"]) == 0
    exp2 = json.loads((tmp_path / "results.json").read_text())["exp2"]
    assert exp2["data"] == 1364 and 700 < exp2["action_data"] < 1000
    assert exp2["action_tree"]["order"][0] == "ball"
    assert (
        main(
            ["paper", "sweep", "--out", str(tmp_path), "--trees", str(tmp_path / "exp2_trees.json")]
        )
        == 0
    )
    sweep = json.loads((tmp_path / "results.json").read_text())["sweep"]
    assert sweep["observations"] == 834_768
    assert sweep["decided"] == round(sweep["coverage"] * 834_768)
    assert sum(sweep["landmarks_needed"].values()) == pytest.approx(1.0)
    assert set(sweep["prediction_success"]) == set(ATTRIBUTES)
    assert (tmp_path / "figure_14.png").exists() and (tmp_path / "figure_15.png").exists()


def test_a_placements_file_changes_where_the_robot_is_taught(tmp_path, capsys):
    places = tmp_path / "places.toml"
    places.write_text(
        "ball = [0.8, 0.2]\nper_start = 2\nmax_steps = 3\n[starts]\nnear = [0.2, 0.0]\n"
    )
    out = tmp_path / "d.csv"
    assert main(["teach", "--exp", "1", "--out", str(out), "--placements", str(places)]) == 0
    result = json.loads(capsys.readouterr().out)
    assert 2 <= result["rows"] <= 6  # one start, two teachings, at most three steps each


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        ("bal = [1, 0]\n", "bal: unknown key"),
        ("ball = [5, 0]\n", "ball: expected [x_m, y_m] on the carpet"),
        ("per_start = 0\n", "per_start: expected an integer >= 1"),
        ("mistake_rate = 1.5\n", "mistake_rate"),
        ("ball = [\n", "not valid TOML"),
    ],
)
def test_bad_placements_exit_2_naming_the_file_and_key(tmp_path, capsys, text, needle):
    places = tmp_path / "p.toml"
    places.write_text(text)
    assert (
        main(["teach", "--exp", "1", "--out", str(tmp_path / "d.csv"), "--placements", str(places)])
        == 2
    )
    err = capsys.readouterr().err
    assert needle in err and str(places) in err
