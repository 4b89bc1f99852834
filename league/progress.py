"""A one-line text progress bar on stderr for long runs (teaching, sweeps, exports)."""

from __future__ import annotations

import sys
import time
from collections.abc import Callable


def text_progress(label: str) -> Callable[[int, int], None]:
    """A callback `(done, total)` that redraws the bar at most every 0.2 s."""
    last = [0.0]

    def show(done: int, total: int) -> None:
        now = time.monotonic()
        if done < total and now - last[0] < 0.2:
            return
        last[0] = now
        filled = int(30 * done / max(total, 1))
        sys.stderr.write(f"\r{label} [{'#' * filled}{'.' * (30 - filled)}] {done}/{total}")
        if done >= total:
            sys.stderr.write("\n")
        sys.stderr.flush()

    return show
