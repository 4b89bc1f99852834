"""The referee: combines the rules into one pure step on game time.

`step(state, snapshot, dt)` returns the new state, the events and the applied actions.
Rules only propose actions; they are applied in order of their explicit priority, each
checked for legality against the state so far, so the order the rules run in never matters.
"""

from __future__ import annotations

from referee.actions import Action
from referee.events import Event
from referee.rules import ball_out, ball_stuck, clock, goal, illegal_defender, penalty_time, pushing
from referee.snapshot import Snapshot
from referee.state import GameState, PlayMode, RefereeConfig, evolve

TRACKERS = (ball_stuck, pushing, illegal_defender, penalty_time)
RULES = (ball_out, ball_stuck, pushing, illegal_defender, penalty_time)


class Referee:
    def __init__(self, config: RefereeConfig | None = None) -> None:
        self.config = config or RefereeConfig()

    def initial_state(self, robots: int = 0) -> GameState:
        """The state before kick-off for `robots` robots (two teams of robots // 2)."""
        zeros = tuple(0.0 for _ in range(robots))
        return GameState(
            kicking_team=self.config.first_kickoff,
            penalised=tuple(False for _ in range(robots)),
            penalty_s=zeros,
            push_s=zeros,
            defend_s=zeros,
        )

    def step(
        self, state: GameState, snap: Snapshot, dt_s: float
    ) -> tuple[GameState, list[Event], list[Action]]:
        """Advance game time by dt_s, then apply what the rules propose."""
        running = state.mode is PlayMode.PLAYING
        timed = evolve(
            state,
            time_s=state.time_s + dt_s,
            mode_s=state.mode_s + dt_s,
            clock_s=state.clock_s + (dt_s if running else 0.0),
        )
        updates: dict = {}
        for rule in TRACKERS:  # each tracker owns its own fields, so their order is moot
            updates.update(rule.track(timed, snap, dt_s, self.config))
        state = evolve(timed, **updates) if updates else timed
        proposed = [*goal.propose(state, snap), *clock.propose(state, snap, self.config)]
        for rule in RULES:
            proposed.extend(rule.propose(state, snap, self.config))
        if len(proposed) > 1:
            proposed.sort(key=lambda a: (a.priority, a.name))
        events: list[Event] = []
        applied: list[Action] = []
        for action in proposed:
            if action.is_legal(state, self.config):
                state, new_events = action.execute(state, self.config)
                events.extend(new_events)
                applied.append(action)
        return state, events, applied
