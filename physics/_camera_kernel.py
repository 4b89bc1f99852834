"""The camera's compiled inner loop: every camera, every object, every ray, in one call.

`scan` does for all cameras what `physics.camera` documents: candidate objects (in range
and overlapping the horizontal field of view), a fan of rays across each one's angular
extent, an exact ray/box slab test against every other robot body, the visible fraction,
the image box and the noisy values. It is compiled with numba through `physics._jit` (no
fastmath, so IEEE arithmetic in program order: the same inputs give the same bits on one
machine; cached on disk, so only a machine's first run pays the compile). With
`LEGGED_KERNELS=numpy` the camera runs `physics._camera_numpy.scan` instead.

One call replaces about 90 numpy calls on tiny arrays, which is where a control period's
time went (docs/benchmarks.md). Everything is scalar code over preallocated arrays; the
Python side (`Camera`) owns the buffers and turns the results into `Detection`s.
"""

from __future__ import annotations

import math

import numpy as np

from physics._jit import jit

TWO_PI = 2.0 * math.pi
# Added to a ray's direction in a box's frame so no component is exactly zero (no division
# by zero in the slab test); far below any direction component that matters.
NUDGE = 1e-300


@jit
def wrap(angle: float) -> float:
    """An angle to [-pi, pi), as numpy's remainder-based wrap does it."""
    return (angle + math.pi) % TWO_PI - math.pi  # Python's %: the sign of the divisor


@jit
def _slab(origin: float, direction: float, half: float) -> tuple[float, float]:
    """Entry and exit parameters of the slab |origin + t * direction| <= half."""
    inv = 1.0 / direction
    t1 = (-half - origin) * inv
    t2 = (half - origin) * inv
    if t1 <= t2:
        return t1, t2
    return t2, t1


@jit
def scan(
    robots: np.ndarray,  # (n, >=3) x, y, heading of every robot (camera b is robot b)
    necks: np.ndarray,  # (n, 2) pan, tilt
    ball_x: float,
    ball_y: float,
    noise: np.ndarray,  # (3, n, m) standard normals: bearing, distance, miss
    present: np.ndarray,  # (n,) bool: the robot is on the field (False: benched, penalised)
    static_xy: np.ndarray,  # (s, 2) landmarks, goals first
    posts: np.ndarray,  # (g, 4) the two posts of each goal: ax, ay, bx, by
    radius: np.ndarray,  # (m,) per object
    z_top_rel: np.ndarray,  # (m,) object top above the camera
    max_range: np.ndarray,  # (m,)
    robot_index: np.ndarray,  # (m,) robot of each object, -1 for others
    fan: np.ndarray,  # (K,) ray offsets across an extent, in -1..1
    scalars: np.ndarray,  # see Camera._scalars
    # outputs
    cand: np.ndarray,  # (n, m) bool: a candidate pair, rays cast
    angles: np.ndarray,  # (n, m, K) world angle of each ray
    lengths: np.ndarray,  # (n, m, K) distance along the ray to the object
    cam_rel: np.ndarray,  # (n, m, K) ray angle from the camera axis
    blocked: np.ndarray,  # (n, m, K) bool: blocked by a robot body
    pair: np.ndarray,  # (n, m, 7) dist, centre bearing, half extent, e_lo, e_hi, vert, frac
    cam_xy: np.ndarray,  # (n, 2) camera positions
    det_idx: np.ndarray,  # (n * m, 2) camera, object of each detection
    det_val: np.ndarray,  # (n * m, 5) bearing, camera bearing, distance, elevation, frac
    det_box: np.ndarray,  # (n * m, 4) left, top, right, bottom pixels
    seen: np.ndarray,  # (n,) bit k set when object k was detected
) -> int:
    """Fill the outputs; return the number of detections (rows of det_*), camera-major."""
    nose, half_h, half_v, cam_h = scalars[0], scalars[1], scalars[2], scalars[3]
    box_hl, box_hw, miss_z, min_frac = scalars[4], scalars[5], scalars[6], scalars[7]
    b_noise, d_noise = scalars[8], scalars[9]
    w2, h2, sx, sy = scalars[10], scalars[11], scalars[12], scalars[13]
    n = robots.shape[0]
    m = radius.shape[0]
    k_rays = fan.shape[0]
    n_static = static_xy.shape[0]
    n_goals = posts.shape[0]
    inv_k = 1.0 / k_rays
    box_cos, box_sin = np.empty(n), np.empty(n)
    local_x, local_y = np.empty(n), np.empty(n)  # a camera's position in each box's frame
    for b in range(n):
        box_cos[b], box_sin[b] = math.cos(robots[b, 2]), math.sin(robots[b, 2])
        cam_xy[b, 0] = robots[b, 0] + nose * box_cos[b]
        cam_xy[b, 1] = robots[b, 1] + nose * box_sin[b]
    count = 0
    for c in range(n):
        cx, cy = cam_xy[c, 0], cam_xy[c, 1]
        if not present[c]:  # a robot taken off the field sees nothing
            for j in range(m):
                cand[c, j] = False
            seen[c] = 0
            continue
        for o in range(n):
            px, py = cx - robots[o, 0], cy - robots[o, 1]
            local_x[o] = px * box_cos[o] + py * box_sin[o]
            local_y[o] = py * box_cos[o] - px * box_sin[o]
        axis = robots[c, 2] + necks[c, 0]
        tilt = necks[c, 1]
        bits = 0
        for j in range(m):
            cand[c, j] = False
            owner = robot_index[j]
            if owner == c or (owner >= 0 and not present[owner]):
                continue  # a camera does not see its own robot, nor one off the field
            if j < n_static:
                ox, oy = static_xy[j, 0], static_xy[j, 1]
            elif owner < 0:
                ox, oy = ball_x, ball_y
            else:
                ox, oy = robots[owner, 0], robots[owner, 1]
            dx, dy = ox - cx, oy - cy
            dist = math.hypot(dx, dy)
            if dist > max_range[j]:
                continue
            if j < n_goals:  # a goal's extent is the angle between its posts
                ax, ay = posts[j, 0] - cx, posts[j, 1] - cy
                bx, by = posts[j, 2] - cx, posts[j, 3] - cy
                span = math.atan2(ay * bx - ax * by, ax * bx + ay * by)  # angle from b to a
                half = 0.5 * abs(span)
                centre = math.atan2(by, bx) + 0.5 * span
            else:
                half = math.asin(min(radius[j] / max(dist, 1e-9), 1.0))
                centre = math.atan2(dy, dx)
            signed = wrap(centre - axis)
            if abs(signed) > half_h + half:
                continue
            cand[c, j] = True
            base_len = dist - radius[j]
            clear = 0
            for r in range(k_rays):
                rel = signed + half * fan[r]  # |rel| < 207 deg: no wrapping needed
                a = rel + axis
                cam_rel[c, j, r] = rel
                angles[c, j, r] = a
                ca, sa = math.cos(a), math.sin(a)
                length = base_len
                if j < n_goals:  # rays to a goal end on its goal line
                    t = (static_xy[j, 0] - cx) / ca
                    if t > 0:
                        length = t
                lengths[c, j, r] = length
                hit = False
                for o in range(n):
                    if o in (c, owner) or not present[o]:
                        continue  # never its own body, a robot does not hide itself
                    co, so = box_cos[o], box_sin[o]
                    ldx = ca * co + sa * so + NUDGE  # the ray's direction in the box frame
                    ldy = sa * co - ca * so + NUDGE
                    x_lo, x_hi = _slab(local_x[o], ldx, box_hl)
                    y_lo, y_hi = _slab(local_y[o], ldy, box_hw)
                    lo, hi = max(x_lo, y_lo), min(x_hi, y_hi)
                    if lo <= hi and hi >= 0.0 and lo <= length:
                        hit = True
                        break
                blocked[c, j, r] = hit
                if not hit and abs(rel) <= half_h:
                    clear += 1
            e_lo = math.atan2(-cam_h, dist) - tilt  # every object stands on the carpet
            e_hi = math.atan2(z_top_rel[j], dist) - tilt
            vert = max(min(e_hi, half_v) - max(e_lo, -half_v), 0.0) / (e_hi - e_lo)
            frac = clear * inv_k * vert
            pair[c, j, 0], pair[c, j, 1], pair[c, j, 2] = dist, signed, half
            pair[c, j, 3], pair[c, j, 4], pair[c, j, 5], pair[c, j, 6] = e_lo, e_hi, vert, frac
            if frac < min_frac or noise[2, c, j] > miss_z:  # P(z > miss_z) = miss probability
                continue
            step = half * inv_k  # each ray stands for a sub-interval of 2 * step
            left, right = -np.inf, np.inf
            for r in range(k_rays):
                rel = cam_rel[c, j, r]
                if not blocked[c, j, r] and abs(rel) <= half_h:
                    left = max(left, rel)
                    right = min(right, rel)
            left = min(max(left + step, -half_h), half_h)
            right = min(max(right - step, -half_h), half_h)
            top = min(max(e_hi, -half_v), half_v)
            bottom = min(max(e_lo, -half_v), half_v)
            det_box[count, 0] = int(min(max(math.floor(w2 - math.tan(left) * sx), 0.0), 2 * w2))
            det_box[count, 1] = int(min(max(math.floor(h2 - math.tan(top) * sy), 0.0), 2 * h2))
            det_box[count, 2] = int(min(max(math.ceil(w2 - math.tan(right) * sx), 0.0), 2 * w2))
            det_box[count, 3] = int(min(max(math.ceil(h2 - math.tan(bottom) * sy), 0.0), 2 * h2))
            cbear = signed + b_noise * noise[0, c, j]
            det_idx[count, 0], det_idx[count, 1] = c, j
            det_val[count, 0] = wrap(cbear + necks[c, 0])
            det_val[count, 1] = cbear
            det_val[count, 2] = dist * max(0.05, 1.0 + d_noise * noise[1, c, j])
            det_val[count, 3] = 0.5 * (e_lo + e_hi)
            det_val[count, 4] = frac
            count += 1
            bits |= 1 << j
        seen[c] = bits
    return count
