"""The camera scan as vectorised numpy: the same contract as `_camera_kernel.scan`.

Used where numba is missing or not wanted (`LEGGED_KERNELS=numpy`, see physics/_jit.py),
and by the tests as a second, independent implementation of the same geometry: the two
must agree to rounding. Points are complex numbers (x + iy) to keep the number of numpy
calls small; all cameras and objects are done at once. It makes about 90 numpy calls a
control period, which is why the compiled kernel is the default (docs/benchmarks.md).
"""

from __future__ import annotations

from typing import Any

import numpy as np

# Added to ray directions so no component is exactly zero (no division by zero in the slab
# test); far below any direction component that matters (1e-300 on a unit vector).
_NUDGE = 1e-300 + 1e-300j


def wrap(angle: Any) -> Any:
    """Angles to [-pi, pi)."""
    return np.remainder(angle + np.pi, 2 * np.pi) - np.pi


def _slab(origin: np.ndarray, direction: np.ndarray, half: float) -> tuple[np.ndarray, np.ndarray]:
    """Entry and exit ray parameters of the slab |origin + t*direction| <= half."""
    inv = 1.0 / direction
    t1 = (-half - origin) * inv
    t2 = (half - origin) * inv
    return np.minimum(t1, t2), np.maximum(t1, t2)


def scan(
    robots: np.ndarray,
    necks: np.ndarray,
    ball_x: float,
    ball_y: float,
    noise: np.ndarray,
    present: np.ndarray,
    static_xy: np.ndarray,
    posts: np.ndarray,
    radius: np.ndarray,
    z_top_rel: np.ndarray,
    max_range: np.ndarray,
    robot_index: np.ndarray,
    fan: np.ndarray,
    scalars: np.ndarray,
    cand: np.ndarray,
    angles: np.ndarray,
    lengths: np.ndarray,
    cam_rel: np.ndarray,
    blocked: np.ndarray,
    pair: np.ndarray,
    cam_xy: np.ndarray,
    det_idx: np.ndarray,
    det_val: np.ndarray,
    det_box: np.ndarray,
    seen: np.ndarray,
) -> int:
    """Fill the outputs as `_camera_kernel.scan` does (arguments documented there)."""
    nose, half_h, half_v, cam_h, box_hl, box_hw, miss_z, min_frac = scalars[:8].tolist()
    b_noise, d_noise, w2, h2, sx, sy = scalars[8:14].tolist()
    n, m, k = robots.shape[0], radius.shape[0], fan.shape[0]
    g = posts.shape[0]
    heading = robots[:, 2]
    pos = robots[:, 0] + 1j * robots[:, 1]
    cam = pos + nose * np.exp(1j * heading)
    static_c = static_xy[:, 0] + 1j * static_xy[:, 1]
    xy = np.concatenate((static_c, (complex(ball_x, ball_y),), pos))
    d = xy - cam[:, None]
    dist = np.abs(d)
    centre = np.arctan2(d.imag, d.real)
    half = np.arcsin(np.minimum(radius / np.maximum(dist, 1e-9), 1.0))
    if g:  # goals come first; a goal's extent is the angle between its posts
        to_a = (posts[:, 0] + 1j * posts[:, 1]) - cam[:, None]
        to_b = (posts[:, 2] + 1j * posts[:, 3]) - cam[:, None]
        rel_posts = to_a / to_b
        span = np.arctan2(rel_posts.imag, rel_posts.real)
        half[:, :g] = 0.5 * np.abs(span)
        centre[:, :g] = np.arctan2(to_b.imag, to_b.real) + 0.5 * span
    axis = heading + necks[:, 0]
    signed = wrap(centre - axis[:, None])  # bearing of each centre from the camera axis
    ok = (dist <= max_range) & (np.abs(signed) <= half_h + half)
    own = robot_index >= 0
    ok[robot_index[own], np.flatnonzero(own)] = False  # a camera does not see its own robot
    ok[~present] = False  # a robot taken off the field sees nothing ...
    ok[:, np.flatnonzero(own)[~present[robot_index[own]]]] = False  # ... and is not seen
    ci, oj = np.nonzero(ok)
    cam_centre = signed[ci, oj]
    rel = cam_centre[:, None] + half[ci, oj, None] * fan  # |rel| < 207 deg: no wrapping
    ang = rel + axis[ci, None]
    dist_p = dist[ci, oj]
    length = (dist_p - radius[oj])[:, None] + np.zeros(k)
    if g:  # rays to a goal end on its goal line
        goal_x = np.full(m, np.nan)
        goal_x[:g] = static_xy[:g, 0]
        # cos is never exactly 0 for a float angle, and NaN (not a goal) compares False
        t = (goal_x[oj, None] - cam.real[ci, None]) / np.cos(ang)
        length = np.where(t > 0, t, length)
    # occlusion: an exact slab test of every ray against every robot body, in its frame
    rot = np.exp(-1j * robots[:, 2])
    local_o = ((cam[ci, None] - pos) * rot)[:, None, :]  # (P, 1, B)
    local_d = np.exp(1j * ang)[..., None] * rot + _NUDGE  # (P, K, B), never 0 + 0j
    x_lo, x_hi = _slab(local_o.real, local_d.real, box_hl)
    y_lo, y_hi = _slab(local_o.imag, local_d.imag, box_hw)
    lo, hi = np.maximum(x_lo, y_lo), np.minimum(x_hi, y_hi)
    hit = (lo <= hi) & (hi >= 0) & (lo <= length[..., None])
    boxes = np.arange(n)
    skip = (boxes == ci[:, None]) | (boxes == robot_index[oj][:, None]) | ~present  # own, target
    hit &= ~skip[:, None, :]
    block = hit.any(axis=2)
    tilt = necks[ci, 1]
    e_lo = np.arctan2(-cam_h, dist_p) - tilt  # every object stands on the carpet
    e_hi = np.arctan2(z_top_rel[oj], dist_p) - tilt
    vert = np.maximum(np.minimum(e_hi, half_v) - np.maximum(e_lo, -half_v), 0.0) / (e_hi - e_lo)
    clear = (np.abs(rel) <= half_h) & ~block
    frac = clear.sum(axis=1) * (1.0 / k) * vert
    cand[...] = ok
    angles[ci, oj], lengths[ci, oj], cam_rel[ci, oj], blocked[ci, oj] = ang, length, rel, block
    pair[ci, oj] = np.stack((dist_p, cam_centre, half[ci, oj], e_lo, e_hi, vert, frac), axis=1)
    cam_xy[:, 0], cam_xy[:, 1] = cam.real, cam.imag
    # detections: the visible enough, less the missed (P(z > miss_z) = miss probability)
    keep = np.flatnonzero((frac >= min_frac) & ~(noise[2, ci, oj] > miss_z))
    cams, objs, count = ci[keep], oj[keep], keep.size
    step = half[cams, objs] / k  # each ray stands for a sub-interval of 2 * step
    seen_rel = rel[keep]
    shown = clear[keep]
    left = np.where(shown, seen_rel, -np.inf).max(axis=1, initial=-np.inf) + step
    right = np.where(shown, seen_rel, np.inf).min(axis=1, initial=np.inf) - step
    edges = np.stack((left, e_hi[keep], right, e_lo[keep]))  # left, top, right, bottom
    limit = np.array([[half_h], [half_v], [half_h], [half_v]])
    edges = np.minimum(np.maximum(edges, -limit), limit)
    centre_px = np.array([[w2], [h2], [w2], [h2]])
    px = centre_px - np.tan(edges) * np.array([[sx], [sy], [sx], [sy]])
    px[:2], px[2:] = np.floor(px[:2]), np.ceil(px[2:])
    det_box[:count] = np.minimum(np.maximum(px, 0.0), 2 * centre_px).T.astype(np.int64)
    det_idx[:count, 0], det_idx[:count, 1] = cams, objs
    cbear = cam_centre[keep] + b_noise * noise[0, cams, objs]
    det_val[:count, 0] = wrap(cbear + necks[cams, 0])
    det_val[:count, 1] = cbear
    det_val[:count, 2] = dist_p[keep] * np.maximum(0.05, 1 + d_noise * noise[1, cams, objs])
    det_val[:count, 3] = 0.5 * (e_lo[keep] + e_hi[keep])
    det_val[:count, 4] = frac[keep]
    bits = np.zeros(n, dtype=np.int64)
    np.bitwise_or.at(bits, cams, np.left_shift(1, objs))
    seen[:] = bits
    return int(count)
