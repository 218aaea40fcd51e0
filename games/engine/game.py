"""The game contract: rules that know nothing of drawing, events or the wall clock.

A game subclasses :class:`Game` and declares:

* ``name`` (used on the command line), ``title`` and a one-line ``description``;
* ``dt``, its fixed physics tick in seconds;
* ``commands``, the :class:`CommandSpec` list it understands;
* ``defaults``, its settings and their default values (the type of each
  default is the type a replay's setting must have).

and implements :meth:`Game.reset`, :meth:`Game.step`, :meth:`Game.summary`
and :meth:`Game.state_values` (the numbers its physics state is made of;
:meth:`Game.digest` hashes them). Its view, a :class:`View` subclass, draws
a state onto any ``pygame.Surface``.
"""

from __future__ import annotations

import hashlib
import math
import struct
from abc import ABC, abstractmethod
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, ClassVar

from .commands import RESTART, Command, CommandSpec

if TYPE_CHECKING:
    import pygame

Setting = bool | int | float | str


class Game(ABC):
    """Base class of every game's state and rules."""

    name: ClassVar[str]
    title: ClassVar[str]
    description: ClassVar[str]
    dt: ClassVar[float]
    commands: ClassVar[tuple[CommandSpec, ...]]
    defaults: ClassVar[Mapping[str, Setting]] = {}

    def __init__(self, settings: Mapping[str, object] | None = None) -> None:
        self.settings: dict[str, Setting] = self.check_settings(settings or {})
        self.seed = 0
        self.ticks = 0
        """Ticks since reset; each game's step counts them."""
        self.events: list[str] = []
        """What happened during the last step ("fire", "land"...), for sounds and banners."""
        self.message = ""
        """The latest thing to tell the player, and the tick it was said on (for a banner)."""
        self.message_tick = 0

    def say(self, message: str) -> None:
        """Tell the player ``message`` now (the view shows it as a fading banner)."""
        self.message = message
        self.message_tick = self.ticks

    @classmethod
    def check_settings(cls, settings: Mapping[str, object]) -> dict[str, Setting]:
        """Defaults overridden by ``settings``; ValueError naming an unknown or mistyped key."""
        out = dict(cls.defaults)
        for key, value in settings.items():
            if key not in cls.defaults:
                known = ", ".join(sorted(cls.defaults)) or "none"
                raise ValueError(f"unknown setting {key!r} for game {cls.name} (known: {known})")
            want = type(cls.defaults[key])
            ok = isinstance(value, want) and not (want is not bool and isinstance(value, bool))
            if want is float and isinstance(value, int) and not isinstance(value, bool):
                value, ok = float(value), True
            if not ok:
                raise ValueError(f"setting {key!r} must be a {want.__name__}, got {value!r}")
            assert isinstance(value, bool | int | float | str)
            out[key] = value
        return out

    @classmethod
    def spec(cls, name: str) -> CommandSpec | None:
        """The spec of command ``name`` (the game's, or the engine's ``restart``), or None."""
        if name == RESTART.name:
            return RESTART
        return next((c for c in cls.commands if c.name == name), None)

    @abstractmethod
    def reset(self, seed: int) -> None:
        """Start over; every random choice comes from a generator seeded with ``seed``."""

    @abstractmethod
    def step(self, commands: Sequence[Command], dt: float) -> None:
        """Apply this tick's commands, then advance the physics by ``dt`` seconds."""

    @abstractmethod
    def summary(self) -> dict[str, object]:
        """The outcome so far as a JSON-able dict (score, distances, times...)."""

    @abstractmethod
    def state_values(self) -> list[float]:
        """Every number of the physics state, in a fixed order (what :meth:`digest` hashes)."""

    def digest(self) -> str:
        """SHA-256 (first 16 hex digits) of :meth:`state_values` packed as IEEE doubles."""
        values = self.state_values()
        return hashlib.sha256(struct.pack(f"<{len(values)}d", *values)).hexdigest()[:16]

    def finite(self) -> bool:
        """True if the state and every number in the summary are finite."""
        return all(math.isfinite(v) for v in self.state_values()) and _finite(self.summary())


def _finite(value: object) -> bool:
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, Mapping):
        return all(_finite(v) for v in value.values())
    if isinstance(value, list | tuple):
        return all(_finite(v) for v in value)
    return True


class View(ABC):
    """Draws a game's state onto any surface; turns mouse events into commands."""

    def __init__(self, game: Game) -> None:
        self.game = game

    @abstractmethod
    def draw(self, surface: pygame.Surface, alpha: float = 1.0) -> None:
        """Draw the current state. ``alpha`` in [0, 1] is how far the clock is past the
        last tick, for interpolating between the previous and the current state."""

    def mouse_commands(self, event: pygame.event.Event,
                       surface: pygame.Surface) -> list[Command]:
        """Commands for a mouse event (none by default)."""
        return []
