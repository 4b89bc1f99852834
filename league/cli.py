"""The `legged` command."""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from league.errors import CliError

EXIT_USAGE = 2


def _match_parser(sub: Any) -> None:
    p = sub.add_parser("match", help="play one match headless and write a replay")
    p.add_argument("--config", type=Path, help="match config TOML file")
    p.add_argument("--seed", type=int)
    p.add_argument("--home", help='home team spec, e.g. "scripted" or "goalie,attacker,idle"')
    p.add_argument("--away", help="away team spec")
    p.add_argument("--duration", type=float, help="match length in game seconds (both halves)")
    p.add_argument("--out", type=Path, help="replay path (default: match-SEED.replay here)")
    p.add_argument("--no-replay", action="store_true", help="do not write a replay")
    p.add_argument("--json", action="store_true", help="print the result as one JSON object")
    p.add_argument(
        "--gamecontroller",
        metavar="HOST:PORT",
        nargs="?",
        const="127.0.0.1:3838",
        help="broadcast GameController packets (default 127.0.0.1:3838)",
    )
    p.add_argument(
        "--realtime",
        metavar="FACTOR",
        type=float,
        nargs="?",
        const=1.0,
        help="pace game time at FACTOR times the wall clock (default 1: a real game's pace)",
    )
    p.set_defaults(func=cmd_match)


def cmd_match(args: argparse.Namespace) -> int:
    from agents.registry import PlayerSpecError
    from league.config import ConfigError, MatchConfig
    from league.match import Match

    overrides: dict[str, Any] = {}
    for key, value in (("seed", args.seed), ("home", args.home), ("away", args.away)):
        if value is not None:
            overrides[key] = value
    if args.duration is not None:
        overrides["duration_s"] = args.duration
    if args.gamecontroller:
        overrides["gamecontroller"] = args.gamecontroller
    try:
        if args.config:
            config = MatchConfig.from_toml(args.config, overrides)
        else:
            config = MatchConfig.from_dict(overrides, "command line")
        match = Match(config)
    except (ConfigError, PlayerSpecError) as exc:
        raise CliError(str(exc)) from None
    if args.realtime is not None and not args.realtime > 0:
        raise CliError(f"--realtime: expected a factor > 0, got {args.realtime!r}")
    out = None if args.no_replay else (args.out or Path(f"match-{config.seed}.replay"))
    result = match.run(out, realtime=args.realtime)
    if args.json:
        print(json.dumps(result.to_json()))
    else:
        print(
            f"home {result.home_score} - {result.away_score} away  "
            f"({result.sim_seconds:.0f} s game time in {result.wall_seconds:.1f} s, "
            f"{result.realtime_factor:.0f}x real time)"
        )
        if result.replay:
            print(f"replay: {result.replay}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="legged", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    _match_parser(sub)
    from league.cli_paper import add_paper_parsers
    from league.cli_replay import add_replay_parser
    from league.cli_tree import add_tree_parser

    add_tree_parser(sub)
    add_replay_parser(sub)
    add_paper_parsers(sub)
    return parser


KERNEL_CHOICES = ("numba", "numpy")  # as physics/_jit.py, checked before physics is imported


def main(argv: Sequence[str] | None = None) -> int:
    kernels = os.environ.get("LEGGED_KERNELS", "numba")
    if kernels not in KERNEL_CHOICES:
        print(
            f"legged: error: environment variable LEGGED_KERNELS: expected "
            f"{' or '.join(KERNEL_CHOICES)}, got {kernels!r}",
            file=sys.stderr,
        )
        return EXIT_USAGE
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args))
    except CliError as exc:
        print(f"legged: error: {exc}", file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":
    sys.exit(main())
