"""Collisions of chapter 6: restitution along a line of action, immovable bodies,
spheres in 2-D/3-D, and a Coulomb friction impulse that spins a ball.

Book: *Physics for Game Programmers*, chapter 6 ("Collisions"), restated in
chapter 8 as eqs. 8.42a/b and 8.43. Two bodies of masses ``m1``, ``m2``
(kg) meet along a line of action with velocities ``v1``, ``v2`` (m/s) and
coefficient of restitution ``e`` (0 = perfectly inelastic, 1 = elastic)::

    v1' = ((m1 - e*m2)*v1 + (1+e)*m2*v2)/(m1+m2)        eq. 8.42a
    v2' = ((1+e)*m1*v1 + (m2 - e*m1)*v2)/(m1+m2)        eq. 8.42b

The same law as an impulse (N*s) along the line, with the reduced mass
``mu = m1*m2/(m1+m2)``::

    J = (1+e)*mu*(v1 - v2),    v1' = v1 - J/m1,    v2' = v2 + J/m2

It conserves momentum and turns the relative velocity ``v1 - v2`` into
``-e`` times itself. The impulse form also takes an immovable body
(``m2 = math.inf``): then ``v1' = v2 - e*(v1 - v2)``.

Unlike the book's SphereCollision program, which re-applies the formula on
every tick that the spheres overlap (so for small ``e`` the velocities flip
back and forth), every function here acts only while the bodies *approach*
and returns the velocities unchanged otherwise.

The friction impulse (not in the book's code, which has no oblique or
friction model; the golf club impact of chapter 7 is its one oblique case)
follows the standard rigid-body treatment: the tangential impulse that would
stop the contact points slipping, ``Pt = u_t/K`` with
``K = 1/m1 + 1/m2 + R1^2/I1 + R2^2/I2``, capped by Coulomb's law
``|Pt| <= mu_f*Jn``. Within the cap the contact sticks (the ball leaves
rolling); beyond it, it slides. For a solid sphere (``I = 2/5 m R^2``)
hitting a fixed surface the sticking impulse is ``(2/7)*m*u_t``: the factor
of the book's club-ball impact.

A 2-D rigid body striking a fixed surface at a point off its line of centres (a hull
against a buoy) is :func:`impulse_at_arm` (not in the book either): the normal impulse
through the collision matrix of the lever arm, then friction, then a last normal impulse
if friction's lever turned the point back in, so that it never adds energy.

Example, the book's SphereCollision defaults (10 kg at 10 m/s meets 5 kg at
-5 m/s, e = 0.9)::

    >>> line_of_action(10.0, 10.0, 5.0, -5.0, 0.9)
    (0.5, 14.0)

Copy: this file alone (numpy is its only need).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

SOLID_SPHERE = 0.4
"""Moment of inertia factor k in I = k*m*R^2 for a solid sphere."""
HOLLOW_SPHERE = 2.0 / 3.0
"""k for a thin spherical shell (a basketball, roughly)."""


def dot(a: Sequence[float] | FloatArray, b: Sequence[float] | FloatArray) -> float:
    """The dot product of two short vectors, summed left to right in Python floats.

    Not ``a @ b``: numpy hands that to BLAS, whose kernel (and so its summation order and
    its use of fused multiply-adds) is chosen for the CPU at run time, so the last bit of
    a contact's impulse, and every replay digest after it, would differ between machines.

    >>> dot((1.0, 2.0, 3.0), (4.0, 5.0, 6.0))
    32.0
    """
    total = 0.0
    for x, y in zip(np.asarray(a, dtype=np.float64).tolist(),
                    np.asarray(b, dtype=np.float64).tolist(), strict=True):
        total += x * y
    return total


def cross3(a: FloatArray, b: FloatArray) -> FloatArray:
    """The cross product of two 3-vectors, in Python floats: ``np.cross``'s products and
    differences in its order (so the same bits), without its 20 us of array handling.

    >>> cross3(np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])).tolist()
    [0.0, 0.0, 1.0]
    """
    a0, a1, a2 = a.tolist()
    b0, b1, b2 = b.tolist()
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


def _check_mass(name: str, m: float, allow_inf: bool = True) -> None:
    ok = m > 0.0 and (math.isfinite(m) or (allow_inf and m == math.inf))
    if not ok:
        allowed = "> 0 kg (math.inf for an immovable body)" if allow_inf else "finite and > 0 kg"
        raise ValueError(f"{name} must be {allowed}, got {m!r}")


def _check_restitution(e: float) -> None:
    if not (0.0 <= e <= 1.0):
        raise ValueError(f"e (coefficient of restitution) must be in [0, 1], got {e!r}")


def _check_friction(mu: float) -> None:
    if not (mu >= 0.0 and math.isfinite(mu)):
        raise ValueError(f"mu (friction coefficient) must be a finite number >= 0, got {mu!r}")


def _inverse(m: float) -> float:
    return 0.0 if m == math.inf else 1.0 / m


# --- one dimension ------------------------------------------------------------------


def line_of_action(m1: float, v1: float, m2: float, v2: float, e: float) -> tuple[float, float]:
    """Velocities after a head-on collision, eqs. 8.42a/b (the book's velocity form).

    Body 1 is behind body 2 along the line (``x1 < x2``); they collide only if
    ``v1 > v2``. Otherwise the velocities come back unchanged. Both masses
    must be finite: use :func:`impulse_1d` for an immovable body.
    """
    _check_mass("m1", m1, allow_inf=False)
    _check_mass("m2", m2, allow_inf=False)
    _check_restitution(e)
    if v1 - v2 <= 0.0:
        return v1, v2
    total = m1 + m2
    return (
        ((m1 - e * m2) * v1 + (1.0 + e) * m2 * v2) / total,
        ((1.0 + e) * m1 * v1 + (m2 - e * m1) * v2) / total,
    )


def impulse_1d(m1: float, v1: float, m2: float, v2: float, e: float) -> float:
    """Impulse J (N*s) that body 1 gives body 2 along the line: ``(1+e)*mu*(v1-v2)``.

    Zero when the bodies separate (``v1 <= v2``). ``m2`` may be ``math.inf``.
    Apply as ``v1 -= J/m1``, ``v2 += J/m2``.
    """
    _check_mass("m1", m1)
    _check_mass("m2", m2)
    _check_restitution(e)
    if m1 == math.inf and m2 == math.inf:
        raise ValueError("m1 and m2 cannot both be immovable (math.inf)")
    closing = v1 - v2
    if closing <= 0.0:
        return 0.0
    return (1.0 + e) * closing / (_inverse(m1) + _inverse(m2))


def bounce_off_immovable(v: float, e: float) -> float:
    """Velocity after hitting a fixed wall head-on: ``v' = -e*v`` (the ``m2 -> inf`` limit).

    The wall is on the +v side of the body; if ``v <= 0`` the body is already
    moving away and ``v`` comes back unchanged.
    """
    _check_restitution(e)
    return -e * v if v > 0.0 else v


# --- spheres in 2-D and 3-D -----------------------------------------------------------


def _unit(normal: Sequence[float] | FloatArray, dim: int) -> FloatArray:
    n = np.asarray(normal, dtype=np.float64)
    if n.shape != (dim,):
        raise ValueError(f"normal must have {dim} components, got shape {n.shape}")
    length = math.sqrt(dot(n, n))
    if not (length > 0.0 and math.isfinite(length)):
        raise ValueError(f"normal must be a finite non-zero vector, got {list(n)}")
    return n / length


def _vec(name: str, v: Sequence[float] | FloatArray) -> FloatArray:
    a = np.asarray(v, dtype=np.float64)
    if a.shape not in ((2,), (3,)):
        raise ValueError(f"{name} must be a 2-D or 3-D vector, got shape {a.shape}")
    if not all(map(math.isfinite, a.tolist())):  # np.all(np.isfinite) costs 3 us on 3 numbers
        raise ValueError(f"{name} must be finite, got {list(a)}")
    return a


def collide_spheres(
    m1: float,
    v1: Sequence[float] | FloatArray,
    m2: float,
    v2: Sequence[float] | FloatArray,
    normal: Sequence[float] | FloatArray,
    e: float,
) -> tuple[FloatArray, FloatArray, float]:
    """Frictionless impact of two bodies along a contact normal, in 2-D or 3-D.

    ``normal`` points from body 1 towards body 2 (the caller's contact
    geometry gives it; it is normalised here). The line-of-action law acts on
    the normal components; tangential components are untouched. Returns
    ``(v1', v2', J)`` with ``J`` the impulse magnitude (N*s) on body 2 along
    ``+normal``; ``J = 0`` and unchanged velocities if the bodies separate.
    ``m2 = math.inf`` is a fixed wall.
    """
    a = _vec("v1", v1)
    b = _vec("v2", v2)
    if a.shape != b.shape:
        raise ValueError(f"v1 and v2 must have the same dimension, got {a.shape} and {b.shape}")
    n = _unit(normal, a.shape[0])
    j = impulse_1d(m1, dot(a, n), m2, dot(b, n), e)
    return a - (j * _inverse(m1)) * n, b + (j * _inverse(m2)) * n, j


@dataclass(frozen=True)
class Body:
    """A body at a contact: mass (kg), velocity (m/s), spin (rad/s), radius (m), k in I = k*m*R^2.

    ``velocity`` is 2-D or 3-D. ``spin`` is a scalar about +z in 2-D (counter-
    clockwise positive) and a vector in 3-D. ``radius`` is the distance from
    the centre to the contact point (0 for a body whose rotation is ignored,
    such as a paddle or the ground). ``mass = math.inf`` is immovable.
    """

    mass: float
    velocity: FloatArray
    spin: FloatArray
    radius: float = 0.0
    inertia_factor: float = SOLID_SPHERE

    def __post_init__(self) -> None:
        _check_mass("mass", self.mass)
        if not (self.radius >= 0.0 and math.isfinite(self.radius)):
            raise ValueError(f"radius must be a finite number >= 0 m, got {self.radius!r}")
        if not (self.inertia_factor > 0.0 and math.isfinite(self.inertia_factor)):
            raise ValueError(f"inertia_factor must be > 0, got {self.inertia_factor!r}")

    @classmethod
    def make(cls, mass: float, velocity: Sequence[float] | FloatArray,
             spin: float | Sequence[float] | FloatArray = 0.0, radius: float = 0.0,
             inertia_factor: float = SOLID_SPHERE) -> Body:
        """Build a body, checking the vectors (2-D: scalar spin; 3-D: vector spin)."""
        v = _vec("velocity", velocity)
        w = np.asarray(spin, dtype=np.float64)
        want = () if v.shape == (2,) else (3,)
        if w.shape != want:
            raise ValueError(
                f"spin must have shape {want} for a {v.shape[0]}-D body, got {w.shape}"
            )
        if not all(map(math.isfinite, np.ravel(w).tolist())):
            raise ValueError(f"spin must be finite, got {w!r}")
        return cls(mass, v, w, radius, inertia_factor)

    @property
    def inverse_mass(self) -> float:
        return _inverse(self.mass)

    @property
    def inverse_inertia(self) -> float:
        """1/I in 1/(kg*m^2); 0 for an immovable or radius-0 body."""
        if self.mass == math.inf or self.radius == 0.0:
            return 0.0
        return 1.0 / (self.inertia_factor * self.mass * self.radius * self.radius)


@dataclass(frozen=True)
class ContactResult:
    """Outcome of :func:`contact_impulse`: the two bodies after the impact.

    ``normal_impulse`` and ``tangent_impulse`` (N*s) act on body 2 (body 1
    gets the opposite). ``sticking`` is True when friction stopped the slip.
    """

    body1: Body
    body2: Body
    normal_impulse: float
    tangent_impulse: FloatArray
    sticking: bool


def _to3(v: FloatArray) -> FloatArray:
    return v if v.shape == (3,) else np.array([v[0], v[1], 0.0])


def _spin3(w: FloatArray) -> FloatArray:
    return w if w.shape == (3,) else np.array([0.0, 0.0, float(w)])


def contact_impulse(body1: Body, body2: Body, normal: Sequence[float] | FloatArray,
                    e: float, mu: float) -> ContactResult:
    """Impact with restitution ``e`` and Coulomb friction ``mu`` at a contact point.

    ``normal`` points from body 1 to body 2; the contact point lies at
    ``+radius1*n`` from body 1's centre and ``-radius2*n`` from body 2's.
    With ``u`` the velocity of body 1's contact point relative to body 2's
    (``v + w x r`` on each side), ``u_n = u.n`` and ``u_t = u - u_n n``:

    * the bodies approach only if ``u_n > 0``; otherwise nothing happens;
    * normal impulse ``Jn = (1+e)*u_n/(1/m1 + 1/m2)``;
    * sticking impulse ``Pt = u_t/K``, ``K = 1/m1 + 1/m2 + R1^2/I1 + R2^2/I2``;
      if ``|Pt| > mu*Jn`` the contact slides and ``Pt = mu*Jn*u_t/|u_t|``;
    * body 2 gets ``P = Jn n + Pt``, body 1 gets ``-P``, each changing its
      velocity by ``P/m`` and its spin by ``(r x P)/I``.

    Spin only enters through the contact-point velocity, so a spinning ball
    bouncing off a wall comes away with sideways velocity ("english").
    """
    _check_restitution(e)
    _check_friction(mu)
    dim = body1.velocity.shape[0]
    if body2.velocity.shape[0] != dim:
        raise ValueError("body1 and body2 must have the same dimension")
    if body1.mass == math.inf and body2.mass == math.inf:
        raise ValueError("body1 and body2 cannot both be immovable (math.inf)")
    n = _to3(_unit(normal, dim))
    v1, v2 = _to3(body1.velocity), _to3(body2.velocity)
    w1, w2 = _spin3(body1.spin), _spin3(body2.spin)
    r1, r2 = body1.radius * n, -body2.radius * n
    u = (v1 + cross3(w1, r1)) - (v2 + cross3(w2, r2))
    un = dot(u, n)
    zero = np.zeros(dim)
    if un <= 0.0:
        return ContactResult(body1, body2, 0.0, zero, False)
    inv_m = body1.inverse_mass + body2.inverse_mass
    jn = (1.0 + e) * un / inv_m
    ut = u - un * n
    k_t = inv_m + body1.radius**2 * body1.inverse_inertia + body2.radius**2 * body2.inverse_inertia
    pt = ut / k_t
    pt_len = math.sqrt(dot(pt, pt))
    sticking = pt_len <= mu * jn
    if not sticking:
        pt = (mu * jn / pt_len) * pt
    p = jn * n + pt
    v1n = v1 - body1.inverse_mass * p
    v2n = v2 + body2.inverse_mass * p
    w1n = w1 + body1.inverse_inertia * cross3(r1, -p)
    w2n = w2 + body2.inverse_inertia * cross3(r2, p)

    def back(v: FloatArray, w: FloatArray, b: Body) -> Body:
        if dim == 2:
            return Body(b.mass, v[:2], np.asarray(w[2]), b.radius, b.inertia_factor)
        return Body(b.mass, v, w, b.radius, b.inertia_factor)

    return ContactResult(back(v1n, w1n, body1), back(v2n, w2n, body2), jn, pt[:dim], sticking)


def impulse_on_fixed(vx: FloatArray, vz: FloatArray, omega: FloatArray, nx: FloatArray,
                     nz: FloatArray, mass: float, radius: float, inertia_factor: float,
                     e: float, mu: float) -> tuple[FloatArray, FloatArray, FloatArray]:
    """:func:`contact_impulse` of many 2-D balls (arrays) each against an immovable surface.

    ``(nx, nz)`` is the unit normal from each ball's centre toward the surface (the line of
    action), ``omega`` the spin counter-clockwise. The same law, written out for body 2 of
    infinite mass and no radius: ``u = v + omega x (R n)``, ``Jn = (1+e)*m*u_n``, sticking
    impulse ``Pt = u_t/K`` with ``K = (1 + 1/k)/m``, capped at ``mu*Jn``. A ball not
    approaching its surface (``u_n <= 0``) comes back unchanged. Returns ``(vx, vz, omega)``.
    """
    _check_restitution(e)
    _check_friction(mu)
    ux = vx - omega * radius * nz
    uz = vz + omega * radius * nx
    un = ux * nx + uz * nz
    jn = np.where(un > 0.0, (1.0 + e) * mass * un, 0.0)
    tx, tz = ux - un * nx, uz - un * nz
    k_t = (1.0 + 1.0 / inertia_factor) / mass
    px_, pz_ = tx / k_t, tz / k_t
    length = np.sqrt(px_ * px_ + pz_ * pz_)
    cap = mu * jn
    with np.errstate(invalid="ignore", divide="ignore"):
        scale = np.where(length > cap, cap / length, 1.0)
    px_, pz_ = np.where(un > 0.0, px_ * scale, 0.0), np.where(un > 0.0, pz_ * scale, 0.0)
    p_x, p_z = jn * nx + px_, jn * nz + pz_
    inertia = inertia_factor * mass * radius * radius
    # r = R*n; the ball gets -P: dw = (r x -P)/I
    torque = radius * (nx * p_z - nz * p_x)
    return vx - p_x / mass, vz - p_z / mass, omega - torque / inertia


@dataclass(frozen=True)
class Knock:
    """Outcome of :func:`impulse_at_arm`: the body's velocity (m/s) and spin (rad/s) after
    the impact, the impulse it took along the normal and the tangent (N*s, >= 0), and
    whether friction stopped the contact point slipping."""

    vx: float
    vy: float
    spin: float
    normal_impulse: float
    tangent_impulse: float
    sticking: bool


def _checked_knock(mass: float, inertia: float, normal: tuple[float, float], e: float,
                   mu: float) -> tuple[float, float]:
    """:func:`impulse_at_arm`'s parameters checked (ValueError naming a bad one); the unit
    normal."""
    _check_restitution(e)
    _check_friction(mu)
    _check_mass("mass", mass, allow_inf=False)
    if not (math.isfinite(inertia) and inertia > 0.0):
        raise ValueError(f"inertia must be a finite number > 0 kg*m^2, got {inertia!r}")
    length = math.hypot(*normal)
    if not (math.isfinite(length) and length > 0.0):
        raise ValueError(f"normal must be a finite non-zero vector, got {normal!r}")
    return normal[0] / length, normal[1] / length


def impulse_at_arm(mass: float, inertia: float, velocity: tuple[float, float], spin: float,
                   arm: tuple[float, float], normal: tuple[float, float], e: float,
                   mu: float) -> Knock:
    """A 2-D rigid body (a hull, a car) striking an immovable surface at a point off its
    line of centres (not in the book's code, whose bodies are spheres, where the arm lies
    along the normal).

    ``arm`` is the contact point less the centre of mass (m), ``normal`` the unit line of
    action from the body toward the surface, ``inertia`` I about the centre (kg*m^2),
    ``spin`` counter-clockwise. ``u = v + w x r`` is the contact point's velocity; nothing
    happens unless ``u_n = u.n > 0``. An impulse ``P`` changes it by ``K P`` with the
    collision matrix ``K = 1/m + r_perp r_perp^T / I``, ``r_perp = (-r_y, r_x)``. The
    impulses are applied in turn, as a game's solver does (each one can only take energy
    out, which Newton's law with friction and a lever arm applied at once cannot promise):

    1. along the normal: ``Jn = (1+e) u_n / (n.K n)``;
    2. friction against the slip ``t`` left after it: ``Pt = |u_t| / (t.K t)`` (the slip
       stopped), capped at ``mu*Jn`` (Coulomb: it slides);
    3. if friction's lever has turned the point back into the surface, a last normal
       impulse that stops it there.

    Then ``v += P/m`` and ``w += (r x P)/I``. With the arm along the normal it is
    :func:`contact_impulse` against an immovable body.
    """
    nx, ny = _checked_knock(mass, inertia, normal, e, mu)
    inv_m, inv_i = 1.0 / mass, 1.0 / inertia
    vx, vy = velocity
    rx, ry = arm

    def point() -> tuple[float, float]:
        return vx - spin * ry, vy + spin * rx

    def push(px: float, py: float) -> None:
        nonlocal vx, vy, spin
        vx, vy, spin = vx + px * inv_m, vy + py * inv_m, spin + (rx * py - ry * px) * inv_i

    def mass_along(ax: float, ay: float) -> float:
        lever = rx * ay - ry * ax
        return inv_m + lever * lever * inv_i

    ux, uy = point()
    un = ux * nx + uy * ny
    if un <= 0.0:
        return Knock(vx, vy, spin, 0.0, 0.0, False)
    jn = (1.0 + e) * un / mass_along(nx, ny)
    push(-jn * nx, -jn * ny)
    ux, uy = point()
    un_after = ux * nx + uy * ny
    sx, sy = ux - un_after * nx, uy - un_after * ny
    slip = math.hypot(sx, sy)
    pt, sticking = 0.0, slip == 0.0
    if slip > 0.0:
        sx, sy = sx / slip, sy / slip
        stop = slip / mass_along(sx, sy)
        sticking = stop <= mu * jn
        pt = stop if sticking else mu * jn
        push(-pt * sx, -pt * sy)
        ux, uy = point()
        back = ux * nx + uy * ny
        if back > 0.0:
            extra = back / mass_along(nx, ny)
            push(-extra * nx, -extra * ny)
            jn += extra
    return Knock(vx, vy, spin, jn, pt, sticking)
