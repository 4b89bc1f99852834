"""Replay reader: validates the magic, version and every record's CRC; reads a file cut
short up to its last whole record and says so (`truncated`); seeks by time in O(log n).

Frames are decoded all at once into a numpy structured array (`Replay.table`), so opening
a full match and jumping to any moment is quick; `Replay.frame(i)` builds one `Frame`.
"""

from __future__ import annotations

import json
import struct
import zlib
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from replays.format import (
    FORMAT_VERSION,
    MAGIC,
    PLAY_MODES,
    REC_ACTION,
    REC_END,
    REC_EVENT,
    REC_FRAME,
    REC_HEADER,
    REC_TRACE,
    RECORD_NAMES,
    Frame,
    ReplayError,
    decode_frames,
    frame_dtype,
    frame_from_record,
)

_REC = struct.Struct("<BI")


@dataclass
class Replay:
    path: Path
    header: dict[str, Any]
    table: np.ndarray  # structured array, one row per frame (replays.format.frame_dtype)
    events: list[dict[str, Any]] = field(default_factory=list)
    traces: list[dict[str, Any]] = field(default_factory=list)
    actions: list[dict[str, Any]] = field(default_factory=list)
    end: dict[str, Any] | None = None
    truncated: bool = False
    problem: str | None = None  # why reading stopped early, if it did

    @property
    def complete(self) -> bool:
        return self.end is not None and not self.truncated

    @property
    def robot_names(self) -> list[str]:
        return list(self.header["robot_names"])

    @property
    def times(self) -> np.ndarray:
        return self.table["time"]

    @property
    def duration_s(self) -> float:
        return float(self.table["time"][-1]) if len(self.table) else 0.0

    def __len__(self) -> int:
        return len(self.table)

    def frame(self, i: int) -> Frame:
        return frame_from_record(self.table[i])

    @cached_property
    def frames(self) -> list[Frame]:
        return [frame_from_record(r) for r in self.table]

    def index_at(self, time_s: float) -> int:
        """The last frame at or before `time_s` (the first frame for earlier times)."""
        k = int(np.searchsorted(self.table["time"], time_s + 1e-9, side="right")) - 1
        return min(max(k, 0), max(len(self.table) - 1, 0))

    def event_counts(self) -> dict[str, int]:
        counts: dict[str, int] = {}
        for e in self.events:
            counts[e["kind"]] = counts.get(e["kind"], 0) + 1
        return dict(sorted(counts.items()))


def read_replay(path: str | Path) -> Replay:
    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise ReplayError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise ReplayError(f"{path}: is a folder, not a replay") from None
    if not data.startswith(MAGIC):
        raise ReplayError(f"{path}: not a legged-league replay (bad magic bytes)")
    records, problem = _records(data)
    if not records or records[0][0] != REC_HEADER:
        raise ReplayError(f"{path}: no header record")
    header = _load_json(data, records[0], path)
    version = header.get("format_version")
    if version != FORMAT_VERSION:
        raise ReplayError(
            f"{path}: replay format version {version!r}; "
            f"this program reads version {FORMAT_VERSION}"
        )
    try:
        n = len(header["robot_names"])
    except (KeyError, TypeError):
        raise ReplayError(f"{path}: header has no robot_names list") from None
    size = frame_dtype(n).itemsize
    kinds = np.array([r[0] for r in records], dtype=np.int64)
    starts_all = np.array([r[1] for r in records], dtype=np.int64)
    lengths = np.array([r[2] for r in records], dtype=np.int64)
    ends = np.flatnonzero(kinds == REC_END)
    if ends.size and ends[0] != len(records) - 1:
        at = starts_all[ends[0] + 1] - _REC.size
        raise ReplayError(f"{path} at byte {at}: record after the end marker")
    is_frame = kinds == REC_FRAME
    wrong = np.flatnonzero(is_frame & (lengths != size))
    if wrong.size:
        at = starts_all[wrong[0]] - _REC.size
        raise ReplayError(
            f"{path} at byte {at}: frame of {lengths[wrong[0]]} bytes, expected {size}"
        )
    frame_starts = starts_all[is_frame]
    events, traces, actions, end = [], [], [], None
    for k in np.flatnonzero(~is_frame)[1:].tolist():  # the header is record 0
        rec = records[k]
        if rec[0] == REC_EVENT:
            events.append(_load_json(data, rec, path))
        elif rec[0] == REC_TRACE:
            traces.append(_load_json(data, rec, path))
        elif rec[0] == REC_ACTION:
            actions.append(_load_json(data, rec, path))
        elif rec[0] == REC_END:
            end = _load_json(data, rec, path)
    buf = np.frombuffer(data, dtype=np.uint8)
    starts = frame_starts
    payloads = (
        buf[starts[:, None] + np.arange(size)] if len(starts) else np.zeros((0, size), np.uint8)
    )
    table = decode_frames(np.ascontiguousarray(payloads), n)
    bad = np.flatnonzero(table["mode"] >= len(PLAY_MODES))
    if bad.size:
        raise ReplayError(f"{path}: frame {int(bad[0])} has an unknown play mode code")
    replay = Replay(path, header, table, events, traces, actions, end, end is None, problem)
    if replay.truncated and replay.problem is None:
        replay.problem = "no end marker: the match was interrupted while writing"
    return replay


def _records(data: bytes) -> tuple[list[tuple[int, int, int]], str | None]:
    """(type, payload start, payload length) of each whole, CRC-checked record."""
    out: list[tuple[int, int, int]] = []
    pos, total, crc32, unpack = len(MAGIC), len(data), zlib.crc32, _REC.unpack_from
    view = memoryview(data)
    while pos < total:
        if pos + _REC.size > total:
            return out, f"cut short at byte {pos}: partial record head"
        kind, length = unpack(data, pos)
        if kind not in RECORD_NAMES:
            return out, f"unknown record type {kind} at byte {pos}"
        start = pos + _REC.size
        end = start + length + 4
        if end > total:
            return out, f"cut short at byte {pos}: partial {RECORD_NAMES[kind]} record"
        (crc,) = struct.unpack_from("<I", data, end - 4)
        if crc != crc32(view[pos : end - 4]):
            return out, f"corrupt {RECORD_NAMES[kind]} record at byte {pos} (CRC mismatch)"
        out.append((kind, start, length))
        pos = end
    return out, None


def _load_json(data: bytes, rec: tuple[int, int, int], path: Path) -> Any:
    _, start, length = rec
    try:
        return json.loads(data[start : start + length])
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ReplayError(
            f"{path} at byte {start - _REC.size}: bad JSON in record: {exc}"
        ) from None
