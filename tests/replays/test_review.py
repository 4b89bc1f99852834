"""Replay review: headless rendering with pixel checks, viewer controls, video export,
`replay info`, and re-simulation checks that pass on fresh replays and fail on edited ones."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import zlib

import numpy as np
import pytest

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")

from league.cli import main
from league.verify import verify_replay
from replays import read_replay
from replays.format import MAGIC
from replays.render import BALL, COLOURS, Renderer
from replays.viewer import SPEEDS, Viewer, render_frame


def test_ball_and_robots_are_drawn_where_their_positions_map(short_replay):
    path, _ = short_replay
    replay = read_replay(path)
    k = replay.index_at(15.0)
    surface = render_frame(replay, k)
    renderer = Renderer(replay.header)
    frame = replay.frame(k)
    assert tuple(surface.get_at(renderer.to_px(*frame.ball[:2])))[:3] == BALL
    x, y, a = (float(v) for v in frame.robots[1, :3])
    # a point inside robot home_1's body, off its numbers and nose line
    px = renderer.to_px(
        x - 0.09 * np.cos(a) + 0.05 * np.sin(a), y - 0.09 * np.sin(a) - 0.05 * np.cos(a)
    )
    assert tuple(surface.get_at(px))[:3] == COLOURS["red"]
    corner = renderer.to_px(-1.38, 0.88)  # carpet, inside the walls
    assert surface.get_at(corner)[1] > surface.get_at(corner)[0]  # green


def test_screenshot_command_writes_a_png_of_the_moment(short_replay, tmp_path, capsys):
    path, _ = short_replay
    out = tmp_path / "shot.png"
    assert main(["replay", "view", str(path), "--screenshot", str(out), "--at", "10"]) == 0
    import pygame

    image = pygame.image.load(str(out))
    assert image.get_size() == Renderer(read_replay(path).header).size


def test_viewer_controls(short_replay):
    path, _ = short_replay
    v = Viewer(read_replay(path))
    start = v.index()
    v.key("right")
    assert v.index() == start + 1
    v.key("left")
    assert v.index() == start
    for _ in range(20):
        v.key("up")
    assert v.speed == SPEEDS[-1] == 64.0
    for _ in range(20):
        v.key("down")
    assert v.speed == 0.125
    v.key("r")
    assert v.speed == -0.125
    v.key("n")  # next event after the start: play started, then half time
    assert v.time_s > 0
    t = v.time_s
    v.key("p")
    assert v.time_s < t
    v.key("end")
    assert v.time_s == v.replay.duration_s
    v.key("3")
    assert v.overlays.trail is False
    v.key("h")
    assert v.overlays.help is True
    assert v.key("q") is False


def test_viewer_window_runs_and_quits_on_a_virtual_display(short_replay):
    import pygame

    v = Viewer(read_replay(path := short_replay[0]))
    pygame.init()
    for key in (pygame.K_SPACE, pygame.K_UP, pygame.K_n, pygame.K_h):
        pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=key))
    pygame.event.post(pygame.event.Event(pygame.QUIT))
    v.run()
    assert v.playing and path.exists()


def test_export_writes_a_video_opencv_can_read(short_replay, tmp_path):
    import cv2

    path, _ = short_replay
    out = tmp_path / "m.mp4"
    assert (
        main(["replay", "export", str(path), str(out), "--to", "8", "--speed", "2", "--fps", "10"])
        == 0
    )
    video = cv2.VideoCapture(str(out))
    frames = int(video.get(cv2.CAP_PROP_FRAME_COUNT))
    ok, image = video.read()
    video.release()
    assert ok and frames == 41 and image.shape[2] == 3


def test_info_json_reports_header_frames_events_and_integrity(short_replay, capsys):
    path, result = short_replay
    assert main(["replay", "info", str(path), "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["frames"] == result.frames and info["truncated"] is False
    assert info["integrity"] == "ok" and info["seed"] == 7
    assert info["events"]["full_time"] == 1 and len(info["players"]) == 6


def test_info_on_a_file_that_is_not_a_replay_exits_2_without_traceback(tmp_path):
    bad = tmp_path / "x.replay"
    bad.write_text("not a replay")
    done = subprocess.run([sys.executable, "-m", "league", "replay", "info", str(bad)],
                          capture_output=True, text=True)  # fmt: skip
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert "not a legged-league replay" in done.stderr


def test_verify_passes_on_a_fresh_replay(short_replay):
    result = verify_replay(read_replay(short_replay[0]))
    assert result.ok and result.frames_checked == len(read_replay(short_replay[0]))


def test_verify_names_the_first_differing_frame_and_field_of_an_edited_replay(
    short_replay, tmp_path
):
    path, _ = short_replay
    replay = read_replay(path)
    data = bytearray(path.read_bytes())
    # find frame 100's record and nudge home_1's x by editing its float32, fixing the CRC
    pos, k = len(MAGIC), -1
    while True:
        kind, length = data[pos], int.from_bytes(data[pos + 1 : pos + 5], "little")
        if kind == 2:
            k += 1
            if k == 100:
                break
        pos += 5 + length + 4
    offset = replay.table.dtype.fields["robots"][1] + 6 * 4  # robots[1, 0]
    start = pos + 5 + offset
    x = np.frombuffer(bytes(data[start : start + 4]), "<f4")[0]
    data[start : start + 4] = np.float32(x + 0.01).tobytes()
    end = pos + 5 + length
    data[end : end + 4] = zlib.crc32(bytes(data[pos:end])).to_bytes(4, "little")
    edited = tmp_path / "edited.replay"
    edited.write_bytes(bytes(data))
    result = verify_replay(read_replay(edited))
    assert not result.ok and result.frames_checked == 100
    assert "frame 100" in result.message and "home_1.x_m" in result.message
    assert main(["replay", "verify", str(edited)]) == 1


def test_review_tools_import_no_physics_code():
    code = (
        "import sys, replays.viewer, replays.export, replays.render;"
        "bad = [m for m in sys.modules if m == 'pymunk' or m.startswith(('physics', 'league'))];"
        "print(bad); sys.exit(1 if bad else 0)"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr


@pytest.mark.parametrize("at", [0.0, 12.3, 1e9])
def test_seeking_lands_on_the_last_frame_at_or_before_the_time(short_replay, at):
    replay = read_replay(short_replay[0])
    k = replay.index_at(at)
    assert replay.times[k] <= max(at, replay.times[0]) + 1e-9
    if k + 1 < len(replay):
        assert replay.times[k + 1] > at


def test_benched_robots_follow_penalty_events_in_order():
    from replays.render import benched_robots

    events = [
        {"kind": "penalty", "robot": 1, "time_s": 10.0},
        {"kind": "penalty", "robot": 4, "time_s": 12.0},
        {"kind": "goal", "team": "home", "time_s": 20.0},
        {"kind": "penalty_over", "robot": 1, "time_s": 40.0},
    ]
    assert benched_robots(events[:2]) == {1, 4}
    assert benched_robots(events) == {4}
    assert benched_robots([]) == set()
