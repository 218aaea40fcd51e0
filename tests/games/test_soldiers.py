"""Soldiers: the book's rows, Reset's, and the capped formula."""

from __future__ import annotations

from games.engine.loop import Session
from games.soldiers.model import Soldiers, rows

from . import labbot
from .labbot import tick


def test_the_soldiers_rows_and_draws() -> None:
    """The book's rows and Reset's; twenty draws a march; the book's speeds capped at
    +2.5155 sd, the fixed ones not."""
    assert rows(False)[0] == [15.0, 10.0] and rows(False)[15] == [20.0, 20.0]
    assert rows(True)[0] == [5.0, 10.0] and rows(True)[15] == [10.0, 20.0]
    highest = []
    for book in (False, True):
        session = Session(Soldiers({"book": book}), 6)
        g = session.game
        assert isinstance(g, Soldiers)
        for _ in range(2):
            tick(session, [("march", None)], 200)
        assert len(g.speeds) == 2 * 20 * 30 and g.round == 2
        assert g.men == rows(book)  # lined up again: the book's Reset rows, 10 px left
        highest.append(max(g.speeds))
    assert highest[1] < 5.0 + 2.5156 < highest[0]


def test_the_bot_reaches_its_goal() -> None:
    session = Session(Soldiers(), 1)
    labbot.GOLDENS["soldiers"][1](session)
    g = session.game
    assert isinstance(g, Soldiers)
    assert g.finished and g.score >= 25, g.summary()
