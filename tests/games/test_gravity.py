"""Gravity drop: the book's GravityGame, tick for tick."""

from __future__ import annotations

import pytest

from games.engine.loop import Session
from games.gravity.model import GravityDrop
from physics import newton

from . import labbot
from .labbot import tick


@pytest.mark.parametrize("wait", [0, 7, 30])
def test_gravity_drop_is_the_books_gravity_game(wait: int) -> None:
    session = Session(GravityDrop(), 2)
    g = session.game
    assert isinstance(g, GravityDrop)
    planet, speed = g.planet, g.box_speed
    tick(session, [("drop", None)], 1 + wait)
    tick(session, [("drop", None)])
    while g.play is not None:
        tick(session)
    book = newton.gravity_drop(newton.PLANETS[planet], speed, wait + 1)
    assert g.wins == int(book.win) and g.last == (f"fell {book.fall_time:.2f} s; the box at"
                                                  f" {book.box:.1f} px")


def test_the_bot_reaches_its_goal() -> None:
    session = Session(GravityDrop(), 1)
    labbot.GOLDENS["gravity"][1](session)
    g = session.game
    assert isinstance(g, GravityDrop)
    assert g.wins == 3, g.summary()
