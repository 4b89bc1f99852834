"""The 1999 rules beyond goals and halves, as tables and tiny scenario matches."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from agents.percepts import Command, Walk
from league.config import MatchConfig
from league.match import Match
from physics import FieldSpec
from referee import PlayMode, Referee, RefereeConfig, Snapshot
from referee.state import evolve

FIELD = FieldSpec()
CONFIG = RefereeConfig()
REF = Referee(CONFIG)
PLAYING = evolve(
    REF.initial_state(6), mode=PlayMode.PLAYING, time_s=100.0, clock_s=90.0, mode_s=50.0,
    ball_anchor=(0.0, 0.0, 99.0),
)  # fmt: skip


def robots(**moves) -> np.ndarray:
    """Six robots well apart; keyword k=(x, y, vx, vy) moves robot k."""
    r = np.array(
        [[-1.3, 0, 0, 0, 0, 0], [-0.5, 0.5, 0, 0, 0, 0], [-0.5, -0.5, 0, 0, 0, 0],
         [1.3, 0, np.pi, 0, 0, 0], [0.5, 0.5, np.pi, 0, 0, 0], [0.5, -0.5, np.pi, 0, 0, 0]],
        dtype=float,
    )  # fmt: skip
    for key, (x, y, vx, vy) in moves.items():
        k = int(key[1:])
        r[k, [0, 1, 3, 4]] = x, y, vx, vy
    return r


def step(state, ball=(0.0, 0.0), r=None, contacts=(), dt=0.1):
    snap = Snapshot(FIELD, *ball, 0.04, robots() if r is None else r, tuple(contacts))
    return REF.step(state, snap, dt)


def kinds(events) -> list[str]:
    return [e.kind for e in events]


def test_pushing_an_opponent_for_push_s_is_penalised():
    r = robots(r1=(0.1, 0.0, 0.1, 0.0), r4=(0.35, 0.0, 0.0, 0.0))  # home_1 walks into away_1
    state, events = PLAYING, []
    for _ in range(int(CONFIG.push_s / 0.1) + 2):
        state, events, _ = step(state, r=r, contacts=[(1, 4, 0.01)])
        if events:
            break
    assert kinds(events) == ["penalty"] and events[0].robot == 1 and events[0].reason == "pushing"
    assert state.penalised[1] and state.penalty_s[1] == CONFIG.penalty_s


def test_contact_without_walking_into_the_opponent_is_no_push():
    r = robots(r1=(0.1, 0.0, -0.1, 0.0), r4=(0.35, 0.0, 0.0, 0.0))  # walking away
    state = PLAYING
    for _ in range(40):
        state, events, _ = step(state, r=r, contacts=[(1, 4, 0.01)])
        assert "penalty" not in kinds(events)


def test_charging_the_goalie_in_its_area_is_penalised_at_once():
    r = robots(r1=(1.05, 0.0, 0.12, 0.0))  # home_1 runs into away_0 (goalie at 1.3, 0)
    _, events, _ = step(PLAYING, r=r, contacts=[(1, 3, 0.02)])
    assert kinds(events) == ["penalty"] and events[0].reason == "charging_goalie"


def test_a_second_defender_in_the_own_penalty_area_is_penalised():
    r = robots(r1=(-1.25, 0.3, 0, 0))  # home_1 in the home penalty area (home defends -x)
    state, found = PLAYING, []
    for _ in range(15):
        state, events, _ = step(state, r=r)
        found += events
    assert [(e.kind, e.robot, e.reason) for e in found] == [("penalty", 1, "illegal_defender")]


def test_the_goalie_may_stand_in_its_area():
    state = PLAYING
    for _ in range(30):
        state, events, _ = step(state)  # home_0 stands at (-1.3, 0)
        assert not events


def test_penalty_time_runs_with_play_then_the_robot_returns():
    state = evolve(PLAYING, penalised=(False, True, *[False] * 4),
                                penalty_s=(0, 0.15, 0, 0, 0, 0))  # fmt: skip
    state, events, _ = step(state)
    assert kinds(events) == [] and state.penalty_s[1] == pytest.approx(0.05)
    state, events, _ = step(state)
    assert kinds(events) == ["penalty_over"] and not state.penalised[1]


def test_penalty_time_stops_outside_play():
    benched = {"penalised": (True, *[False] * 5), "penalty_s": (10.0, 0, 0, 0, 0, 0)}
    state = evolve(PLAYING, mode=PlayMode.SET, mode_s=0.0, **benched)
    state, _, _ = step(state)
    assert state.penalty_s[0] == 10.0


def test_a_stuck_ball_goes_to_the_nearest_free_spot():
    state = evolve(PLAYING, ball_anchor=(0.3, 0.1, 100.0 - CONFIG.stuck_s))
    state, events, _ = step(state, ball=(0.3, 0.1))
    assert kinds(events) == ["ball_repositioned"] and events[0].reason == "stuck"
    spot = (events[0].x_m, events[0].y_m)
    assert spot != (0.3, 0.1) and min(np.hypot(*(robots()[:, :2] - spot).T)) >= 0.35
    assert state.ball_anchor[:2] == spot


def test_a_moving_ball_is_never_stuck():
    state = PLAYING
    for k in range(int(2 * CONFIG.stuck_s / 0.1)):
        state, events, _ = step(state, ball=(0.2 * np.sin(k / 20), 0.0))
        assert "ball_repositioned" not in kinds(events)


def test_stuck_ball_can_restart_with_a_kick_off():
    ref = Referee(dataclasses.replace(CONFIG, stuck_restart="kick_off"))
    state = evolve(PLAYING, ball_anchor=(0.3, 0.1, 100.0 - CONFIG.stuck_s))
    state, events, _ = ref.step(state, Snapshot(FIELD, 0.3, 0.1, 0.04, robots()), 0.1)
    assert kinds(events) == ["kick_off"] and state.mode is PlayMode.SET


def test_a_ball_out_of_the_field_comes_back_to_the_nearest_point_inside():
    _, events, _ = step(PLAYING, ball=(0.5, 0.97))
    assert kinds(events) == ["ball_repositioned"] and events[0].reason == "out"
    assert events[0].x_m == 0.5 and events[0].y_m == pytest.approx(0.9 - 0.08)


def test_the_mirrored_scene_gives_the_mirrored_decisions():
    def run(sign: int) -> list[tuple]:
        r = robots(r1=(-1.25, 0.3, 0, 0), r4=(0.1, 0.2, -0.1, 0.0), r5=(0.35, 0.2, 0, 0))
        r[:, 1] *= sign  # mirror the whole scene left-right
        r[:, 4] *= sign
        r[:, 2] *= sign
        state, out = PLAYING, []
        for _ in range(30):
            state, events, _ = step(state, r=r, contacts=[(4, 5, 0.01)], ball=(0.3, 0.4 * sign))
            out += [(e.kind, getattr(e, "robot", None), getattr(e, "reason", None)) for e in events]
        return out

    assert run(1) == run(-1) and run(1)


def test_decisions_depend_on_game_time_only_not_on_how_it_is_chopped():
    r = robots(r1=(-1.25, 0.3, 0, 0))
    coarse, fine = PLAYING, PLAYING
    coarse_events, fine_events = [], []
    for _ in range(20):
        coarse, ev, _ = step(coarse, r=r, dt=0.1)
        coarse_events += [(e.kind, round(e.time_s, 6)) for e in ev]
        for _ in range(2):
            fine, ev, _ = step(fine, r=r, dt=0.05)
            fine_events += [(e.kind, round(e.time_s, 6)) for e in ev]
    assert coarse_events == fine_events != []


# -- tiny scenario matches ---------------------------------------------------------------
class Walker:
    """A test player that walks straight on, at a set speed, whatever it sees."""

    role = "walker"

    def __init__(self, forward_mps: float) -> None:
        self.forward = forward_mps

    def reset(self, info) -> None:
        pass

    def act(self, obs) -> Command:
        return Command(Walk(self.forward if obs.game.play_mode == "playing" else 0.0))

    def trace(self):
        return None


def scenario(players, place, duration_s: float = 40.0):
    config = MatchConfig(half_s=duration_s / 2, team_size=2)
    match = Match(config, players)
    match.begin()
    place(match.world)
    while True:
        _st, obs = match.sense()
        if obs is None:
            return match
        match.command(obs, [p.act(o) for p, o in zip(match.players, obs, strict=True)])
        match.advance()


def test_scenario_a_robot_walking_into_another_is_penalised_and_benched():
    def place(world):
        world.place_robot(1, -0.3, 0.0, 0.0)  # home_1 faces away_1
        world.place_robot(3, 0.0, 0.0, np.pi)

    match = scenario([Walker(0.0), Walker(0.15), Walker(0.0), Walker(0.0)], place, 20.0)
    assert match.counts["penalty"] >= 1
    assert match.state.penalised[1] or match.counts["penalty_over"] >= 1


def test_scenario_a_field_player_in_its_own_area_is_penalised():
    def place(world):
        world.place_robot(1, -1.2, 0.2, 0.0)  # home_1 inside the home penalty area

    match = scenario([Walker(0.0)] * 4, place, 10.0)
    assert match.counts["penalty"] == 1


def test_scenario_a_ball_nobody_touches_is_moved_after_stuck_s():
    def place(world):
        world.place_ball(0.6, 0.6)

    match = scenario([Walker(0.0)] * 4, place, 2 * CONFIG.stuck_s + 10)
    assert match.counts["ball_repositioned"] >= 1
