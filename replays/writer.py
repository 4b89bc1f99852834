"""Append-only replay writer. Writes to `PATH.part` and renames to PATH only after the END
record, so an interrupted match never leaves a file that looks complete."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from replays.format import (
    FORMAT_VERSION,
    MAGIC,
    REC_ACTION,
    REC_END,
    REC_EVENT,
    REC_FRAME,
    REC_HEADER,
    REC_TRACE,
    Frame,
    encode_frame,
    encode_record,
)


def _json(obj: Any) -> bytes:
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), allow_nan=False).encode()


class ReplayWriter:
    """Usage: `with ReplayWriter(path, header) as w: w.frame(...); w.event(...)`."""

    def __init__(self, path: str | Path, header: dict[str, Any]) -> None:
        self.path = Path(path)
        self.part = self.path.with_name(self.path.name + ".part")
        self._file = open(self.part, "wb")  # noqa: SIM115 - closed in close()/abort()
        self._file.write(MAGIC)
        self.frames = self.events = 0
        self._write(REC_HEADER, _json({"format_version": FORMAT_VERSION, **header}))

    def _write(self, kind: int, payload: bytes) -> None:
        self._file.write(encode_record(kind, payload))

    def frame(self, frame: Frame) -> None:
        self._write(REC_FRAME, encode_frame(frame))
        self.frames += 1

    def event(self, event: dict[str, Any]) -> None:
        self._write(REC_EVENT, _json(event))
        self.events += 1

    def action(self, action: dict[str, Any]) -> None:
        """A referee decision (imperative name, its fields, the match time)."""
        self._write(REC_ACTION, _json(action))

    def trace(self, tick: int, player: str, trace: dict[str, Any]) -> None:
        self._write(REC_TRACE, _json({"tick": tick, "player": player, "trace": trace}))

    def close(self, summary: dict[str, Any] | None = None) -> Path:
        """Write the END record and publish the file under its final name."""
        end = {"frames": self.frames, "events": self.events, **(summary or {})}
        self._write(REC_END, _json(end))
        self._file.flush()
        os.fsync(self._file.fileno())
        self._file.close()
        os.replace(self.part, self.path)
        return self.path

    def abort(self) -> None:
        """Close without an END record; the `.part` file stays, readable up to its last record."""
        if not self._file.closed:
            self._file.close()

    def __enter__(self) -> ReplayWriter:
        return self

    def __exit__(self, exc_type: object, exc: object, tb: object) -> None:
        if exc_type is not None:
            self.abort()
