"""The Figure 6 decision loop, driven by a tiny hand-made world (no simulator needed)."""

from __future__ import annotations

import math

import pytest

from agents.percepts import GameInfo, MacroAction, Observation, PlayerInfo
from agents.tree.agent import TreeAgent, TreeAgentConfig
from agents.tree.build import build_tree
from agents.tree.prediction import TreeSet
from agents.tree.quantise import (
    ball_direction,
    landmark_direction,
    team_landmarks,
)
from physics.camera import Detection
from physics.field import FieldSpec

FIELD = FieldSpec()
FOV = math.radians(26.5)
GAME = GameInfo("playing", 1, 0, 0, False, "yellow", "skyblue")


def action_trees() -> TreeSet:
    """TG's direction decides: c -> left_forward, d -> forward, e -> right_forward, o -> rotate."""
    tg = ["c", "d", "e", "o", "c", "d"]
    actions = ["left_forward", "forward", "right_forward", "rotate_left", "left_forward", "forward"]
    cols = {"ball": ["h"] * 6, "TG": tg}
    action = build_tree(cols, actions, "fixed", "action")
    # prediction: after forward, TG stays where it was
    pred_cols = {"TG": tg, "act": actions}
    tg_tree = build_tree(pred_cols, tg, "fixed", "TG_next")
    return TreeSet(action, {"TG": tg_tree}, {})


class FakeWorld:
    """One robot whose neck follows commands at 2 rad/s; the goal sits at a fixed bearing."""

    def __init__(self, goal_bearing: float | None) -> None:
        self.pan, self.goal, self.t = 0.0, goal_bearing, 0.0

    def observe(self) -> Observation:
        dets = [Detection("ball", 0.0, -self.pan, 1.0, 0.0, 1.0, (40, 20, 48, 28))]
        if self.goal is not None and abs(self.goal - self.pan) < FOV:
            dets.append(Detection("goal_yellow", self.goal, self.goal - self.pan, 2.0, 0.0, 1.0,
                                  (0, 0, 10, 10)))  # fmt: skip
        return Observation(self.t, tuple(dets), self.pan, -0.2, (0.0, 0.0, 0.0), GAME, 0.1)

    def run(self, agent: TreeAgent, periods: int) -> list:
        commands = []
        for _ in range(periods):
            cmd = agent.act(self.observe())
            commands.append(cmd)
            self.pan += max(-0.2, min(0.2, cmd.pan_rad - self.pan))
            self.t += 0.1
        return commands


def agent(**config) -> TreeAgent:
    a = TreeAgent(action_trees(), FIELD, TreeAgentConfig(**config))
    a.reset(PlayerInfo("home", 1, "red"))
    return a


def test_in_view_landmark_decides_without_panning():
    a = agent()
    cmds = FakeWorld(goal_bearing=0.0).run(a, 1)
    assert cmds[0].walk is MacroAction.FORWARD
    d = a.decisions[0]
    assert d.action == "forward" and not d.re_observed and d.pan_s == 0.0
    assert d.probabilities["forward"] == pytest.approx(1.0)


def test_out_of_view_landmark_is_searched_left_to_right_then_decided():
    a = agent()
    world = FakeWorld(goal_bearing=math.radians(30))
    cmds = world.run(a, 10)
    assert cmds[0].pan_rad == pytest.approx(math.radians(90))  # first to the left end
    assert a.trace() is not None
    decided = [c for c in cmds if c.walk is MacroAction.LEFT_FORWARD]
    assert decided, "found TG at c (15..40 deg) and chose left-forward"
    d = a.decisions[0]
    assert d.re_observed and d.searched == ["TG"] and d.pan_s > 0


def test_a_landmark_never_found_becomes_not_visible():
    a = agent()
    cmds = FakeWorld(goal_bearing=None).run(a, 40)
    assert any(c.walk is MacroAction.ROTATE_LEFT for c in cmds)
    assert a.decisions[0].landmarks["TG"] == {"o": 1.0}


def trees_with_prediction(next_tg: list[str]) -> TreeSet:
    """After right-forward with TG at e, TG is next seen at the given directions."""
    base = action_trees()
    n = len(next_tg)
    pred = build_tree({"TG": ["e"] * n, "act": ["right_forward"] * n}, next_tg, "fixed", "TG_next")
    return TreeSet(base.action, {"TG": pred}, {})


def test_a_certain_prediction_is_used_without_looking():
    a = TreeAgent(trees_with_prediction(["e", "e"]), FIELD, TreeAgentConfig(action_periods=2))
    world = FakeWorld(goal_bearing=math.radians(-20))
    world.run(a, 2)  # sees TG at e, walks right-forward
    world.goal = math.radians(-60)  # now out of view
    world.run(a, 1)
    second = a.decisions[1]
    assert second.action == "right_forward" and not second.re_observed
    assert second.landmarks["TG"]["e"] == pytest.approx(1.0)


def test_peak_search_looks_first_at_the_most_probable_bin():
    trees = trees_with_prediction(["e", "f", "f"])  # f is the peak; right-forward only 0.5
    a = TreeAgent(trees, FIELD, TreeAgentConfig(action_periods=2, search="peak"))
    world = FakeWorld(goal_bearing=math.radians(-20))
    world.run(a, 2)
    world.goal = math.radians(-60)
    cmds = world.run(a, 1)
    assert a.trace()["sought"] == "TG"
    assert cmds[0].pan_rad == pytest.approx(math.radians(-52.5))  # centre of bin f
    left_to_right = TreeAgent(trees, FIELD, TreeAgentConfig(action_periods=2))
    world = FakeWorld(goal_bearing=math.radians(-20))
    world.run(left_to_right, 2)
    world.goal = math.radians(-60)
    assert world.run(left_to_right, 1)[0].pan_rad == pytest.approx(math.radians(90))


def test_the_action_lasts_its_periods_then_the_robot_stops_and_predicts():
    a = agent(action_periods=5)
    world = FakeWorld(goal_bearing=0.0)
    cmds = world.run(a, 7)
    assert [c.walk for c in cmds[:5]] == [MacroAction.FORWARD] * 5
    assert len(a.decisions) == 2  # decided again after stopping
    # the prediction tree said TG stays at d after forward, and it was seen at d again
    assert a.decisions[1].action == "forward"


def test_not_playing_means_standing_still():
    a = agent()
    obs = FakeWorld(0.0).observe()._replace(game=GAME._replace(play_mode="set"))
    cmd = a.act(obs)
    assert cmd.walk.forward_mps == 0 and a.decisions == []


def test_threshold_must_be_a_probability():
    with pytest.raises(ValueError, match="threshold"):
        TreeAgentConfig(threshold=1.5)


@pytest.mark.parametrize(
    ("deg", "letter"),
    [(80, "a"), (50, "b"), (20, "c"), (0, "d"), (-20, "e"), (-50, "f"), (-80, "g"), (100, "o")],
)
def test_landmark_bins_run_left_to_right(deg, letter):
    assert landmark_direction(math.radians(deg)) == letter


def test_ball_bins_split_near_and_far_at_30_degrees():
    assert ball_direction(0.0, math.radians(40)) == "c"  # near, centre
    assert ball_direction(0.0, math.radians(10)) == "h"  # far, centre
    assert ball_direction(math.radians(60), math.radians(10)) == "f"
    assert ball_direction(math.radians(-60), math.radians(40)) == "e"
    assert ball_direction(None) == "o"


def test_team_relative_names_turn_with_the_target_goal():
    home = team_landmarks(FIELD, "yellow")
    away = team_landmarks(FIELD, "skyblue")
    assert home["goal_yellow"] == "TG" and away["goal_yellow"] == "OG"
    assert home["pole_pink_yellow"] == "NW" and away["pole_pink_yellow"] == "SE"
    assert home["pole_pink_green"] == "CW" and away["pole_pink_green"] == "CE"
    assert sorted(home.values()) == sorted(away.values())
