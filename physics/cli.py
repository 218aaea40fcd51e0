"""``python -m physics``: a command-line calculator over the models.

Subcommands (a public interface: option names and JSON keys stay stable):

* ``projectile``: a chapter 5 ball flight (gravity, drag, wind, spin).
* ``atmosphere``: the U.S. Standard Atmosphere 1976 (or the book's variant).

Bad input prints one line on stderr that names the option, and exits with
status 2.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable, Sequence
from typing import NoReturn

from . import atmosphere as atm
from . import golf
from .projectile import Drag, Flight, Projectile, Spin, fly, state

BOOK_DT = 0.07
"""The book's GolfGame tick, s."""
FINE_DT = 0.001
"""Default tick without --book, s."""


class OneLineParser(argparse.ArgumentParser):
    """argparse with one-line errors (no usage dump) and exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def _number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return value


def _bounded(low: float, inclusive: bool, unit: str) -> Callable[[str], float]:
    def parse(text: str) -> float:
        value = _number(text)
        if value < low or (value == low and not inclusive):
            sign = ">=" if inclusive else ">"
            raise argparse.ArgumentTypeError(f"must be {sign} {low:g}{unit}, got {text!r}")
        return value

    return parse


def _vector(size: int) -> Callable[[str], tuple[float, ...]]:
    def parse(text: str) -> tuple[float, ...]:
        parts = text.split(",")
        if len(parts) != size:
            raise argparse.ArgumentTypeError(
                f"expected {size} comma-separated numbers, got {text!r}"
            )
        return tuple(_number(p.strip()) for p in parts)

    return parse


def _emit(args: argparse.Namespace, record: dict[str, object], table: list[tuple[str, str]],
          title: str) -> None:
    if args.json:
        print(json.dumps(record))
        return
    print(title)
    widths = [max(len(h), len(v)) for h, v in table]
    print("  ".join(h.rjust(w) for (h, _), w in zip(table, widths, strict=True)))
    print("  ".join(v.rjust(w) for (_, v), w in zip(table, widths, strict=True)))


MODELS = ("gravity", "drag", "wind", "spin")


def _how(book: bool) -> str:
    return ("book loop: landing = first tick with z <= 0, apex = highest sample" if book
            else "landing and apex interpolated")


def _flight_table(flight: Flight) -> list[tuple[str, str]]:
    """The table columns every flight prints (units in the headers)."""
    return [
        ("ticks", str(flight.ticks)),
        ("flight time (s)", f"{flight.flight_time_s:.4f}"),
        ("carry (m)", f"{flight.carry_m:.4f}"),
        ("lateral (m)", f"{flight.lateral_m:.4f}"),
        ("apex (m)", f"{flight.apex_m:.4f}"),
        ("landing speed (m/s)", f"{flight.landing_speed_mps:.4f}"),
    ]


def _flight_record(flight: Flight) -> dict[str, object]:
    """The JSON keys every flight reports."""
    return {
        "ticks": flight.ticks,
        "flight_time_s": flight.flight_time_s,
        "carry_m": flight.carry_m,
        "lateral_m": flight.lateral_m,
        "apex_m": flight.apex_m,
        "landing_speed_mps": flight.landing_speed_mps,
    }


def _projectile(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    if args.pos[2] < 0.0:
        parser.error(f"argument --pos: z must be >= 0 m (the ground is z = 0), got {args.pos[2]:g}")
    level = MODELS.index(args.model)
    drag = Drag(args.mass, args.area, args.cd, args.density) if level >= 1 else None
    wind = (args.wind[0], args.wind[1]) if level >= 2 else (0.0, 0.0)
    spin = None
    if level >= 3:
        axis = (args.spin_axis[0], args.spin_axis[1], args.spin_axis[2])
        spin = Spin(axis=axis, omega=args.omega, radius=args.radius)
    model = Projectile(drag=drag, wind=wind, spin=spin)
    dt = args.dt if args.dt is not None else (BOOK_DT if args.book else FINE_DT)
    try:
        flight = fly(model, state(args.pos, args.v0), dt, book=args.book)
    except ValueError as exc:
        parser.error(f"argument --v0: {exc}")
    record: dict[str, object] = {
        "model": args.model,
        "book": args.book,
        "dt_s": dt,
        **_flight_record(flight),
    }
    title = f"projectile, {args.model} model, dt {dt:g} s ({_how(args.book)})"
    _emit(args, record, _flight_table(flight), title)
    return 0


def _club(text: str) -> golf.Club:
    try:
        return golf.club(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _golf(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    launch = golf.impact(args.club, args.speed, spin_model=args.spin_model)
    axis = (args.spin_axis[0], args.spin_axis[1], args.spin_axis[2])
    ball = golf.golf_ball(launch.omega_radps, spin_axis=axis,
                          wind=(args.wind[0], args.wind[1]), density=args.density)
    dt = args.dt if args.dt is not None else (BOOK_DT if args.book else FINE_DT)
    try:
        flight = fly(ball, golf.launch_state(launch), dt, book=args.book)
    except ValueError as exc:
        parser.error(f"argument --speed: {exc}")
    record: dict[str, object] = {
        "club": args.club.name,
        "club_speed_mps": args.speed,
        "spin_model": args.spin_model,
        "book": args.book,
        "dt_s": dt,
        "vbp_mps": launch.vbp,
        "vbn_mps": launch.vbn,
        "vx0_mps": launch.vx0,
        "vz0_mps": launch.vz0,
        "omega_radps": launch.omega_radps,
        "spin_rpm": launch.spin_rpm,
        "launch_angle_deg": launch.launch_angle_deg,
        "ball_speed_mps": launch.ball_speed_mps,
        **_flight_record(flight),
    }
    if not args.json:
        print(f"golf, {args.club.name} at {args.speed:g} m/s ({args.spin_model} spin): launch")
        widths = ("ball speed (m/s)", "vx0 (m/s)", "vz0 (m/s)", "omega (rad/s)", "spin (rpm)",
                  "launch angle (deg)")
        values = (launch.ball_speed_mps, launch.vx0, launch.vz0, launch.omega_radps,
                  launch.spin_rpm, launch.launch_angle_deg)
        print("  ".join(widths))
        print("  ".join(f"{v:.4f}".rjust(len(h)) for h, v in zip(widths, values, strict=True)))
    _emit(args, record, _flight_table(flight), f"flight, dt {dt:g} s ({_how(args.book)})")
    return 0


def _atmosphere(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    try:
        air = atm.atmosphere(args.altitude, book=args.book)
    except ValueError as exc:
        parser.error(f"argument --altitude: {exc}")
    record: dict[str, object] = {
        "model": "book" if args.book else "USSA76",
        "altitude_m": air.geometric_altitude_m,
        "geopotential_altitude_m": air.geopotential_altitude_m,
        "temperature_K": air.temperature_K,
        "pressure_Pa": air.pressure_Pa,
        "density_kgpm3": air.density_kgpm3,
        "speed_of_sound_mps": air.speed_of_sound_mps,
        "viscosity_Pas": air.viscosity_Pas,
    }
    title = f"atmosphere ({record['model']}) at z = {args.altitude:g} m geometric"
    _emit(args, record, [
        ("h (m')", f"{air.geopotential_altitude_m:.2f}"),
        ("T (K)", f"{air.temperature_K:.3f}"),
        ("p (Pa)", f"{air.pressure_Pa:.6g}"),
        ("rho (kg/m^3)", f"{air.density_kgpm3:.6g}"),
        ("a (m/s)", f"{air.speed_of_sound_mps:.3f}"),
        ("mu (Pa s)", f"{air.viscosity_Pas:.5g}"),
    ], title)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(prog="python -m physics",
                     description="Calculator over the models of Physics for Game Programmers.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    p = sub.add_parser("projectile", help="fly a ball (chapter 5: gravity, drag, wind, spin)",
                       description="Fly a ball with the chapter 5 models. Defaults are the"
                       " book's GolfGame 1-4 (a golf ball, 10 m/s tailwind, 300 rad/s backspin).")
    p.add_argument("--v0", type=_vector(3), required=True, metavar="VX,VY,VZ",
                   help="launch velocity, m/s (required)")
    p.add_argument("--pos", type=_vector(3), default=(0.0, 0.0, 0.0), metavar="X,Y,Z",
                   help="launch position, m (default 0,0,0; z >= 0)")
    p.add_argument("--model", choices=MODELS, default="spin",
                   help="forces: gravity only, + drag, + wind, + spin (default spin)")
    p.add_argument("--mass", type=_bounded(0.0, False, " kg"), default=0.0459,
                   help="kg (default 0.0459)")
    p.add_argument("--area", type=_bounded(0.0, True, " m^2"), default=0.001432,
                   help="frontal area, m^2 (default 0.001432)")
    p.add_argument("--cd", type=_bounded(0.0, True, ""), default=0.25,
                   help="drag coefficient (default 0.25)")
    p.add_argument("--density", type=_bounded(0.0, True, " kg/m^3"), default=1.225,
                   help="air density, kg/m^3 (default 1.225)")
    p.add_argument("--wind", type=_vector(2), default=(10.0, 0.0), metavar="WX,WY",
                   help="wind over the ground, m/s; +x is a tailwind (default 10,0)")
    p.add_argument("--spin-axis", type=_vector(3), default=(0.0, 1.0, 0.0), metavar="RX,RY,RZ",
                   help="the book's spin vector r, Magnus force along v x r; 0,1,0 is backspin"
                   " (default 0,1,0)")
    p.add_argument("--omega", type=_number, default=300.0, help="spin rate, rad/s (default 300)")
    p.add_argument("--radius", type=_bounded(0.0, False, " m"), default=0.02135,
                   help="ball radius for the spin ratio, m (default 0.02135)")
    p.add_argument("--dt", type=_bounded(0.0, False, " s"), default=None,
                   help=f"time step, s (default {BOOK_DT} with --book, else {FINE_DT})")
    p.add_argument("--book", action="store_true",
                   help="the original program's loop: stop at the first tick with z <= 0,"
                   " no interpolation")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_projectile, parser=p)

    g = sub.add_parser("golf", help="club impact and golf-ball flight (chapter 7)",
                       description="The chapter 7 club-ball impact and golf-ball flight. Clubs: "
                       + ", ".join(golf.CLUBS) + " (the wedges are not from the book).")
    g.add_argument("--club", type=_club, required=True, metavar="NAME",
                   help="club: " + ", ".join(golf.CLUBS) + " (case-insensitive)")
    g.add_argument("--speed", type=_bounded(0.0, False, " m/s"), required=True, metavar="V",
                   help="club-head speed, m/s")
    g.add_argument("--wind", type=_vector(2), default=(0.0, 0.0), metavar="WX,WY",
                   help="wind over the ground, m/s; +x is a tailwind (default 0,0)")
    g.add_argument("--spin-axis", type=_vector(3), default=(0.0, 1.0, 0.0), metavar="RX,RY,RZ",
                   help="the book's spin vector r (default 0,1,0: backspin)")
    g.add_argument("--density", type=_bounded(0.0, True, " kg/m^3"), default=1.225,
                   help="air density, kg/m^3 (default 1.225)")
    g.add_argument("--spin-model", choices=golf.SPIN_MODELS, default="book",
                   help="book: omega = (5/7) vcn/R as the book; consistent: times mc/(mc+mb)")
    g.add_argument("--dt", type=_bounded(0.0, False, " s"), default=None,
                   help=f"time step, s (default {BOOK_DT} with --book, else {FINE_DT})")
    g.add_argument("--book", action="store_true",
                   help="the original GolfGame loop: stop at the first tick with z <= 0")
    g.add_argument("--json", action="store_true", help="print one JSON object")
    g.set_defaults(run=_golf, parser=g)

    a = sub.add_parser("atmosphere", help="air at an altitude (U.S. Standard Atmosphere 1976)",
                       description="Temperature, pressure, density, speed of sound and viscosity"
                       " of the U.S. Standard Atmosphere 1976 (to 86 km), or of the book's"
                       " variant.")
    a.add_argument("--altitude", type=_number, required=True, metavar="Z",
                   help="geometric altitude, m")
    a.add_argument("--book", action="store_true",
                   help="the book's USatm76 (R = 287.1, rounded base pressures,"
                   " top layer at 84 km')")
    a.add_argument("--json", action="store_true", help="print one JSON object")
    a.set_defaults(run=_atmosphere, parser=a)
    return parser


VECTOR_OPTIONS = ("--v0", "--pos", "--wind", "--spin-axis")


def _join_negative_vectors(argv: Sequence[str]) -> list[str]:
    """Let ``--v0 -31,0,35`` through: argparse would take ``-31,0,35`` for an option."""
    out: list[str] = []
    i = 0
    while i < len(argv):
        word = argv[i]
        nxt = argv[i + 1] if i + 1 < len(argv) else ""
        if word in VECTOR_OPTIONS and nxt[:1] == "-" and (nxt[1:2].isdigit() or nxt[1:2] == "."):
            out.append(f"{word}={nxt}")
            i += 2
        else:
            out.append(word)
            i += 1
    return out


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(_join_negative_vectors(sys.argv[1:] if argv is None else argv))
    if args.command is None:
        parser.print_help(sys.stderr)
        return 2
    result: int = args.run(args, args.parser)
    return result
