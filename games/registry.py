"""The games that `python -m games` knows, by the name used on the command line."""

from __future__ import annotations

from .drag_race import GAME as DRAG_RACE
from .drag_race import VIEW as DRAG_RACE_VIEW
from .engine.game import Game, View
from .free_throw import GAME as FREE_THROW
from .free_throw import VIEW as FREE_THROW_VIEW
from .golf import GAME as GOLF
from .golf import VIEW as GOLF_VIEW
from .paddle import CLASSIC_GAME, CLASSIC_VIEW
from .paddle import GAME as PADDLE
from .paddle import VIEW as PADDLE_VIEW
from .projectile import GAME as PROJECTILE
from .projectile import VIEW as PROJECTILE_VIEW
from .rocket import GAME as ROCKET
from .rocket import VIEW as ROCKET_VIEW
from .speedboat import GAME as SPEEDBOAT
from .speedboat import VIEW as SPEEDBOAT_VIEW

GAMES: dict[str, tuple[type[Game], type[View]]] = {
    GOLF.name: (GOLF, GOLF_VIEW),
    PROJECTILE.name: (PROJECTILE, PROJECTILE_VIEW),
    FREE_THROW.name: (FREE_THROW, FREE_THROW_VIEW),
    DRAG_RACE.name: (DRAG_RACE, DRAG_RACE_VIEW),
    ROCKET.name: (ROCKET, ROCKET_VIEW),
    SPEEDBOAT.name: (SPEEDBOAT, SPEEDBOAT_VIEW),
    PADDLE.name: (PADDLE, PADDLE_VIEW),
    CLASSIC_GAME.name: (CLASSIC_GAME, CLASSIC_VIEW),
}


def lookup(name: str) -> tuple[type[Game], type[View]] | None:
    """The (game, view) classes registered as ``name``, or None."""
    return GAMES.get(name)
