"""Rewrite the golden replay after an intended change of match results.

    python tests/golden/regenerate.py

Bump MATCH_SPEC_VERSION (league/match.py) and note the change in docs/changelog.md.
"""

from pathlib import Path

from league.config import MatchConfig
from league.match import Match

GOLDEN = Path(__file__).with_name("short-seed3.replay")
CONFIG = {"seed": 3, "duration_s": 30.0}

if __name__ == "__main__":
    Match(MatchConfig.from_dict(CONFIG)).run(GOLDEN)
    print(GOLDEN, GOLDEN.stat().st_size, "bytes")
