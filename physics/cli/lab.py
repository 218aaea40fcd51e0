"""``python -m physics lab NAME``: the book's small programs of chapters 3, 4, 12, 14 and 15:
``gravity`` and ``shuffleboard`` (physics/newton.py), ``beanbag`` (physics/kinematics.py),
``spring`` (physics/spring.py), ``gas-tank`` (physics/heat.py), ``laser`` (physics/laser.py),
``normal``, ``soldiers`` and ``pi`` (physics/montecarlo.py). ``--book`` runs the book's
program exactly; without it each runs its improved model: the shuffleboard's exact stop and
its zone's points, a toss onto a cornhole board, the spring's RK4 with its exact solution
and energy, the wall by finite differences beside the closed forms, a Gaussian beam, the
exact normal, the fixed inverse with a histogram, pi with its standard error. ``gravity``
has no improved mode (its closed form is exact): it needs ``--book``."""

from __future__ import annotations

import argparse
import math

import numpy as np

from .. import heat, kinematics, laser, montecarlo, newton, spring
from ..ode import rk4_step
from .common import bounded, check_finite, emit, number

IMPROVED = ("shuffleboard", "beanbag", "spring", "gas-tank", "laser", "normal", "soldiers", "pi")
"""the programs with an improved mode (gravity's closed form is already exact)"""
OPTIONS = {"gravity": ("planet", "box_speed", "drop_tick"), "shuffleboard": ("mu", "v0"),
           "beanbag": ("vx", "vz"),
           "spring": ("mass", "damping", "k", "x0", "dt", "duration"),
           "gas-tank": ("material", "thickness", "flame_k"),
           "laser": ("radius_cm", "power", "absorption"), "normal": ("x", "p"),
           "soldiers": ("n", "mean", "sd", "seed", "ticks"), "pi": ("n", "seed")}
"""the options each program takes (the rest are refused for it)"""
PROGRAMS = tuple(OPTIONS)
MAX_SAMPLES = 100_000


def add(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Register the ``lab`` subcommand."""
    p = sub.add_parser("lab", help="the book's small programs (chapters 3, 4, 12, 14, 15)",
                       description="Run one of the book's small programs: gravity (GravityGame),"
                       " shuffleboard, beanbag, spring (SpringSimulator and RK4Spring), gas-tank"
                       " (GasTank), laser, normal, soldiers and pi. --book: the original program"
                       " exactly; without it the improved model (gravity has none: its closed"
                       " form is exact).")
    p.add_argument("name", choices=PROGRAMS, metavar="NAME",
                   help=f"one of {', '.join(PROGRAMS)}")
    p.add_argument("--planet", choices=tuple(newton.PLANETS), default=None,
                   help="gravity: earth (9.81), moon (1.624) or jupiter (24.8); default earth")
    p.add_argument("--box-speed", type=number, default=None, metavar="V",
                   help="gravity: the box's speed, px/s (default 25)")
    p.add_argument("--drop-tick", type=int, default=None, metavar="N",
                   help="gravity: Drop pressed after tick N (0 = with Start; default 0)")
    p.add_argument("--mu", type=bounded(0.0, False, "", 10.0), default=None, metavar="M",
                   help="shuffleboard: the friction coefficient (default 0.5)")
    p.add_argument("--v0", type=bounded(0.0, False, " m/s", 100.0), default=None, metavar="V",
                   help="shuffleboard: the disk's speed, m/s (default 4.5)")
    p.add_argument("--vx", type=number, default=None, metavar="V",
                   help="beanbag: the horizontal speed, m/s (default 2.5; improved 6.7, > 0)")
    p.add_argument("--vz", type=number, default=None, metavar="V",
                   help="beanbag: the vertical speed, m/s (default 2.0; improved 6.0)")
    p.add_argument("--mass", type=bounded(0.0, False, " kg", 1e6), default=None, metavar="KG",
                   help="spring: kg (default 1.0)")
    p.add_argument("--damping", type=bounded(0.0, True, " kg/s", 1e6), default=None,
                   metavar="MU", help="spring: kg/s (default 1.5)")
    p.add_argument("--k", type=bounded(0.0, False, " N/m", 1e9), default=None, metavar="K",
                   help="spring: N/m (default 20.0)")
    p.add_argument("--x0", type=number, default=None, metavar="M",
                   help="spring: the start, m, + up, at rest (default -0.2)")
    p.add_argument("--dt", type=bounded(0.0, False, " s", 1.0), default=None, metavar="S",
                   help="spring: the step, s (default 0.1)")
    p.add_argument("--duration", type=bounded(0.0, True, " s", 1e4), default=None,
                   metavar="S", help="spring: steps while t <= S (default 7.0)")
    p.add_argument("--material", choices=tuple(heat.REAL_MATERIALS), default=None,
                   help="gas-tank: aluminum or concrete (default aluminum); improved also"
                   " steel, stainless and copper")
    p.add_argument("--thickness", type=bounded(0.0, False, " m", 10.0), default=None,
                   metavar="M", help="gas-tank: the wall, m (default 0.02)")
    p.add_argument("--flame-k", type=bounded(0.0, False, " K", 5000.0), default=None,
                   metavar="K", help="gas-tank: the flame's temperature, K (default 1000)")
    p.add_argument("--radius-cm", type=bounded(0.0, False, " cm", 1e4), default=None,
                   metavar="R", help="laser: the beam's radius, cm (default 35.0; improved:"
                   " its 1/e^2 radius)")
    p.add_argument("--power", type=bounded(0.0, False, "", 1e15), default=None, metavar="P",
                   help="laser: the beam's power (the book's muddled 'J/cm^2'; default 7.5e6)")
    p.add_argument("--absorption", type=bounded(0.0, False, "", 1.0), default=None,
                   metavar="A", help="laser: the target's absorption coefficient (default"
                   " 0.75)")
    p.add_argument("--x", type=number, default=None, metavar="X",
                   help="normal: the CDF at X")
    p.add_argument("--p", type=bounded(0.0, False, "", 1.0), default=None, metavar="P",
                   help="normal: the inverse at P, in (0, 1)")
    p.add_argument("--n", type=int, default=None, metavar="N",
                   help="soldiers: soldiers (default 30); pi: points (default 10)")
    p.add_argument("--mean", type=number, default=None, metavar="M",
                   help="soldiers: the mean speed, px/s (default 5)")
    p.add_argument("--sd", type=bounded(0.0, True, "", 1e6), default=None, metavar="S",
                   help="soldiers: the speeds' standard deviation (default 1.0)")
    p.add_argument("--seed", type=int, default=None, metavar="K",
                   help="soldiers, pi: the generator's seed (default 0; the book's is the clock)")
    p.add_argument("--ticks", type=int, default=None, metavar="T",
                   help="soldiers: ticks of draws (default 1)")
    p.add_argument("--book", action="store_true", help="the original program, exactly")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=run, parser=p)


def given(args: argparse.Namespace, name: str, default: float) -> float:
    value = getattr(args, name)
    return default if value is None else value


def run(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    for option in sorted({o for opts in OPTIONS.values() for o in opts}):
        if getattr(args, option) is not None and option not in OPTIONS[args.name]:
            parser.error(f"argument --{option.replace('_', '-')}: not an option of"
                         f" {args.name} (it takes"
                         f" {', '.join('--' + o.replace('_', '-') for o in OPTIONS[args.name])})")
    if not args.book and args.name not in IMPROVED:
        parser.error(f"argument --book: {args.name} has no improved mode (its closed form is"
                     " exact); give --book for the book's program")
    record, table = {"gravity": _gravity, "shuffleboard": _shuffleboard,
                     "beanbag": _beanbag, "spring": _spring, "gas-tank": _gas_tank,
                     "laser": _laser, "normal": _normal, "soldiers": _soldiers,
                     "pi": _pi}[args.name](args, parser)
    check_finite(record, parser, "NAME")
    mode = "the book's program" if args.book else "improved"
    emit(args, record, table, f"{args.name} ({mode}):", parser, "NAME")
    return 0


Result = tuple[dict[str, object], list[tuple[str, str]]]


def _gravity(args: argparse.Namespace, parser: argparse.ArgumentParser) -> Result:
    g = newton.PLANETS[args.planet or "earth"]
    drop_tick = 0 if args.drop_tick is None else args.drop_tick
    if not 0 <= drop_tick <= newton.MAX_TICKS:
        parser.error(f"argument --drop-tick: must be in [0, {newton.MAX_TICKS}], got"
                     f" {drop_tick}")
    d = newton.gravity_drop(g, given(args, "box_speed", 25.0), drop_tick)
    record: dict[str, object] = {"ticks": d.ticks, "t_s": d.t, "fall_time_s": d.fall_time,
                                 "altitude_m": d.altitude, "box_m": d.box, "win": d.win}
    return record, [("ticks", str(d.ticks)), ("t (s)", f"{d.t:.2f}"),
                    ("fall (s)", f"{d.fall_time:.2f}"), ("box", f"{d.box:.1f}"),
                    ("verdict", "You Win!" if d.win else "Try again")]


def _shuffleboard(args: argparse.Namespace, parser: argparse.ArgumentParser) -> Result:
    """Improved: the exact stop (or where it leaves the end still moving) and its points."""
    mu, v0 = given(args, "mu", 0.5), given(args, "v0", 4.5)
    s = newton.shuffleboard(mu, v0) if args.book else newton.slide_exact(mu, v0)
    record: dict[str, object] = {"ticks": s.ticks, "t_s": s.t, "x_m": s.x, "v_mps": s.v}
    rows = [("ticks", str(s.ticks)), ("t (s)", f"{s.t:.4f}"), ("x (m)", f"{s.x:.4f}"),
            ("v (m/s)", f"{s.v:.4f}")]
    if not args.book:
        record["points"] = 0 if s.v > 0.0 else newton.points(s.x)
        rows.append(("points", str(record["points"])))
    return record, rows


def _beanbag(args: argparse.Namespace, parser: argparse.ArgumentParser) -> Result:
    """Improved: a toss onto the cornhole board; the stop is where the bag comes to rest,
    falls in the hole or off the back, or lands on the grass."""
    if args.book:
        b = kinematics.toss(given(args, "vx", 2.5), given(args, "vz", 2.0))
        record: dict[str, object] = {"ticks": b.ticks, "t_s": b.t, "x_m": b.x, "z_m": b.z}
        return record, [("ticks", str(b.ticks)), ("t (s)", f"{b.t:.2f}"),
                        ("x (m)", f"{b.x:.4f}"), ("z (m)", f"{b.z:.4f}")]
    vx = given(args, "vx", 6.7)
    if not vx > 0.0:
        parser.error(f"argument --vx: must be > 0 (toward the board), got {vx:g}")
    c = kinematics.cornhole(vx, given(args, "vz", 6.0))
    x, z = c.at(math.inf)  # where it ended: at rest, or at the bottom of the hole
    ticks = max(1, math.ceil(c.t_end / kinematics.DT - 1e-9))
    record = {"ticks": ticks, "t_s": c.t_end, "x_m": x, "z_m": z, "result": c.result,
              "points": c.points, "landed_x_m": c.x_land}
    return record, [("result", c.result), ("points", str(c.points)),
                    ("landed at (m)", f"{c.x_land:.3f}"), ("t (s)", f"{c.t_end:.3f}"),
                    ("x (m)", f"{x:.4f}"), ("z (m)", f"{z:.4f}")]


def _spring(args: argparse.Namespace, parser: argparse.ArgumentParser) -> Result:
    """RK4Spring: a step, then t += dt, a line printed, while t <= duration (so the last line
    is one step past it, t accumulated). Improved: t = i*dt for i = 1 .. duration/dt, and
    beside each RK4 sample the exact x and the energy."""
    model = spring.Spring(given(args, "mass", 1.0), given(args, "damping", 1.5),
                          given(args, "k", 20.0))
    dt, duration = given(args, "dt", 0.1), given(args, "duration", 7.0)
    if duration / dt > MAX_SAMPLES:
        parser.error(f"argument --duration: at most {MAX_SAMPLES} steps (duration/dt), got"
                     f" {duration / dt:.0f}")
    x0 = given(args, "x0", -0.2)
    q = np.array([0.0, x0])
    t = 0.0
    samples: list[dict[str, float]] = []
    if not args.book:
        for i in range(1, max(1, round(duration / dt)) + 1):
            q = rk4_step(model.rhs, t, q, dt)
            t = i * dt
            x, v = float(q[spring.X]), float(q[spring.V])
            samples.append({"t_s": t, "x_m": x, "v_mps": v, "exact_x_m": model.exact(t, x0)[1],
                            "energy_j": model.energy(x, v)})
        last = samples[-1]
        worst = max(abs(s["x_m"] - s["exact_x_m"]) for s in samples)
        return {"samples": samples}, [
            ("steps", str(len(samples))), ("t (s)", f"{last['t_s']:.4f}"),
            ("x (m)", f"{last['x_m']:.7f}"), ("exact x (m)", f"{last['exact_x_m']:.7f}"),
            ("largest error (m)", f"{worst:.2e}"),
            ("energy (J)", f"{model.energy(x0, 0.0):.4f} -> {last['energy_j']:.4f}")]
    while t <= duration:
        q = rk4_step(model.rhs, t, q, dt)
        t += dt
        samples.append({"t_s": t, "x_m": float(q[spring.X]), "v_mps": float(q[spring.V])})
    last = samples[-1]
    return {"samples": samples}, [("steps", str(len(samples))), ("t (s)", f"{last['t_s']:.4f}"),
                                  ("x (m)", f"{last['x_m']:.7f}"),
                                  ("v (m/s)", f"{last['v_mps']:.7f}")]


def _gas_tank(args: argparse.Namespace, parser: argparse.ArgumentParser) -> Result:
    """Improved: the insulated slab by finite differences, with its exact series, and the
    semi-infinite closed form with math.erf and with the book's table, at every tick."""
    material = args.material or "aluminum"
    thickness, flame = given(args, "thickness", 0.02), given(args, "flame_k", 1000.0)
    if args.book and material not in heat.MATERIALS:
        parser.error(f"argument --material: the book's program has"
                     f" {' and '.join(heat.MATERIALS)}, got {material!r}")
    if not args.book:
        c = heat.conduct(material, thickness, flame)
        shown = "-" if c.ignition_t is None else f"{c.ignition_t:.1f}"
        _t, fd, exact, erf, table = c.samples[-1]
        return {"ignition_tick": c.ignition_tick, "ignition_t_s": c.ignition_t,
                "samples": [{"t_s": a, "inner_k": b, "slab_exact_k": e, "erf_k": f,
                             "book_table_k": g} for a, b, e, f, g in c.samples]}, [
            ("ignition tick", str(c.ignition_tick or "-")), ("ignition (s)", shown),
            ("inner wall, finite differences (K)", f"{fd:.2f}"),
            ("inner wall, exact (K)", f"{exact:.2f}"),
            ("semi-infinite, math.erf (K)", f"{erf:.2f}"),
            ("semi-infinite, book's table (K)", f"{table:.2f}")]
    run = heat.gas_tank(material, thickness, flame)
    record: dict[str, object] = {
        "ignition_tick": run.ignition_tick, "ignition_t_s": run.ignition_t,
        "samples": [{"t_s": t, "inner_k": k} for t, k in run.samples]}
    shown = "-" if run.ignition_t is None else f"{run.ignition_t:.1f}"
    return record, [("ignition tick", str(run.ignition_tick or "-")), ("ignition (s)", shown),
                    ("inner wall (K)", f"{run.samples[-1][1]:.1f}")]


def _laser(args: argparse.Namespace, parser: argparse.ArgumentParser) -> Result:
    """Improved: a Gaussian beam centred on the target (the top hat's time beside it)."""
    r, power, a = (given(args, "radius_cm", 35.0), given(args, "power", 7.5e6),
                   given(args, "absorption", 0.75))
    t = laser.kill_time(r, power, a)
    if args.book:
        return {"t_kill_s": t}, [("kill time (s)", f"{t:.3f}")]
    g, peak = laser.gaussian_kill_time(r, power, a), laser.fluence_rate(0.0, r, power)
    return {"t_kill_s": g, "t_kill_top_hat_s": t, "peak_w_cm2": peak}, [
        ("kill time (s)", f"{g:.3f}"), ("top hat's (s)", f"{t:.3f}"),
        ("peak (W/cm^2)", f"{peak:.5g}")]


def _normal(args: argparse.Namespace, parser: argparse.ArgumentParser) -> Result:
    if (args.x is None) == (args.p is None):
        parser.error("argument --x: give --x X (the CDF) or --p P (the inverse), one of them")
    if args.x is not None:
        cdf = montecarlo.book_cdf(args.x) if args.book else montecarlo.exact_cdf(args.x)
        return {"cdf": cdf}, [("cdf", f"{cdf:.7f}")]
    if not args.p < 1.0:
        parser.error(f"argument --p: must be < 1, got {args.p:g}")
    inverse = montecarlo.inverse_normal(args.p) if args.book else \
        montecarlo.exact_inverse(args.p)
    return {"inverse": inverse}, [("inverse", f"{inverse:.7f}")]


def _count(args: argparse.Namespace, name: str, default: int, high: int,
           parser: argparse.ArgumentParser) -> int:
    value = getattr(args, name)
    value = default if value is None else value
    if not 1 <= value <= high:
        parser.error(f"argument --{name}: must be in [1, {high:,}], got {value}")
    return int(value)


def _soldiers(args: argparse.Namespace, parser: argparse.ArgumentParser) -> Result:
    n = _count(args, "n", 30, 100_000, parser)
    ticks = _count(args, "ticks", 1, 100_000, parser)
    if n * ticks > 1_000_000:
        parser.error(f"argument --ticks: at most 1,000,000 draws (n*ticks), got {n * ticks:,}")
    """Improved: the fixed inverse, and the speeds' histogram against the normal's."""
    mean, sd = given(args, "mean", 5.0), given(args, "sd", 1.0)
    s = montecarlo.soldier_speeds(n, mean, sd, args.seed or 0, ticks, fixed=not args.book)
    record: dict[str, object] = {"speeds": {"mean": s.mean, "sd": s.sd, "min": s.low,
                                            "max": s.high}}
    rows = [("draws", str(s.count)), ("mean", f"{s.mean:.4f}"), ("sd", f"{s.sd:.4f}"),
            ("min", f"{s.low:.4f}"), ("max", f"{s.high:.4f}")]
    if not args.book and sd > 0.0:
        bars = montecarlo.histogram(montecarlo.draw_speeds(n, mean, sd, args.seed or 0, ticks,
                                                           fixed=True), mean, sd)
        record["histogram"] = [{"low": b.low, "high": b.high, "count": b.count,
                                "expected": b.expected} for b in bars]
        record["chi_square"] = montecarlo.chi_square(bars)
        rows.append(("chi-square (12 bars)", f"{record['chi_square']:.2f}"))
    return record, rows


def _pi(args: argparse.Namespace, parser: argparse.ArgumentParser) -> Result:
    """Improved: the same estimate, with its standard error and its convergence."""
    n = _count(args, "n", 10, 10_000_000, parser)
    e = montecarlo.estimate_pi(n, args.seed or 0)
    record: dict[str, object] = {"estimate": e.estimate, "inside": e.inside,
                                 "samples": e.samples}
    rows = [("estimate", f"{e.estimate:.6f}"), ("inside", str(e.inside)),
            ("samples", str(e.samples))]
    if not args.book:
        record["standard_error"] = montecarlo.pi_band(n)
        record["convergence"] = [{"samples": m, "estimate": v, "standard_error": b}
                                 for m, v, b in montecarlo.pi_convergence(n, args.seed or 0)]
        rows.append(("standard error", f"{montecarlo.pi_band(n):.6f}"))
    return record, rows
