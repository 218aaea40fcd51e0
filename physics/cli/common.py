"""What every calculator subcommand shares: one-line argument errors, number and vector
options, the table-or-JSON output, and the columns of a flight."""

from __future__ import annotations

import argparse
import json
import math
from collections.abc import Callable
from typing import NoReturn

from ..projectile import Flight

BOOK_DT = 0.07
"""The book's GolfGame tick, s."""
FINE_DT = 0.001
"""Default tick without --book, s."""


class OneLineParser(argparse.ArgumentParser):
    """argparse with one-line errors (no usage dump) and exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return value


def bounded(low: float, inclusive: bool, unit: str) -> Callable[[str], float]:
    def parse(text: str) -> float:
        value = number(text)
        if value < low or (value == low and not inclusive):
            sign = ">=" if inclusive else ">"
            raise argparse.ArgumentTypeError(f"must be {sign} {low:g}{unit}, got {text!r}")
        return value

    return parse


def vector(size: int) -> Callable[[str], tuple[float, ...]]:
    def parse(text: str) -> tuple[float, ...]:
        parts = text.split(",")
        if len(parts) != size:
            raise argparse.ArgumentTypeError(
                f"expected {size} comma-separated numbers, got {text!r}"
            )
        return tuple(number(p.strip()) for p in parts)

    return parse


def emit(args: argparse.Namespace, record: dict[str, object], table: list[tuple[str, str]],
          title: str) -> None:
    if args.json:
        print(json.dumps(record))
        return
    print(title)
    widths = [max(len(h), len(v)) for h, v in table]
    print("  ".join(h.rjust(w) for (h, _), w in zip(table, widths, strict=True)))
    print("  ".join(v.rjust(w) for (_, v), w in zip(table, widths, strict=True)))


def how(book: bool) -> str:
    return ("book loop: landing = first tick with z <= 0, apex = highest sample" if book
            else "landing and apex interpolated")


def flight_table(flight: Flight) -> list[tuple[str, str]]:
    """The table columns every flight prints (units in the headers)."""
    return [
        ("ticks", str(flight.ticks)),
        ("flight time (s)", f"{flight.flight_time_s:.4f}"),
        ("carry (m)", f"{flight.carry_m:.4f}"),
        ("lateral (m)", f"{flight.lateral_m:.4f}"),
        ("apex (m)", f"{flight.apex_m:.4f}"),
        ("landing speed (m/s)", f"{flight.landing_speed_mps:.4f}"),
    ]


def flight_record(flight: Flight) -> dict[str, object]:
    """The JSON keys every flight reports."""
    return {
        "ticks": flight.ticks,
        "flight_time_s": flight.flight_time_s,
        "carry_m": flight.carry_m,
        "lateral_m": flight.lateral_m,
        "apex_m": flight.apex_m,
        "landing_speed_mps": flight.landing_speed_mps,
    }
