"""`legged replay info|view|export|verify`."""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path
from typing import Any

from league.errors import CliError


def add_replay_parser(sub: Any) -> None:
    replay = sub.add_parser("replay", help="review replay files")
    cmds = replay.add_subparsers(dest="replay_command", required=True)

    p = cmds.add_parser("info", help="header, duration, frames, events, integrity")
    p.add_argument("file", type=Path)
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_info)

    p = cmds.add_parser("view", help="open a replay in a window (or render one frame)")
    p.add_argument("file", type=Path)
    p.add_argument("--screenshot", type=Path, help="write one frame to this PNG, no window")
    p.add_argument("--at", type=float, default=0.0, help="seconds into the match (screenshot)")
    p.set_defaults(func=cmd_view)

    p = cmds.add_parser("export", help="render a replay to a video (OpenCV)")
    p.add_argument("file", type=Path)
    p.add_argument("out", type=Path)
    p.add_argument("--from", dest="from_s", type=float, default=0.0, help="start, seconds")
    p.add_argument("--to", dest="to_s", type=float, help="end, seconds")
    p.add_argument("--speed", type=float, default=1.0, help="game seconds per video second")
    p.add_argument("--fps", type=int, default=25)
    p.set_defaults(func=cmd_export)

    p = cmds.add_parser("verify", help="re-simulate and check every frame")
    p.add_argument("file", type=Path)
    p.set_defaults(func=cmd_verify)


def _open(path: Path):
    from replays import ReplayError, read_replay

    try:
        return read_replay(path)
    except ReplayError as exc:
        raise CliError(str(exc)) from None


def info(replay) -> dict[str, Any]:
    h = replay.header
    return {
        "file": str(replay.path),
        "format_version": h["format_version"],
        "program_version": h.get("program_version"),
        "seed": h.get("seed"),
        "players": h.get("players"),
        "config": h.get("config"),
        "duration_s": replay.duration_s,
        "frames": len(replay),
        "events": replay.event_counts(),
        "score": {"home": int(replay.table["home"][-1]), "away": int(replay.table["away"][-1])}
        if len(replay)
        else None,
        "truncated": replay.truncated,
        "integrity": "ok" if replay.problem is None else replay.problem,
    }


def cmd_info(args: argparse.Namespace) -> int:
    result = info(_open(args.file))
    if args.json:
        print(json.dumps(result))
        return 0
    print(f"{result['file']}: replay format {result['format_version']}, "
          f"legged-league {result['program_version']}, seed {result['seed']}")  # fmt: skip
    print(f"  {result['frames']} frames, {result['duration_s']:.1f} s, score {result['score']}")
    print("  players: " + ", ".join(f"{p['name']}={p['spec']}" for p in result["players"]))
    print("  events: " + ", ".join(f"{k} {v}" for k, v in result["events"].items()))
    print(f"  integrity: {result['integrity']}" + ("  (TRUNCATED)" if result["truncated"] else ""))
    return 0


def cmd_view(args: argparse.Namespace) -> int:
    replay = _open(args.file)
    if args.screenshot:
        os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
        from replays.viewer import screenshot

        print(screenshot(replay, args.at, args.screenshot))
        return 0
    from replays.viewer import Viewer, has_display

    if not has_display():
        raise CliError("no display to open a window on; use --screenshot OUT.png --at SECONDS")
    Viewer(replay).run()
    return 0


def cmd_export(args: argparse.Namespace) -> int:
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    import time

    from league.progress import text_progress
    from replays.export import ExportError, export_video

    replay = _open(args.file)
    start = time.perf_counter()
    try:
        n = export_video(
            replay, args.out, args.from_s, args.to_s, args.speed, args.fps, text_progress("export")
        )
    except ExportError as exc:
        raise CliError(str(exc)) from None
    wall = time.perf_counter() - start
    print(f"{args.out}: {n} frames in {wall:.1f} s ({n / wall:.0f} frames/s)")
    return 0


def cmd_verify(args: argparse.Namespace) -> int:
    from league.config import ConfigError
    from league.verify import verify_replay

    replay = _open(args.file)
    try:
        result = verify_replay(replay)
    except (ConfigError, KeyError) as exc:
        raise CliError(f"{args.file}: cannot rebuild the match from the header: {exc}") from None
    print(("OK: " if result.ok else "MISMATCH: ") + result.message)
    return 0 if result.ok else 1
