"""MatchConfig: TOML and flags, refused before anything runs when malformed."""

from __future__ import annotations

import pytest

from league.config import ConfigError, MatchConfig


def write(tmp_path, text: str):
    path = tmp_path / "match.toml"
    path.write_text(text)
    return path


def test_toml_sets_match_and_nested_spec_values(tmp_path):
    cfg = MatchConfig.from_toml(
        write(tmp_path, 'seed = 4\nduration_s = 60\nhome = "idle"\n[field]\nlength_m = 3.0\n')
    )
    assert (cfg.seed, cfg.half_s, cfg.home, cfg.field.length_m) == (4, 30.0, "idle", 3.0)
    assert cfg.period_s == pytest.approx(0.1)


def test_round_trip_through_a_plain_dict():
    cfg = MatchConfig.from_dict({"seed": 9, "camera": {"rays_per_object": 5}})
    assert MatchConfig.from_dict(cfg.to_dict()) == cfg


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        ("sed = 3\n", "sed: unknown key"),
        ('seed = "three"\n', "seed: expected an integer"),
        ("seed = -1\n", "seed: expected an integer >= 0"),
        ("half_s = 0\n", "half_s: expected a duration > 0"),
        ("dt_s = 0.5\n", "dt_s: expected a physics step"),
        ("[robot]\nmass_kg = -2\n", "robot.mass_kg: expected a value > 0"),
        ("[camera]\nfov_deg = 50\n", "camera.fov_deg: unknown key"),
        ("field = 3\n", "field: expected a table"),
        ("seed = [\n", "not valid TOML"),
    ],
)
def test_bad_config_names_the_file_and_the_key(tmp_path, text, needle):
    path = write(tmp_path, text)
    with pytest.raises(ConfigError) as info:
        MatchConfig.from_toml(path)
    assert str(path) in str(info.value) and needle in str(info.value)


def test_missing_file_is_a_config_error(tmp_path):
    with pytest.raises(ConfigError, match="no such config file"):
        MatchConfig.from_toml(tmp_path / "nope.toml")


def test_the_example_config_loads():
    from pathlib import Path

    path = Path(__file__).resolve().parents[2] / "examples" / "match.toml"
    cfg = MatchConfig.from_toml(path)
    assert cfg.seed == 7 and cfg.half_s == 300.0 and cfg.referee.penalty_s == 30.0
