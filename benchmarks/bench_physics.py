"""Projectile RK4 throughput and single-flight latency (physics/projectile.py).

Prints measured figures; it asserts nothing. Targets (issue 2): a batch of
states at >= 5 million projectile-steps per second on one core, and one
complete flight at dt = 0.01 s in <= 5 ms.

    python benchmarks/bench_physics.py [--seconds S]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from physics.projectile import Drag, Projectile, Spin, fly, state

MODEL = Projectile(drag=Drag(), wind=(10.0, 0.0), spin=Spin())  # drag + wind + spin
V0 = (31.0, 0.0, 35.0)


def steps_per_second(n: int, budget: float, repeats: int = 3) -> float:
    """Best of ``repeats`` runs: projectile-steps per second for n states (n = 1: float path).

    The best run, not the mean: on a shared machine the other load only ever slows a run.
    """
    return max(_steps_per_second(n, budget / repeats) for _ in range(repeats))


def _steps_per_second(n: int, budget: float) -> float:
    rng = np.random.default_rng(1)
    q = np.zeros((n, 6)) if n > 1 else np.zeros(6)
    vel = rng.uniform(10.0, 60.0, size=(n, 3))
    if n > 1:
        q[:, [0, 2, 4]] = vel
    else:
        q[[0, 2, 4]] = vel[0]
    steps = 0
    start = time.perf_counter()
    while True:
        for _ in range(10):
            q = MODEL.step(0.0, q, 0.001)
        steps += 10
        elapsed = time.perf_counter() - start
        if elapsed >= budget:
            return steps * n / elapsed


def flight_ms(dt: float, budget: float) -> tuple[float, int]:
    """Best wall time (ms) of one complete flight from launch to the interpolated landing."""
    best = float("inf")
    ticks = 0
    start = time.perf_counter()
    while time.perf_counter() - start < budget:
        t0 = time.perf_counter()
        ticks = fly(MODEL, state((0, 0, 0), V0), dt).ticks
        best = min(best, time.perf_counter() - t0)
    return best * 1e3, ticks


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=1.0, help="time budget per figure")
    args = parser.parse_args()
    print("projectile RK4, drag + wind + spin (GolfGame 4 defaults), one core")
    for n in (1, 1_000, 10_000, 100_000):
        rate = steps_per_second(n, args.seconds)
        label = "one state" if n == 1 else f"batch of {n:>7,}"
        print(f"  {label:>18}: {rate / 1e6:8.3f} million projectile-steps/s")
    for dt in (0.001, 0.01):
        ms, ticks = flight_ms(dt, args.seconds)
        print(f"  one complete flight at dt = {dt:<5} s: {ms:8.3f} ms ({ticks} steps)")


if __name__ == "__main__":
    main()
