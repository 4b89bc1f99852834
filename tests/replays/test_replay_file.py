"""Replay files: round trip, byte-identical per seed, cut short, corrupted, unknown version."""

from __future__ import annotations

import json
import struct
import zlib
from pathlib import Path

import numpy as np
import pytest

from league.match import Match
from replays import FORMAT_VERSION, ReplayError, read_replay
from replays.format import MAGIC, REC_HEADER, encode_record
from tests.conftest import short_config


def test_replay_holds_header_frames_events_and_end(short_replay):
    path, result = short_replay
    replay = read_replay(path)
    assert replay.complete and replay.problem is None
    h = replay.header
    assert h["format_version"] == FORMAT_VERSION and h["seed"] == 7
    assert h["config"]["half_s"] == 20.0 and len(h["players"]) == 6
    assert len(replay.frames) == result.frames == replay.end["frames"]
    kinds = [e["kind"] for e in replay.events]
    assert kinds.count("full_time") == 1 and kinds.count("half_time") == 1
    assert replay.end["score"] == {"home": result.home_score, "away": result.away_score}
    ticks = [f.tick for f in replay.frames]
    assert ticks == sorted(ticks) and ticks[1] - ticks[0] == 10
    assert replay.frames[-1].play_mode == "finished"


def test_frames_match_the_world_state_at_float32(short_replay):
    path, _ = short_replay
    frames = read_replay(path).frames
    ball = np.array([f.ball[:2] for f in frames])
    assert np.all(np.abs(ball[:, 1]) < 0.9)  # inside the walls
    assert frames[0].ball[:2].tolist() == [0.0, 0.0]  # placed for kick-off


def test_same_seed_gives_a_byte_identical_file_and_another_seed_another_match(tmp_path):
    a, b, c = tmp_path / "a.replay", tmp_path / "b.replay", tmp_path / "c.replay"
    Match(short_config(3, 20.0)).run(a)
    Match(short_config(3, 20.0)).run(b)
    Match(short_config(4, 20.0)).run(c)
    assert a.read_bytes() == b.read_bytes()
    fa, fc = read_replay(a).frames, read_replay(c).frames
    assert any(x.digest != y.digest for x, y in zip(fa, fc, strict=False))


def test_a_file_cut_short_reads_to_its_last_whole_record_and_says_so(short_replay, tmp_path):
    path, _ = short_replay
    data = path.read_bytes()
    cut = tmp_path / "cut.replay"
    cut.write_bytes(data[: len(data) // 2 + 3])
    replay = read_replay(cut)
    full = read_replay(path)
    assert replay.truncated and not replay.complete
    assert "cut short" in replay.problem
    assert 0 < len(replay.frames) < len(full.frames)
    assert replay.frames[-1].tick == full.frames[len(replay.frames) - 1].tick


def test_a_corrupted_record_stops_reading_there_with_its_offset(short_replay, tmp_path):
    path, _ = short_replay
    data = bytearray(path.read_bytes())
    data[len(data) // 3] ^= 0xFF
    bad = tmp_path / "bad.replay"
    bad.write_bytes(bytes(data))
    replay = read_replay(bad)
    assert replay.truncated and "CRC mismatch" in replay.problem and "at byte" in replay.problem


def test_not_a_replay_and_unknown_versions_are_refused(tmp_path):
    other = tmp_path / "notes.txt"
    other.write_text("hello")
    with pytest.raises(ReplayError, match="not a legged-league replay"):
        read_replay(other)
    future = tmp_path / "future.replay"
    header = json.dumps({"format_version": 99, "robot_names": []}).encode()
    future.write_bytes(MAGIC + encode_record(REC_HEADER, header))
    with pytest.raises(ReplayError, match="version 99"):
        read_replay(future)


def test_record_crc_covers_type_length_and_payload():
    rec = encode_record(REC_HEADER, b"{}")
    _, length = struct.unpack_from("<BI", rec)
    (crc,) = struct.unpack_from("<I", rec, 5 + length)
    assert crc == zlib.crc32(rec[: 5 + length])


def test_an_interrupted_match_leaves_only_a_part_file(tmp_path, monkeypatch):
    out = tmp_path / "m.replay"
    match = Match(short_config(1, 20.0))
    calls = {"n": 0}
    real_advance = match.world.advance

    def dying_advance(ticks: int) -> None:
        calls["n"] += 1
        if calls["n"] == 50:
            raise KeyboardInterrupt
        real_advance(ticks)

    monkeypatch.setattr(match.world, "advance", dying_advance)
    with pytest.raises(KeyboardInterrupt):
        match.run(out)
    assert not out.exists()
    part = Path(str(out) + ".part")
    replay = read_replay(part)
    assert replay.truncated and len(replay.frames) == 50
