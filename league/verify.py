"""`legged replay verify`: re-simulate a match from its replay header and compare frames.

Each match is a pure function of (config, seed, player definitions), so re-running it must
give every recorded frame bit for bit (float32 fields and the float64 state digest). On a
mismatch the first differing frame and field are named.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from league.config import MatchConfig
from league.match import Match, environment
from replays.format import PLAY_MODES, Frame, encode_frame
from replays.reader import Replay

FIELDS = ("x_m", "y_m", "angle_rad", "vx_mps", "vy_mps", "w_radps")


@dataclass(frozen=True)
class VerifyResult:
    ok: bool
    frames_checked: int
    message: str


class _Mismatch(Exception):
    pass


class _Checker:
    """Receives the re-simulated match like a replay writer and compares as it goes."""

    def __init__(self, replay: Replay) -> None:
        self.replay = replay
        self.k = 0
        self.events: list[dict[str, Any]] = []

    def frame(self, frame: Frame) -> None:
        if self.k >= len(self.replay):
            raise _Mismatch(f"re-simulation goes on past the {len(self.replay)} recorded frames")
        recorded = self.replay.table[self.k]
        fresh = np.frombuffer(encode_frame(frame), dtype=recorded.dtype)[0]
        if fresh.tobytes() != recorded.tobytes():
            raise _Mismatch(self._describe(recorded, fresh))
        self.k += 1

    def event(self, event: dict[str, Any]) -> None:
        self.events.append(event)

    def action(self, action: dict[str, Any]) -> None:
        pass

    def trace(self, tick: int, player: str, trace: dict[str, Any]) -> None:
        pass

    def _describe(self, rec: np.void, new: np.void) -> str:
        names = self.replay.robot_names
        where = f"frame {self.k} (tick {int(rec['tick'])}, t={float(rec['time']):.2f} s)"
        for key in ("tick", "mode", "half", "home", "away", "clock", "time"):
            if rec[key] != new[key]:
                a, b = rec[key], new[key]
                if key == "mode":
                    a, b = PLAY_MODES[int(a)], PLAY_MODES[int(b)]
                return f"{where}: {key} recorded {a}, re-simulated {b}"
        for j in np.flatnonzero(rec["ball"] != new["ball"]):
            label = ("x_m", "y_m", "vx_mps", "vy_mps")[j]
            a, b = rec["ball"][j], new["ball"][j]
            return f"{where}: ball.{label} recorded {a!r}, re-simulated {b!r}"
        diff = np.argwhere(rec["robots"] != new["robots"])
        if diff.size:
            i, j = diff[0]
            return (
                f"{where}: {names[i]}.{FIELDS[j]} recorded {rec['robots'][i, j]!r}, "
                f"re-simulated {new['robots'][i, j]!r}"
            )
        diff = np.argwhere(rec["necks"] != new["necks"])
        if diff.size:
            i, j = diff[0]
            return f"{where}: {names[i]}.{('pan_rad', 'tilt_rad')[j]} differs"
        seen = np.flatnonzero(rec["seen"] != new["seen"])
        if seen.size:
            return f"{where}: {names[seen[0]]} detected other objects"
        return f"{where}: the full-precision state digest differs (below float32 resolution)"


def _environment_note(replay: Replay) -> str:
    """Why a mismatch may be expected: versions that decide floating-point results differ."""
    recorded, here = replay.header.get("environment", {}), environment()
    changed = [
        f"{key} {recorded.get(key, '?')} -> {here.get(key, '?')}"
        for key in sorted(set(recorded) | set(here))
        if recorded.get(key) != here.get(key)
    ]
    if not changed:
        return ""
    return (
        f" (recorded in another environment: {', '.join(changed)}; bit-for-bit re-simulation"
        " needs the same one)"
    )


def verify_replay(replay: Replay) -> VerifyResult:
    """Re-simulate and compare every frame; never raises for a mismatch."""
    config = MatchConfig.from_dict(replay.header["config"], f"{replay.path} header")
    specs = [p["spec"] for p in replay.header["players"]]
    match = Match(config)
    if match.player_specs != specs:
        return VerifyResult(False, 0, f"player definitions differ: {match.player_specs} vs {specs}")
    checker = _Checker(replay)
    try:
        match.play(checker)  # the same loop that wrote the replay
    except _Mismatch as exc:
        return VerifyResult(False, checker.k, f"{exc}{_environment_note(replay)}")
    if checker.k != len(replay):
        return VerifyResult(False, checker.k, f"re-simulation ended after {checker.k} frames")
    if replay.truncated:
        return VerifyResult(False, checker.k, f"all {checker.k} recorded frames match, but the "
                            f"file is truncated ({replay.problem})")  # fmt: skip
    if checker.events != replay.events:
        return VerifyResult(False, checker.k, "frames match but the referee events differ")
    return VerifyResult(
        True, checker.k, f"all {checker.k} frames and {len(replay.events)} events match"
    )
