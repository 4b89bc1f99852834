"""Replays: the versioned append-only format, writer, reader, renderer, viewer and video
export. Nothing here imports pymunk or the simulation."""

from replays.format import FORMAT_VERSION, Frame, ReplayError, state_digest
from replays.reader import Replay, read_replay
from replays.writer import ReplayWriter

__all__ = [
    "FORMAT_VERSION",
    "Frame",
    "Replay",
    "ReplayError",
    "ReplayWriter",
    "read_replay",
    "state_digest",
]
