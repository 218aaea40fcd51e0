"""The improved car (physics/car.py): one RealCar step, and the quarter-mile batch's set-up.

Prints measured figures beside the reference loop (benchmarks/reference.py); it asserts
nothing. Targets (issue 25): a step of the improved car (its force law, RK4 and the event
search of a tick of 0.01 s, at full throttle through the gears) under 10 us normalized; the
batch computing shift points once per distinct car, not once per row.

    python benchmarks/bench_car.py
"""

from __future__ import annotations

import time
import timeit

from reference import Reference  # benchmarks/reference.py, beside this script

from physics import car as pc

STEPS = 2000
TARGET_US = 10.0


def step_s() -> float:
    """Best seconds of one step over a 20 s full-throttle run (launch, five shifts)."""
    points = pc.BOXSTER_S.optimal_shifts()

    def run() -> None:
        state = pc.RealCar(shift_points=points)
        for _ in range(STEPS):
            state.step(pc.DT)
    return min(timeit.repeat(run, number=1, repeat=7)) / STEPS


def batch_setup_s(cars: list[pc.Car]) -> float:
    t0 = time.perf_counter()
    pc.QuarterMileBatch(cars)
    return time.perf_counter() - t0


def main() -> None:
    reference = Reference()
    s = step_s()
    norm = reference.normalized(s)
    verdict = "met" if norm * 1e6 < TARGET_US else "NOT met"
    print(f"RealCar.step at dt {pc.DT} s: {s * 1e6:.2f} us a step, {norm * 1e6:.2f} us"
          f" normalized (target < {TARGET_US:g} us: {verdict})")
    one = pc.BOXSTER_S
    t0 = time.perf_counter()
    one.optimal_shifts()
    search = time.perf_counter() - t0
    same = batch_setup_s([one] * 8)
    distinct = batch_setup_s([pc.with_gears(one, final_drive=3.0 + 0.1 * i) for i in range(8)])
    print(f"QuarterMileBatch set-up, 8 rows: one car {same * 1e3:.1f} ms, 8 distinct cars"
          f" {distinct * 1e3:.1f} ms (one shift-point search: {search * 1e3:.1f} ms)")
    reference.sample()
    print(reference.line())


if __name__ == "__main__":
    main()
