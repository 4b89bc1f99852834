"""What the review tools need beside a frame: ball trail, latest traces, events so far."""

from __future__ import annotations

from bisect import bisect_right
from typing import Any

from replays.reader import Replay

REVIEW_EVENTS = ("goal", "kick_off", "penalty", "ball_repositioned", "half_time", "full_time")


class Timeline:
    """Indexes a replay's events and traces by time and tick for quick seeking."""

    def __init__(self, replay: Replay, trail_frames: int = 40) -> None:
        self.replay = replay
        self.trail_frames = trail_frames
        self.event_times = [float(e["time_s"]) for e in replay.events]
        self._traces: dict[str, tuple[list[int], list[dict[str, Any]]]] = {}
        for t in replay.traces:
            ticks, items = self._traces.setdefault(t["player"], ([], []))
            ticks.append(int(t["tick"]))
            items.append(t["trace"])

    def trail(self, index: int) -> list[tuple[float, float]]:
        lo = max(0, index - self.trail_frames)
        balls = self.replay.table["ball"][lo : index + 1, :2]
        return [(float(x), float(y)) for x, y in balls]

    def traces_at(self, tick: int) -> dict[str, dict[str, Any]]:
        out = {}
        for player, (ticks, items) in self._traces.items():
            k = bisect_right(ticks, tick) - 1
            if k >= 0:
                out[player] = items[k]
        return out

    def events_until(self, time_s: float) -> list[dict[str, Any]]:
        return self.replay.events[: bisect_right(self.event_times, time_s + 1e-9)]

    def next_event(
        self, time_s: float, forward: bool, kinds: tuple[str, ...] = REVIEW_EVENTS
    ) -> float | None:
        """Time of the next (or previous) event of the given kinds, if any."""
        times = [
            t
            for t, e in zip(self.event_times, self.replay.events, strict=True)
            if e["kind"] in kinds
        ]
        if forward:
            later = [t for t in times if t > time_s + 1e-6]
            return later[0] if later else None
        earlier = [t for t in times if t < time_s - 1e-6]
        return earlier[-1] if earlier else None
