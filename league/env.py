"""PettingZoo environments: `parallel_env(**kwargs)` (ParallelEnv) and `env(**kwargs)` (AEC).

One step is one control period (0.1 s of game time). Learning agents send actions; the
other robots are scripted players. Observations hold only each robot's own senses;
ground truth is in `infos[agent]["ground_truth"]`, for evaluation only.

Options: team_size, learners ("all", "home", or a list of agent names), home/away (team
specs for the scripted robots), observation ("senses" | "quantised"), action ("continuous"
| "macro"), reward_weights ({"goal": 1, "ball_progress": 0, "ball_distance": 0}), half_s,
halves, max_cycles, seed, render_mode ("rgb_array" | "human").
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, ClassVar, cast

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv
from pettingzoo.utils.conversions import parallel_to_aec

from agents.percepts import Command, MacroAction, Observation, Walk
from agents.registry import make_player, team_players
from agents.scripted import Memory, look_at
from agents.tree.quantise import ATTRIBUTES, detection_direction, team_landmarks, values_of
from league.config import MatchConfig
from league.match import Match

PLAY_MODES = ("initial", "ready", "set", "playing", "finished")
SLOT_FEATURES = 5  # visible, bearing_rad, distance_m, elevation_rad, visible_fraction
REWARD_TERMS = ("goal", "ball_progress", "ball_distance")
MACROS = tuple(MacroAction)
ODOMETRY_LIMIT_M = 100.0  # odometry is clipped to this box (about 35 field lengths)


def parallel_env(**kwargs: Any) -> LeggedParallelEnv:
    return LeggedParallelEnv(**kwargs)


def env(**kwargs: Any):
    """The AEC version, as PettingZoo's own environment modules provide it."""
    return parallel_to_aec(LeggedParallelEnv(**kwargs))


class LeggedParallelEnv(ParallelEnv):
    metadata: ClassVar[dict[str, Any]] = {
        "name": "legged_league_v0",
        "render_modes": ["human", "rgb_array"],
        "is_parallelizable": True,
        "render_fps": 10,
    }

    def __init__(
        self,
        team_size: int = 3,
        learners: str | Sequence[str] = "all",
        home: str = "scripted",
        away: str = "scripted",
        observation: str = "senses",
        action: str = "continuous",
        reward_weights: dict[str, float] | None = None,
        half_s: float = 600.0,
        halves: int = 2,
        max_cycles: int = 1000,
        seed: int = 0,
        render_mode: str | None = None,
        config: MatchConfig | None = None,
    ) -> None:
        if observation not in ("senses", "quantised"):
            raise ValueError(f"observation: expected 'senses' or 'quantised', got {observation!r}")
        if action not in ("continuous", "macro"):
            raise ValueError(f"action: expected 'continuous' or 'macro', got {action!r}")
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode: expected one of {self.metadata['render_modes']}")
        weights = {
            "goal": 1.0,
            "ball_progress": 0.0,
            "ball_distance": 0.0,
            **(reward_weights or {}),
        }
        unknown = set(weights) - set(REWARD_TERMS)
        if unknown:
            raise ValueError(
                f"reward_weights: unknown terms {sorted(unknown)} (known: {REWARD_TERMS})"
            )
        base = config or MatchConfig()
        self.config = MatchConfig.from_dict(
            {**base.to_dict(), "team_size": team_size, "home": home, "away": away,
             "half_s": half_s, "halves": halves, "seed": seed}
        )  # fmt: skip
        names = [f"home_{i}" for i in range(team_size)] + [f"away_{i}" for i in range(team_size)]
        if learners == "all":
            chosen = names
        elif learners in ("home", "away"):
            chosen = [n for n in names if n.startswith(str(learners))]
        else:
            chosen = list(learners)
            bad = [n for n in chosen if n not in names]
            if bad:
                raise ValueError(f"learners: unknown agents {bad} (agents: {names})")
        self.possible_agents = [n for n in names if n in chosen]
        self.agents: list[str] = []
        self.observation_kind, self.action_kind = observation, action
        self.weights = weights
        self.max_cycles = max_cycles
        self.render_mode = render_mode
        self._seed = seed
        self._index = {n: k for k, n in enumerate(names)}
        self._slot_names = self._slots()
        self._obs_spaces = {a: self._make_obs_space() for a in self.possible_agents}
        self._act_spaces = {a: self._make_act_space() for a in self.possible_agents}
        self.match: Match | None = None
        self._window: Any = None

    # -- spaces ----------------------------------------------------------------------
    def _slots(self) -> list[str]:
        n = self.config.team_size
        return [*ATTRIBUTES] + [f"mate_{k}" for k in range(n - 1)] + [f"opp_{k}" for k in range(n)]

    def _make_obs_space(self) -> spaces.Space:
        if self.observation_kind == "quantised":
            return spaces.MultiDiscrete([len(values_of(a)) for a in ATTRIBUTES] + [len(PLAY_MODES)])
        r = self.config.robot
        slot_lo = [0.0, -math.pi, 0.0, -math.pi / 2, 0.0]
        slot_hi = [1.0, math.pi, 10.0, math.pi / 2, 1.0]
        k = len(self._slots())
        odo = ODOMETRY_LIMIT_M
        lo = slot_lo * k + [r.pan_min_rad, r.tilt_min_rad, -odo, -odo, -math.pi] + [0.0] * 7
        hi = slot_hi * k + [r.pan_max_rad, r.tilt_max_rad, odo, odo, math.pi] + [1.0] * 7
        return spaces.Box(np.array(lo, np.float32), np.array(hi, np.float32), dtype=np.float32)

    def _make_act_space(self) -> spaces.Space:
        if self.action_kind == "macro":
            return spaces.Discrete(len(MACROS))
        r = self.config.robot
        lo = [
            -r.max_backward_mps,
            -r.max_sideways_mps,
            -r.max_turn_radps,
            r.pan_min_rad,
            r.tilt_min_rad,
        ]
        hi = [
            r.max_forward_mps,
            r.max_sideways_mps,
            r.max_turn_radps,
            r.pan_max_rad,
            r.tilt_max_rad,
        ]
        return spaces.Box(np.array(lo, np.float32), np.array(hi, np.float32), dtype=np.float32)

    def observation_space(self, agent: str) -> spaces.Space:
        return self._obs_spaces[agent]

    def action_space(self, agent: str) -> spaces.Space:
        return self._act_spaces[agent]

    # -- episode ---------------------------------------------------------------------
    def reset(self, seed: int | None = None, options: dict | None = None):
        if seed is not None:
            self._seed = int(seed)
        config = MatchConfig.from_dict({**self.config.to_dict(), "seed": self._seed})
        specs = [
            *team_players(config.home, config.team_size),
            *team_players(config.away, config.team_size),
        ]
        players = [make_player(s, config.field) for s in specs]
        self.match = Match(config, players)
        self.match.begin()
        self._memories = {a: Memory() for a in self.possible_agents}
        self.agents = list(self.possible_agents)
        self.cycles = 0
        self._st, self._observations = self.match.sense()
        self._last_ball = self._st.ball.copy()
        obs = {a: self._encode(a) for a in self.agents}
        return obs, {a: self._info(a, {}) for a in self.agents}

    def step(self, actions: dict[str, Any]):
        assert self.match is not None and self._observations is not None, "call reset() first"
        match, observations = self.match, self._observations
        commands: list[Command | None] = [None] * len(observations)
        for agent, action in actions.items():
            if agent in self.agents:
                i = self._index[agent]
                commands[i] = self._command(agent, action, observations[i])
        for i, (player, seen) in enumerate(zip(match.players, observations, strict=True)):
            if commands[i] is None:  # not a learner, or a learner that sent no action
                commands[i] = player.act(seen)
        before = (match.state.home_score, match.state.away_score)
        match.command(observations, cast(list[Command], commands))  # every slot is filled
        match.advance()
        self.cycles += 1
        self._st, self._observations = match.sense()
        after = (match.state.home_score, match.state.away_score)
        finished = self._observations is None
        truncated = self.cycles >= self.max_cycles
        agents = list(self.agents)
        terms = {a: self._reward_terms(a, before, after) for a in agents}
        rewards = {a: sum(self.weights[k] * v for k, v in terms[a].items()) for a in agents}
        obs = {a: self._encode(a) for a in agents}
        infos = {a: self._info(a, terms[a]) for a in agents}
        terminations = dict.fromkeys(agents, finished)
        truncations = dict.fromkeys(agents, truncated and not finished)
        self._last_ball = self._st.ball.copy()
        if finished or truncated:
            self.agents = []
        if self.render_mode == "human":
            self.render()
        return obs, rewards, terminations, truncations, infos

    # -- pieces ----------------------------------------------------------------------
    def _command(self, agent: str, action: Any, obs: Observation) -> Command:
        if self.action_kind == "macro":
            memory = self._memories[agent]
            memory.update(obs, ("ball",))
            pan, tilt = look_at(memory.recent("ball", obs.time_s, 2.0), obs)
            return Command(MACROS[int(action)], pan, tilt)
        a = np.asarray(action, dtype=float)
        return Command(Walk(float(a[0]), float(a[1]), float(a[2])), float(a[3]), float(a[4]))

    def _team(self, agent: str) -> str:
        return "home" if agent.startswith("home") else "away"

    def _encode(self, agent: str) -> np.ndarray:
        space = self._obs_spaces[agent]
        if self._observations is None:  # after full time: a zero observation in the space
            return np.zeros(space.shape or (), dtype=space.dtype or np.float32)
        obs = self._observations[self._index[agent]]
        names = team_landmarks(self.config.field, obs.game.target_goal)
        if self.observation_kind == "quantised":
            dets = {("ball" if d.name == "ball" else names.get(d.name)): d for d in obs.detections}
            codes = [
                values_of(a).index(detection_direction(a, dets.get(a), obs.tilt_rad))
                for a in ATTRIBUTES
            ]
            return np.array([*codes, PLAY_MODES.index(obs.game.play_mode)], dtype=space.dtype)
        assert isinstance(space, spaces.Box)
        return self._encode_senses(agent, obs, names, space)

    def _encode_senses(
        self, agent: str, obs: Observation, names: dict[str, str], space: spaces.Box
    ) -> np.ndarray:
        slots = self._slot_names
        values = np.zeros((len(slots), SLOT_FEATURES))
        c = self.config
        own = f"robot_{c.home_colour if self._team(agent) == 'home' else c.away_colour}"
        mates = sorted((d for d in obs.detections if d.name == own), key=lambda d: d.distance_m)
        opps = sorted(
            (d for d in obs.detections if d.name.startswith("robot_") and d.name != own),
            key=lambda d: d.distance_m,
        )
        by_slot = {
            ("ball" if d.name == "ball" else names.get(d.name, "")): d for d in obs.detections
        }
        by_slot |= {f"mate_{k}": d for k, d in enumerate(mates)} | {
            f"opp_{k}": d for k, d in enumerate(opps)
        }
        for k, slot in enumerate(slots):
            d = by_slot.get(slot)
            if d is not None:
                values[k] = (1.0, d.bearing_rad, d.distance_m, d.elevation_rad, d.visible_fraction)
        mode = [float(obs.game.play_mode == m) for m in PLAY_MODES]
        game = [float(obs.game.kicking_off), min(1.0, obs.game.secs_remaining / self.config.half_s)]
        tail = [obs.pan_rad, obs.tilt_rad, *obs.odometry, *mode, *game]
        out = np.concatenate((values.ravel(), tail)).astype(np.float32)
        return np.minimum(np.maximum(out, space.low), space.high)  # np.clip, without its wrapper

    def _reward_terms(
        self, agent: str, before: tuple[int, int], after: tuple[int, int]
    ) -> dict[str, float]:
        team = self._team(agent)
        ours, theirs = (0, 1) if team == "home" else (1, 0)
        goal = float((after[ours] - before[ours]) - (after[theirs] - before[theirs]))
        assert self.match is not None
        side = self.match.state.attack_side(team)
        progress = float(side * (self._st.ball[0] - self._last_ball[0]))
        robot = self._st.robots[self._index[agent]]
        distance = -float(math.hypot(robot[0] - self._st.ball[0], robot[1] - self._st.ball[1]))
        return {"goal": goal, "ball_progress": progress, "ball_distance": distance}

    def _info(self, agent: str, terms: dict[str, float]) -> dict[str, Any]:
        i = self._index[agent]
        assert self.match is not None
        return {
            "reward_terms": terms,
            "ground_truth": {
                "pose": self._st.robots[i, :3].tolist(),
                "ball": self._st.ball[:2].tolist(),
                "score": {"home": self.match.state.home_score, "away": self.match.state.away_score},
                "play_mode": self.match.state.mode.value,
            },
        }

    def render(self) -> np.ndarray | None:
        if self.render_mode is None or self.match is None:
            return None
        import os

        if self.render_mode == "rgb_array":
            os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
        import pygame

        from replays.render import Renderer

        if not hasattr(self, "_renderer"):
            self._renderer = Renderer(self.match.header())
        surface = self._renderer.new_surface()
        self._renderer.draw(surface, self.match.frame(self._st, self._observations is not None))
        if self.render_mode == "rgb_array":
            return np.transpose(pygame.surfarray.array3d(surface), (1, 0, 2))
        if self._window is None:
            pygame.init()
            self._window = pygame.display.set_mode(surface.get_size())
        self._window.blit(surface, (0, 0))
        pygame.event.pump()
        pygame.display.flip()
        return None

    def close(self) -> None:
        if self._window is not None:
            import pygame

            pygame.display.quit()
            self._window = None
