"""Cars: chapter 8's Porsche Boxster S, its engine, gears, drag, rolling friction and brakes.

Book: *Physics for Game Programmers*, chapter 8 ("Cars and Motorcycles"): Car, BoxsterS and
the CarSimulator. Straight-line motion along x; SI units, engine speed in rpm.

**The book's car** (:class:`BookCar`, exactly the original). The torque curve is three
lines, ``Te = b*rpm + d`` (N*m): b = 0, d = 220 up to 1000 rpm; b = 0.025, d = 195 below
4600; b = -0.032, d = 457.2 above (eqs. 8.17a-c). With ``k = g_gear*G_final/r_wheel`` and
``v`` the speed plus 1e-8 m/s::

    accelerating:  dv/dt = -0.5*rho*A*Cd*v^2/m + 60*k^2*b*v/(2*pi*m) + (k*d + mu_r*m*G)/m
    braking:       dv/dt = -5 m/s^2 while the stage speed is above 0.1 m/s, else 0
    cruising:      dv/dt = 0
    dx/dt = v

with ``G = -9.81`` (so the rolling term is negative). The segment (b, d) is chosen from the
rpm stored at the start of the step and kept for all four RK4 stages (dt 0.06 s); after
the step the rpm is recomputed from the speed, ``rpm = v*60*k/(2*pi)`` (eq. 8.13), so it
reads 150 rpm after the first tick: there is no clutch and no idle. A shift scales the rpm
by the ratio of the gears (eq. 8.14) and keeps the speed. Above the 7200 rpm redline only
a warning shows; above 8000 rpm the engine is blown and the run stops. Kept as the book has
them, though dubious: cruise holds any speed for nothing, braking ignores drag and rolling
and leaves a creep of 0.028 m/s (it stops braking at 0.1 m/s), the torque reaches the
wheels undiminished and without a traction limit, shifts take no time.

**The improved car** (:class:`RealCar`, not in the book's code; each change from the book,
and the parameters chosen for the Boxster S, is listed in :class:`Car`):

* traction: the rear (driven) axle carries ``w_r*m*g + (F - D - R)*h/L`` (the static share
  plus the load the acceleration transfers back), so the most the tyres take is
  ``F_max = mu*(w_r*m*g - (D + R)*h/L)/(1 - mu*h/L)``; after the launch the throttle is
  trimmed to it, as a driver or traction control does;
* the clutch and the launch: the engine is held at a launch rpm and the clutch slips, passing
  the torque of that rpm, until the wheels' rpm in first gear reaches it; if that torque is
  more than the tyres take, they spin, and spinning tyres give only ``mu_k`` of the load;
* a drivetrain efficiency; a shift time during which no torque reaches the wheels;
* a rev limiter (no torque at or above the redline) instead of a blown engine;
* braking at the tyres' friction, with drag and rolling resistance acting, stopped exactly at
  v = 0 (no creep); engine braking ``Teb = mu_eb*rpm/60`` (eq. 8.30) through the gears when
  the throttle is closed; drag and rolling resistance while cruising (``cruise``: the engine
  makes up for them, as far as it can).

Example, the book's scenario C2 (full throttle, a shift right after each tick at or above
7200 rpm)::

    >>> run = book_run(BOXSTER_S, shift_rpm=7200.0, duration=300.0)
    >>> run.t_0_100kmh_s, round(run.samples[-1].speed_mps * 3.6, 2)
    (4.56, 271.21)

Copy: this file with ode.py, roots.py and units.py (numpy is its only other need).
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from .ode import FloatArray, crossing_fraction
from .roots import sign_change
from .units import FOOT, KMH, MPH

G = -9.81
"""m/s^2, signed: the book's value"""
SPEED_EPS = 1e-8
BOOK_DT = 0.06
"""s, the CarSimulator's tick"""
DT = 0.01
"""s, the improved car's tick"""
BLOWN_RPM = 8000.0
BOOK_BRAKE = -5.0
"""m/s^2, the book's constant braking"""
MILESTONE_SPEEDS = {"t_0_60mph_s": 60 * MPH, "t_0_100kmh_s": 100 * KMH,
                    "t_0_200kmh_s": 200 * KMH}
"""m/s"""
MILESTONE_DISTANCES = {"t_60ft_s": 60 * FOOT, "t_330ft_s": 330 * FOOT,
                       "t_eighth_mile_s": 660 * FOOT, "t_1000ft_s": 1000 * FOOT,
                       "quarter_mile_s": 1320 * FOOT}
"""m: the timing lights of a drag strip"""
TRAP_M = 66 * FOOT
"""m: a trap speed is the mean speed over the last 66 ft before its line (NHRA timing)"""
QUARTER_MILE_M = 1320 * FOOT


@dataclass(frozen=True)
class Car:
    """A car's parameters: the book's, then those only the improved model uses.

    The defaults are the book's Boxster S (BoxsterS.java, Car.java, chapter 8's text). The
    improved model's, chosen for the 986 Boxster S and not from the book's code: the rear
    axle's static share 0.54 (its 46/54 weight split), the centre of gravity 0.48 m up
    (chosen), the wheelbase 2.415 m (the text's 2.41), the tyres' friction 1.0 (chosen: a
    street tyre on a dry, prepared strip; the text's "maximum tire acceleration of 0.91g" is
    its cornering figure, and with it the quarter mile takes 14.3 s) and 0.75 when spinning
    (chosen: rubber slides at about 80 % of its grip), the drivetrain's efficiency 0.88
    (chosen: a manual gearbox and final drive lose 10-15 %), a shift of 0.35 s (chosen: a
    quick manual shift), the rev limiter 100 rpm over the redline (so a shift at the redline
    is always reached), the book's engine-braking coefficient 0.74 (eq. 8.30, an F1 value it
    quotes), braking at the tyres' friction. With them, at full throttle, the best launch
    (:meth:`best_launch_rpm`) and a shift at the redline, 0-100 km/h takes 5.6 s (the book's
    table: 5.5 s; Porsche: 5.7 s) and the quarter mile 14.0 s (measured for a 265 hp
    Boxster: 14.0 s); tests/physics/test_car.py holds them to 5.2-5.9 s and 13.3-14.3 s.
    """

    name: str = "Porsche Boxster S"
    mass: float = 1393.0
    """kg, with a 70 kg driver"""
    area: float = 1.94
    """m^2 (0.85 * 1.78 m * 1.28 m)"""
    cd: float = 0.31
    density: float = 1.2
    """kg/m^3"""
    mu_r: float = 0.015
    redline: float = 7200.0
    """rpm"""
    final_drive: float = 3.44
    wheel_radius: float = 0.3186
    """m (225/40ZR-18)"""
    gears: tuple[float, ...] = (3.82, 2.20, 1.52, 1.22, 1.02, 0.84)
    torque_curve: tuple[tuple[float, float, float], ...] = (
        (1000.0, 0.0, 220.0), (4600.0, 0.025, 195.0), (math.inf, -0.032, 457.2))
    """(up to rpm, b, d) segments of Te = b*rpm + d, N*m: the book's eqs. 8.17a-c"""
    rear_weight: float = 0.54
    cg_height: float = 0.48
    """m"""
    wheelbase: float = 2.415
    """m"""
    mu_tyre: float = 1.0
    mu_spin: float = 0.75
    efficiency: float = 0.88
    shift_time: float = 0.35
    """s"""
    engine_braking: float = 0.74
    """mu_eb of eq. 8.30, N*m per rpm/60"""
    idle_rpm: float = 1000.0
    limiter_margin: float = 100.0
    """rpm over the redline where the rev limiter cuts the fuel"""

    def __post_init__(self) -> None:
        for name in ("mass", "area", "cd", "density", "redline", "final_drive", "wheel_radius",
                     "wheelbase", "mu_tyre", "efficiency"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
        for name in ("mu_r", "cg_height", "mu_spin", "shift_time", "engine_braking"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f"{name} must be a finite number >= 0, got {value!r}")
        if not 0.0 < self.rear_weight <= 1.0:
            raise ValueError(f"rear_weight must be in (0, 1], got {self.rear_weight!r}")
        if not self.gears or any(not (math.isfinite(g) and g > 0.0) for g in self.gears):
            raise ValueError(f"gears must be finite ratios > 0, got {self.gears!r}")
        if self.mu_tyre * self.cg_height >= self.wheelbase:
            raise ValueError("mu_tyre * cg_height must be less than the wheelbase (the car"
                             " would flip over backwards)")

    @property
    def top_gear(self) -> int:
        return len(self.gears)

    @property
    def limiter(self) -> float:
        """rpm at which the rev limiter cuts the torque"""
        return self.redline + self.limiter_margin

    def best_launch_rpm(self) -> float:
        """The highest launch rpm (in steps of 10 from idle) whose torque through first gear
        the tyres take without spinning all through the clutch's slip: up to the speed where
        first gear turns the engine at that rpm (the grip falls as the drag grows)."""
        rpm = self.idle_rpm
        while rpm + 10.0 <= self.redline and (
                self.efficiency * self.torque(rpm + 10.0) * self.k(1)
                <= self.traction(self.speed_at(rpm + 10.0, 1))):
            rpm += 10.0
        return rpm

    def k(self, gear: int) -> float:
        """Wheel force per engine torque in ``gear`` (1-based), 1/m: g*G/r_w."""
        return self.gears[gear - 1] * self.final_drive / self.wheel_radius

    def rpm_at(self, speed: float, gear: int) -> float:
        """Engine rpm at road ``speed`` (m/s) in ``gear``: v*60*k/(2*pi) (eq. 8.13)."""
        return speed * 60.0 * self.gears[gear - 1] * self.final_drive / (
            2.0 * math.pi * self.wheel_radius)

    def speed_at(self, rpm: float, gear: int) -> float:
        """Road speed (m/s) at engine ``rpm`` in ``gear`` (eq. 8.23)."""
        return 2.0 * math.pi * self.wheel_radius * rpm / (
            60.0 * self.gears[gear - 1] * self.final_drive)

    def segment(self, rpm: float) -> tuple[float, float]:
        """(b, d) of the torque curve's line at ``rpm`` (the book's tests: <= the first end,
        < the next)."""
        first = self.torque_curve[0]
        if rpm <= first[0]:
            return first[1], first[2]
        for end, b, d in self.torque_curve[1:]:
            if rpm < end:
                return b, d
        return self.torque_curve[-1][1], self.torque_curve[-1][2]

    def torque(self, rpm: float) -> float:
        """Engine torque (N*m) at ``rpm``."""
        b, d = self.segment(rpm)
        return b * rpm + d

    def power(self, rpm: float) -> float:
        """Engine power (W) at ``rpm``: Te*omega (eqs. 8.8-8.9)."""
        return self.torque(rpm) * 2.0 * math.pi * rpm / 60.0

    def drag(self, speed: float) -> float:
        """N"""
        return 0.5 * self.density * self.area * self.cd * speed * speed

    def rolling(self) -> float:
        """N (positive: against the motion)"""
        return -self.mu_r * self.mass * G

    def traction(self, speed: float, mu: float | None = None) -> float:
        """The most drive force (N) the rear tyres take at ``speed``, with the load the
        acceleration transfers to them (see the module docstring)."""
        mu = self.mu_tyre if mu is None else mu
        ratio = self.cg_height / self.wheelbase
        resist = self.drag(speed) + self.rolling()
        return mu * (self.rear_weight * self.mass * -G - resist * ratio) / (1.0 - mu * ratio)

    def wheel_force(self, speed: float, gear: int) -> float:
        """Full-throttle drive force (N) at ``speed`` in ``gear``, through the drivetrain and
        limited by the tyres (0 at or above the redline: the rev limiter)."""
        rpm = self.rpm_at(speed, gear)
        if rpm >= self.limiter:
            return 0.0
        engine = self.efficiency * self.torque(max(rpm, self.idle_rpm)) * self.k(gear)
        return min(engine, self.traction(speed))

    def torques(self, rpm: FloatArray) -> FloatArray:
        """:meth:`torque` of an array of rpm."""
        (end0, b0, d0), *rest = self.torque_curve
        out: FloatArray = b0 * rpm + d0
        below = rpm <= end0
        for end, b, d in rest:  # each later line where no earlier one applies
            out = np.where(below, out, b * rpm + d)
            below = below | (rpm < end)
        return out

    def grips(self, speeds: FloatArray) -> FloatArray:
        """:meth:`traction` of an array of speeds (m/s)."""
        ratio = self.cg_height / self.wheelbase
        resist = 0.5 * self.density * self.area * self.cd * speeds * speeds + self.rolling()
        out: FloatArray = self.mu_tyre * (self.rear_weight * self.mass * -G - resist * ratio) \
            / (1.0 - self.mu_tyre * ratio)
        return out

    def wheel_forces(self, speeds: FloatArray, gear: int) -> FloatArray:
        """:meth:`wheel_force` of an array of speeds (m/s) in ``gear``."""
        rpm = self.rpm_at(1.0, gear) * speeds
        engine = self.efficiency * self.torques(np.maximum(rpm, self.idle_rpm)) * self.k(gear)
        out: FloatArray = np.where(rpm >= self.limiter, 0.0,
                                   np.minimum(engine, self.grips(speeds)))
        return out

    def optimal_shifts(self) -> tuple[float, ...]:
        """For each gear but the top one, the engine rpm at which to shift up: the lowest
        speed where the next gear gives more wheel force than this one (:meth:`wheel_force`,
        so the tyres' limit counts), else the redline. Found on a grid of speeds 0.01 m/s
        apart up to this gear's redline speed."""
        out = []
        for gear in range(1, self.top_gear):
            v = np.arange(self.speed_at(self.idle_rpm, gear), self.speed_at(self.redline, gear),
                          0.01)
            better = np.flatnonzero(self.wheel_forces(v, gear + 1) > self.wheel_forces(v, gear))
            out.append(self.rpm_at(float(v[better[0]]), gear) if len(better) else self.redline)
        return tuple(out)


BOXSTER_S = Car()
PRESETS = {"boxster-s": BOXSTER_S}


# --- runs and timeslips -------------------------------------------------------------------

@dataclass(frozen=True)
class Sample:
    """The car after a tick."""

    t: float
    speed_mps: float
    x_m: float
    gear: int
    rpm: float
    force_n: float = 0.0
    """drive force at the wheels over the tick (N; improved model)"""
    spinning: bool = False


@dataclass(frozen=True)
class Shift:
    t_s: float
    gear_from: int
    gear_to: int
    speed_kmh: float
    rpm_before: float
    rpm_after: float

    def as_dict(self) -> dict[str, object]:
        return {"t_s": self.t_s, "from": self.gear_from, "to": self.gear_to,
                "speed_kmh": self.speed_kmh, "rpm_before": self.rpm_before,
                "rpm_after": self.rpm_after}


@dataclass
class Run:
    """A full-throttle run: every tick's :class:`Sample`, the shifts, and the timeslip.

    ``book``: a milestone's time is the time of the first tick at or past it (as the
    original's display shows), else interpolated between the ticks (speeds linearly,
    distances on the cubic through both ticks' distance and speed).
    """

    book: bool
    samples: list[Sample] = field(default_factory=list)
    shifts: list[Shift] = field(default_factory=list)
    blown: bool = False

    def time_at_speed(self, speed: float) -> float | None:
        prev = Sample(0.0, 0.0, 0.0, 1, 0.0)
        for s in self.samples:
            if s.speed_mps >= speed:
                if self.book or s.speed_mps == prev.speed_mps:
                    return s.t
                return prev.t + (s.t - prev.t) * (speed - prev.speed_mps) / (
                    s.speed_mps - prev.speed_mps)
            prev = s
        return None

    def time_at_distance(self, x: float) -> float | None:
        """When the car first got to ``x`` m (None if it never did). A car never backs up,
        so the ticks' distances never decrease, and the first tick at or past ``x`` is
        found by bisection (a timeslip asks for eight of them)."""
        i = bisect.bisect_left(self.samples, x, key=_distance)
        if i == len(self.samples):
            return None
        s = self.samples[i]
        prev = self.samples[i - 1] if i > 0 else Sample(0.0, 0.0, 0.0, 1, 0.0)
        return s.t if self.book else _hermite_time(prev, s, x)

    def trap_kmh(self, x: float) -> float | None:
        """Mean speed (km/h) over the last 66 ft before ``x``."""
        t1, t0 = self.time_at_distance(x), self.time_at_distance(x - TRAP_M)
        if t1 is None or t0 is None or t1 <= t0:
            return None
        return TRAP_M / (t1 - t0) * 3.6

    def __getattr__(self, name: str) -> float | None:
        if name in MILESTONE_SPEEDS:
            return self.time_at_speed(MILESTONE_SPEEDS[name])
        if name in MILESTONE_DISTANCES:
            return self.time_at_distance(MILESTONE_DISTANCES[name])
        raise AttributeError(name)

    @property
    def top_speed_kmh(self) -> float:
        return max((s.speed_mps for s in self.samples), default=0.0) * 3.6

    def timeslip(self) -> dict[str, object]:
        """The calculator's JSON keys (physics/cli/car.py)."""
        out: dict[str, object] = {k: self.time_at_speed(v) for k, v in MILESTONE_SPEEDS.items()}
        for key, x in MILESTONE_DISTANCES.items():
            out[key] = self.time_at_distance(x)
        out["eighth_mile_trap_kmh"] = self.trap_kmh(MILESTONE_DISTANCES["t_eighth_mile_s"])
        out["quarter_mile_trap_kmh"] = self.trap_kmh(QUARTER_MILE_M)
        out["top_speed_kmh"] = self.top_speed_kmh
        out["blown"] = self.blown
        out["shifts"] = [s.as_dict() for s in self.shifts]
        return {k: out[k] for k in ("t_0_60mph_s", "t_0_100kmh_s", "t_0_200kmh_s", "t_60ft_s",
                                    "t_330ft_s", "t_eighth_mile_s", "eighth_mile_trap_kmh",
                                    "t_1000ft_s", "quarter_mile_s", "quarter_mile_trap_kmh",
                                    "top_speed_kmh", "blown", "shifts")}


def _distance(s: Sample) -> float:
    return s.x_m


def _hermite_time(a: Sample, b: Sample, x: float) -> float:
    """When the car passes ``x`` between ticks ``a`` and ``b``: on the cubic through both
    ticks' distance and speed (physics/ode.py)."""
    h = b.t - a.t
    if h <= 0.0 or b.x_m == a.x_m:
        return b.t
    return a.t + h * crossing_fraction(a.x_m - x, h * a.speed_mps, b.x_m - x, h * b.speed_mps)


# --- the book's car ---------------------------------------------------------------------

@dataclass
class BookCar:
    """The CarSimulator's state: speed, distance, time, gear, the stored rpm and the mode
    ("accelerating", "cruising", "braking")."""

    car: Car = BOXSTER_S
    speed: float = 0.0
    x: float = 0.0
    t: float = 0.0
    gear: int = 1
    rpm: float = 1000.0
    mode: str = "accelerating"

    def accel(self, v_stage: float, b: float, d: float) -> float:
        c = self.car
        if self.mode == "accelerating":
            v = abs(v_stage) + SPEED_EPS
            fd = 0.5 * c.density * c.area * c.cd * v * v
            fr = c.mu_r * c.mass * G
            tmp = c.gears[self.gear - 1] * c.final_drive / c.wheel_radius
            return -fd / c.mass + 60.0 * tmp * tmp * b * v / (2.0 * math.pi * c.mass) \
                + (tmp * d + fr) / c.mass
        if self.mode == "braking":
            return BOOK_BRAKE if v_stage > 0.1 else 0.0
        return 0.0

    def step(self, dt: float = BOOK_DT) -> None:
        """One tick: the RK4 step (segment from the stored rpm), then the rpm from the speed."""
        b, d = self.car.segment(self.rpm)
        v = self.speed
        dv1 = dt * self.accel(v, b, d)
        dx1 = dt * v
        dv2 = dt * self.accel(v + 0.5 * dv1, b, d)
        dx2 = dt * (v + 0.5 * dv1)
        dv3 = dt * self.accel(v + 0.5 * dv2, b, d)
        dx3 = dt * (v + 0.5 * dv2)
        dv4 = dt * self.accel(v + dv3, b, d)
        dx4 = dt * (v + dv3)
        self.speed = v + (dv1 + 2.0 * dv2 + 2.0 * dv3 + dv4) / 6.0
        self.x = self.x + (dx1 + 2.0 * dx2 + 2.0 * dx3 + dx4) / 6.0
        self.t += dt
        c = self.car
        self.rpm = self.speed * 60.0 * c.gears[self.gear - 1] * c.final_drive / (
            2.0 * math.pi * c.wheel_radius)

    def shift(self, by: int) -> bool:
        """Shift ``by`` gears (the book's shiftGear): refused beyond 1..top; the rpm scales by
        the ratio. True if it shifted."""
        new = self.gear + by
        if not 1 <= new <= self.car.top_gear:
            return False
        old_ratio = self.car.gears[self.gear - 1]
        self.gear = new
        self.rpm = self.rpm * self.car.gears[new - 1] / old_ratio
        return True

    @property
    def over_redline(self) -> bool:
        return self.rpm > self.car.redline

    @property
    def blown(self) -> bool:
        return self.rpm > BLOWN_RPM


ShiftPolicy = Callable[[int, float, float], bool]
"""(gear, rpm, speed) -> shift up now?"""


def at_rpm(rpm: float) -> ShiftPolicy:
    """Shift up at or above ``rpm``."""
    return lambda gear, now, speed: now >= rpm


def book_run(car: Car = BOXSTER_S, *, shift_rpm: float | None = 7200.0,
             shifts: Sequence[float] | None = None, duration: float = 300.0,
             dt: float = BOOK_DT) -> Run:
    """The CarSimulator at full throttle from rest for ``duration`` s: a shift right after a
    tick whose rpm is at or above ``shift_rpm`` (or ``shifts[gear - 1]``; None: never), up
    to the top gear; the run stops if the engine blows."""
    state = BookCar(car)
    run = Run(book=True)
    while state.t < duration - 1e-9:
        state.step(dt)
        if state.blown:
            run.blown = True
            run.samples.append(Sample(state.t, state.speed, state.x, state.gear, state.rpm))
            break
        run.samples.append(Sample(state.t, state.speed, state.x, state.gear, state.rpm))
        limit = shifts[state.gear - 1] if shifts is not None and state.gear < car.top_gear \
            else shift_rpm
        if limit is not None and state.gear < car.top_gear and state.rpm >= limit:
            before, gear = state.rpm, state.gear
            state.shift(1)
            run.shifts.append(Shift(state.t, gear, state.gear, state.speed * 3.6, before,
                                    state.rpm))
    return run


def book_brake(car: Car = BOXSTER_S, speed: float = 100 * KMH,
               dt: float = BOOK_DT) -> tuple[float, float, float]:
    """The CarSimulator braking from ``speed`` (m/s) until the speed stops changing (the
    first tick that leaves it as it was): (distance m, time s, the speed left, m/s)."""
    state = BookCar(car, speed=speed, rpm=car.rpm_at(speed, 1), mode="braking")
    for _ in range(1_000_000):
        before = state.speed
        state.step(dt)
        if state.speed == before:
            return state.x, state.t, state.speed
    raise ValueError("the car never stopped")


# --- the improved car -----------------------------------------------------------------------

@dataclass
class RealCar:
    """The improved car's state (see the module docstring). ``phase`` is "launch" (clutch
    slipping at ``launch_rpm``), "drive", "shift" (``shift_left`` s to go), or "stopped";
    ``throttle`` in [0, 1] and ``brake`` (bool) are the driver's."""

    car: Car = BOXSTER_S
    launch_rpm: float | None = None
    """rpm the engine is held at while the clutch slips (None: :meth:`Car.best_launch_rpm`)"""
    speed: float = 0.0
    x: float = 0.0
    t: float = 0.0
    gear: int = 1
    rpm: float = 1000.0
    phase: str = "launch"
    shift_left: float = 0.0
    next_gear: int = 1
    throttle: float = 1.0
    brake: bool = False
    cruise: bool = False
    """hold the speed: the throttle opens as far as drag and rolling need (up to ``throttle``)"""
    spinning: bool = False
    force: float = 0.0
    """the drive force at the wheels now (after the last tick), N"""
    stopped_at: float | None = None
    """s: when it last came to a stop (located within its tick)"""
    shift_points: tuple[float, ...] | None = None
    """rpm at which to shift up out of each gear, the shift started where the rpm reaches it
    inside the tick (None: the caller shifts, with :meth:`shift`, between ticks)"""
    shifted: list[Shift] = field(default_factory=list)
    """the shifts :attr:`shift_points` started, at their times"""
    _laws: tuple[object, Callable[[float], tuple[float, float, bool]],
                 Callable[[float], list[float]]] | None = field(
        default=None, init=False, repr=False, compare=False)
    """(the state they were made for, :meth:`_law`, :meth:`_watch`): made again only when
    the phase or a control changes"""

    def __post_init__(self) -> None:
        if self.launch_rpm is None:
            self.launch_rpm = self.car.best_launch_rpm()
        if not (math.isfinite(self.launch_rpm) and
                self.car.idle_rpm <= self.launch_rpm <= self.car.redline):
            raise ValueError(f"launch_rpm must be in [{self.car.idle_rpm:g},"
                             f" {self.car.redline:g}] rpm, got {self.launch_rpm!r}")

    def drive_force(self, v: float) -> tuple[float, bool]:
        """The force at the wheels (N, negative: engine braking) at speed ``v`` in this phase,
        and whether the tyres spin."""
        _, force, spinning = self._current()[0](v)
        return force, spinning

    def accel(self, v: float) -> float:
        """The acceleration (m/s^2) at speed ``v`` in this phase."""
        return self._current()[0](v)[0]

    def _current(self) -> tuple[Callable[[float], tuple[float, float, bool]],
                                Callable[[float], list[float]]]:
        """:meth:`_law` and :meth:`_watch` of the state now, made again only when the phase
        or a control has changed since they were made."""
        key = (self.car, self.phase, self.gear, self.throttle, self.brake, self.cruise,
               self.launch_rpm, self.shift_points)
        if self._laws is None or self._laws[0] != key:  # Car compares by identity first
            self._laws = (key, self._law(), self._watch())
        return self._laws[1], self._laws[2]

    def _law(self) -> Callable[[float], tuple[float, float, bool]]:
        """This phase's force law as one function of the speed on floats: ``v -> (acceleration,
        drive force, spinning)``, everything that does not depend on ``v`` worked out once.

        The drive force: nothing while braking, shifting or stopped; at the launch the
        clutch's torque ``eff*Te(launch rpm)*k1*throttle``, or the sliding tyres' force when
        that is more than the grip; in gear ``eff*Te(max(rpm, idle))*k*throttle`` (0 past the
        rev limiter; in cruise no more than drag and rolling), limited by the grip, or the
        engine braking ``-mu_eb*rpm/60*k`` with the throttle shut. The grip (:meth:`Car.traction`)
        is ``mu*(W_rear - (D + R)*h/L)/(1 - mu*h/L)``, the drag ``D = 0.5*rho*A*Cd*v^2``. The
        acceleration is ``(F - D - R - brakes)/m``, rolling ``R`` only once moving or pushed.
        The arithmetic is :class:`Car`'s, operation for operation (the same bits)."""
        c = self.car
        mass, q, rolling = c.mass, 0.5 * c.density * c.area * c.cd, c.rolling()
        ratio, load = c.cg_height / c.wheelbase, c.rear_weight * c.mass * -G
        mu, den = c.mu_tyre, 1.0 - c.mu_tyre * ratio
        mu_s, den_s = c.mu_spin, 1.0 - c.mu_spin * ratio
        brake = c.mu_tyre * c.mass * -G if self.brake else 0.0
        braking = self.brake
        mode = 0 if self.brake or self.phase in ("shift", "stopped") else (
            1 if self.phase == "launch" else 2)
        launch = 0.0
        if mode == 1:
            assert self.launch_rpm is not None
            launch = c.efficiency * c.torque(self.launch_rpm) * c.k(1) * self.throttle
        ratio_g, fd, den_r = c.gears[self.gear - 1], c.final_drive, 2.0 * math.pi * c.wheel_radius
        k, eff, eb, throttle = c.k(self.gear), c.efficiency, c.engine_braking, self.throttle
        idle, limiter, cruise, coast = c.idle_rpm, c.limiter, self.cruise, self.throttle <= 0.0
        (end0, b0, d0), rest = c.torque_curve[0], c.torque_curve[1:]
        last_b, last_d = c.torque_curve[-1][1], c.torque_curve[-1][2]

        def law(v: float) -> tuple[float, float, bool]:
            drag = q * v * v
            spinning = False
            if mode == 0:
                force = 0.0
            elif mode == 1:
                force = launch
                if force > mu * (load - (drag + rolling) * ratio) / den:
                    force, spinning = mu_s * (load - (drag + rolling) * ratio) / den_s, True
            else:
                rpm = v * 60.0 * ratio_g * fd / den_r
                if coast:
                    force = -eb * rpm / 60.0 * k
                else:
                    if rpm >= limiter:
                        engine = 0.0
                    else:
                        r = max(rpm, idle)
                        b, d = b0, d0
                        if not r <= end0:  # as Car.segment, NaN included
                            b, d = last_b, last_d
                            for end, b1, d1 in rest:
                                if r < end:
                                    b, d = b1, d1
                                    break
                        engine = eff * (b * r + d) * k * throttle
                    if cruise:
                        engine = min(engine, drag + rolling)
                    force = min(engine, mu * (load - (drag + rolling) * ratio) / den)
            resist = drag + (rolling if v > 0.0 or force > 0.0 else 0.0)  # moving off
            if braking:
                resist += brake
            return (force - resist) / mass, force, spinning

        return law

    def _rk4(self, law: Callable[[float], tuple[float, float, bool]], v: float,
             h: float) -> tuple[float, float, float]:
        """One RK4 step of ``h`` s from speed ``v`` under ``law`` (:meth:`_law`): (new speed,
        distance, first stage's acceleration)."""
        a1 = law(v)[0]
        a2 = law(v + 0.5 * h * a1)[0]
        a3 = law(v + 0.5 * h * a2)[0]
        a4 = law(v + h * a3)[0]
        new_v = v + h * (a1 + 2.0 * a2 + 2.0 * a3 + a4) / 6.0
        dx = h * (v + 2.0 * (v + 0.5 * h * a1) + 2.0 * (v + 0.5 * h * a2) + (v + h * a3)) / 6.0
        return new_v, dx, a1

    def _watch(self) -> Callable[[float], list[float]]:
        """The event functions of this phase, as one function of the speed, whose zeros are
        the corners of its force law or a change of phase: the clutch locking and the tyres
        starting or stopping to spin at the launch; in gear the torque curve's corners, the
        idle, the rev limiter, the drive force reaching the tyres' grip, and the rpm of an
        automatic shift. A step that crosses one is cut there (:meth:`step`)."""
        c = self.car
        if self.brake or self.phase in ("shift", "stopped"):
            return lambda v: []  # drag and rolling only: smooth
        q, rolling = 0.5 * c.density * c.area * c.cd, c.rolling()
        ratio, load = c.cg_height / c.wheelbase, c.rear_weight * c.mass * -G
        mu, den = c.mu_tyre, 1.0 - c.mu_tyre * ratio
        den_r, fd = 2.0 * math.pi * c.wheel_radius, c.final_drive
        if self.phase == "launch":
            assert self.launch_rpm is not None
            engine = c.efficiency * c.torque(self.launch_rpm) * c.k(1) * self.throttle
            launch, first = self.launch_rpm, c.gears[0]
            return lambda v: [v * 60.0 * first * fd / den_r - launch,
                              engine - mu * (load - (q * v * v + rolling) * ratio) / den]
        ratio_g, k, eff, throttle = c.gears[self.gear - 1], c.k(self.gear), c.efficiency, \
            self.throttle
        corners = (*(end for end, _, _ in c.torque_curve[:-1]), c.idle_rpm, c.limiter)
        grip = self.throttle > 0.0 and not self.cruise
        shift = (self.shift_points[self.gear - 1] if self.shift_points is not None
                 and self.gear < c.top_gear else None)
        torque, idle = c.torque, c.idle_rpm

        def events(v: float) -> list[float]:
            rpm = v * 60.0 * ratio_g * fd / den_r
            out = [rpm - corner for corner in corners]
            if grip:
                engine = eff * torque(max(rpm, idle)) * k
                out.append(engine * throttle - mu * (load - (q * v * v + rolling) * ratio) / den)
            if shift is not None:
                out.append(rpm - shift)
            return out

        return events

    def _substep(self, v: float, h: float) -> tuple[float, float, float, float]:
        """(step length, new speed, distance, first acceleration): ``h`` s, or less to end
        where a watched event function changes sign (the Illinois method on the length)."""
        law, watch = self._current()
        rk4 = self._rk4
        new_v, dx, a1 = rk4(law, v, h)
        before, after = watch(v), watch(new_v)
        best = h
        for i, (g0, g1) in enumerate(zip(before, after, strict=True)):
            if (g0 < 0.0) == (g1 < 0.0) or abs(g0) <= 1e-9 * (1.0 + abs(g1)):
                continue
            g_hi = watch(rk4(law, v, best)[0])[i]
            if (g0 < 0.0) == (g_hi < 0.0):
                continue  # an earlier cut already ends before this one

            def g(m: float, i: int = i) -> float:
                return watch(rk4(law, v, m)[0])[i]
            best = sign_change(g, 0.0, g0, best, g_hi, 1e-12 * max(h, 1e-3))
        if best < h:
            new_v, dx, a1 = rk4(law, v, best)
        return best, new_v, dx, a1

    def step(self, dt: float = DT) -> None:
        """One tick: RK4 on (v, x) with this phase's forces, in substeps that end at every
        event inside the tick (a shift ending, the clutch locking, a corner of the force law,
        an automatic shift), so the run converges at RK4's order; the stop located at v = 0
        when braking."""
        c = self.car
        if self.phase == "stopped" and not self.brake and self.throttle > 0.0:
            self.phase = "launch" if self.gear == 1 else "drive"
        if self.phase == "stopped":
            self.force, self.spinning = 0.0, False
            self.t += dt
            return
        end = self.t + dt
        left = dt
        while left > 1e-12 * dt:
            v = self.speed
            limit = min(left, self.shift_left) if self.phase == "shift" else left
            h, new_v, dx, a1 = self._substep(v, limit)
            if new_v <= 0.0 and a1 < 0.0:  # it stops within the tick: no creep, no reversing
                t_stop = -v / a1 if a1 != 0.0 else 0.0
                t_stop = min(max(t_stop, 0.0), h)
                self.x += v * t_stop + 0.5 * a1 * t_stop * t_stop
                self.speed = 0.0
                self.stopped_at = self.t + t_stop
                self.t = end
                self.phase = "stopped"
                self.rpm = c.idle_rpm
                self.force, self.spinning = 0.0, False
                return
            self.speed, self.x = new_v, self.x + dx
            self.t += h
            left -= h
            if self.phase == "shift":
                self.shift_left -= h
            self._phase_changes()
        self.t = end
        if self.phase == "launch":
            assert self.launch_rpm is not None
            self.rpm = self.launch_rpm
        elif self.phase == "shift":
            self.rpm = max(c.rpm_at(self.speed, self.next_gear), c.idle_rpm)
        else:
            self.rpm = max(c.rpm_at(self.speed, self.gear), c.idle_rpm)
        self.force, self.spinning = self.drive_force(self.speed)

    def _phase_changes(self) -> None:
        """After a substep: a shift ending, the clutch locking, an automatic shift."""
        c = self.car
        if self.phase == "shift":
            self.shift_left = 0.0 if self.shift_left <= 1e-12 else self.shift_left
            if self.shift_left == 0.0:
                self.gear = self.next_gear
                self.phase = "drive"
        assert self.launch_rpm is not None
        if self.phase == "launch" and c.rpm_at(self.speed, 1) >= self.launch_rpm * (
                1.0 - 1e-12):
            self.phase = "drive"  # the clutch locks
        points = self.shift_points
        if points is not None and self.phase == "drive" and self.gear < c.top_gear:
            rpm = c.rpm_at(self.speed, self.gear)
            if rpm >= points[self.gear - 1] * (1.0 - 1e-12):
                gear = self.gear
                self.shift(1)
                self.shifted.append(Shift(self.t, gear, gear + 1, self.speed * 3.6, rpm,
                                          c.rpm_at(self.speed, gear + 1)))

    def shift(self, by: int) -> bool:
        """Start a shift ``by`` gears (refused beyond 1..top, during a shift or the launch);
        True if it started."""
        new = self.gear + by
        if not 1 <= new <= self.car.top_gear or self.phase in ("shift", "launch", "stopped"):
            return False
        self.next_gear = new
        self.phase = "shift"
        self.shift_left = self.car.shift_time
        return True


def real_run(car: Car = BOXSTER_S, *, shift: ShiftPolicy | None = None,
             shift_points: Sequence[float] | None = None, launch_rpm: float | None = None,
             duration: float = 300.0, dt: float = DT) -> Run:
    """The improved car at full throttle from rest for ``duration`` s. It shifts up at
    ``shift_points`` (rpm out of each gear; default :meth:`Car.optimal_shifts`), each shift
    started where the rpm reaches its point inside the tick; or, given a policy ``shift``
    (``(gear, rpm, speed) -> bool``), after the first tick at which it says so."""
    state = RealCar(car, launch_rpm=launch_rpm)
    if shift is None:
        points = tuple(car.optimal_shifts() if shift_points is None else shift_points)
        if len(points) < car.top_gear - 1:
            raise ValueError(f"shift_points must give an rpm for each of gears 1 to"
                             f" {car.top_gear - 1}, got {len(points)}")
        state.shift_points = points
    run = Run(book=False)
    while state.t < duration - 1e-9:
        state.step(dt)
        run.samples.append(Sample(state.t, state.speed, state.x, state.gear, state.rpm,
                                  state.force, state.spinning))
        if shift is not None and state.phase == "drive" and state.gear < car.top_gear and \
                shift(state.gear, state.rpm, state.speed):
            before, gear = state.rpm, state.gear
            state.shift(1)
            run.shifts.append(Shift(state.t, gear, gear + 1, state.speed * 3.6, before,
                                    car.rpm_at(state.speed, gear + 1)))
    if shift is None:
        run.shifts = list(state.shifted)
    return run


def optimal(car: Car = BOXSTER_S) -> ShiftPolicy:
    """Shift up at :meth:`Car.optimal_shifts`' rpm for the gear."""
    points = car.optimal_shifts()
    return lambda gear, rpm, speed: gear < car.top_gear and rpm >= points[gear - 1]


def real_brake(car: Car = BOXSTER_S, speed: float = 100 * KMH,
               dt: float = DT) -> tuple[float, float, float]:
    """The improved car braking at the tyres' friction from ``speed`` (m/s), in gear with
    the clutch in (no engine braking), to the stop: (distance m, time s, speed left)."""
    state = RealCar(car, speed=speed, phase="drive", gear=car.top_gear, brake=True,
                    throttle=0.0)
    state.rpm = car.rpm_at(speed, state.gear)
    for _ in range(1_000_000):
        state.step(dt)
        if state.phase == "stopped":
            assert state.stopped_at is not None
            return state.x, state.stopped_at, state.speed
    raise ValueError("the car never stopped")


def with_gears(car: Car, gears: Sequence[float] | None = None,
               final_drive: float | None = None) -> Car:
    """``car`` with other gear ratios or final drive (the dyno's edits)."""
    return replace(car, gears=tuple(gears) if gears is not None else car.gears,
                   final_drive=final_drive if final_drive is not None else car.final_drive)


# --- the batch path: many set-ups down the quarter mile at once ---------------------------------

class QuarterMileBatch:
    """Full-throttle quarter miles of many set-ups of one car at once (the dyno's "what if"):
    :func:`real_run`'s phases, forces and steps on arrays, one row per set-up (its gears
    and final drive, its launch rpm, its shift rpm per gear). :meth:`run` takes a number of
    steps, so a game can spread the work over its ticks; :attr:`times` holds each row's
    quarter-mile time (NaN until it gets there), interpolated between ticks as a
    :class:`Run` does. Unlike :class:`RealCar` it changes phase (the clutch locking, a shift
    starting or ending) at the ends of its steps, not where they happen inside them: it is
    first order in dt, within 2 ms of :func:`real_run` at dt 0.01 s, which is enough to rank
    the dyno's set-ups."""

    def __init__(self, cars: Sequence[Car], *, launch_rpm: Sequence[float] | None = None,
                 shift_rpm: Sequence[Sequence[float]] | None = None, dt: float = DT,
                 distance: float = QUARTER_MILE_M, max_time: float = 60.0) -> None:
        if not cars:
            raise ValueError("cars must hold at least one set-up")
        base = cars[0]
        if any(len(c.gears) != len(base.gears) for c in cars):
            raise ValueError("every set-up must have the same number of gears")
        self.base, self.dt, self.distance, self.max_time = base, dt, distance, max_time
        n, top = len(cars), base.top_gear
        self.k = np.array([[c.k(g) for g in range(1, top + 1)] for c in cars])
        self.rpm_per = self.k * 60.0 / (2.0 * math.pi)
        distinct = dict.fromkeys(cars)  # rows often share a car: its search once per car
        if launch_rpm is None:
            best = {c: c.best_launch_rpm() for c in distinct}
            launch_rpm = [best[c] for c in cars]
        self.launch = np.array(launch_rpm, dtype=np.float64)
        if shift_rpm is None:
            points = {c: c.optimal_shifts() for c in distinct}
            shift_rpm = [points[c] for c in cars]
        shifts = shift_rpm
        self.shift_at = np.array([[*s, math.inf] for s in shifts], dtype=np.float64)
        self._launch_force = base.efficiency * base.torques(self.launch) * self.k[:, 0]
        self.v = np.zeros(n)
        self.x = np.zeros(n)
        self.gear = np.zeros(n, dtype=np.int64)  # 0-based
        self.next_gear = np.zeros(n, dtype=np.int64)
        self.phase = np.zeros(n, dtype=np.int64)  # 0 launch, 1 drive, 2 shift
        self.shift_left = np.zeros(n)
        self.times = np.full(n, np.nan)
        self.t = 0.0
        self._rows = np.arange(n)

    @property
    def done(self) -> bool:
        return bool(np.all(np.isfinite(self.times))) or self.t >= self.max_time

    def _accel(self, v: FloatArray) -> FloatArray:
        c, rows = self.base, self._rows
        ratio = c.cg_height / c.wheelbase
        drag = 0.5 * c.density * c.area * c.cd * v * v
        resist = drag + c.rolling()
        load = c.rear_weight * c.mass * -G - resist * ratio
        grip = c.mu_tyre * load / (1.0 - c.mu_tyre * ratio)
        spin = c.mu_spin * load / (1.0 - c.mu_spin * ratio)
        launch = np.where(self._launch_force > grip, spin, self._launch_force)
        k = self.k[rows, self.gear]
        rpm = self.rpm_per[rows, self.gear] * v
        engine = c.efficiency * c.torques(np.maximum(rpm, c.idle_rpm)) * k
        drive = np.where(rpm >= c.limiter, 0.0, np.minimum(engine, grip))
        force = np.select([self.phase == 0, self.phase == 1], [launch, drive], 0.0)
        out: FloatArray = (force - resist) / c.mass
        return out

    def run(self, steps: int | None = None) -> bool:
        """Take up to ``steps`` steps (None: until every row is past the line); True when
        done."""
        dt, taken = self.dt, 0
        while not self.done and (steps is None or taken < steps):
            taken += 1
            v, x = self.v, self.x
            a1 = self._accel(v)
            a2 = self._accel(v + 0.5 * dt * a1)
            a3 = self._accel(v + 0.5 * dt * a2)
            a4 = self._accel(v + dt * a3)
            new_v = v + dt * (a1 + 2.0 * a2 + 2.0 * a3 + a4) / 6.0
            new_x = x + dt * (v + 2.0 * (v + 0.5 * dt * a1) + 2.0 * (v + 0.5 * dt * a2)
                              + (v + dt * a3)) / 6.0
            t0, t1 = self.t, self.t + dt
            crossed = ~np.isfinite(self.times) & (new_x >= self.distance)
            for i in np.flatnonzero(crossed):
                self.times[i] = _hermite_time(Sample(t0, float(v[i]), float(x[i]), 1, 0.0),
                                              Sample(t1, float(new_v[i]), float(new_x[i]), 1,
                                                     0.0), self.distance)
            self.v, self.x, self.t = new_v, new_x, t1
            shifting = self.phase == 2
            self.shift_left = np.where(shifting, self.shift_left - dt, self.shift_left)
            ended = shifting & (self.shift_left <= 1e-12)
            self.gear = np.where(ended, self.next_gear, self.gear)
            self.phase = np.where(ended, 1, self.phase)
            locks = (self.phase == 0) & (self.rpm_per[:, 0] * new_v >= self.launch)
            self.phase = np.where(locks, 1, self.phase)
            rpm = self.rpm_per[self._rows, self.gear] * new_v
            up = (self.phase == 1) & (self.gear < self.base.top_gear - 1) & (
                np.maximum(rpm, self.base.idle_rpm) >= self.shift_at[self._rows, self.gear])
            self.next_gear = np.where(up, self.gear + 1, self.next_gear)
            self.phase = np.where(up, 2, self.phase)
            self.shift_left = np.where(up, self.base.shift_time, self.shift_left)
        return self.done


def quarter_miles(cars: Sequence[Car], **kwargs: object) -> FloatArray:
    """The full-throttle quarter-mile time (s) of each set-up (:class:`QuarterMileBatch`)."""
    batch = QuarterMileBatch(cars, **kwargs)  # type: ignore[arg-type]
    batch.run()
    return batch.times
