"""Chapter 4's BeanBag: a toss in closed form, exactly.

Book: *Physics for Game Programmers*, chapter 4 ("Kinematics"), BeanBag. The bag leaves
(0.5, 1.7) m at (vx, vz) m/s; each 50 ms tick (dt 0.05 s, the time accumulated) puts it at::

    x = x0 + vx*t ;  z = z0 + vz*t + 0.5*G*t^2      (G = -9.81)

and it stops when z <= 1.4 m (the ground line is drawn at 1.25 m). The drawn zones (1.5-1.75
"10", 1.75-2.0 "20", 2.0-2.25 "50", beyond 2.25 "0") are never scored. The spring of the same
chapter is physics/spring.py.

**The improved toss** (:func:`cornhole`): a regulation cornhole board, each change named:

* the board (American Cornhole League rules): 48 x 24 in, its front edge 3 in and its back
  12 in off the ground (10.8 deg), the 6 in hole centred 9 in from the top, the front edges
  27 ft apart; the bag leaves the hand 1.0 m up at the other board's front edge;
* the flight is the book's closed form (no drag), to the first surface it meets (a bag
  that strikes the board's front face drops there, on the grass);
* on the board a bag (it does not bounce) keeps the velocity along the board less the
  impact's Coulomb friction impulse (``|du| <= mu*v_n``), then slides up the slope against
  ``g*(sin(theta) + mu*cos(theta))``, stopping where its speed runs out (static friction
  holds it: tan(theta) = 0.19 < mu);
* a bag that crosses the hole falls in if the hole is long enough for it to drop its own
  half-thickness, 2.5 cm, while over it (``g*(d/u)^2/2 >= 0.025`` with d the hole's 0.152 m:
  slower than 2.13 m/s); one that passes the top falls off the back;
* points: 3 in the hole, 1 on the board. mu 0.40, bag on board, is my estimate.

Example, the defaults (vx 2.5, vz 2.0)::

    >>> toss().ticks, round(toss().x, 3)
    (11, 1.875)
    >>> cornhole().result, cornhole(6.5, 6.0).result, cornhole(5.0, 5.0).result
    ('hole', 'board', 'ground')

Copy: this file alone (the standard library is its only need).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

G = -9.81
DT = 0.05
START = (0.5, 1.7)
"""m: where the bag leaves the hand"""
STOP_Z = 1.4
MAX_TICKS = 100_000


@dataclass(frozen=True)
class Toss:
    """The stop: the tick, time (s) and the bag's (x, z) m there."""

    ticks: int
    t: float
    x: float
    z: float


def toss(vx: float = 2.5, vz: float = 2.0) -> Toss:
    """BeanBag's toss at (``vx``, ``vz``) m/s."""
    for name, value in (("vx", vx), ("vz", vz)):
        if not math.isfinite(value):
            raise ValueError(f"{name} must be a finite number, got {value!r}")
    x0, z0 = START
    t = 0.0
    for tick in range(1, MAX_TICKS + 1):
        t += DT
        x = x0 + vx * t
        z = z0 + vz * t + 0.5 * G * t * t
        if z <= STOP_Z:
            return Toss(tick, t, x, z)
    raise ValueError(f"the bag is still in the air after {MAX_TICKS} ticks")


# --- the improved toss: a cornhole board ---------------------------------------------------

INCH = 0.0254
BOARD_X = 27 * 12 * INCH
"""m: the target board's front edge from the thrower (8.23 m)"""
BOARD_LENGTH, FRONT_H, BACK_H = 48 * INCH, 3 * INCH, 12 * INCH
HOLE_AT, HOLE_D = BOARD_LENGTH - 9 * INCH, 6 * INCH
"""m along the board's top face from its front edge to the hole's centre; its diameter"""
RELEASE_Z, BAG_MU, BAG_HALF = 1.0, 0.40, 0.025
THETA = math.asin((BACK_H - FRONT_H) / BOARD_LENGTH)
BOARD_RUN = BOARD_LENGTH * math.cos(THETA)
"""m: the board's length along the ground"""
POINTS = {"hole": 3, "board": 1, "ground": 0, "off": 0}


def board_z(x: float) -> float:
    """m: the board's top at ``x`` (the ground, 0, off the board)."""
    if not BOARD_X <= x <= BOARD_X + BOARD_RUN:
        return 0.0
    return FRONT_H + (x - BOARD_X) * math.tan(THETA)


@dataclass(frozen=True)
class Cornhole:
    """A toss: its verdict ("hole", "board", "ground" or "off"), the landing's time and x,
    the speed along the board after the impact, and where (s along the board, m) and when it
    stopped or left the board."""

    result: str
    t_land: float
    x_land: float
    u_land: float
    s_land: float
    s_end: float
    t_end: float
    vx: float
    vz: float

    @property
    def points(self) -> int:
        return POINTS[self.result]

    def at(self, t: float) -> tuple[float, float]:
        """The bag's (x, z) m at ``t`` s: in flight, sliding, or at rest where it ended (in
        the hole: at its bottom, the ground)."""
        if t <= self.t_land:
            return self.vx * t, RELEASE_Z + self.vz * t + 0.5 * G * t * t
        if self.result == "ground":
            return self.x_land, 0.0
        tau = min(t, self.t_end) - self.t_land
        s = self.s_land + self.u_land * tau - 0.5 * _decel() * tau * tau
        if t > self.t_end and self.result in ("hole", "off"):
            x = BOARD_X + (HOLE_AT if self.result == "hole" else BOARD_LENGTH) * math.cos(THETA)
            return x, 0.0
        s = min(s, self.s_end) if self.result == "board" else s
        return BOARD_X + s * math.cos(THETA), FRONT_H + s * math.sin(THETA)


def _decel() -> float:
    return -G * (math.sin(THETA) + BAG_MU * math.cos(THETA))


def _landing(vx: float, vz: float) -> tuple[float, float, bool]:
    """(t, x, on the board) where the flight from (0, RELEASE_Z) first meets the board's top
    or the ground: a root of a quadratic on each. A bag that would cross the board's plane
    short of its front edge strikes the front face (or the grass before it): it drops there."""
    tan = math.tan(THETA)
    # on the board's plane: z0 + vz t + G t^2/2 = FRONT_H + (vx t - BOARD_X) tan
    b, c = vz - vx * tan, RELEASE_Z - FRONT_H + BOARD_X * tan
    t = (-b - math.sqrt(b * b - 2.0 * G * c)) / G
    if BOARD_X <= vx * t <= BOARD_X + BOARD_RUN:
        return t, vx * t, True
    t = (-vz - math.sqrt(vz * vz - 2.0 * G * RELEASE_Z)) / G
    if vx * t >= BOARD_X and vx * t <= BOARD_X + BOARD_RUN:  # short: into the front face
        t = BOARD_X / vx
    return t, vx * t, False


def cornhole(vx: float = 6.7, vz: float = 6.0) -> Cornhole:
    """A toss at (``vx`` > 0, ``vz``) m/s from 1.0 m up, onto the cornhole board 27 ft off."""
    if not (math.isfinite(vx) and vx > 0.0):
        raise ValueError(f"vx must be a finite number > 0, got {vx!r}")
    if not math.isfinite(vz):
        raise ValueError(f"vz must be a finite number, got {vz!r}")
    t, x, on_board = _landing(vx, vz)
    if not on_board:
        return Cornhole("ground", t, x, 0.0, 0.0, 0.0, t, vx, vz)
    wz = vz + G * t
    c, s_ = math.cos(THETA), math.sin(THETA)
    along, normal = vx * c + wz * s_, vx * s_ - wz * c  # normal > 0: into the board
    u = max(along - BAG_MU * max(normal, 0.0), 0.0) if along > 0.0 else 0.0
    s0, a = (x - BOARD_X) / c, _decel()
    stop = s0 + u * u / (2.0 * a)
    lo, hi = HOLE_AT - HOLE_D / 2.0, HOLE_AT + HOLE_D / 2.0
    if lo <= s0 <= hi:  # straight into the hole
        return Cornhole("hole", t, x, u, s0, s0, t, vx, vz)
    if s0 < lo and stop >= lo:  # it reaches the hole: in, if slow enough there or it stops
        u_lo = math.sqrt(max(u * u - 2.0 * a * (lo - s0), 0.0))
        if stop <= hi or -G * (HOLE_D / u_lo) ** 2 / 2.0 >= BAG_HALF:
            tau = (u - u_lo) / a
            return Cornhole("hole", t, x, u, s0, lo, t + tau, vx, vz)
    if stop > BOARD_LENGTH:  # over the top
        u_top = math.sqrt(u * u - 2.0 * a * (BOARD_LENGTH - s0))
        return Cornhole("off", t, x, u, s0, BOARD_LENGTH, t + (u - u_top) / a, vx, vz)
    return Cornhole("board", t, x, u, s0, stop, t + u / a, vx, vz)
