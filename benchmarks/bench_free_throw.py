"""The free-throw success map (physics/basketball.py): a 100 x 100 grid of regulation shots,
with rim, board and floor contacts, on the batch path.

Prints measured figures; it asserts nothing. Targets: the map of (angle, speed) that score,
and each angle's speed window, for one release height in under 0.5 s (issue 12), normalized
by the reference loop (benchmarks/reference.py; issue 25); and a time linear in the number of
cells beyond 50 x 50 (issue 25): for maps from 25 x 25 to 200 x 200 it prints the time a
cell and the cost of each cell added since the map before (a fixed cost a step of the
batch, then a steady cost a cell: the time grows as a + b*cells, not faster).

    python benchmarks/bench_free_throw.py [--repeats N] [--size N]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from reference import Reference  # benchmarks/reference.py, beside this script

from physics import basketball as b


def map_s(size: int, repeats: int, spin: float = b.BACKSPIN_HZ) -> float:
    """Best wall seconds of a size x size map over ``repeats`` runs."""
    angles, speeds = np.linspace(40.0, 65.0, size), np.linspace(6.5, 9.0, size)
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        b.success_map(angles, speeds, backspin_hz=spin)
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--size", type=int, default=100, help="angles and speeds (default 100)")
    args = parser.parse_args()
    reference = Reference()
    angles, speeds = np.linspace(40.0, 65.0, args.size), np.linspace(6.5, 9.0, args.size)
    for spin in (0.0, b.BACKSPIN_HZ):
        times = []
        for _ in range(args.repeats):
            start = time.perf_counter()
            grid = b.success_map(angles, speeds, backspin_hz=spin)
            times.append(time.perf_counter() - start)
        i = int(np.argmin(np.abs(angles - 52.0)))
        print(f"success map {args.size} x {args.size}, backspin {spin:g} Hz:"
              f" best {min(times):.3f} s ({reference.normalized(min(times)):.3f} s normalized),"
              f" median {sorted(times)[len(times) // 2]:.3f} s"
              f" (target < 0.5 s normalized); {int(grid.made.sum())} of {grid.made.size} score;"
              f" at {angles[i]:.2f} deg the window is {grid.low_mps[i]:.3f}-"
              f"{grid.high_mps[i]:.3f} m/s around {grid.centre_mps[i]:.3f} m/s")
    print("scaling (3 Hz backspin, best of the repeats): the time of each map, its time a"
          " cell, and the cost of each cell added since the map before it")
    last: tuple[int, float] | None = None
    for size in (25, 50, 71, 100, 141, 200):
        t = map_s(size, max(2, args.repeats // (1 + size // 100)))
        added = "" if last is None else (f"; {(t - last[1]) / (size**2 - last[0]) * 1e6:5.1f} us"
                                         " an added cell")
        print(f"  {size:>3} x {size:<3} {t:7.3f} s, {t / size**2 * 1e6:6.1f} us a cell{added}")
        last = (size**2, t)
    reference.sample()
    start = time.perf_counter()
    n = 50
    for k in range(n):
        b.shoot(7.3 + 0.01 * k, 52.0, backspin_hz=3.0)
    print(f"one shot on the single path: {(time.perf_counter() - start) / n * 1000:.2f} ms")
    print(reference.line())


if __name__ == "__main__":
    main()
