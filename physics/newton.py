"""Chapter 3's two closed-form games: GravityGame (drop a ball into a moving box, on three
planets) and Shuffleboard (a disk sliding to rest under friction), exactly.

Book: *Physics for Game Programmers*, chapter 3 ("Newtonian mechanics"), GravityGame and
Shuffleboard. Both tick every 50 ms with dt 0.05 s, the time accumulated by repeated
addition, and evaluate closed forms at that time.

**GravityGame** (pixels stand in for metres)::

    box   = v*t                                   the box moves from x = 0
    z     = 120 - 0.5*g*t_drop^2                  once Drop is pressed (the ball at x = 210)
    stop when z <= 0: "You Win!" if box <= 210 <= box + 30, else "Try again"

with g 9.81 (Earth), 1.624 (the Moon) or 24.8 (Jupiter), v 25 by default. Kept as the book
has them: the win test uses 30 px of the box's 40; the fall time is the accumulated drop
time, a whole number of ticks (4.95 s shown on Earth for the closed form's 4.946); Start
does not reset the time.

**Shuffleboard**::

    v = v0 - mu*g*t ;  x = v0*t - 0.5*mu*g*t^2 ;  stop when v <= 0 or x > 2.9

with mu 0.5, v0 4.5 m/s, g 9.81. Kept: the mass is read and never used (the deceleration
mu*g does not depend on it); x is taken at a tick where v may already be slightly negative,
so the stop is short of the exact v0^2/(2*mu*g).

**The improved table** (:func:`slide_exact`, :func:`slide_step`, :func:`knock`, :func:`points`)
changes, each named:

* the slide is the closed form to the instant it stops, ``t = v0/(mu*g)``,
  ``x = v0^2/(2*mu*g)`` (no tick past the stop), in 2-D for a puck moving any way;
* pucks of 2-5/16 in (58.7 mm across; 0.35 kg, about a table weight's, which cancels between
  equal pucks) knock each other along their line of centres
  with collision.py's impulse (restitution 0.8, my estimate; no friction between them);
* the scoring zones of table shuffleboard (Wikipedia, "Table shuffleboard", 2007: lines
  8 in from the end, 8 in more, and a "1" zone four times as long): a puck scores a zone only
  when wholly past its line, a puck hanging over the end scores 4 and a puck whose centre is
  past the end falls off (0). The end is the book's 2.9 m.

Example, the defaults::

    >>> shuffleboard().ticks, round(shuffleboard().x, 4), round(4.5**2 / (2 * 0.5 * 9.81), 4)
    (19, 2.0616, 2.0642)
    >>> [gravity_drop(g).ticks for g in PLANETS.values()]
    [99, 244, 63]

Copy: this file with collision.py (numpy is its only other need).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .collision import collide_spheres

DT = 0.05
"""s: both programs' tick"""
PLANETS = {"earth": 9.81, "moon": 1.624, "jupiter": 24.8}
"""m/s^2 (px/s^2 in GravityGame)"""
BALL_X, DROP_HEIGHT, WIN_WIDTH = 210.0, 120.0, 30.0
MAX_TICKS = 100_000


@dataclass(frozen=True)
class Drop:
    """GravityGame's stop: the tick, the time, the drop's time, the ball's altitude and the
    box's position then, and the verdict."""

    ticks: int
    t: float
    fall_time: float
    altitude: float
    box: float
    win: bool


@dataclass
class GravityRound:
    """GravityGame tick by tick (for a game): Start makes one, ``dropped`` is Drop pressed,
    :meth:`tick` is one 50 ms tick and returns the stop once the ball is down."""

    g: float = PLANETS["earth"]
    box_speed: float = 25.0
    ticks: int = 0
    t: float = 0.0
    drop: float = 0.0
    altitude: float = DROP_HEIGHT
    box: float = 0.0
    dropped: bool = False

    def tick(self) -> Drop | None:
        self.ticks += 1
        self.t += DT
        self.box = self.box_speed * self.t
        if self.dropped:
            self.drop += DT
            self.altitude = DROP_HEIGHT - 0.5 * self.g * self.drop * self.drop
        if self.altitude <= 0.0:
            return Drop(self.ticks, self.t, self.drop, self.altitude, self.box,
                        self.box <= BALL_X <= self.box + WIN_WIDTH)
        return None


def gravity_drop(g: float = PLANETS["earth"], box_speed: float = 25.0,
                 drop_tick: int = 0) -> Drop:
    """GravityGame with Drop pressed after tick ``drop_tick`` (0: with Start)."""
    if not (math.isfinite(g) and g > 0.0):
        raise ValueError(f"g must be a finite number > 0, got {g!r}")
    if not math.isfinite(box_speed):
        raise ValueError(f"box_speed must be finite, got {box_speed!r}")
    if not (isinstance(drop_tick, int) and 0 <= drop_tick <= MAX_TICKS):
        raise ValueError(f"drop_tick must be a whole number in [0, {MAX_TICKS}], got"
                         f" {drop_tick!r}")
    game = GravityRound(g, box_speed)
    for tick in range(1, 2 * MAX_TICKS + 1):
        game.dropped = tick > drop_tick
        stop = game.tick()
        if stop is not None:
            return stop
    raise ValueError("the ball never lands")  # unreachable for g > 0


@dataclass(frozen=True)
class Slide:
    """Shuffleboard's stop: the tick, time (s), position (m) and velocity (m/s) there."""

    ticks: int
    t: float
    x: float
    v: float


def shuffleboard(mu: float = 0.5, v0: float = 4.5, mass: float = 1.0,
                 g: float = 9.81) -> Slide:
    """Shuffleboard's slide (``mass`` is read, as the book's, and unused)."""
    for name, value in (("mu", mu), ("v0", v0), ("mass", mass)):
        if not (math.isfinite(value) and value > 0.0):
            raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    t = 0.0
    for tick in range(1, MAX_TICKS + 1):
        t += DT
        v = v0 - mu * g * t
        x = v0 * t - 0.5 * mu * g * t * t
        if v <= 0.0 or x > 2.9:
            return Slide(tick, t, x, v)
    raise ValueError(f"the disk is still sliding after {MAX_TICKS} ticks")


# --- the improved table --------------------------------------------------------------------

TABLE_END = 2.9
"""m: the board's end (the book's stop at x > 2.9)"""
PUCK_RADIUS, PUCK_MASS, PUCK_E = 0.0294, 0.35, 0.8
"""m, kg, and the restitution between two pucks (my estimate)"""
ZONE = 0.2032
"""m: 8 in, the depth of the "3" and the "2" zones ("1" is four times it)"""
LINES = ((TABLE_END - 6.0 * ZONE, 1), (TABLE_END - 2.0 * ZONE, 2), (TABLE_END - ZONE, 3))
"""(x m of the line, the points of a puck wholly past it)"""


def points(x: float, radius: float = PUCK_RADIUS) -> int:
    """A puck's score at ``x`` m (its centre): 0 off the end, 4 hanging over it, else the
    highest line it is wholly past (a puck on a line scores the lower zone)."""
    if x > TABLE_END:
        return 0
    if x + radius > TABLE_END:
        return 4
    return max((value for line, value in LINES if x - radius > line), default=0)


def slide_exact(mu: float = 0.5, v0: float = 4.5, g: float = 9.81) -> Slide:
    """The slide's true stop: at ``v0/(mu*g)`` s and ``v0^2/(2*mu*g)`` m with v = 0, or where
    the puck passes the end (2.9 m) still moving. ``ticks``: the book tick it falls in."""
    for name, value in (("mu", mu), ("v0", v0), ("g", g)):
        if not (math.isfinite(value) and value > 0.0):
            raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    a = mu * g
    t, x, v = v0 / a, v0 * v0 / (2.0 * a), 0.0
    if x > TABLE_END:  # off the end: x = v0 t - a t^2/2 = 2.9, the first root
        v = math.sqrt(v0 * v0 - 2.0 * a * TABLE_END)
        t, x = (v0 - v) / a, TABLE_END
    return Slide(max(1, math.ceil(t / DT - 1e-9)), t, x, v)


Vec = tuple[float, float]


def slide_step(position: Vec, velocity: Vec, dt: float, mu: float,
               g: float = 9.81) -> tuple[Vec, Vec]:
    """A puck ``dt`` s on: Coulomb friction ``mu*g`` against its velocity, in closed form,
    stopping exactly (and staying) when its speed runs out within the step."""
    (x, y), (vx, vy) = position, velocity
    speed, a = math.hypot(vx, vy), mu * g
    if speed == 0.0:
        return position, velocity
    ux, uy = vx / speed, vy / speed
    if speed <= a * dt:  # stops within the step, at speed^2/(2a) on
        d = speed * speed / (2.0 * a)
        return (x + ux * d, y + uy * d), (0.0, 0.0)
    d, s = speed * dt - 0.5 * a * dt * dt, speed - a * dt
    return (x + ux * d, y + uy * d), (ux * s, uy * s)


def knock(v1: Vec, v2: Vec, normal: Vec, e: float = PUCK_E,
          m1: float = PUCK_MASS, m2: float = PUCK_MASS) -> tuple[Vec, Vec]:
    """Two pucks meeting along ``normal`` (from puck 1 toward puck 2): collision.py's
    impulse on their line of centres (momentum kept, the closing speed times -e)."""
    a, b, _ = collide_spheres(m1, v1, m2, v2, normal, e)
    return (float(a[0]), float(a[1])), (float(b[0]), float(b[1]))
