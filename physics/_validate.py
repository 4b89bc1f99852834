"""Building frozen spec dataclasses from plain mappings, with errors that name the key."""

from __future__ import annotations

import dataclasses
from typing import Any


class SpecError(ValueError):
    """A spec or config figure is unknown, mistyped or impossible; the message names it."""


def build_frozen(cls: Any, data: dict[str, Any], where: str, **given: Any) -> Any:
    """Construct a flat frozen dataclass from a mapping, checking keys and types.

    `where` prefixes every message (e.g. "field"), so an error reads "field.length_m: ...".
    The dataclass's own `__post_init__` checks values and raises SpecError. `given` are
    fields already built (nested specs), passed through unchecked.
    """
    known = {f.name: f for f in dataclasses.fields(cls) if f.name not in given}
    kwargs: dict[str, Any] = {}
    for key, value in data.items():
        if key not in known:
            raise SpecError(f"{where}.{key}: unknown key (expected one of {', '.join(known)})")
        kwargs[key] = _check_type(known[key].default, value, f"{where}.{key}")
    return cls(**kwargs, **given)


def _check_type(default: Any, value: Any, name: str) -> Any:
    if isinstance(default, bool):
        ok, expected = isinstance(value, bool), "a boolean"
    elif isinstance(default, int):
        ok, expected = isinstance(value, int) and not isinstance(value, bool), "an integer"
    elif isinstance(default, float):
        ok, expected = isinstance(value, int | float) and not isinstance(value, bool), "a number"
        value = float(value) if ok else value
    else:
        ok, expected = isinstance(value, type(default)), f"a {type(default).__name__}"
    if not ok:
        raise SpecError(f"{name}: expected {expected}, got {type(value).__name__} {value!r}")
    return value


def require(condition: bool, name: str, expected: str, value: Any) -> None:
    """Raise SpecError naming `name` unless `condition` holds."""
    if not condition:
        raise SpecError(f"{name}: expected {expected}, got {value!r}")
