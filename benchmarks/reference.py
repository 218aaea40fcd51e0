"""The reference loop every benchmark prints beside its figures, so that figures measured on
different machines (or on one machine under different loads) compare.

The loop is pure Python: ``s = 0; for i in range(10_000_000): s += i``, run as a script's
top level runs it (its names are globals, as in ``python -c``; in a function, with local
names, it runs about 3x faster, and would not be the issue's loop). A figure divided by
the loop's time and multiplied by :data:`REFERENCE_S` is the figure "normalized": what it
would be on a machine whose loop takes 0.5 s. The issues' targets are normalized figures.
"""

from __future__ import annotations

import statistics
import time

REFERENCE_S = 0.5
"""The loop's time on the machine the targets are set for, s."""
LOOP_N = 10_000_000
_LOOP = compile(f"s = 0\nfor i in range({LOOP_N}):\n    s += i\n", "<reference loop>", "exec")


def loop_s() -> float:
    """Wall seconds of one run of the reference loop, at a module's top level."""
    names: dict[str, int] = {}
    t0 = time.perf_counter()
    exec(_LOOP, names)
    elapsed = time.perf_counter() - t0
    assert names["s"] == LOOP_N * (LOOP_N - 1) // 2
    return elapsed


class Reference:
    """The loop timed a few times during one benchmark run (the machine's load changes while
    it runs): :meth:`sample` adds a run, :attr:`seconds` is the median of the runs so far."""

    def __init__(self, runs: int = 3) -> None:
        self.runs: list[float] = [loop_s() for _ in range(runs)]

    def sample(self) -> None:
        self.runs.append(loop_s())

    @property
    def seconds(self) -> float:
        return statistics.median(self.runs)

    def normalized(self, value: float) -> float:
        """``value`` (a time) as it would be on the machine whose loop takes REFERENCE_S."""
        return value * REFERENCE_S / self.seconds

    def line(self) -> str:
        runs = ", ".join(f"{r:.3f}" for r in self.runs)
        return (f"reference loop (10 million additions in pure Python): median {self.seconds:.3f}"
                f" s of {len(self.runs)} runs ({runs}); normalized = measured x"
                f" {REFERENCE_S} / {self.seconds:.3f}")
