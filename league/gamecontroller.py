"""GameController-compatible broadcast of the referee state (optional, off by default).

Packets follow the SPL `RoboCupGameControlData` layout (header "RGme", version 18,
little-endian, 20 players per team), so real robots' software can listen. Sent over UDP
every 0.5 s of game time, to loopback unless configured. The mapping from our state is in
docs/gamecontroller.md. Sockets live here, at the edge; the referee itself has none.
"""

from __future__ import annotations

import math
import socket
import struct
from dataclasses import dataclass
from typing import Any

from referee.state import GameState, PlayMode

HEADER = b"RGme"
VERSION = 18
PORT = 3838
MAX_PLAYERS = 20
PERIOD_S = 0.5  # 2 Hz
_HEAD = struct.Struct("<4sBBBBBBBBBBhh")
_TEAM = struct.Struct("<BBBBBBHH")
_ROBOT = struct.Struct("<BB")
PACKET_SIZE = _HEAD.size + 2 * (_TEAM.size + MAX_PLAYERS * _ROBOT.size)
STATES = {
    PlayMode.INITIAL: 0,
    PlayMode.READY: 1,
    PlayMode.SET: 2,
    PlayMode.PLAYING: 3,
    PlayMode.FINISHED: 4,
}
COLOURS = {
    "blue": 0,
    "red": 1,
    "yellow": 2,
    "black": 3,
    "white": 4,
    "green": 5,
    "orange": 6,
    "purple": 7,
}
PENALTY_NONE, PENALTY_PUSHING, PENALTY_ILLEGAL_POSITION = 0, 2, 5
PENALTY_CODES = {"pushing": PENALTY_PUSHING, "charging_goalie": PENALTY_PUSHING,
                 "illegal_defender": PENALTY_ILLEGAL_POSITION}  # fmt: skip


class PacketError(ValueError):
    """A datagram is not a RoboCupGameControlData packet of our version."""


@dataclass(frozen=True)
class Teams:
    """Team numbers and jersey colours as the GameController knows them."""

    home_number: int = 1
    away_number: int = 2
    home_colour: str = "red"
    away_colour: str = "blue"


def encode(
    state: GameState, half_s: float, set_s: float, teams: Teams, packet_number: int,
    reasons: dict[int, str] | None = None,
) -> bytes:  # fmt: skip
    """One packet for the current state; `reasons[robot]` names each penalty's cause."""
    kicking = teams.home_number if state.kicking_team == "home" else teams.away_number
    remaining = max(0, math.ceil(half_s - state.clock_s))
    secondary = max(0, math.ceil(set_s - state.mode_s)) if state.mode is PlayMode.SET else 0
    n = state.team_size
    head = _HEAD.pack(
        HEADER, VERSION, packet_number % 256, n, 0, 0, 0, STATES[state.mode], 0,
        1 if state.half == 1 else 0, kicking, min(remaining, 32767), min(secondary, 32767),
    )  # fmt: skip
    body = b""
    for t, (number, colour, score) in enumerate(
        ((teams.home_number, teams.home_colour, state.home_score),
         (teams.away_number, teams.away_colour, state.away_score))
    ):  # fmt: skip
        c = COLOURS.get(colour, 9)
        body += _TEAM.pack(number, c, c, 1, min(score, 255), 0, 0, 0)
        for k in range(MAX_PLAYERS):
            robot = t * n + k
            if k < n and state.penalised[robot]:
                code = PENALTY_CODES.get((reasons or {}).get(robot, ""), PENALTY_PUSHING)
                body += _ROBOT.pack(code, min(255, math.ceil(state.penalty_s[robot])))
            else:
                body += _ROBOT.pack(PENALTY_NONE, 0)
    return head + body


def decode(data: bytes) -> dict[str, Any]:
    """The fields of a packet, refusing anything else with a clear message."""
    if len(data) != PACKET_SIZE:
        raise PacketError(f"packet of {len(data)} bytes, expected {PACKET_SIZE}")
    fields = _HEAD.unpack_from(data)
    header, version, packet, per_team = fields[:4]
    state, first_half, kicking, secs, secondary = fields[7], *fields[9:]
    if header != HEADER:
        raise PacketError(f"header {header!r}, expected {HEADER!r}")
    if version != VERSION:
        raise PacketError(f"version {version}, expected {VERSION}")
    teams, offset = [], _HEAD.size
    for _ in range(2):
        number, colour, _, keeper, score = _TEAM.unpack_from(data, offset)[:5]
        offset += _TEAM.size
        players = []
        for _ in range(MAX_PLAYERS):
            players.append(_ROBOT.unpack_from(data, offset))
            offset += _ROBOT.size
        teams.append({"number": number, "colour": colour, "goalkeeper": keeper, "score": score,
                      "players": players})  # fmt: skip
    return {"packet_number": packet, "players_per_team": per_team, "state": state,
            "first_half": first_half, "kicking_team": kicking, "secs_remaining": secs,
            "secondary_time": secondary, "teams": teams}  # fmt: skip


class Broadcaster:
    """Sends a packet every 0.5 s of game time; never raises into the match loop."""

    def __init__(
        self, address: str, half_s: float, set_s: float, teams: Teams | None = None
    ) -> None:
        host, _, port = address.rpartition(":")
        self.target = (host or "127.0.0.1", int(port or PORT))
        self.half_s, self.set_s, self.teams = half_s, set_s, teams or Teams()
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_BROADCAST, 1)
        self.packets, self.errors = 0, 0
        self._next_s = 0.0
        self.reasons: dict[int, str] = {}

    def update(self, state: GameState) -> None:
        if state.time_s + 1e-9 < self._next_s:
            return
        self._next_s = state.time_s + PERIOD_S
        data = encode(state, self.half_s, self.set_s, self.teams, self.packets, self.reasons)
        try:
            self.sock.sendto(data, self.target)
            self.packets += 1
        except OSError:
            self.errors += 1  # a network problem must not stop the match

    def close(self) -> None:
        self.sock.close()
