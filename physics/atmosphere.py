"""The U.S. Standard Atmosphere 1976 below 86 km, and the book's variant of it.

Book: *Physics for Game Programmers*, chapter 11 (the USatm76 class behind the
rocket simulator). The atmosphere is a stack of layers in which temperature
varies linearly with *geopotential* altitude ``h``; hydrostatic balance and
the ideal gas law then give pressure and density::

    h   = r0*z/(r0 + z)                      geometric z (m) -> geopotential h (m')
    T   = Tb + L*(h - hb)                    K; L is the layer's lapse rate, K/m'
    p   = pb*(Tb/T)^(g0/(L*R))               Pa, when L != 0
    p   = pb*exp(-g0*(h - hb)/(R*Tb))        Pa, when L == 0
    rho = p/(R*T)                            kg/m^3
    a   = sqrt(gamma*R*T)                    speed of sound, m/s (gamma = 1.4)
    mu  = 1.458e-6*T^1.5/(T + 110.4)         dynamic viscosity (Sutherland), Pa*s

with ``g0 = 9.80665`` m/s^2 and ``r0 = 6356766`` m.

Two variants:

* :data:`USSA76`, the published standard: ``R = R*/M0 = 8314.32/28.9644 =
  287.053`` J/(kg*K); base pressures computed from the layers themselves, so
  pressure is continuous (they match the published 22632.06, 5474.889, ...
  Pa to better than 1e-5 relative); valid from -5 km to 86 km geometric
  (84.852 km geopotential). Above 86 km the standard changes its formulation
  (varying molecular weight), which is not modelled here: such altitudes
  raise ValueError.
* :data:`BOOK`, the book's USatm76 as coded, to reproduce its rocket:
  ``R = 287.1``; base pressures rounded (22631.9, 5474.8, 868.0, 110.9, 66.9,
  3.96 Pa), so pressure jumps a little at each boundary (at 11 km 22637.61
  becomes 22631.90 Pa); the last layer (186.9 K, 0.373 Pa, isothermal)
  starts at 84 km' instead of 84.852 km', which makes T drop from 188.65 to
  186.90 K and p by 15 % at z = 85124.86 m; and that isothermal layer goes
  on without limit (and layer 0 below sea level). The first layer is chosen
  with ``h <= 11000``, the others with ``h < top``, as in the book.

Example, the tropopause (11 km geopotential) of the standard::

    >>> air = atmosphere(geometric(11000.0))
    >>> round(air.temperature_K, 2), round(air.pressure_Pa, 2)
    (216.65, 22632.06)

Copy: this file alone (the standard library is its only need).
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property

G0 = 9.80665
"""Standard gravity, m/s^2."""
EARTH_RADIUS = 6356766.0
"""r0 of USSA76, m (used for the geopotential altitude)."""
GAMMA = 1.4
"""Ratio of specific heats of air."""
SUTHERLAND_BETA = 1.458e-6
"""kg/(m*s*K^0.5)"""
SUTHERLAND_S = 110.4
"""Sutherland's constant, K."""


@dataclass(frozen=True)
class Layer:
    """One layer: base geopotential altitude (m'), lapse rate (K/m'), base T (K), base p (Pa)."""

    base_m: float
    lapse_Kpm: float
    base_temperature_K: float
    base_pressure_Pa: float


@dataclass(frozen=True)
class AirState:
    """The air at one altitude."""

    geometric_altitude_m: float
    geopotential_altitude_m: float
    temperature_K: float
    pressure_Pa: float
    density_kgpm3: float
    speed_of_sound_mps: float
    viscosity_Pas: float


def geopotential(z_m: float) -> float:
    """Geopotential altitude (m') of the geometric altitude ``z_m`` (m): ``r0*z/(r0+z)``."""
    return z_m * EARTH_RADIUS / (z_m + EARTH_RADIUS)


def geometric(h_m: float) -> float:
    """Geometric altitude (m) of the geopotential altitude ``h_m`` (m'): ``r0*h/(r0-h)``."""
    return h_m * EARTH_RADIUS / (EARTH_RADIUS - h_m)


def _layer_state(layer: Layer, h: float, gas_constant: float) -> tuple[float, float]:
    dh = h - layer.base_m
    if layer.lapse_Kpm == 0.0:
        t = layer.base_temperature_K
        p = layer.base_pressure_Pa * math.exp(-G0 * dh / (gas_constant * t))
    else:
        t = layer.base_temperature_K + layer.lapse_Kpm * dh
        p = layer.base_pressure_Pa * (layer.base_temperature_K / t) ** (
            G0 / (layer.lapse_Kpm * gas_constant)
        )
    return t, p


@dataclass(frozen=True)
class AtmosphereModel:
    """A layered atmosphere; call :meth:`at` with a geometric altitude in metres."""

    name: str
    gas_constant: float
    """specific gas constant of air, J/(kg*K)"""
    layers: tuple[Layer, ...]
    min_altitude_m: float
    """lowest geometric altitude accepted, m"""
    max_altitude_m: float
    """highest geometric altitude accepted, m (math.inf: extrapolate the last layer)"""
    first_layer_inclusive: bool = False
    """the book picks layer 0 with h <= top (11000), the others with h < top"""

    @cached_property
    def _tops(self) -> tuple[float, ...]:
        """Each layer's upper bound (the next one's base), m', for a bisection."""
        return tuple(layer.base_m for layer in self.layers[1:])

    def layer_index(self, h: float) -> int:
        """Index of the layer that holds geopotential altitude ``h``: the first whose top is
        above ``h`` (or equal to it, for the first layer of the book's variant)."""
        tops = self._tops
        if self.first_layer_inclusive and h == tops[0]:
            return 0
        return bisect.bisect_right(tops, h)

    def pressure_density(self, z_m: float) -> tuple[float, float]:
        """Pressure (Pa) and density (kg/m^3) at ``z_m`` (geometric, m): the two numbers a
        rocket's right-hand side reads, by the same arithmetic as :meth:`at` (so the same
        bits) without building the full record. Raises ValueError where :meth:`at` does."""
        p, rho, _ = self.lean(z_m)
        return p, rho

    def speed_of_sound(self, temperature_K: float) -> float:
        """m/s in this model's air at ``temperature_K`` (:meth:`at`'s arithmetic)."""
        return math.sqrt(GAMMA * self.gas_constant * temperature_K)

    @cached_property
    def lean(self) -> Callable[[float], tuple[float, float, float]]:
        """Pressure (Pa), density (kg/m^3) and temperature (K) at ``z_m`` (geometric, m), as
        :meth:`pressure_density` gives the first two: a closure over the layers' numbers (a
        right-hand side calls it four times a step: each attribute and call it saves
        counts)."""
        lo, hi, r, tops = self.min_altitude_m, self.max_altitude_m, self.gas_constant, self._tops
        first_top = tops[0] if self.first_layer_inclusive else math.nan  # nan: never equal
        rows = tuple((layer.base_m, layer.lapse_Kpm, layer.base_temperature_K,
                      layer.base_pressure_Pa) for layer in self.layers)
        at, find, exp, radius, g0 = self.at, bisect.bisect_right, math.exp, EARTH_RADIUS, G0

        def lean(z_m: float) -> tuple[float, float, float]:
            if not (lo <= z_m <= hi):
                at(z_m)  # raises, with the message
            h = z_m * radius / (z_m + radius)
            base, lapse, t0, p0 = rows[0 if h == first_top else find(tops, h)]
            if lapse == 0.0:  # _layer_state's arithmetic, operation for operation
                t = t0
                p = p0 * exp(-g0 * (h - base) / (r * t))
            else:
                t = t0 + lapse * (h - base)
                p = p0 * (t0 / t) ** (g0 / (lapse * r))
            return p, p / (r * t), t

        return lean

    def at(self, z_m: float) -> AirState:
        """Temperature, pressure, density, speed of sound and viscosity at ``z_m`` (geometric, m).

        Raises ValueError outside ``[min_altitude_m, max_altitude_m]``.
        """
        if not (self.min_altitude_m <= z_m <= self.max_altitude_m):
            raise ValueError(
                f"altitude must be between {self.min_altitude_m:g} and {self.max_altitude_m:g} m"
                f" for the {self.name} atmosphere, got {z_m!r}"
            )
        h = geopotential(z_m)
        r = self.gas_constant
        t, p = _layer_state(self.layers[self.layer_index(h)], h, r)
        return AirState(
            geometric_altitude_m=z_m,
            geopotential_altitude_m=h,
            temperature_K=t,
            pressure_Pa=p,
            density_kgpm3=p / (r * t),
            speed_of_sound_mps=math.sqrt(GAMMA * r * t),
            viscosity_Pas=SUTHERLAND_BETA * t**1.5 / (t + SUTHERLAND_S),
        )


def _standard_layers(gas_constant: float) -> tuple[Layer, ...]:
    """USSA76 below 84.852 km': base temperatures and pressures follow from the lapse rates."""
    bases = (0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0)
    lapses = (-0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002)
    layers = [Layer(0.0, lapses[0], 288.15, 101325.0)]
    for base, lapse in zip(bases[1:], lapses[1:], strict=True):
        t, p = _layer_state(layers[-1], base, gas_constant)
        layers.append(Layer(base, lapse, t, p))
    return tuple(layers)


USSA76_GAS_CONSTANT = 8314.32 / 28.9644
"""R*/M0 of USSA76, J/(kg*K) (287.053)."""
USSA76_TOP_GEOPOTENTIAL = 84852.0
"""Top of the layered model, m' (86 km geometric)."""

USSA76 = AtmosphereModel(
    name="USSA76",
    gas_constant=USSA76_GAS_CONSTANT,
    layers=_standard_layers(USSA76_GAS_CONSTANT),
    min_altitude_m=-5000.0,
    max_altitude_m=86000.0,
)
"""The published U.S. Standard Atmosphere 1976, -5 km to 86 km geometric."""

BOOK = AtmosphereModel(
    name="book",
    gas_constant=287.1,
    layers=(
        Layer(0.0, -0.0065, 288.15, 101325.0),
        Layer(11000.0, 0.0, 216.65, 22631.9),
        Layer(20000.0, 0.001, 216.65, 5474.8),
        Layer(32000.0, 0.0028, 228.65, 868.0),
        Layer(47000.0, 0.0, 270.65, 110.9),
        Layer(51000.0, -0.0028, 270.65, 66.9),
        Layer(71000.0, -0.002, 214.65, 3.96),
        Layer(84000.0, 0.0, 186.9, 0.373),
    ),
    min_altitude_m=-EARTH_RADIUS / 2.0,
    max_altitude_m=math.inf,
    first_layer_inclusive=True,
)
"""The book's USatm76 as coded (see the module docstring for how it differs)."""


def atmosphere(z_m: float, *, book: bool = False) -> AirState:
    """The air at geometric altitude ``z_m`` (m): USSA76, or the book's variant if ``book``."""
    if not math.isfinite(z_m):
        raise ValueError(f"altitude must be a finite number of metres, got {z_m!r}")
    return (BOOK if book else USSA76).at(z_m)
