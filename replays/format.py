"""The replay file format, version 1 (docs/replay-format.md).

A file is the 8-byte magic `LEGGEDRP` followed by records. Each record is
`type:u8, length:u32 LE, payload, crc32:u32 LE` where the CRC covers the type byte and the
payload. HEADER, EVENT, TRACE and END payloads are UTF-8 JSON; FRAME payloads are binary.
No pickle. This module imports neither pymunk nor any simulation code.
"""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass

import numpy as np

MAGIC = b"LEGGEDRP"
FORMAT_VERSION = 1
REC_HEADER, REC_FRAME, REC_EVENT, REC_TRACE, REC_END = 1, 2, 3, 4, 5
RECORD_NAMES = {1: "header", 2: "frame", 3: "event", 4: "trace", 5: "end"}
_REC = struct.Struct("<BI")
_CRC = struct.Struct("<I")
# tick, play-mode code, half, home score, away score, game clock of the half, match time
FRAME_HEAD = struct.Struct("<IBBBBdd")
PLAY_MODES = ("initial", "ready", "set", "playing", "finished")


class ReplayError(ValueError):
    """A file is not a replay, is of an unknown version, or is corrupt; says where."""


@dataclass(frozen=True, slots=True)
class Frame:
    """One control period's recorded state. Arrays are float32 as stored.

    ball: (4,) x_m, y_m, vx_mps, vy_mps; robots: (N, 6) x_m, y_m, angle_rad, vx_mps,
    vy_mps, w_radps; necks: (N, 2) pan_rad, tilt_rad; digest: crc32 of the full-precision
    (float64) state, so re-simulation can be checked beyond float32.
    """

    tick: int
    play_mode: str
    half: int
    home_score: int
    away_score: int
    clock_s: float
    time_s: float
    ball: np.ndarray
    robots: np.ndarray
    necks: np.ndarray
    digest: int


def state_digest(ball: np.ndarray, robots: np.ndarray, necks: np.ndarray) -> int:
    """crc32 of the float64 little-endian bytes of ball, robots, necks."""
    data = b"".join(np.ascontiguousarray(a, dtype="<f8").tobytes() for a in (ball, robots, necks))
    return zlib.crc32(data)


def encode_record(kind: int, payload: bytes) -> bytes:
    head = _REC.pack(kind, len(payload))
    return head + payload + _CRC.pack(zlib.crc32(payload, zlib.crc32(head[:1])))


def encode_frame(frame: Frame) -> bytes:
    head = FRAME_HEAD.pack(
        frame.tick,
        PLAY_MODES.index(frame.play_mode),
        frame.half,
        frame.home_score,
        frame.away_score,
        frame.clock_s,
        frame.time_s,
    )
    arrays = np.concatenate((frame.ball.ravel(), frame.robots.ravel(), frame.necks.ravel()))
    return head + arrays.astype("<f4").tobytes() + _CRC.pack(frame.digest)


def decode_frame(payload: bytes, n_robots: int, where: str) -> Frame:
    n_floats = 4 + 6 * n_robots + 2 * n_robots
    expected = FRAME_HEAD.size + 4 * n_floats + 4
    if len(payload) != expected:
        raise ReplayError(f"{where}: frame of {len(payload)} bytes, expected {expected}")
    tick, mode, half, home, away, clock, time_s = FRAME_HEAD.unpack_from(payload)
    if mode >= len(PLAY_MODES):
        raise ReplayError(f"{where}: unknown play mode code {mode}")
    floats = np.frombuffer(payload, dtype="<f4", count=n_floats, offset=FRAME_HEAD.size)
    (digest,) = _CRC.unpack_from(payload, expected - 4)
    return Frame(
        tick,
        PLAY_MODES[mode],
        half,
        home,
        away,
        clock,
        time_s,
        floats[:4].copy(),
        floats[4 : 4 + 6 * n_robots].reshape(n_robots, 6).copy(),
        floats[4 + 6 * n_robots :].reshape(n_robots, 2).copy(),
        digest,
    )
