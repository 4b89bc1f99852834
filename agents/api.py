"""The one interface every player implements: scripted, tree agent, keyboard, remote.

The match loop calls `reset` once at match start and `act` once per control period. A
player that publishes a decision trace (the tree agent) returns it from `trace`.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

from agents.percepts import Command, Observation, PlayerInfo


@runtime_checkable
class Agent(Protocol):
    """A player. Implementations must be deterministic given their seed and observations."""

    def reset(self, info: PlayerInfo) -> None:
        """Called once before the first `act`."""

    def act(self, obs: Observation) -> Command:
        """Decide this control period's command from the robot's own senses."""
        ...

    def trace(self) -> dict[str, Any] | None:
        """The last decision's trace (published to replays), or None."""
        ...
