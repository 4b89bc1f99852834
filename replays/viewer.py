"""`legged replay view`: a pygame-ce window to review a replay, or one headless frame.

Play/pause, one frame either way, speed 1/8x..64x forwards or backwards, a seek bar, jumps
to the next/previous event, toggled overlays, a key-help overlay.
"""

from __future__ import annotations

import os
from pathlib import Path

from replays.reader import Replay
from replays.render import Overlays, Renderer
from replays.timeline import Timeline

SPEEDS = (0.125, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0)
BAR_PX = 24


def render_frame(
    replay: Replay, index: int, renderer: Renderer | None = None, overlays: Overlays | None = None
):
    """A pygame Surface of frame `index` with every overlay the viewer would show."""
    renderer = renderer or Renderer(replay.header)
    timeline = Timeline(replay)
    frame = replay.frame(index)
    surface = renderer.new_surface()
    renderer.draw(
        surface,
        frame,
        overlays,
        timeline.trail(index),
        timeline.traces_at(frame.tick),
        timeline.events_until(frame.time_s),
    )
    return surface


def screenshot(replay: Replay, at_s: float, out: str | Path) -> Path:
    """Render the frame at `at_s` seconds to a PNG without a display."""
    import pygame

    surface = render_frame(replay, replay.index_at(at_s))
    pygame.image.save(surface, str(out))
    return Path(out)


class Viewer:
    """The interactive window. State is plain numbers so it is easy to test."""

    def __init__(self, replay: Replay) -> None:
        self.replay = replay
        self.timeline = Timeline(replay)
        self.renderer = Renderer(replay.header)
        self.overlays = Overlays()
        self.time_s = float(replay.times[0]) if len(replay) else 0.0
        self.playing = False
        self.speed_index = SPEEDS.index(1.0)
        self.direction = 1

    @property
    def speed(self) -> float:
        return SPEEDS[self.speed_index] * self.direction

    def index(self) -> int:
        return self.replay.index_at(self.time_s)

    def seek(self, time_s: float) -> None:
        self.time_s = min(max(time_s, float(self.replay.times[0])), self.replay.duration_s)

    def step(self, frames: int) -> None:
        k = min(max(self.index() + frames, 0), len(self.replay) - 1)
        self.seek(float(self.replay.times[k]))

    def jump(self, forward: bool, kinds: tuple[str, ...] | None = None) -> None:
        t = self.timeline.next_event(self.time_s, forward, *(() if kinds is None else (kinds,)))
        if t is not None:
            self.seek(t)

    def key(self, name: str) -> bool:
        """Apply one key; False means quit."""
        toggles = {"1": "cones", "2": "detections", "3": "trail", "4": "numbers", "5": "score",
                   "6": "traces", "7": "events", "h": "help"}  # fmt: skip
        if name in ("q", "escape"):
            return False
        if name == "space":
            self.playing = not self.playing
        elif name in ("right", "left"):
            self.playing = False
            self.step(1 if name == "right" else -1)
        elif name == "up":
            self.speed_index = min(self.speed_index + 1, len(SPEEDS) - 1)
        elif name == "down":
            self.speed_index = max(self.speed_index - 1, 0)
        elif name == "r":
            self.direction = -self.direction
        elif name in ("n", "p"):
            self.jump(name == "n")
        elif name in ("g", "k"):
            self.jump(name == "g", ("goal",))
        elif name == "home":
            self.seek(0.0)
        elif name == "end":
            self.seek(self.replay.duration_s)
        elif name in toggles:
            attr = toggles[name]
            setattr(self.overlays, attr, not getattr(self.overlays, attr))
        return True

    def advance(self, wall_dt_s: float) -> None:
        if self.playing:
            self.seek(self.time_s + self.speed * wall_dt_s)
            if self.time_s in (0.0, self.replay.duration_s):
                self.playing = self.time_s != self.replay.duration_s or self.direction < 0

    def draw(self, screen) -> None:
        import pygame

        index = self.index()
        frame = self.replay.frame(index)
        status = (
            f"{'playing' if self.playing else 'paused'} {self.speed:+g}x  t={frame.time_s:.1f}s"
        )
        surface = screen.subsurface(pygame.Rect(0, 0, *self.renderer.size))
        self.renderer.draw(
            surface,
            frame,
            self.overlays,
            self.timeline.trail(index),
            self.timeline.traces_at(frame.tick),
            self.timeline.events_until(frame.time_s),
            status,
        )
        self._bar(screen)

    def _bar(self, screen) -> None:
        import pygame

        w, h = self.renderer.size
        pygame.draw.rect(screen, (50, 50, 60), pygame.Rect(0, h, w, BAR_PX))
        duration = max(self.replay.duration_s, 1e-9)
        for t, e in zip(self.timeline.event_times, self.replay.events, strict=True):
            if e["kind"] == "goal":
                x = int(t / duration * w)
                pygame.draw.line(screen, (255, 220, 0), (x, h), (x, h + BAR_PX), 2)
        x = int(self.time_s / duration * w)
        pygame.draw.rect(screen, (230, 230, 230), pygame.Rect(x - 2, h, 4, BAR_PX))

    def click(self, x: int, y: int) -> None:
        w, h = self.renderer.size
        if h <= y < h + BAR_PX:
            self.seek(x / w * self.replay.duration_s)

    def run(self) -> None:
        import pygame

        pygame.init()
        w, h = self.renderer.size
        screen = pygame.display.set_mode((w, h + BAR_PX))
        pygame.display.set_caption(f"legged-league replay: {self.replay.path.name}")
        clock = pygame.time.Clock()
        running = True
        while running:
            dt = clock.tick(60) / 1000.0
            for event in pygame.event.get():
                if event.type == pygame.QUIT:
                    running = False
                elif event.type == pygame.KEYDOWN:
                    running = self.key(pygame.key.name(event.key))
                elif event.type == pygame.MOUSEBUTTONDOWN:
                    self.click(*event.pos)
            self.advance(dt)
            self.draw(screen)
            pygame.display.flip()
        pygame.quit()


def has_display() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")) or os.name == "nt"
