"""The calculator under hostile input: whatever the options, it prints finite strict JSON
and exits 0, or prints one line on stderr and exits 2, and it does so quickly."""

from __future__ import annotations

import contextlib
import io
import json
import math
import time
import warnings

from hypothesis import given, settings
from hypothesis import strategies as st

from physics.cli import main

NASTY = st.sampled_from([
    "--", "-", "", " ", "nan", "NaN", "inf", "-inf", "1e308", "-1e308", "1e-320", "1e400",
    "0", "-0", "-1", "1e-7", "10", "1000", "3" + "0" * 400, "x" * 10_000, "1,2", "1,2,3",
    "1,2,3,4", "-31,0,35", "0,0,0", "nan,0,0", "1e308,0,1e308", "٣", "0x10", "1_000",
])
NUMBERS = st.one_of(NASTY, st.floats(allow_nan=True, allow_infinity=True).map(repr),
                    st.integers(-10**30, 10**30).map(str))
PROJECTILE = ["--v0", "--pos", "--mass", "--area", "--cd", "--density", "--wind",
              "--spin-axis", "--omega", "--radius", "--dt"]
GOLF = ["--club", "--speed", "--wind", "--spin-axis", "--density", "--dt", "--spin-model"]
ATMOSPHERE = ["--altitude"]


def _run(argv: list[str]) -> tuple[int, str, str, float]:
    out, err = io.StringIO(), io.StringIO()
    start = time.perf_counter()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), \
            warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            status = main(argv)
        except SystemExit as exc:
            status = exc.code if isinstance(exc.code, int) else 2
    for w in caught:  # a warning is more lines on a user's stderr
        err.write(f"warning: {w.message}\n")
    return status, out.getvalue(), err.getvalue(), time.perf_counter() - start


def _check(argv: list[str]) -> None:
    status, out, err, seconds = _run(argv)
    assert seconds < 20.0, f"{argv}: took {seconds:.1f} s"
    if status == 0:
        assert err == ""
        if "--json" in argv:
            record = json.loads(out, parse_constant=lambda c: (_ for _ in ()).throw(
                AssertionError(f"{c} in JSON")))
            assert all(math.isfinite(v) for v in record.values()
                       if isinstance(v, float)), record
    else:
        assert status == 2, f"{argv}: exit {status}"
        lines = err.strip().splitlines()
        assert len(lines) == 1 and len(lines[0]) < 400, f"{argv}: {err[:500]}"
        assert "Traceback" not in err


def _argv(command: str, options: list[str], draw: st.DrawFn) -> list[str]:
    argv = [command]
    if command == "projectile":
        argv += ["--v0", draw(st.one_of(st.just("31,0,35"), NUMBERS))]
    if command == "golf":
        argv += ["--club", draw(st.sampled_from(["driver", "7-iron", "PW", "--"])),
                 "--speed", draw(st.one_of(st.just("40"), NUMBERS))]
    if command == "atmosphere":
        argv += ["--altitude", draw(NUMBERS)]
    for option in draw(st.lists(st.sampled_from(options), max_size=3)):
        glue = draw(st.booleans())
        value = draw(NUMBERS)
        argv += [f"{option}={value}"] if glue else [option, value]
    argv += draw(st.lists(st.sampled_from(["--json", "--book"]), max_size=2, unique=True))
    return argv


@settings(max_examples=120)
@given(st.data())
def test_projectile_options_fuzzed(data: st.DataObject) -> None:
    _check(data.draw(st.composite(lambda draw: _argv("projectile", PROJECTILE, draw))()))


@settings(max_examples=80)
@given(st.data())
def test_golf_options_fuzzed(data: st.DataObject) -> None:
    _check(data.draw(st.composite(lambda draw: _argv("golf", GOLF, draw))()))


@settings(max_examples=60)
@given(st.data())
def test_atmosphere_options_fuzzed(data: st.DataObject) -> None:
    _check(data.draw(st.composite(lambda draw: _argv("atmosphere", ATMOSPHERE, draw))()))


def test_the_classes_the_hardening_issue_found() -> None:
    for argv in (["projectile", "--v0", "31,0,35", "--dt=1e-320"],
                 ["projectile", "--v0", "31,0,35", "--mass=--"],
                 ["projectile", "--v0", "31,0,35", "--omega=1e308", "--json"],
                 ["projectile", "--v0", "31,0,35", "--dt", "10", "--json"],
                 ["golf", "--club", "driver", "--speed=1e308"],
                 ["atmosphere", "--altitude=1e308", "--book", "--json"],
                 ["projectile", "--v0", "1" + "0" * 400 + ",0,1"]):
        status, _, err, _ = _run(argv)
        assert status == 2 and len(err.strip().splitlines()) == 1, (argv, err)
