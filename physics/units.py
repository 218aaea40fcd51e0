"""Unit conversions used at the edges (input fields, HUDs); everything inside is SI.

Exact definitions: 1 mile = 1609.344 m, 1 ft = 0.3048 m, 1 yd = 0.9144 m,
1 nautical mile = 1852 m, 1 lbm = 0.45359237 kg. One rpm is 2*pi/60 rad/s.
Each function works on a float or a numpy array::

    >>> mph_to_mps(100.0)
    44.704

Copy: this file alone (numpy is its only need).
"""

from __future__ import annotations

import math
from typing import TypeVar

import numpy as np
from numpy.typing import NDArray

T = TypeVar("T", float, NDArray[np.float64])

MPH = 1609.344 / 3600.0
"""m/s in one mile per hour (0.44704)."""
KMH = 1000.0 / 3600.0
"""m/s in one kilometre per hour."""
KNOT = 1852.0 / 3600.0
"""m/s in one knot (nautical mile per hour)."""
FOOT = 0.3048
"""m in one foot."""
YARD = 0.9144
"""m in one yard."""
POUND_MASS = 0.45359237
"""kg in one pound-mass (lbm)."""
RPM = 2.0 * math.pi / 60.0
"""rad/s in one revolution per minute."""
DEGREE = math.pi / 180.0
"""rad in one degree."""


def mph_to_mps(v: T) -> T:
    return v * MPH


def mps_to_mph(v: T) -> T:
    return v / MPH


def kmh_to_mps(v: T) -> T:
    return v * KMH


def mps_to_kmh(v: T) -> T:
    return v / KMH


def knots_to_mps(v: T) -> T:
    return v * KNOT


def mps_to_knots(v: T) -> T:
    return v / KNOT


def ft_to_m(d: T) -> T:
    return d * FOOT


def m_to_ft(d: T) -> T:
    return d / FOOT


def yd_to_m(d: T) -> T:
    return d * YARD


def m_to_yd(d: T) -> T:
    return d / YARD


def lbm_to_kg(m: T) -> T:
    return m * POUND_MASS


def kg_to_lbm(m: T) -> T:
    return m / POUND_MASS


def rpm_to_radps(w: T) -> T:
    return w * RPM


def radps_to_rpm(w: T) -> T:
    return w / RPM


def deg_to_rad(a: T) -> T:
    return a * DEGREE


def rad_to_deg(a: T) -> T:
    return a / DEGREE
