"""The replay file format, version 1 (docs/replay-format.md).

A file is the 8-byte magic `LEGGEDRP` followed by records. Each record is
`type:u8, length:u32 LE, payload, crc32:u32 LE` where the CRC covers the type, the length
and the payload. HEADER, EVENT, TRACE and END payloads are UTF-8 JSON; FRAME payloads are binary.
No pickle. This module imports neither pymunk nor any simulation code.
"""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass

import numpy as np

MAGIC = b"LEGGEDRP"
FORMAT_VERSION = 1
REC_HEADER, REC_FRAME, REC_EVENT, REC_TRACE, REC_END, REC_ACTION = 1, 2, 3, 4, 5, 6
RECORD_NAMES = {1: "header", 2: "frame", 3: "event", 4: "trace", 5: "end", 6: "action"}
_REC = struct.Struct("<BI")
_CRC = struct.Struct("<I")
PLAY_MODES = ("initial", "ready", "set", "playing", "finished")


def frame_dtype(n_robots: int) -> np.dtype:
    """The packed little-endian layout of a frame payload for `n_robots` robots."""
    return np.dtype(
        [
            ("tick", "<u4"),
            ("mode", "u1"),
            ("half", "u1"),
            ("home", "u1"),
            ("away", "u1"),
            ("clock", "<f8"),
            ("time", "<f8"),
            ("ball", "<f4", (4,)),
            ("robots", "<f4", (n_robots, 6)),
            ("necks", "<f4", (n_robots, 2)),
            ("seen", "<u4", (n_robots,)),
            ("digest", "<u4"),
        ]
    )


class ReplayError(ValueError):
    """A file is not a replay, is of an unknown version, or is corrupt; says where."""


@dataclass(frozen=True, slots=True)
class Frame:
    """One control period's recorded state. Arrays are float32 as stored.

    ball: (4,) x_m, y_m, vx_mps, vy_mps; robots: (N, 6) x_m, y_m, angle_rad, vx_mps,
    vy_mps, w_radps; necks: (N, 2) pan_rad, tilt_rad; seen: (N,) bit k set when the robot
    detected object k of the header's "objects" list this period; digest: crc32 of the
    full-precision (float64) state, so re-simulation can be checked beyond float32.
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
    seen: np.ndarray
    digest: int


def state_digest(ball: np.ndarray, robots: np.ndarray, necks: np.ndarray) -> int:
    """crc32 of the float64 little-endian bytes of ball, robots, necks."""
    data = b"".join(np.ascontiguousarray(a, dtype="<f8").tobytes() for a in (ball, robots, necks))
    return zlib.crc32(data)


def encode_record(kind: int, payload: bytes) -> bytes:
    """type, length, payload, then the CRC-32 of all three (the head is protected too)."""
    body = _REC.pack(kind, len(payload)) + payload
    return body + _CRC.pack(zlib.crc32(body))


_FRAME_HEAD = struct.Struct("<IBBBBdd")


def encode_frame(frame: Frame) -> bytes:
    """The packed bytes of `frame_dtype(N)` (built with struct and tobytes: it is hot)."""
    head = _FRAME_HEAD.pack(
        frame.tick, PLAY_MODES.index(frame.play_mode), frame.half, frame.home_score,
        frame.away_score, frame.clock_s, frame.time_s,
    )  # fmt: skip
    floats = np.concatenate((frame.ball.ravel(), frame.robots.ravel(), frame.necks.ravel()))
    return b"".join(
        (head, floats.astype("<f4").tobytes(), np.asarray(frame.seen, "<u4").tobytes(),
         _CRC.pack(frame.digest))
    )  # fmt: skip


def decode_frames(payloads: np.ndarray, n_robots: int) -> np.ndarray:
    """A structured array of frames from an (F, frame size) uint8 array of payloads."""
    return payloads.view(frame_dtype(n_robots)).reshape(-1)


def frame_from_record(rec: np.void) -> Frame:
    mode = int(rec["mode"])
    return Frame(
        int(rec["tick"]),
        PLAY_MODES[mode] if mode < len(PLAY_MODES) else "unknown",
        int(rec["half"]),
        int(rec["home"]),
        int(rec["away"]),
        float(rec["clock"]),
        float(rec["time"]),
        rec["ball"].copy(),
        rec["robots"].copy(),
        rec["necks"].copy(),
        rec["seen"].copy(),
        int(rec["digest"]),
    )
