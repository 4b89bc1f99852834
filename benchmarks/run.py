"""Speed figures: `python benchmarks/run.py [--quick]`. Prints one line per figure.

- real-time factor of a full 3 v 3 scripted match (one core, with and without a replay;
  also with LEGGED_KERNELS=numpy)
- physics step time (the pymunk space of a match)
- camera: rays per second, compiled scan vs numpy scan vs pymunk segment queries
- tree method: fixed-order build on 1,364 x 10, propagation of 834,768 inputs
- the paper's section 5 sweep (834,768 simulated observations)
- replays: full-match size, open + seek, video export speed
- PettingZoo: parallel steps per second beside mpe2's simple_spread (N=6), if installed
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from league.config import MatchConfig
from league.match import Match


def best_of(fn: Callable[[], object], repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def bench_match(quick: bool, repeat: int) -> None:
    """Best and median of `repeat` runs: this machine's timings vary by tens of percent."""
    half_s = 120.0 if quick else 600.0
    for with_replay in (False, True):
        factors, size = [], 0.0
        for _ in range(repeat):
            with tempfile.TemporaryDirectory() as tmp:
                out = Path(tmp) / "m.replay" if with_replay else None
                result = Match(MatchConfig(seed=0, half_s=half_s)).run(out)
                size = os.path.getsize(out) / 1e6 if out else 0.0
            factors.append(result.realtime_factor)
        label = "with replay" if with_replay else "no replay  "
        extra = f", replay {size:.2f} MB" if with_replay else ""
        print(
            f"match {label}: {result.sim_seconds:.0f} s game; real-time factor best "
            f"{max(factors):.0f}x, median {statistics.median(factors):.0f}x of {repeat}{extra}"
        )


def bench_idle_match(quick: bool, repeat: int) -> None:
    """The same match with idle players: what the simulator costs without player code."""
    half_s = 120.0 if quick else 600.0
    best = max(
        Match(MatchConfig(seed=0, half_s=half_s, home="idle", away="idle"))
        .run(None)
        .realtime_factor
        for _ in range(repeat)
    )
    print(f"match no replay, idle players: real-time factor best {best:.0f}x of {repeat}")


def bench_physics() -> None:
    match = Match(MatchConfig(seed=0, half_s=60.0))
    match.run(None)
    space, dt, n = match.world.space, match.config.dt_s, 20000
    seconds = best_of(lambda: [space.step(dt) for _ in range(n)], 3)
    print(f"physics step: {seconds / n * 1e6:.2f} us per step ({len(space.bodies)} bodies)")
    advance = best_of(lambda: match.world.advance(10), 200)
    print(f"world.advance(10 steps) incl. gait and necks: {advance * 1e6:.1f} us")


def bench_camera() -> None:
    """Rays per second of the compiled scan, the numpy scan and pymunk segment queries."""
    from physics.camera import Camera

    match = Match(MatchConfig(seed=0, half_s=30.0))
    match.run(None)
    c, st = match.config, match.world.state()
    rng = np.random.default_rng(0)
    reps, per_period = 5000, {}
    for kernels in ("numba", "numpy"):
        cam = Camera(c.camera, c.field, c.robot, c.ball, match.camera.team_colours, kernels)
        fan = cam.fan(st.robots, st.necks, st.ball)
        rays = fan.angles.size
        t_scan = best_of(
            lambda cam=cam: [cam.fan(st.robots, st.necks, st.ball) for _ in range(reps)], 3
        )
        t_detect = best_of(
            lambda cam=cam: [cam.detect(st.robots, st.necks, st.ball, rng) for _ in range(reps)],
            3,
        )
        per_period[kernels] = (rays * reps / t_scan, t_detect / reps * 1e6)
    t_pymunk = best_of(lambda: match.camera.occlusion_pymunk(match.world.space, fan), 5)
    (nb_rays, nb_us), (np_rays, np_us) = per_period["numba"], per_period["numpy"]
    print(
        f"camera rays/s ({rays} rays in view of 6 cameras; whole scan incl. culling): compiled"
        f" {nb_rays:,.0f}, numpy {np_rays:,.0f}, pymunk segment queries {rays / t_pymunk:,.0f}"
    )
    print(f"camera detect, all 6 robots, per control period: compiled {nb_us:.1f} us, numpy"
          f" {np_us:.1f} us")  # fmt: skip


def bench_numpy_match(quick: bool) -> None:
    """The same match with LEGGED_KERNELS=numpy (a fresh process: the choice is global)."""
    import subprocess

    half_s = 120.0 if quick else 600.0
    code = (
        "from league.config import MatchConfig; from league.match import Match; "
        f"r = Match(MatchConfig(seed=0, half_s={half_s})).run(None); print(r.realtime_factor)"
    )
    env = {**os.environ, "LEGGED_KERNELS": "numpy"}
    root = Path(__file__).resolve().parents[1]
    done = subprocess.run(
        [sys.executable, "-c", code], env=env, cwd=root, capture_output=True, text=True, check=True
    )
    print(f"match no replay, LEGGED_KERNELS=numpy: real-time factor {float(done.stdout):.0f}x")


def bench_replay(quick: bool) -> None:
    """Full-match replay size, open + seek time, export frames per second."""
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    from replays import read_replay
    from replays.export import export_video

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "m.replay"
        Match(MatchConfig(seed=0, half_s=120.0 if quick else 600.0)).run(path)
        size = os.path.getsize(path) / 1e6
        read_replay(path)  # warm the imports
        opens = []
        for at in (0.0, 333.3, 900.0, 1e9):
            start = time.perf_counter()
            replay = read_replay(path)
            replay.frame(replay.index_at(at))
            opens.append(time.perf_counter() - start)
        start = time.perf_counter()
        n = export_video(replay, Path(tmp) / "m.mp4", 0.0, 20.0, 1.0, 25)
        fps = n / (time.perf_counter() - start)
    worst_ms = max(opens) * 1e3
    print(
        f"replay: {size:.2f} MB for {replay.duration_s:.0f} s; open + seek {worst_ms:.1f} ms worst"
    )
    print(f"replay export: {fps:.0f} video frames/s ({fps / 25:.1f}x real time at 25 fps)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--quick", action="store_true", help="shorter match")
    parser.add_argument("--repeat", type=int, default=3, help="runs per match figure")
    args = parser.parse_args()
    bench_match(args.quick, args.repeat)
    bench_numpy_match(args.quick)
    bench_idle_match(args.quick, args.repeat)
    bench_physics()
    bench_camera()
    bench_replay(args.quick)
    from benchmarks.env_speed import bench_env
    from benchmarks.trees import bench_sweep, bench_trees

    bench_trees()
    bench_sweep()
    bench_env()


if __name__ == "__main__":
    main()
