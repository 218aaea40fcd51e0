"""Chapter 14's LaserSimulator: how long a beam must dwell on a target to destroy it, exactly.

Book: *Physics for Game Programmers*, chapter 14 ("Lasers"), LaserSimulator::

    t_kill = 10000*(pi*r^2)/(absorption*power)

with the beam's radius r in cm, its power (labelled "J/cm^2": the units are muddled) and the
target's absorption coefficient: the absorbed energy density reaching 10000 J/cm^2. The
defaults (35.0 cm, 7.5e6, 0.75) give 6.842 s. Kept as the book has them: the units, and the
game's hit box, which starts 10 px above the plane drawn at y = 20 (the dwell time resets on
any miss).

**The improved beam** (:func:`fluence_rate`, :func:`gaussian_kill_time`), each change named:
the units read as the formula means them (power in W, the radius in cm, the threshold
10000 J/cm^2 of absorbed energy); the beam is Gaussian, not a top hat: its radius is the
1/e^2 radius w of ``I(r) = 2*P/(pi*w^2) * exp(-2*r^2/w^2)`` (W/cm^2), which carries all of P
(``integral I dA = P``), twice the top hat's intensity at its centre; the threshold is met
first at the spot the beam is centred on, in half the book's time, and ``exp(2*d^2/w^2)``
times that at ``d`` cm from the centre. A spot's dose is the absorbed fluence summed over
time (no reset when the beam moves off).

Example::

    >>> round(kill_time(), 3), round(gaussian_kill_time(), 3)
    (6.842, 3.421)

Copy: this file alone (the standard library is its only need).
"""

from __future__ import annotations

import math


def kill_time(radius_cm: float = 35.0, power: float = 7.5e6, absorption: float = 0.75) -> float:
    """s the beam must dwell on the target."""
    for name, value in (("radius_cm", radius_cm), ("power", power),
                        ("absorption", absorption)):
        if not (math.isfinite(value) and value > 0.0):
            raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return 10000.0 * (math.pi * radius_cm * radius_cm) / (absorption * power)


HIT_BOX_SHIFT = 10.0
"""px: how far above the plane it draws (at y = 20) LaserSimulator's hit box starts (y = 10)"""
THRESHOLD = 10000.0
"""J/cm^2 of absorbed energy that destroys the target"""


def fluence_rate(d_cm: float, radius_cm: float = 35.0, power: float = 7.5e6) -> float:
    """W/cm^2 of a Gaussian beam ``d_cm`` from its centre (``radius_cm`` its 1/e^2 radius)."""
    w2 = radius_cm * radius_cm
    return 2.0 * power / (math.pi * w2) * math.exp(-2.0 * d_cm * d_cm / w2)


def gaussian_kill_time(radius_cm: float = 35.0, power: float = 7.5e6,
                       absorption: float = 0.75, d_cm: float = 0.0) -> float:
    """s a Gaussian beam held ``d_cm`` off a spot takes to give it the threshold dose."""
    kill_time(radius_cm, power, absorption)  # the same checks
    if not (math.isfinite(d_cm) and d_cm >= 0.0):
        raise ValueError(f"d_cm must be a finite number >= 0, got {d_cm!r}")
    return THRESHOLD / (absorption * fluence_rate(d_cm, radius_cm, power))
