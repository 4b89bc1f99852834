"""Shared fixtures: short matches and their replays, made once per session."""

from __future__ import annotations

from pathlib import Path

import pytest

from league.config import MatchConfig
from league.match import Match, MatchResult


def short_config(seed: int = 7, duration_s: float = 40.0) -> MatchConfig:
    return MatchConfig.from_dict({"seed": seed, "duration_s": duration_s})


@pytest.fixture(scope="session")
def short_replay(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, MatchResult]:
    path = tmp_path_factory.mktemp("replays") / "short.replay"
    result = Match(short_config()).run(path)
    return path, result
