"""Reading a user's data file field by field (courses, level sets, and the stage and motor
files to come): every value's type, finiteness and range, and unknown keys, checked, so a
bad file is one line naming the file, the field and the problem."""

from __future__ import annotations

import math
import re
from collections.abc import Collection, Sequence
from typing import Any

from .settings import shown

NAME = re.compile(r"[A-Za-z0-9_-]{1,64}")
"""A data file's name: letters, digits, - and _ (no paths)."""


def plain_name(name: object, what: str) -> str:
    """``name`` if it is a plain name (not a path); ValueError otherwise."""
    if not isinstance(name, str) or not NAME.fullmatch(name):
        raise ValueError(f"{what} must be a plain name (letters, digits, - and _, at most 64),"
                         f" got {shown(name)}")
    return name


def obj(value: object, where: str, required: Collection[str] = (),
        optional: Collection[str] = ()) -> dict[str, Any]:
    """``value`` as an object with these keys (all of ``required``, any of ``optional``)."""
    if not isinstance(value, dict):
        raise ValueError(f"{where} must be an object, got {_kind(value)}")
    for key in value:
        if key not in required and key not in optional:
            known = ", ".join(sorted({*required, *optional}))
            raise ValueError(f"{where}: unknown key {shown(key)} (known: {known})")
    for key in required:
        if key not in value:
            raise ValueError(f"{where}: missing {key!r}")
    return value


def array(value: object, where: str, low: int = 0, high: int = 10_000) -> list[Any]:
    """``value`` as a list of ``low`` to ``high`` items."""
    if not isinstance(value, list):
        raise ValueError(f"{where} must be a list, got {_kind(value)}")
    if not low <= len(value) <= high:
        raise ValueError(f"{where} must have {low} to {high} items, got {len(value)}")
    return value


def number(value: object, where: str, low: float = -math.inf, high: float = math.inf,
           integer: bool = False) -> float:
    """``value`` as a finite number in [low, high] (an integer if asked)."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(f"{where} must be a number, got {_kind(value)}")
    if isinstance(value, int) and not -2**53 <= value <= 2**53:
        raise ValueError(f"{where} is too large: {shown(value)}")
    if not math.isfinite(value):
        raise ValueError(f"{where} must be finite, got {value!r}")
    if integer and not float(value).is_integer():
        raise ValueError(f"{where} must be an integer, got {value!r}")
    if not low <= value <= high:
        raise ValueError(f"{where} must be in [{low:g}, {high:g}], got {value!r}")
    return float(value)


def numbers(value: object, where: str, size: int, low: float = -math.inf,
            high: float = math.inf) -> tuple[float, ...]:
    """``value`` as a list of ``size`` finite numbers in [low, high]."""
    items = array(value, where, size, size)
    return tuple(number(v, f"{where}[{i}]", low, high) for i, v in enumerate(items))


def text(value: object, where: str, high: int = 60) -> str:
    """``value`` as a non-empty string of at most ``high`` characters."""
    if not isinstance(value, str) or not value.strip():
        raise ValueError(f"{where} must be a non-empty string, got {_kind(value)}")
    if len(value) > high:
        raise ValueError(f"{where} must be at most {high} characters, got {len(value)}")
    return value


def choice(value: object, where: str, options: Sequence[str]) -> str:
    """``value`` as one of ``options``."""
    if not isinstance(value, str) or value not in options:
        raise ValueError(f"{where} must be one of {', '.join(options)}, got {shown(value)}")
    return value


def _kind(value: object) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return f"{str(value).lower()}"
    if isinstance(value, dict):
        return "an object"
    if isinstance(value, list):
        return "a list"
    return shown(value)
