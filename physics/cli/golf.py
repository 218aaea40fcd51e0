"""``python -m physics golf``: chapter 7's club impact and golf-ball flight."""

from __future__ import annotations

import argparse

from .. import golf
from ..projectile import fly
from .common import (
    BOOK_DT,
    DT_RANGE,
    FINE_DT,
    bounded,
    emit,
    flight_record,
    flight_table,
    how,
    step,
    vector,
)

MAX_CLUB_SPEED = 100.0
"""m/s: twice the fastest long-drive swings (about 150 mph, 67 m/s)."""


def _club(text: str) -> golf.Club:
    try:
        return golf.club(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def add(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Register the ``golf`` subcommand."""
    g = sub.add_parser("golf", help="club impact and golf-ball flight (chapter 7)",
                       description="The chapter 7 club-ball impact and golf-ball flight. Clubs: "
                       + ", ".join(golf.CLUBS) + " (the wedges are not from the book).")
    g.add_argument("--club", type=_club, required=True, metavar="NAME",
                   help="club: " + ", ".join(golf.CLUBS) + " (case-insensitive)")
    g.add_argument("--speed", type=bounded(0.0, False, " m/s", MAX_CLUB_SPEED), required=True,
                   metavar="V", help=f"club-head speed, m/s (at most {MAX_CLUB_SPEED:g})")
    g.add_argument("--wind", type=vector(2), default=(0.0, 0.0), metavar="WX,WY",
                   help="wind over the ground, m/s; +x is a tailwind (default 0,0)")
    g.add_argument("--spin-axis", type=vector(3), default=(0.0, 1.0, 0.0), metavar="RX,RY,RZ",
                   help="the book's spin vector r (default 0,1,0: backspin)")
    g.add_argument("--density", type=bounded(0.0, True, " kg/m^3"), default=1.225,
                   help="air density, kg/m^3 (default 1.225)")
    g.add_argument("--spin-model", choices=golf.SPIN_MODELS, default="book",
                   help="book: omega = (5/7) vcn/R as the book; consistent: times mc/(mc+mb)")
    g.add_argument("--dt", type=step, default=None,
                   help=f"time step, s, in [{DT_RANGE[0]:g}, {DT_RANGE[1]:g}] (default {BOOK_DT}"
                   f" with --book, else {FINE_DT})")
    g.add_argument("--book", action="store_true",
                   help="the original GolfGame loop: stop at the first tick with z <= 0")
    g.add_argument("--json", action="store_true", help="print one JSON object")
    g.set_defaults(run=run, parser=g)


def run(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    launch = golf.impact(args.club, args.speed, spin_model=args.spin_model)
    axis = (args.spin_axis[0], args.spin_axis[1], args.spin_axis[2])
    ball = golf.golf_ball(launch.omega_radps, spin_axis=axis,
                          wind=(args.wind[0], args.wind[1]), density=args.density)
    dt = args.dt if args.dt is not None else (BOOK_DT if args.book else FINE_DT)
    try:
        flight = fly(ball, golf.launch_state(launch), dt, book=args.book)
    except ValueError as exc:
        parser.error(str(exc))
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
        **flight_record(flight),
    }
    if not args.json:
        print(f"golf, {args.club.name} at {args.speed:g} m/s ({args.spin_model} spin): launch")
        widths = ("ball speed (m/s)", "vx0 (m/s)", "vz0 (m/s)", "omega (rad/s)", "spin (rpm)",
                  "launch angle (deg)")
        values = (launch.ball_speed_mps, launch.vx0, launch.vz0, launch.omega_radps,
                  launch.spin_rpm, launch.launch_angle_deg)
        print("  ".join(widths))
        print("  ".join(f"{v:.4f}".rjust(len(h)) for h, v in zip(widths, values, strict=True)))
    emit(args, record, flight_table(flight), f"flight, dt {dt:g} s ({how(args.book)})", parser,
         "--speed")
    return 0
