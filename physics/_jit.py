"""Which implementation runs the hot loops: numba-compiled kernels, or numpy and Python.

`LEGGED_KERNELS=numba` (the default) compiles `physics/_camera_kernel.py` and
`physics/_world_kernel.py` with numba; `LEGGED_KERNELS=numpy` (or numba not installed)
runs the camera as vectorised numpy (`physics/_camera_numpy.py`) and the world's small
per-period loops as plain Python. Both give the same matches to rounding; bit for bit
only within one choice, which is why a replay's `environment` records it.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any, TypeVar, cast

F = TypeVar("F", bound=Callable[..., Any])
CHOICES = ("numba", "numpy")

KERNELS = os.environ.get("LEGGED_KERNELS", "numba")
if KERNELS not in CHOICES:
    raise ImportError(f"LEGGED_KERNELS: expected one of {', '.join(CHOICES)}, got {KERNELS!r}")
NUMBA_VERSION = ""
if KERNELS == "numba":
    try:
        import numba

        NUMBA_VERSION = numba.__version__
    except ImportError:  # a platform without numba wheels: still runs, more slowly
        KERNELS = "numpy"


def jit(fn: F) -> F:
    """numba's njit (no fastmath: IEEE arithmetic in program order; cached on disk where a
    folder is writable), or the function itself when the kernels run as Python."""
    if KERNELS != "numba":
        return fn
    from numba import njit

    try:
        return cast(F, njit(cache=True, nogil=True)(fn))
    except RuntimeError:  # no writable cache folder anywhere: compile in each process instead
        return cast(F, njit(nogil=True)(fn))
