"""The paper's quantisation (Figure 7) and its team-relative landmark names.

Landmarks: seven bearing bins relative to the body, named a..g from left to right, plus
"o" (not visible, or beyond +-90 deg). Ball: five pan bins a..e (near, lower image row)
and f..j (far, upper row), left to right, split at 30 deg below the horizontal, plus "o".
Angles are positive to the left (DESIGN.md section 3), so "a" is the leftmost bin.
"""

from __future__ import annotations

import functools
import math

from physics.camera import Detection
from physics.field import FieldSpec

MISSING = "o"
LANDMARKS = ("TG", "OG", "NW", "NE", "CW", "CE", "SW", "SE")
ATTRIBUTES = ("ball", *LANDMARKS)
LANDMARK_EDGES_DEG = (65.0, 40.0, 15.0, -15.0, -40.0, -65.0)  # a | b | c | d | e | f | g
BALL_EDGES_DEG = (45.0, 12.0, -12.0, -45.0)  # a | b | c | d | e
NEAR_DEPRESSION_DEG = 30.0
LANDMARK_VALUES = (*"abcdefg", MISSING)
BALL_VALUES = (*"abcdefghij", MISSING)
BIN_CENTRES_DEG = {
    "landmark": dict(zip("abcdefg", (77.5, 52.5, 27.5, 0.0, -27.5, -52.5, -77.5), strict=True)),
    "ball": dict(zip("abcde", (67.5, 28.5, 0.0, -28.5, -67.5), strict=True)),
}


def _bin(bearing_deg: float, edges: tuple[float, ...]) -> int | None:
    if not -90.0 <= bearing_deg <= 90.0:
        return None
    for k, edge in enumerate(edges):
        if bearing_deg > edge:
            return k
    return len(edges)


def landmark_direction(bearing_rad: float | None) -> str:
    """Bin letter of a landmark seen at a body-relative bearing, or "o"."""
    if bearing_rad is None:
        return MISSING
    k = _bin(math.degrees(bearing_rad), LANDMARK_EDGES_DEG)
    return MISSING if k is None else "abcdefg"[k]


def ball_direction(bearing_rad: float | None, depression_rad: float = 0.0) -> str:
    """Bin letter of the ball: pan bin, near (a..e) when more than 30 deg below level."""
    if bearing_rad is None:
        return MISSING
    k = _bin(math.degrees(bearing_rad), BALL_EDGES_DEG)
    if k is None:
        return MISSING
    near = math.degrees(depression_rad) > NEAR_DEPRESSION_DEG
    return "abcde"[k] if near else "fghij"[k]


def detection_direction(attribute: str, det: Detection | None, tilt_rad: float) -> str:
    """Quantised direction of one attribute from its detection (None: not seen)."""
    if det is None:
        return MISSING
    if attribute == "ball":
        return ball_direction(det.bearing_rad, -(tilt_rad + det.elevation_rad))
    return landmark_direction(det.bearing_rad)


def bin_centre_rad(attribute: str, value: str) -> float | None:
    """Body-relative bearing at the centre of a bin (for the peak-direction search)."""
    if value == MISSING:
        return None
    if attribute == "ball":
        return math.radians(BIN_CENTRES_DEG["ball"]["abcde"["abcdefghij".index(value) % 5]])
    return math.radians(BIN_CENTRES_DEG["landmark"][value])


def values_of(attribute: str) -> tuple[str, ...]:
    return BALL_VALUES if attribute == "ball" else LANDMARK_VALUES


@functools.lru_cache(maxsize=64)
def team_landmarks(field: FieldSpec, target_colour: str) -> dict[str, str]:
    """{object name: team-relative name} for a team attacking the goal of `target_colour`.

    North is toward the target goal; west is to the left when facing north. Cached (players
    ask every control period): treat the returned mapping as read-only.
    """
    if target_colour not in (field.positive_goal_colour, field.negative_goal_colour):
        raise ValueError(f"target goal colour {target_colour!r} is not a goal of this field")
    side = 1.0 if target_colour == field.positive_goal_colour else -1.0
    names = {}
    for lm in field.landmarks():
        x, y = side * lm.x_m, side * lm.y_m
        if lm.kind == "goal":
            names[lm.name] = "TG" if x > 0 else "OG"
        else:
            ns = "N" if x > 1e-9 else ("S" if x < -1e-9 else "C")
            names[lm.name] = ns + ("W" if y > 0 else "E")
    return names
