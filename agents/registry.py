"""Players picked by a definition string, so scripted, tree and remote players interchange.

A team spec is either a named team ("scripted", "idle") or a comma-separated list of player
specs, one per robot ("goalie,attacker,attacker"). Robot 0 is the goalie by convention.
"tree:PATH" is the paper's tree agent playing with the tree set saved at PATH.
"""

from __future__ import annotations

from collections.abc import Callable

from agents.api import Agent
from agents.percepts import Command, Observation, PlayerInfo, Walk
from agents.scripted import Attacker, Goalie, Supporter
from physics.field import FieldSpec


class Idle:
    """Stands still and looks ahead. Useful as a dummy opponent."""

    role = "idle"

    def reset(self, info: PlayerInfo) -> None:
        pass

    def act(self, obs: Observation) -> Command:
        return Command(Walk())

    def trace(self) -> None:
        return None


class PlayerSpecError(ValueError):
    """A player or team definition string names no known player."""


PLAYERS: dict[str, Callable[[], Agent]] = {
    "attacker": Attacker,
    "goalie": Goalie,
    "supporter": Supporter,
    "idle": Idle,
}

TEAMS: dict[str, tuple[str, ...]] = {
    "scripted": ("goalie", "attacker", "supporter"),
    "idle": ("idle", "idle", "idle"),
}


def team_players(spec: str, size: int) -> tuple[str, ...]:
    """Player specs for a team of `size` from a team spec string."""
    if spec in TEAMS:
        named = TEAMS[spec]
        players = named[:size] + (named[-1],) * max(0, size - len(named))
    else:
        players = tuple(p.strip() for p in spec.split(","))
        if len(players) != size:
            raise PlayerSpecError(
                f"team {spec!r}: expected {size} players (one per robot), got {len(players)}"
            )
    for p in players:
        if p not in PLAYERS and not p.startswith("tree:"):
            known = ", ".join(sorted(PLAYERS) + sorted(TEAMS))
            raise PlayerSpecError(f"player {p!r} in team {spec!r}: unknown (known: {known})")
    return players


def make_player(spec: str, field: FieldSpec | None = None) -> Agent:
    """A fresh player from its spec string; "tree:PATH" loads a tree set for the tree agent."""
    if spec.startswith("tree:"):
        from agents.tree.agent import TreeAgent
        from agents.tree.model import TreeFileError
        from agents.tree.prediction import TreeSet

        try:
            trees = TreeSet.load(spec[len("tree:") :])
        except TreeFileError as exc:
            raise PlayerSpecError(f"player {spec!r}: {exc}") from None
        return TreeAgent(trees, field or FieldSpec())
    try:
        return PLAYERS[spec]()
    except KeyError:
        known = ", ".join(sorted(PLAYERS))
        raise PlayerSpecError(f"player {spec!r}: unknown (known: {known}, tree:PATH)") from None
