"""Golf courses: data files in ``assets/courses/NAME.json``, read strictly.

A hole is laid along its centre line, x from the tee toward the green, y
lateral (+y to the left of a golfer facing +x), z up. Its ground height
varies along x only (the ``profile`` polyline); what the ground *is* at a
point comes from ``regions``, checked last to first, over a base of fairway
within ``fairway_half_width`` of the centre line and rough outside it::

    {"name": "Meadow", "holes": [{
        "name": "The Brook", "par": 4, "wind": [2.0, -1.0],
        "profile": [[-20, 0], [0, 0], [200, 3], [420, 2]],
        "fairway_half_width": 18, "out_of_bounds_y": 45,
        "regions": [{"ground": "tee", "x": [-4, 4]},
                    {"ground": "water", "x": [150, 170]},
                    {"ground": "bunker", "circle": [330, 10, 6]},
                    {"ground": "green", "circle": [360, 0, 14]}],
        "pin": [362, 2], "green_slope": [0.01, -0.012]}]}

``x`` bands cross the whole hole; ``circle`` is ``[cx, cy, r]``. Grounds are
physics.golf.GROUNDS (tee, fairway, rough, green, bunker, water). The ball is
out of bounds beyond ``out_of_bounds_y`` or off either end of the profile.
"""

from __future__ import annotations

import bisect
import itertools
import json
import math
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

from games.engine.assets import asset_dir
from physics.golf import GROUNDS


@dataclass(frozen=True)
class Region:
    ground: str
    x_band: tuple[float, float] | None = None
    circle: tuple[float, float, float] | None = None

    def contains(self, x: float, y: float) -> bool:
        if self.x_band is not None:
            return self.x_band[0] <= x <= self.x_band[1]
        assert self.circle is not None
        cx, cy, r = self.circle
        return (x - cx) ** 2 + (y - cy) ** 2 <= r * r


@dataclass(frozen=True)
class Hole:
    name: str
    par: int
    wind: tuple[float, float]
    profile: tuple[tuple[float, float], ...]
    fairway_half_width: float
    out_of_bounds_y: float
    regions: tuple[Region, ...]
    pin: tuple[float, float]
    green_slope: tuple[float, float]

    @property
    def x_min(self) -> float:
        return self.profile[0][0]

    @property
    def x_max(self) -> float:
        return self.profile[-1][0]

    @cached_property
    def _xs(self) -> tuple[float, ...]:
        return tuple(x for x, _ in self.profile)

    def _segment(self, x: float) -> int:
        """Index j of the profile segment [x_j, x_j+1] that holds x (the ends clamp)."""
        return min(max(bisect.bisect_right(self._xs, x) - 1, 0), len(self.profile) - 2)

    def height(self, x: float) -> float:
        """Ground height (m) at x: the profile interpolated linearly, flat beyond its ends."""
        if x <= self.profile[0][0]:
            return self.profile[0][1]
        if x >= self.profile[-1][0]:
            return self.profile[-1][1]
        j = self._segment(x)
        (x0, z0), (x1, z1) = self.profile[j], self.profile[j + 1]
        return (z1 - z0) / (x1 - x0) * (x - x0) + z0

    def gradient_x(self, x: float) -> float:
        """dz/dx of the profile at x (0 beyond its ends)."""
        if not self.profile[0][0] <= x <= self.profile[-1][0]:
            return 0.0
        j = self._segment(x)
        (x0, z0), (x1, z1) = self.profile[j], self.profile[j + 1]
        return (z1 - z0) / (x1 - x0)

    def ground_at(self, x: float, y: float) -> str:
        for region in reversed(self.regions):
            if region.contains(x, y):
                return region.ground
        return "fairway" if abs(y) <= self.fairway_half_width else "rough"

    def out_of_bounds(self, x: float, y: float) -> bool:
        return abs(y) > self.out_of_bounds_y or not self.x_min <= x <= self.x_max

    def slope_at(self, x: float, y: float, ground: str | None = None) -> tuple[float, float]:
        """Gradient (dz/dx, dz/dy) a rolling ball feels: the profile, plus the green's tilt.

        ``ground`` is ``ground_at(x, y)`` when the caller already has it.
        """
        gx, gy = self.gradient_x(x), 0.0
        if (ground or self.ground_at(x, y)) == "green":
            gx += self.green_slope[0]
            gy += self.green_slope[1]
        return gx, gy

    @property
    def green(self) -> Region:
        return next(r for r in reversed(self.regions) if r.ground == "green")

    @property
    def length_m(self) -> float:
        return math.hypot(*self.pin)


@dataclass(frozen=True)
class Course:
    name: str
    holes: tuple[Hole, ...]

    @property
    def par(self) -> int:
        return sum(h.par for h in self.holes)


def _number(data: dict[str, Any], key: str, where: str) -> float:
    value = data.get(key)
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ValueError(f"{where}.{key} must be a number, got {value!r}")
    return float(value)


def _pair(value: object, where: str, size: int = 2) -> tuple[float, ...]:
    if (not isinstance(value, list) or len(value) != size
            or not all(isinstance(v, int | float) and not isinstance(v, bool) for v in value)):
        raise ValueError(f"{where} must be a list of {size} numbers, got {value!r}")
    return tuple(float(v) for v in value)


def parse_hole(data: object, where: str) -> Hole:
    if not isinstance(data, dict):
        raise ValueError(f"{where} must be an object")
    name = data.get("name")
    if not isinstance(name, str):
        raise ValueError(f"{where}.name must be a string")
    par = data.get("par")
    if not isinstance(par, int) or isinstance(par, bool) or not 3 <= par <= 6:
        raise ValueError(f"{where}.par must be an integer from 3 to 6, got {par!r}")
    profile_raw = data.get("profile")
    if not isinstance(profile_raw, list) or len(profile_raw) < 2:
        raise ValueError(f"{where}.profile must list at least two [x, z] points")
    profile = tuple(_pair(p, f"{where}.profile[{i}]") for i, p in enumerate(profile_raw))
    if any(b[0] <= a[0] for a, b in itertools.pairwise(profile)):
        raise ValueError(f"{where}.profile x values must increase")
    regions = []
    for i, r in enumerate(data.get("regions", [])):
        rw = f"{where}.regions[{i}]"
        if not isinstance(r, dict) or r.get("ground") not in GROUNDS:
            raise ValueError(f"{rw}.ground must be one of {', '.join(GROUNDS)}")
        if "x" in r:
            regions.append(Region(r["ground"], x_band=_pair(r["x"], f"{rw}.x")))  # type: ignore[arg-type]
        elif "circle" in r:
            regions.append(Region(r["ground"], circle=_pair(r["circle"], f"{rw}.circle", 3)))  # type: ignore[arg-type]
        else:
            raise ValueError(f"{rw} needs an 'x' band or a 'circle'")
    hole = Hole(
        name=name, par=par,
        wind=_pair(data.get("wind", [0, 0]), f"{where}.wind"),  # type: ignore[arg-type]
        profile=profile,  # type: ignore[arg-type]
        fairway_half_width=_number(data, "fairway_half_width", where),
        out_of_bounds_y=_number(data, "out_of_bounds_y", where),
        regions=tuple(regions),
        pin=_pair(data.get("pin"), f"{where}.pin"),  # type: ignore[arg-type]
        green_slope=_pair(data.get("green_slope", [0, 0]), f"{where}.green_slope"),  # type: ignore[arg-type]
    )
    if not any(r.ground == "green" for r in hole.regions):
        raise ValueError(f"{where} has no green region")
    if hole.ground_at(*hole.pin) != "green":
        raise ValueError(f"{where}.pin must lie on the green")
    if not hole.x_min < hole.pin[0] < hole.x_max or not hole.x_min < 0.0:
        raise ValueError(f"{where}: the profile must run from behind the tee (x < 0) past the pin")
    return hole


def load_course(name: str) -> Course:
    """Read ``assets/courses/NAME.json``; ValueError naming what is wrong."""
    path = Path(asset_dir()) / "courses" / f"{name}.json"
    if not path.exists():
        known = ", ".join(sorted(p.stem for p in path.parent.glob("*.json")))
        raise ValueError(f"no course {name!r} (courses: {known})")
    data = json.loads(path.read_text(encoding="utf-8"))
    if not isinstance(data, dict) or not isinstance(data.get("holes"), list) or not data["holes"]:
        raise ValueError(f"{path}: must be an object with a non-empty 'holes' list")
    holes = tuple(parse_hole(h, f"{path.name}: holes[{i}]") for i, h in enumerate(data["holes"]))
    return Course(str(data.get("name", name)), holes)
