"""Shuffleboard: the exact slide, the knocks and the book's stop beside them."""

from __future__ import annotations

import pytest

from games.engine.loop import Session
from games.shuffleboard.model import Shuffleboard
from physics import newton

from . import labbot
from .labbot import tick


def test_a_lone_puck_stops_where_the_exact_slide_does_and_a_knock_keeps_momentum() -> None:
    session = Session(Shuffleboard(), 0)
    g = session.game
    assert isinstance(g, Shuffleboard)
    tick(session, [("shoot", None)], 30)
    tick(session, [("shoot", None)])
    v0 = g.v0
    while g.moving:
        tick(session)
    assert g.pucks[0][0] == pytest.approx(newton.slide_exact(0.5, v0).x, abs=1e-9)
    assert g.pucks[0][1] == 0.0 and g.book_x == newton.shuffleboard(0.5, v0).x
    tick(session, [("shoot", None)], 30)  # the same slide again: it meets the first puck
    tick(session, [("shoot", None)])
    before = sum(p[2] for p in g.pucks)
    tick(session)
    while g.knocks == 0 and g.moving:
        before = sum(p[2] for p in g.pucks)
        tick(session)
    assert g.knocks >= 1
    # momentum along the table is the shooter's, less friction over the one step
    assert sum(p[2] for p in g.pucks) == pytest.approx(before - 0.5 * 9.81 * g.dt, abs=0.05)


def test_the_bot_reaches_its_goal() -> None:
    session = Session(Shuffleboard(), 1)
    labbot.GOLDENS["shuffleboard"][1](session)
    g = session.game
    assert isinstance(g, Shuffleboard)
    assert g.finished and g.score >= 15, g.summary()
