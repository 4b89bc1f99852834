"""The decision loop of the paper's Figure 6, as an Agent.

1. predict every landmark's direction from the previous step (prediction trees, eq. 10),
2. observe what is in view, 3. update, 4. compute the action probabilities, 5. act when one
exceeds the threshold (0.60), otherwise 6. choose the next landmark (not yet observed here,
nearest the root of the action tree, uncertain prediction) and 7. pan to find it; a sweep
that ends without it makes it "o". 8. The action lasts four walk cycles (4.8 s) while the
neck watches the ball, the root of the tree; 9. then the robot stops and 10. starts over.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from agents.percepts import Command, MacroAction, Observation, PlayerInfo, Walk
from agents.tree.gain import entropy
from agents.tree.model import compensate
from agents.tree.prediction import ACTION_ATTRIBUTE, TreeSet
from agents.tree.quantise import (
    MISSING,
    bin_centre_rad,
    detection_direction,
    team_landmarks,
    values_of,
)
from physics.field import FieldSpec

SEARCHES = ("left_to_right", "peak")
Dist = dict[str, float]


@dataclass(frozen=True, slots=True)
class TreeAgentConfig:
    threshold: float = 0.60  # act when one action's probability exceeds this
    search: str = "left_to_right"  # the paper's fixed strategy, or "peak" (its proposal)
    action_periods: int = 48  # 4.8 s of walking per action at a 0.1 s control period
    search_tilt_rad: float = math.radians(-12.0)
    pan_limit_rad: float = math.radians(90.0)
    certain_bits: float = 0.05  # a prediction with less entropy than this is not checked
    default_action: str | None = None  # when all is searched and none passes; None: the best

    def __post_init__(self) -> None:
        if not 0.0 < self.threshold < 1.0:
            raise ValueError(f"threshold: expected 0 < t < 1, got {self.threshold!r}")
        if self.search not in SEARCHES:
            raise ValueError(f"search: expected one of {SEARCHES}, got {self.search!r}")
        if self.action_periods < 1:
            raise ValueError("action_periods: expected >= 1")


@dataclass
class Decision:
    """One decision as the paper's Figures 10-12 show it."""

    time_s: float
    action: str
    probabilities: Dist
    landmarks: dict[str, Dist]  # distributions at decision time
    observed: list[str]  # attributes looked at (or found in view) at this position
    searched: list[str]  # attributes the robot panned to find
    pan_s: float
    re_observed: bool
    defaulted: bool = False


@dataclass
class _Position:
    """State of the decision at the current position (reset after every action)."""

    dists: dict[str, Dist]
    observed: set[str] = field(default_factory=set)
    searched: list[str] = field(default_factory=list)
    sought: str | None = None
    plan: list[float] = field(default_factory=list)  # pan targets still to visit
    pan_s: float = 0.0


class TreeAgent:
    """Decides by the action tree and prediction trees; never localises itself."""

    role = "tree"

    def __init__(
        self, trees: TreeSet, field_spec: FieldSpec, config: TreeAgentConfig | None = None
    ):
        self.trees = trees
        self.field = field_spec
        self.config = config or TreeAgentConfig()
        self.attributes = list(trees.action.order)
        self.actions = list(trees.action.classes)
        self.decisions: list[Decision] = []
        self._reset_state()

    def _reset_state(self) -> None:
        self._here: _Position | None = None
        self._walking: str | None = None
        self._walk_left = 0
        self._last: tuple[dict[str, Dist], str] | None = None  # dists and action of last step
        self._trace: dict[str, Any] | None = None
        self._ball: tuple[float, float] | None = None  # last seen ball bearing and tilt

    def reset(self, info: PlayerInfo) -> None:
        self.decisions = []
        self._reset_state()

    def trace(self) -> dict[str, Any] | None:
        return self._trace

    # -- the loop ------------------------------------------------------------------
    def act(self, obs: Observation) -> Command:
        seen = self._quantise(obs)
        if obs.game.play_mode != "playing" or obs.game.penalised:
            # placed by hand or taken off: the last step predicts nothing about the next
            self._here, self._walking, self._last = None, None, None
            self._trace = {"phase": "waiting"}
            return self._watch_ball(Walk())
        if self._walking is not None:
            self._walk_left -= 1
            if self._walk_left > 0:
                self._trace = {"phase": "walking", "action": self._walking}
                return self._watch_ball(MacroAction(self._walking))
            self._walking = None  # step 9: stop locomotion
        if self._here is None:
            self._here = _Position(self._predict())  # step 1
        return self._decide(obs, seen)

    def _decide(self, obs: Observation, seen: dict[str, str]) -> Command:
        here = self._here
        assert here is not None
        for attr, value in seen.items():  # steps 2-3
            here.dists[attr] = {value: 1.0}
            here.observed.add(attr)
        if here.sought is not None and here.sought in seen:
            here.sought, here.plan = None, []
        probs = self._action_probabilities(here.dists)  # step 4
        best = max(self.actions, key=lambda a: (probs[a], -self.actions.index(a)))
        if probs[best] > self.config.threshold:  # step 5
            return self._start(best, probs, obs)
        if here.sought is None or not here.plan:
            if here.sought is not None:  # a sweep ended without the landmark: not visible
                here.dists[here.sought] = {MISSING: 1.0}
                here.observed.add(here.sought)
                here.sought = None
                return self._decide(obs, {})
            nxt = self._next_landmark(here)  # step 6
            if nxt is None:
                default = self.config.default_action or best
                return self._start(default, probs, obs, defaulted=True)
            here.sought, here.plan = nxt, self._search_plan(nxt, here.dists[nxt])
            here.searched.append(nxt)
        return self._search(obs, probs)  # step 7

    def _start(
        self, action: str, probs: Dist, obs: Observation, defaulted: bool = False
    ) -> Command:
        here = self._here
        assert here is not None
        self.decisions.append(
            Decision(
                obs.time_s, action, probs, {a: dict(d) for a, d in here.dists.items()},
                sorted(here.observed), list(here.searched), here.pan_s, bool(here.searched),
                defaulted,
            )
        )  # fmt: skip
        self._last = (here.dists, action)
        self._here = None
        self._walking, self._walk_left = action, self.config.action_periods
        self._trace = {
            "phase": "decided",
            "action": action,
            "probabilities": probs,
            "sought": None,
            "pan_s": here.pan_s,
            "re_observed": bool(here.searched),
        }
        return self._watch_ball(MacroAction(action))

    def _search(self, obs: Observation, probs: Dist) -> Command:
        here = self._here
        assert here is not None and here.plan
        target = here.plan[0]
        if abs(obs.pan_rad - target) < math.radians(1.0):
            here.plan.pop(0)
        here.pan_s += obs.period_s
        self._trace = {
            "phase": "searching",
            "probabilities": probs,
            "sought": here.sought,
            "pan_s": here.pan_s,
            "re_observed": True,
        }
        return Command(Walk(), target, self.config.search_tilt_rad)

    # -- pieces ----------------------------------------------------------------------
    def _quantise(self, obs: Observation) -> dict[str, str]:
        """Quantised directions of the attributes in view now (team-relative names)."""
        names = team_landmarks(self.field, obs.game.target_goal)
        seen: dict[str, str] = {}
        for det in obs.detections:
            attr = "ball" if det.name == "ball" else names.get(det.name)
            if attr is None or attr in seen:
                continue
            if attr == "ball":
                self._ball = (det.bearing_rad, obs.tilt_rad + det.elevation_rad)
            value = detection_direction(attr, det, obs.tilt_rad)
            if value != MISSING:
                seen[attr] = value
        return seen

    def _predict(self) -> dict[str, Dist]:
        """Step 1: every attribute's distribution from the previous step and action."""
        if self._last is None:
            return {a: _uniform(values_of(a)) for a in self.attributes}
        prev, action = self._last
        inputs = {**prev, ACTION_ATTRIBUTE: {action: 1.0}}
        out = {}
        for attr in self.attributes:
            tree = self.trees.predictions.get(attr)
            if tree is None:
                out[attr] = _uniform(values_of(attr))
                continue
            raw = tree.propagate(inputs)
            full = {v: raw.get(v, 0.0) for v in values_of(attr)}
            out[attr] = compensate(full)
        return out

    def _action_probabilities(self, dists: dict[str, Dist]) -> Dist:
        raw = self.trees.action.propagate(dists)
        return compensate({a: raw.get(a, 0.0) for a in self.actions})

    def _next_landmark(self, here: _Position) -> str | None:
        """Step 6: not observed here, nearest the root, prediction not already certain."""
        for attr in self.attributes:
            if attr in here.observed:
                continue
            if entropy(here.dists[attr]) > self.config.certain_bits:
                return attr
        return None

    def _search_plan(self, attr: str, dist: Dist) -> list[float]:
        """Pan targets: the peak bin first (peak search), then left to right."""
        limit = self.config.pan_limit_rad
        plan = [limit, -limit]
        if self.config.search == "peak":
            peak = max((v for v in dist if v != MISSING), key=lambda v: dist[v], default=None)
            centre = bin_centre_rad(attr, peak) if peak is not None else None
            if centre is not None:
                plan.insert(0, max(-limit, min(limit, centre)))
        return plan

    def _watch_ball(self, walk: Walk | MacroAction) -> Command:
        if self._ball is None:
            return Command(walk, 0.0, self.config.search_tilt_rad)
        bearing, elevation = self._ball
        return Command(walk, bearing, max(-math.pi / 2, min(elevation, math.radians(10.0))))


def _uniform(values: tuple[str, ...]) -> Dist:
    return {v: 1.0 / len(values) for v in values}
