"""`legged teach` and `legged paper exp1|exp2|sweep|compare`."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from league.errors import CliError


def add_paper_parsers(sub: Any) -> None:
    p = sub.add_parser("teach", help="direct teaching (paper section 4) to a CSV")
    p.add_argument("--exp", type=int, choices=(1, 2), required=True)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--config", type=Path, help="match config TOML (field, robot, camera)")
    p.add_argument(
        "--placements", type=Path, help="TOML: ball, [starts], per_start, max_steps, ..."
    )
    p.set_defaults(func=cmd_teach)

    paper = sub.add_parser("paper", help="reproduce the paper's experiments")
    cmds = paper.add_subparsers(dest="paper_command", required=True)
    for name, text in (
        ("exp1", "Experiment 1: Tables III-VI, Figures 10-12"),
        ("exp2", "Experiment 2: Tables VII-X"),
        ("sweep", "section 5: coverage, Figures 14-15"),
        ("compare", "beyond the paper: trees, thresholds, searches, baselines"),
    ):
        p = cmds.add_parser(name, help=text)
        p.add_argument("--seed", type=int, default=0)
        p.add_argument("--out", type=Path, default=Path(f"paper-{name}"))
        if name == "sweep":
            p.add_argument("--trees", type=Path, help="Experiment-2 tree set (default: taught now)")
        p.set_defaults(func=cmd_paper, experiment=name)


def _config(path: Path | None):
    from league.config import ConfigError, MatchConfig

    try:
        return MatchConfig.from_toml(path) if path else MatchConfig()
    except ConfigError as exc:
        raise CliError(str(exc)) from None


def cmd_teach(args: argparse.Namespace) -> int:
    import tomllib

    from league.paper.teach import plan, teach
    from league.progress import text_progress

    overrides = {}
    if args.placements:
        try:
            overrides = tomllib.loads(args.placements.read_text(encoding="utf-8"))
        except FileNotFoundError:
            raise CliError(f"{args.placements}: no such file") from None
        except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
            raise CliError(f"{args.placements}: not valid TOML: {exc}") from None
    try:
        teaching = plan(args.exp, overrides, str(args.placements))
    except ValueError as exc:
        raise CliError(str(exc)) from None
    config = _config(args.config)
    rows = teach(args.exp, args.out, args.seed, config, text_progress("teaching"), teaching)
    mistakes = sum(r[12] == "1" for r in rows)
    print(json.dumps({"out": str(args.out), "rows": len(rows), "mistakes": mistakes}))
    return 0


def cmd_paper(args: argparse.Namespace) -> int:
    from agents.tree.model import TreeFileError
    from league.paper import experiments
    from league.progress import text_progress

    bar = text_progress(args.experiment)
    try:
        if args.experiment == "exp1":
            experiments.exp1(args.seed, args.out, progress=bar)
        elif args.experiment == "exp2":
            experiments.exp2(args.seed, args.out, progress=bar)
        elif args.experiment == "sweep":
            experiments.sweep(args.seed, args.out, args.trees, progress=bar)
        else:
            from league.paper.compare import compare

            compare(args.seed, args.out, progress=bar)
    except TreeFileError as exc:
        raise CliError(str(exc)) from None
    print(f"{args.out / 'report.md'}")
    return 0
