"""Replay reader: validates the magic, version and every record's CRC; reads a file cut
short up to its last whole record and says so (`truncated`)."""

from __future__ import annotations

import json
import struct
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from replays.format import (
    FORMAT_VERSION,
    MAGIC,
    REC_END,
    REC_EVENT,
    REC_FRAME,
    REC_HEADER,
    REC_TRACE,
    RECORD_NAMES,
    Frame,
    ReplayError,
    decode_frame,
)

_REC = struct.Struct("<BI")


@dataclass
class Replay:
    path: Path
    header: dict[str, Any]
    frames: list[Frame] = field(default_factory=list)
    events: list[dict[str, Any]] = field(default_factory=list)
    traces: list[dict[str, Any]] = field(default_factory=list)
    end: dict[str, Any] | None = None
    truncated: bool = False
    problem: str | None = None  # why reading stopped early, if it did

    @property
    def complete(self) -> bool:
        return self.end is not None and not self.truncated


def read_replay(path: str | Path) -> Replay:
    path = Path(path)
    data = path.read_bytes()
    if not data.startswith(MAGIC):
        raise ReplayError(f"{path}: not a legged-league replay (bad magic bytes)")
    records, problem = _records(data, path)
    if not records or records[0][0] != REC_HEADER:
        raise ReplayError(f"{path}: no header record")
    header = _load_json(records[0][1], path, len(MAGIC))
    version = header.get("format_version")
    if version != FORMAT_VERSION:
        raise ReplayError(
            f"{path}: replay format version {version!r}; "
            f"this program reads version {FORMAT_VERSION}"
        )
    replay = Replay(path, header, problem=problem)
    n = len(header["robot_names"])
    for kind, payload, offset in records[1:]:
        where = f"{path} at byte {offset}"
        if replay.end is not None:
            raise ReplayError(f"{where}: record after the end marker")
        if kind == REC_FRAME:
            replay.frames.append(decode_frame(payload, n, where))
        elif kind == REC_EVENT:
            replay.events.append(_load_json(payload, path, offset))
        elif kind == REC_TRACE:
            replay.traces.append(_load_json(payload, path, offset))
        elif kind == REC_END:
            replay.end = _load_json(payload, path, offset)
    replay.truncated = replay.end is None
    if replay.truncated and replay.problem is None:
        replay.problem = "no end marker: the match was interrupted while writing"
    return replay


def _records(data: bytes, path: Path) -> tuple[list[tuple[int, bytes, int]], str | None]:
    out: list[tuple[int, bytes, int]] = []
    pos = len(MAGIC)
    while pos < len(data):
        if pos + _REC.size > len(data):
            return out, f"cut short at byte {pos}: partial record head"
        kind, length = _REC.unpack_from(data, pos)
        if kind not in RECORD_NAMES:
            return out, f"unknown record type {kind} at byte {pos}"
        end = pos + _REC.size + length + 4
        if end > len(data):
            return out, f"cut short at byte {pos}: partial {RECORD_NAMES[kind]} record"
        payload = data[pos + _REC.size : end - 4]
        (crc,) = struct.unpack_from("<I", data, end - 4)
        if crc != zlib.crc32(payload, zlib.crc32(data[pos : pos + 1])):
            return out, f"corrupt {RECORD_NAMES[kind]} record at byte {pos} (CRC mismatch)"
        out.append((kind, payload, pos))
        pos = end
    return out, None


def _load_json(payload: bytes, path: Path, offset: int) -> Any:
    try:
        return json.loads(payload)
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ReplayError(f"{path} at byte {offset}: bad JSON in record: {exc}") from None
