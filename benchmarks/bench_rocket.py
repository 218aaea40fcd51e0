"""The book's rocket (physics/rocket.py's book_flight) per RK4 step, beside the same flight in Java.

The Java is benchmarks/java/BookRocket.java: our own program in the shape of the book's
(an RK4 that allocates its stage arrays, an atmosphere object updated for every stage),
compiled and run here when a JDK is on the machine, timed after its JIT has warmed up.
Both fly scenario R1 (one F1, 151 steps) and print its final altitude, which must agree.
The target (issue 25): Python within 15x of Java per step. Figures are the best of several
runs (other load only ever slows a run), with the reference loop (benchmarks/reference.py)
beside them. It asserts nothing: the figures are the result.

    python benchmarks/bench_rocket.py
"""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
import timeit
from pathlib import Path

from reference import Reference  # benchmarks/reference.py, beside this script

from physics.rocket import book_flight

JAVA = Path(__file__).resolve().parent / "java" / "BookRocket.java"
TARGET_X = 15.0


def python_step_s(repeats: int = 7, flights: int = 100) -> tuple[float, float]:
    """Seconds of one step of book_flight("F1"), best of ``repeats``; and its last altitude."""
    steps = len(book_flight("F1").samples)
    best = min(timeit.repeat(lambda: book_flight("F1"), number=flights, repeat=repeats))
    return best / (flights * steps), book_flight("F1").samples[-1].altitude_m


def java_step_s() -> tuple[float, float] | str:
    """(seconds of one step, last altitude) of the Java program; or why it was not run."""
    javac, java = shutil.which("javac"), shutil.which("java")
    if javac is None or java is None:
        return "no JDK on this machine (javac and java): the Java reference is not run"
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([javac, "-d", out, str(JAVA)], check=True, timeout=300)
        best: tuple[float, float] | None = None
        for _ in range(3):
            text = subprocess.run([java, "-cp", out, "BookRocket"], check=True, timeout=300,
                                  capture_output=True, text=True).stdout
            found = re.search(r"altitude ([\d.]+) m, ([\d.]+) ns a step", text)
            assert found, text
            run = (float(found[2]) * 1e-9, float(found[1]))
            best = run if best is None or run[0] < best[0] else best
        assert best is not None
        return best


def main() -> None:
    reference = Reference()
    py_s, py_alt = python_step_s()
    java = java_step_s()
    reference.sample()
    print("book rocket, scenario R1 (one F1, RK4 steps of 1 s, 151 steps to t = 151 s)")
    print(f"  Python book_flight: {py_s * 1e6:6.2f} us a step"
          f" ({reference.normalized(py_s) * 1e6:.2f} us normalized); final altitude"
          f" {py_alt:.3f} m")
    if isinstance(java, str):
        print(f"  Java: {java}")
    else:
        java_s, java_alt = java
        print(f"  Java BookRocket:    {java_s * 1e6:6.2f} us a step; final altitude"
              f" {java_alt:.3f} m ({'the same' if abs(java_alt - py_alt) < 1e-3 else 'DIFFERENT'})")
        ratio = py_s / java_s
        print(f"  Python / Java: {ratio:.1f}x (target <= {TARGET_X:g}x:"
              f" {'met' if ratio <= TARGET_X else 'NOT met'})")
    print(reference.line())


if __name__ == "__main__":
    main()
