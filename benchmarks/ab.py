"""A/B of the match speed of two git revisions: `python benchmarks/ab.py REV_A REV_B`.

On a shared machine whose timings move 10-20 % between runs, a change of a few percent is
only visible when the two versions run interleaved, in fresh processes, several rounds,
on the same machine at the same time. Each revision is checked out in a temporary git
worktree; every run plays one full scripted match (after a short warm-up match, so numba's
compile and set-up are not timed) and prints the real-time factor. Needs a clean install
of this project's dependencies in the running Python (the worktrees import their own code).
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RUN = """
import sys
sys.path.insert(0, ".")
from league.config import MatchConfig
from league.match import Match
Match(MatchConfig(seed={seed}, half_s=1.0)).run(None)
print(Match(MatchConfig(seed={seed}, half_s={half_s})).run(None).realtime_factor)
"""


def realtime_factor(tree: Path, seed: int, half_s: float) -> float:
    code = RUN.format(seed=seed, half_s=half_s)
    done = subprocess.run(
        [sys.executable, "-c", code], cwd=tree, capture_output=True, text=True, check=True
    )
    return float(done.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("revs", nargs=2, metavar="REV", help="git revisions, e.g. HEAD~1 HEAD")
    parser.add_argument("--rounds", type=int, default=3, help="interleaved runs of each")
    parser.add_argument("--half-s", type=float, default=600.0, help="length of each half")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        trees = []
        for k, rev in enumerate(args.revs):
            tree = Path(tmp) / f"{k}"
            subprocess.run(
                ["git", "worktree", "add", "--detach", "-q", str(tree), rev], cwd=ROOT, check=True
            )
            trees.append(tree)
        try:
            results: list[list[float]] = [[] for _ in trees]
            for _ in range(args.rounds):
                for k, tree in enumerate(trees):
                    results[k].append(realtime_factor(tree, args.seed, args.half_s))
        finally:
            for tree in trees:
                subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=ROOT)
    for rev, factors in zip(args.revs, results, strict=True):
        runs = " ".join(f"{f:.0f}" for f in factors)
        print(
            f"{rev}: best {max(factors):.0f}x, median {statistics.median(factors):.0f}x "
            f"(runs: {runs})"
        )


if __name__ == "__main__":
    main()
