"""Regression: today's code reproduces the checked-in replay bit for bit.

A failure means match results changed. If that was intended, bump MATCH_SPEC_VERSION,
note it in docs/changelog.md and run tests/golden/regenerate.py.
"""

from __future__ import annotations

import pytest

from league.config import MatchConfig
from league.match import Match, environment
from league.verify import verify_replay
from replays import read_replay
from tests.golden.regenerate import CONFIG, GOLDEN


@pytest.fixture(autouse=True)
def same_environment():
    recorded = read_replay(GOLDEN).header["environment"]
    if recorded != environment():
        pytest.skip(f"golden replay made with {recorded}, this is {environment()}: regenerate it")


def test_golden_replay_re_simulates_exactly():
    replay = read_replay(GOLDEN)
    result = verify_replay(replay)
    assert result.ok, result.message


def test_a_fresh_run_writes_the_same_bytes(tmp_path):
    out = tmp_path / "again.replay"
    Match(MatchConfig.from_dict(CONFIG)).run(out)
    assert out.read_bytes() == GOLDEN.read_bytes()
