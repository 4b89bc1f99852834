"""GameController packets: layout, round trip, a real UDP broadcast during a match."""

from __future__ import annotations

import socket

import pytest

from league.config import MatchConfig
from league.gamecontroller import PACKET_SIZE, PacketError, Teams, decode, encode
from league.match import Match
from referee import PlayMode, Referee, RefereeConfig
from referee.state import evolve


def state(**changes):
    base = Referee(RefereeConfig()).initial_state(6)
    return evolve(base, **changes)


def test_packet_is_the_spl_layout_of_version_18():
    data = encode(state(), 600.0, 2.0, Teams(), 0)
    assert len(data) == PACKET_SIZE == 118
    assert data[:4] == b"RGme" and data[4] == 18


def test_round_trip_carries_the_state_score_and_penalties():
    s = state(mode=PlayMode.PLAYING, half=2, clock_s=100.4, home_score=2, away_score=1,
              kicking_team="away", penalised=(False, True, False, False, False, False),
              penalty_s=(0, 12.2, 0, 0, 0, 0))  # fmt: skip
    d = decode(
        encode(s, 600.0, 2.0, Teams(home_number=7, away_number=9), 300, {1: "illegal_defender"})
    )
    assert d["state"] == 3 and d["first_half"] == 0 and d["kicking_team"] == 9
    assert d["secs_remaining"] == 500 and d["packet_number"] == 300 % 256
    assert d["players_per_team"] == 3
    home, away = d["teams"]
    assert (home["number"], home["score"], away["score"]) == (7, 2, 1)
    assert home["players"][1] == (5, 13) and home["players"][0] == (0, 0)


@pytest.mark.parametrize(
    ("data", "needle"),
    [
        (b"RGme", "bytes"),
        (b"XXXX" + bytes(114), "header"),
        (b"RGme" + bytes([17]) + bytes(113), "version"),
    ],
)
def test_foreign_packets_are_refused(data, needle):
    with pytest.raises(PacketError, match=needle):
        decode(data)


def test_a_match_broadcasts_over_udp_at_2_hz_of_game_time():
    listener = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    listener.bind(("127.0.0.1", 0))
    listener.settimeout(5.0)
    port = listener.getsockname()[1]
    config = MatchConfig.from_dict({"duration_s": 10.0, "gamecontroller": f"127.0.0.1:{port}"})
    match = Match(config)
    result = match.run(None)
    packets = []
    listener.setblocking(False)
    try:
        while True:
            packets.append(decode(listener.recv(1024)))
    except BlockingIOError:
        pass
    listener.close()
    expected = result.sim_seconds / 0.5
    assert abs(len(packets) - expected) <= 2
    assert packets[-1]["state"] == 4  # finished


def test_bad_gamecontroller_address_is_refused():
    from league.config import ConfigError

    with pytest.raises(ConfigError, match="gamecontroller"):
        MatchConfig.from_dict({"gamecontroller": "nowhere"})
