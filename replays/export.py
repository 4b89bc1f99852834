"""`legged replay export`: render a replay to a video with OpenCV, much faster than real time."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import cv2
import numpy as np

from replays.reader import Replay
from replays.render import Overlays, Renderer
from replays.timeline import Timeline


class ExportError(ValueError):
    """The video cannot be written (bad range, codec or path)."""


def export_video(
    replay: Replay,
    out: str | Path,
    from_s: float = 0.0,
    to_s: float | None = None,
    speed: float = 1.0,
    fps: int = 25,
    progress: Callable[[int, int], None] | None = None,
) -> int:
    """Write frames from `from_s` to `to_s` (game seconds) at `speed`; returns frames written."""
    import pygame

    end = replay.duration_s if to_s is None else min(to_s, replay.duration_s)
    if not (speed > 0 and fps > 0):
        raise ExportError("speed and fps must be positive")
    if end <= from_s:
        raise ExportError(f"nothing to export between {from_s} s and {end} s")
    renderer = Renderer(replay.header)
    timeline = Timeline(replay)
    w, h = renderer.size
    w, h = w - w % 2, h - h % 2  # encoders want even sizes
    writer = cv2.VideoWriter(str(out), cv2.VideoWriter.fourcc(*"mp4v"), fps, (w, h))
    if not writer.isOpened():
        raise ExportError(f"{out}: OpenCV could not open a video writer for this path")
    times = np.arange(from_s, end + 1e-9, speed / fps)
    surface = renderer.new_surface()
    overlays = Overlays()
    try:
        for k, t in enumerate(times):
            index = replay.index_at(float(t))
            frame = replay.frame(index)
            renderer.draw(
                surface, frame, overlays, timeline.trail(index),
                timeline.traces_at(frame.tick), timeline.events_until(frame.time_s),
            )  # fmt: skip
            rgb = pygame.surfarray.array3d(surface)[:w, :h].transpose(1, 0, 2)
            writer.write(cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2BGR))
            if progress:
                progress(k + 1, len(times))
    finally:
        writer.release()
    return len(times)
