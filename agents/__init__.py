"""Agents: the Agent API, percepts and commands, scripted players and the paper's tree agent."""

from agents.api import Agent
from agents.percepts import Command, GameInfo, MacroAction, Observation, PlayerInfo, Walk
from agents.registry import PlayerSpecError, make_player, team_players

__all__ = [
    "Agent",
    "Command",
    "GameInfo",
    "MacroAction",
    "Observation",
    "PlayerInfo",
    "PlayerSpecError",
    "Walk",
    "make_player",
    "team_players",
]
