"""The match loop: the one place that wires world, camera, players, referee and recorder.

Per control period: the referee decides on the current world (and its placements are
applied), the frame is recorded, every robot observes and acts, and physics advances one
control period. One seed drives every random choice through separate generator streams.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from agents import (
    Agent,
    Command,
    GameInfo,
    Observation,
    PlayerInfo,
    Walk,
    make_player,
    team_players,
)
from agents.macros import walk_for
from league.config import MatchConfig
from league.gamecontroller import Broadcaster, Teams
from physics import Camera, World, WorldState
from referee import GameState, PlayMode, Referee, RefereeConfig, Snapshot, kickoff_poses
from referee.events import BallRepositioned, KickOffAwarded, PenaltyEnded, RobotPenalised
from replays import Frame, ReplayWriter, state_digest

PROGRAM_VERSION = "0.1.0"
# event kinds `legged match --json` always reports, zero when they did not happen
EVENT_KINDS = ("goal", "kick_off", "half_time", "full_time", "penalty", "ball_repositioned")
MATCH_SPEC_VERSION = 1  # bump when a change alters match results (docs/changelog.md)
_STAND = Walk()


@dataclass(frozen=True, slots=True)
class MatchResult:
    seed: int
    home_score: int
    away_score: int
    sim_seconds: float
    wall_seconds: float  # of run(): the match itself, without imports and construction
    replay: str | None
    events: dict[str, int] = field(default_factory=dict)
    frames: int = 0

    @property
    def realtime_factor(self) -> float:
        return self.sim_seconds / self.wall_seconds if self.wall_seconds > 0 else float("inf")

    def to_json(self) -> dict[str, Any]:
        return {
            "seed": self.seed,
            "score": {"home": self.home_score, "away": self.away_score},
            "sim_seconds": self.sim_seconds,
            "wall_seconds": self.wall_seconds,
            "realtime_factor": self.realtime_factor,
            "replay": self.replay,
            "frames": self.frames,
            "events": dict(sorted({**dict.fromkeys(EVENT_KINDS, 0), **self.events}.items())),
        }


def environment() -> dict[str, str]:
    """Versions that decide floating-point results: bit-for-bit replay needs the same."""
    import platform

    import pymunk

    from physics._jit import KERNELS, NUMBA_VERSION

    return {
        "python": platform.python_version(),
        "numpy": np.__version__,
        "kernels": KERNELS,  # numba-compiled or numpy (physics/_jit.py)
        "numba": NUMBA_VERSION if KERNELS == "numba" else "",
        "pymunk": pymunk.version,
        "chipmunk": pymunk.chipmunk_version,
        "machine": platform.machine(),
    }


class Recorder(Protocol):
    """Where a match's frames, events and traces go: a replay writer, or a checker."""

    def frame(self, frame: Frame) -> None: ...

    def event(self, event: dict[str, Any]) -> None: ...

    def action(self, action: dict[str, Any]) -> None: ...

    def trace(self, tick: int, player: str, trace: dict[str, Any]) -> None: ...


class Match:
    """A match ready to run. `run()` plays it to full time."""

    def __init__(self, config: MatchConfig, players: list[Agent] | None = None) -> None:
        self.config = config
        c = config
        self.player_specs = [*team_players(c.home, c.team_size), *team_players(c.away, c.team_size)]
        self.names = tuple(f"home_{i}" for i in range(c.team_size)) + tuple(
            f"away_{i}" for i in range(c.team_size)
        )
        self.teams = ["home"] * c.team_size + ["away"] * c.team_size
        colours = tuple(c.home_colour if t == "home" else c.away_colour for t in self.teams)
        root = np.random.default_rng(c.seed)
        world_rng, self._camera_rng, player_rng = root.spawn(3)
        self.world = World(c.field, c.robot, c.ball, self.names, world_rng, c.dt_s)
        self.camera = Camera(c.camera, c.field, c.robot, c.ball, colours)
        # A process's first call of a compiled kernel sets numba up (about 0.25 s, once):
        # done here so that run()'s wall time is the match's, not the process start's.
        self.world.state()
        self._pace: tuple[float, float] | None = None  # (wall start, factor) of a paced run
        self.players = players or [make_player(s, c.field) for s in self.player_specs]
        seeds = player_rng.integers(0, 2**31, size=len(self.players))
        for i, p in enumerate(self.players):
            info = PlayerInfo(self.teams[i], i % c.team_size, colours[i], self.player_specs[i])
            p.reset(PlayerInfo(info.team, info.number, info.colour, info.role, int(seeds[i])))
        timing: dict[str, Any] = {
            "half_s": c.half_s,
            "halves": c.halves,
            "set_s": c.set_s,
            "first_kickoff": c.first_kickoff,
        }
        rules: dict[str, Any] = dataclasses.asdict(c.referee)
        self.referee = Referee(RefereeConfig(**rules, **timing))
        self.state: GameState = self.referee.initial_state(len(self.names))
        self.broadcaster = (
            Broadcaster(
                c.gamecontroller,
                c.half_s,
                c.set_s,
                Teams(home_colour=c.home_colour, away_colour=c.away_colour),
            )
            if c.gamecontroller
            else None
        )
        self.counts: Counter[str] = Counter()

    def header(self) -> dict[str, Any]:
        return {
            "program": "legged-league",
            "program_version": PROGRAM_VERSION,
            "match_spec_version": MATCH_SPEC_VERSION,
            "environment": environment(),
            "config": self.config.to_dict(),
            "seed": self.config.seed,
            "robot_names": list(self.names),
            "players": [
                {"name": n, "team": t, "spec": s}
                for n, t, s in zip(self.names, self.teams, self.player_specs, strict=True)
            ],
            "period_s": self.config.period_s,
            "team_colours": {"home": self.config.home_colour, "away": self.config.away_colour},
            "objects": list(self.camera.names),
            "landmarks": [dataclasses.asdict(lm) for lm in self.config.field.landmarks()],
        }

    def run(self, out: str | Path | None = None, realtime: float | None = None) -> MatchResult:
        """Play to full time, writing a replay to `out` if given.

        `realtime`: run game time at most this many times as fast as the wall clock (1.0:
        as fast as a real game, for a GameController listener or a spectator). Pacing only
        waits; the match is the same.
        """
        if realtime is not None and not realtime > 0:
            raise ValueError(f"realtime: expected a factor > 0, got {realtime!r}")
        start = time.perf_counter()  # wall clock only for the report, never in the replay
        writer = ReplayWriter(out, self.header()) if out is not None else None
        if realtime is not None:
            self._pace = (start, realtime)
        try:
            frames = self.play(writer)
            path = str(writer.close(self._summary())) if writer else None
        except BaseException:
            if writer:
                writer.abort()
            raise
        finally:
            if self.broadcaster:
                self.broadcaster.close()
        wall = time.perf_counter() - start
        s = self.state
        return MatchResult(
            self.config.seed,
            s.home_score,
            s.away_score,
            round(self.world.tick * self.config.dt_s, 9),  # game time, without float drift
            wall,
            path,
            dict(self.counts),
            frames,
        )

    def _summary(self) -> dict[str, Any]:
        s = self.state
        score = {"home": s.home_score, "away": s.away_score}
        return {"score": score, "event_counts": dict(self.counts)}

    def play(self, writer: Recorder | None) -> int:
        """Play to full time, handing every frame, event and trace to `writer`."""
        self.begin(writer)
        frames = 0
        while True:
            st, observations = self.sense()
            if writer:
                writer.frame(self.frame(st, observations is not None))
            frames += 1
            if observations is None:
                return frames
            commands = [p.act(o) for p, o in zip(self.players, observations, strict=True)]
            if writer:
                for name, player in zip(self.names, self.players, strict=True):
                    trace = player.trace()
                    if trace is not None:
                        writer.trace(st.tick, name, trace)
            self.command(observations, commands)
            self.advance(writer)
            if self._pace is not None:
                self._wait()

    def _wait(self) -> None:
        """Sleep until the wall clock catches up with game time (paced runs only)."""
        assert self._pace is not None
        start, factor = self._pace
        ahead = start + self.state.time_s / factor - time.perf_counter()
        if ahead > 0:
            time.sleep(ahead)

    # -- the loop in steps (the PettingZoo env drives these one control period at a time) --
    def begin(self, writer: Recorder | None = None) -> None:
        """The referee's first decision: robots and ball to their kick-off spots."""
        self._referee_step(0.0, writer)

    def sense(self) -> tuple[WorldState, list[Observation] | None]:
        """Ground truth now and every robot's Observation (None once the match is over)."""
        st = self.world.state()
        if self.state.mode is PlayMode.FINISHED:
            return st, None
        penalised = self.state.penalised  # benched robots are not on the field
        on_field = ~np.array(penalised, dtype=bool) if any(penalised) else None  # None: all
        detections = self.camera.detect(st.robots, st.necks, st.ball, self._camera_rng, on_field)
        infos = {t: self._game_info(t) for t in ("home", "away")}
        odo, necks = self.world.odometry.tolist(), self.world.neck.tolist()
        now, period = self.state.time_s, self.config.period_s
        out = []
        for i, team in enumerate(self.teams):
            info = infos[team]._replace(penalised=True) if penalised[i] else infos[team]
            x, y, a = odo[i]
            pan, tilt = necks[i]
            out.append(Observation(now, detections[i], pan, tilt, (x, y, a), info, period))
        return st, out

    def command(self, observations: list[Observation], commands: list[Command]) -> None:
        """Every robot's command for this control period (macro actions resolved)."""
        rows = [
            (*(_STAND if o.game.penalised else walk_for(c.walk, o)), c.pan_rad, c.tilt_rad)
            for c, o in zip(commands, observations, strict=True)
        ]  # a penalised robot stands still
        self.world.set_command_rows(np.array(rows, dtype=float))

    def advance(self, writer: Recorder | None = None) -> None:
        """Physics for one control period, then the referee on the new world."""
        self.world.advance(self.config.control_period_ticks)
        self._referee_step(self.config.period_s, writer)

    def _referee_step(self, dt: float, writer: Recorder | None) -> None:
        c, world = self.config, self.world
        st = world.state()
        snap = Snapshot(
            c.field, float(st.ball[0]), float(st.ball[1]), c.ball.radius_m, st.robots,
            world.robot_contacts(), c.robot.length_m,
        )  # fmt: skip
        self.state, events, actions = self.referee.step(self.state, snap, dt)
        for e in events:  # the referee decided; the loop does the placing
            if isinstance(e, KickOffAwarded):
                self._place_for_kickoff()
            elif isinstance(e, RobotPenalised):
                x, y = self._bench(e.robot)
                world.place_robot(e.robot, x, y, 0.0)
                if self.broadcaster:
                    self.broadcaster.reasons[e.robot] = e.reason
            elif isinstance(e, PenaltyEnded):
                world.place_robot(e.robot, *self._return_spot(e.robot, st))
            elif isinstance(e, BallRepositioned):
                world.place_ball(e.x_m, e.y_m)
            self.counts[e.kind] += 1
            if writer:
                writer.event(e.to_dict())
        if writer:
            for a in actions:
                writer.action({"time_s": self.state.time_s, **a.to_dict()})
        if self.broadcaster:
            self.broadcaster.update(self.state)

    def _bench(self, robot: int) -> tuple[float, float]:
        """Off the field beside the side wall, one spot per robot."""
        f = self.config.field
        n = len(self.names)
        x = (robot - (n - 1) / 2) * 0.4
        return x, -(f.half_width_m + 0.35)

    def _return_spot(self, robot: int, st: WorldState) -> tuple[float, float, float]:
        """Back at the side line in the own half, on the side farther from the ball."""
        f, s = self.config.field, self.state
        side = s.attack_side(self.teams[robot])
        y = f.half_width_m - 0.15
        y = -y if st.ball[1] > 0 else y
        return -side * 0.4, y, (math.pi / 2 if y < 0 else -math.pi / 2)

    def _place_for_kickoff(self) -> None:
        c, s = self.config, self.state
        for team in ("home", "away"):
            poses = kickoff_poses(c.field, c.team_size, s.attack_side(team), s.kicking_team == team)
            offset = 0 if team == "home" else c.team_size
            for k, (x, y, a) in enumerate(poses):
                if not s.penalised[offset + k]:  # penalised robots stay off the field
                    self.world.place_robot(offset + k, x, y, a)
        self.world.place_ball(0.0, 0.0)

    def frame(self, st: WorldState, sensed: bool) -> Frame:
        """The replay frame of `st`; `sensed`: the cameras' masks of this period are valid."""
        s = self.state
        seen = self.camera.seen_mask.copy() if sensed else np.zeros(len(self.names), np.uint32)
        return Frame(
            st.tick, s.mode.value, s.half, s.home_score, s.away_score, s.clock_s, s.time_s,
            st.ball, st.robots, st.necks, seen, state_digest(st.ball, st.robots, st.necks),
        )  # fmt: skip

    def _game_info(self, team: str) -> GameInfo:
        s, f = self.state, self.config.field
        side = s.attack_side(team)
        opp = "away" if team == "home" else "home"
        remaining = max(0.0, self.config.half_s - s.clock_s)
        return GameInfo(
            s.mode.value, s.half, s.score(team), s.score(opp), s.kicking_team == team,
            f.goal_colour(side), f.goal_colour(-side), False, remaining,
        )  # fmt: skip


def run_match(config: MatchConfig, out: str | Path | None = None) -> MatchResult:
    """Play one match to full time; write a replay to `out` when given."""
    return Match(config).run(out)
