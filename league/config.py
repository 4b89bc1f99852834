"""MatchConfig: every setting of a match, from a TOML file and/or command-line flags.

Validated once where it is built: an unknown key, a wrong type or an impossible value
raises ConfigError naming the file, the key and what was expected.
"""

from __future__ import annotations

import dataclasses
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from physics import BallSpec, CameraSpec, FieldSpec, RobotSpec, SpecError
from physics._validate import build_frozen
from referee.state import RuleSpec

SPEC_TABLES: dict[str, type] = {
    "field": FieldSpec,
    "robot": RobotSpec,
    "ball": BallSpec,
    "camera": CameraSpec,
    "referee": RuleSpec,
}


class ConfigError(ValueError):
    """A match config is malformed; the message names the file, the key and what was expected."""


@dataclass(frozen=True, slots=True)
class MatchConfig:
    """One match. Game time in seconds; SI units throughout."""

    seed: int = 0
    half_s: float = 600.0  # length of one half, game time
    halves: int = 2
    set_s: float = 2.0  # SET pause before each kick-off, clock stopped
    dt_s: float = 0.01  # physics step
    control_period_ticks: int = 10  # control period = ticks * dt_s (0.1 s)
    team_size: int = 3
    home: str = "scripted"  # team spec (agents.registry)
    away: str = "scripted"
    home_colour: str = "red"
    away_colour: str = "blue"
    first_kickoff: str = "home"
    gamecontroller: str = ""  # "HOST:PORT" to broadcast GameController packets; "" = off
    field: FieldSpec = dataclasses.field(default_factory=FieldSpec)
    robot: RobotSpec = dataclasses.field(default_factory=RobotSpec)
    ball: BallSpec = dataclasses.field(default_factory=BallSpec)
    camera: CameraSpec = dataclasses.field(default_factory=CameraSpec)
    referee: RuleSpec = dataclasses.field(default_factory=RuleSpec)

    def __post_init__(self) -> None:
        checks = [
            ("seed", self.seed >= 0, "an integer >= 0"),
            ("half_s", self.half_s > 0, "a duration > 0"),
            ("halves", self.halves >= 1, "an integer >= 1"),
            ("set_s", self.set_s >= 0, "a duration >= 0"),
            ("dt_s", 0 < self.dt_s <= 0.05, "a physics step in (0, 0.05] s"),
            ("control_period_ticks", self.control_period_ticks >= 1, "an integer >= 1"),
            ("team_size", 1 <= self.team_size <= 6, "an integer from 1 to 6"),
            ("first_kickoff", self.first_kickoff in ("home", "away"), '"home" or "away"'),
            ("away_colour", self.home_colour != self.away_colour, "a colour unlike home_colour"),
            ("gamecontroller", _address_ok(self.gamecontroller), '"" or "HOST:PORT"'),
        ]
        for key, ok, expected in checks:
            if not ok:
                raise SpecError(f"{key}: expected {expected}, got {getattr(self, key)!r}")

    @property
    def period_s(self) -> float:
        return self.dt_s * self.control_period_ticks

    @property
    def duration_s(self) -> float:
        return self.half_s * self.halves

    def to_dict(self) -> dict[str, Any]:
        """Plain nested mapping (the replay header stores it; `from_dict` reads it back)."""
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any], where: str = "config") -> MatchConfig:
        """Build from a nested mapping; errors name `where` (usually the file)."""
        flat = {k: v for k, v in data.items() if k not in SPEC_TABLES}
        try:
            if "duration_s" in flat:
                duration = flat.pop("duration_s")
                if not isinstance(duration, int | float) or isinstance(duration, bool):
                    raise SpecError(f"duration_s: expected a number, got {duration!r}")
                flat["half_s"] = float(duration) / int(flat.get("halves", 2))
            tables: dict[str, Any] = {}
            for key, spec_cls in SPEC_TABLES.items():
                table = data.get(key, {})
                if not isinstance(table, dict):
                    raise SpecError(f"{key}: expected a table, got {type(table).__name__}")
                try:
                    tables[key] = build_frozen(spec_cls, table, key)
                except ValueError as exc:  # a rule figure out of range
                    raise SpecError(str(exc)) from None
            config = build_frozen(cls, flat, "", **tables)
        except SpecError as exc:
            raise ConfigError(f"{where}: {str(exc).lstrip('.')}") from None
        return config

    @classmethod
    def from_toml(cls, path: str | Path, overrides: dict[str, Any] | None = None) -> MatchConfig:
        path = Path(path)
        try:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
        except FileNotFoundError:
            raise ConfigError(f"{path}: no such config file") from None
        except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
            raise ConfigError(f"{path}: not valid TOML: {exc}") from None
        data.update(overrides or {})
        return cls.from_dict(data, str(path))


def _address_ok(address: str) -> bool:
    if not address:
        return True
    host, sep, port = address.rpartition(":")
    return bool(sep and host and port.isdigit() and 0 < int(port) < 65536)
