"""Drawing a replay frame with pygame-ce: field, robots, ball and the review overlays.

Works on any `pygame.Surface`, so the window, headless screenshots and video export share
it. Reads only the replay header and frames (no simulation code).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from typing import Any

os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
import pygame

from replays.format import Frame

CARPET = (34, 120, 52)
WALL = (235, 235, 235)
BALL = (255, 140, 0)
PINK = (240, 110, 180)
TEXT = (250, 250, 250)
PANEL = (25, 25, 30)
COLOURS = {
    "yellow": (235, 205, 40),
    "skyblue": (110, 185, 245),
    "green": (40, 170, 70),
    "pink": PINK,
    "red": (220, 45, 45),
    "blue": (40, 80, 230),
}
MARGIN_M = 0.25
PANEL_PX = 220


@dataclass
class Overlays:
    """What is drawn on top of the field; each can be toggled in the viewer."""

    cones: bool = True
    detections: bool = True
    trail: bool = True
    numbers: bool = True
    score: bool = True
    traces: bool = True
    events: bool = True
    help: bool = False
    flags: dict[str, bool] = field(default_factory=dict)


class Renderer:
    """Maps field metres to pixels and draws frames. One per replay header."""

    def __init__(self, header: dict[str, Any], width_px: int = 1000) -> None:
        self.header = header
        cfg = header["config"]
        self.field = cfg["field"]
        self.robot = cfg["robot"]
        self.camera = cfg["camera"]
        self.ball_r = cfg["ball"]["radius_m"]
        self.names = list(header["robot_names"])
        self.objects = list(header.get("objects", []))
        self.landmarks = list(header.get("landmarks", []))
        colours = header.get("team_colours", {"home": "red", "away": "blue"})
        self.robot_colours = [
            colours["home" if n.startswith("home") else "away"] for n in self.names
        ]
        half_x = max(
            self.field["pole_x_m"], self.field["length_m"] / 2 + self.field["goal_depth_m"]
        )
        half_y = max(self.field["pole_y_m"], self.field["width_m"] / 2)
        self.half_x, self.half_y = half_x + MARGIN_M, half_y + MARGIN_M
        field_w = width_px - PANEL_PX
        self.scale = field_w / (2 * self.half_x)
        self.size = (width_px, round(2 * self.half_y * self.scale))
        pygame.font.init()
        self.font = pygame.font.Font(None, 20)
        self.big = pygame.font.Font(None, 30)

    def to_px(self, x_m: float, y_m: float) -> tuple[int, int]:
        """Field metres to pixels (+x right, +y up)."""
        return (
            round((x_m + self.half_x) * self.scale),
            round((self.half_y - y_m) * self.scale),
        )

    def new_surface(self) -> pygame.Surface:
        return pygame.Surface(self.size)

    # -- the picture ------------------------------------------------------------------
    def draw(
        self,
        surface: pygame.Surface,
        frame: Frame,
        overlays: Overlays | None = None,
        trail: list[tuple[float, float]] | None = None,
        traces: dict[str, dict[str, Any]] | None = None,
        events: list[dict[str, Any]] | None = None,
        status: str = "",
    ) -> None:
        ov = overlays or Overlays()
        benched = benched_robots(events or [])
        surface.fill(PANEL)
        self._field(surface)
        if ov.cones:
            self._cones(surface, frame, benched)
        if ov.detections:
            self._detections(surface, frame)
        if ov.trail and trail:
            pts = [self.to_px(x, y) for x, y in trail]
            if len(pts) > 1:
                pygame.draw.lines(surface, (255, 200, 120), False, pts, 2)
        self._robots(surface, frame, ov.numbers, benched)
        pygame.draw.circle(
            surface, BALL, self.to_px(*frame.ball[:2]), max(3, int(self.ball_r * self.scale))
        )
        self._panel(surface, frame, ov, traces or {}, events or [], status)

    def _field(self, s: pygame.Surface) -> None:
        f = self.field
        hl, hw = f["length_m"] / 2, f["width_m"] / 2
        gw, gd = f["goal_width_m"] / 2, f["goal_depth_m"]
        tl, br = self.to_px(-hl, hw), self.to_px(hl, -hw)
        pygame.draw.rect(s, CARPET, pygame.Rect(tl, (br[0] - tl[0], br[1] - tl[1])))
        pygame.draw.rect(s, WALL, pygame.Rect(tl, (br[0] - tl[0], br[1] - tl[1])), 3)
        pygame.draw.line(s, WALL, self.to_px(0, hw), self.to_px(0, -hw), 1)
        pd, pw = f["penalty_depth_m"], f["penalty_width_m"] / 2
        for side in (1, -1):
            a, b = self.to_px(side * hl, pw), self.to_px(side * (hl - pd), -pw)
            pygame.draw.rect(
                s, WALL, pygame.Rect(min(a[0], b[0]), a[1], abs(b[0] - a[0]), b[1] - a[1]), 1
            )
        for lm in self.landmarks:
            if lm["kind"] == "goal":
                colour = COLOURS.get(lm["name"].removeprefix("goal_"), (200, 200, 200))
                side = 1 if lm["x_m"] > 0 else -1
                a = self.to_px(lm["x_m"], gw)
                b = self.to_px(lm["x_m"] + side * gd, -gw)
                rect = pygame.Rect(min(a[0], b[0]), a[1], abs(b[0] - a[0]), b[1] - a[1])
                pygame.draw.rect(s, colour, rect)
            else:
                self._pole(s, lm)

    def _pole(self, s: pygame.Surface, lm: dict[str, Any]) -> None:
        parts = lm["name"].removeprefix("pole_").split("_")
        top, bottom = (COLOURS.get(p, (200, 200, 200)) for p in (parts + parts)[:2])
        r = max(4, int(lm["radius_m"] * self.scale))
        centre = self.to_px(lm["x_m"], lm["y_m"])
        pygame.draw.circle(s, bottom, centre, r)
        pygame.draw.circle(s, top, centre, max(2, r // 2))

    def _nose(self, frame: Frame, i: int) -> tuple[float, float, float]:
        x, y, a = (float(v) for v in frame.robots[i, :3])
        off = self.robot["length_m"] / 2
        return x + off * math.cos(a), y + off * math.sin(a), a

    def _cones(self, s: pygame.Surface, frame: Frame, benched: set[int]) -> None:
        half = self.camera["fov_h_rad"] / 2
        reach = self.camera["range_pole_m"]
        layer = pygame.Surface(s.get_size(), pygame.SRCALPHA)
        for i in range(len(self.names)):
            if i in benched:
                continue  # off the field: its camera reports nothing
            x, y, a = self._nose(frame, i)
            axis = a + float(frame.necks[i, 0])
            pts = [self.to_px(x, y)]
            for k in range(9):
                t = axis - half + 2 * half * k / 8
                pts.append(self.to_px(x + reach * math.cos(t), y + reach * math.sin(t)))
            colour = COLOURS[self.robot_colours[i]]
            pygame.draw.polygon(layer, (*colour, 45), pts)
        s.blit(layer, (0, 0))

    def object_xy(self, frame: Frame, k: int) -> tuple[float, float] | None:
        """Position of object k of the header's object list in this frame."""
        n_static = len(self.landmarks)
        if k < n_static:
            return self.landmarks[k]["x_m"], self.landmarks[k]["y_m"]
        if k == n_static:
            return float(frame.ball[0]), float(frame.ball[1])
        r = k - n_static - 1
        return (
            (float(frame.robots[r, 0]), float(frame.robots[r, 1])) if r < len(self.names) else None
        )

    def _detections(self, s: pygame.Surface, frame: Frame) -> None:
        for i in range(len(self.names)):
            mask = int(frame.seen[i])
            if not mask:
                continue
            x, y, _ = self._nose(frame, i)
            start = self.to_px(x, y)
            for k in range(len(self.objects)):
                if mask >> k & 1:
                    xy = self.object_xy(frame, k)
                    if xy is not None:
                        pygame.draw.line(s, (255, 255, 255), start, self.to_px(*xy), 1)

    def _robots(self, s: pygame.Surface, frame: Frame, numbers: bool, benched: set[int]) -> None:
        hl, hw = self.robot["length_m"] / 2, self.robot["width_m"] / 2
        for i, name in enumerate(self.names):
            x, y, a = (float(v) for v in frame.robots[i, :3])
            c, sn = math.cos(a), math.sin(a)
            corners = [(hl, hw), (hl, -hw), (-hl, -hw), (-hl, hw)]
            pts = [self.to_px(x + c * u - sn * v, y + sn * u + c * v) for u, v in corners]
            r, g, b = COLOURS[self.robot_colours[i]]
            if i in benched:  # penalised: drawn faded where it waits, beside the field
                r, g, b = ((v + 2 * p) // 3 for v, p in zip((r, g, b), PANEL, strict=True))
            pygame.draw.polygon(s, (r, g, b), pts)
            nose = self._nose(frame, i)
            pygame.draw.line(s, (255, 255, 255), self.to_px(x, y), self.to_px(nose[0], nose[1]), 2)
            if numbers:
                label = self.font.render(name.split("_")[1], True, TEXT)
                s.blit(label, label.get_rect(center=self.to_px(x, y)))

    def _panel(
        self,
        s: pygame.Surface,
        frame: Frame,
        ov: Overlays,
        traces: dict[str, dict[str, Any]],
        events: list[dict[str, Any]],
        status: str,
    ) -> None:
        x0 = self.size[0] - PANEL_PX + 10
        y = 10
        if ov.score:
            minutes, secs = divmod(int(frame.clock_s), 60)
            text = f"{frame.home_score} : {frame.away_score}   {minutes:02d}:{secs:02d}"
            s.blit(self.big.render(text, True, TEXT), (x0, y))
            y += 30
            s.blit(self.font.render(f"half {frame.half}  {frame.play_mode}", True, TEXT), (x0, y))
            y += 24
        if status:
            s.blit(self.font.render(status, True, (200, 200, 120)), (x0, y))
            y += 24
        if ov.traces:
            for player, trace in traces.items():
                y = self._trace(s, x0, y, player, trace)
        if ov.events:
            s.blit(self.font.render("events", True, (180, 180, 180)), (x0, y))
            y += 18
            for e in events[-12:]:
                line = f"{e['time_s']:7.1f}  {e['kind']}" + (f" {e['team']}" if "team" in e else "")
                s.blit(self.font.render(line, True, TEXT), (x0, y))
                y += 16
        if ov.help:
            self._help(s)

    def _trace(self, s: pygame.Surface, x0: int, y: int, player: str, trace: dict[str, Any]) -> int:
        s.blit(self.font.render(f"{player}: {trace.get('phase', '')}", True, TEXT), (x0, y))
        y += 18
        if trace.get("sought"):
            s.blit(self.font.render(f"  looking for {trace['sought']}", True, TEXT), (x0, y))
            y += 18
        for action, p in (trace.get("probabilities") or {}).items():
            pygame.draw.rect(s, (70, 70, 80), pygame.Rect(x0 + 90, y + 3, 100, 10))
            pygame.draw.rect(s, (230, 230, 230), pygame.Rect(x0 + 90, y + 3, int(100 * p), 10))
            s.blit(self.font.render(action[:12], True, TEXT), (x0, y))
            y += 16
        return y + 6

    def _help(self, s: pygame.Surface) -> None:
        lines = [
            "space  play / pause",
            "left / right  step one frame",
            "up / down  faster / slower (1/8x .. 64x)",
            "r  reverse",
            "n / p  next / previous event",
            "g / k  next / previous goal",
            "home / end  start / end",
            "click the bar  seek",
            "1 cones  2 detections  3 trail",
            "4 numbers  5 score  6 traces  7 events",
            "h  this help   q / esc  quit",
        ]
        box = pygame.Surface((380, 20 * len(lines) + 20), pygame.SRCALPHA)
        box.fill((0, 0, 0, 200))
        for k, line in enumerate(lines):
            box.blit(self.font.render(line, True, TEXT), (12, 10 + 20 * k))
        s.blit(box, (40, 40))


def benched_robots(events: list[dict[str, Any]]) -> set[int]:
    """Robots penalised and not yet back, after `events` (in match order)."""
    out: set[int] = set()
    for e in events:
        if e["kind"] == "penalty":
            out.add(int(e["robot"]))
        elif e["kind"] == "penalty_over":
            out.discard(int(e["robot"]))
    return out
