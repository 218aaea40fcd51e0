"""Shuffleboard: the exact slide, the knocks and the book's stop beside them."""

from __future__ import annotations

import pytest

from games.engine.loop import Session
from games.shuffleboard.model import Shuffleboard
from physics import newton

from . import labbot
from .labbot import tick


def test_a_lone_puck_stops_where_the_exact_slide_does_and_a_knock_is_the_impulse() -> None:
    """A puck slid alone stops at v0^2/(2 mu g) (the book's program a little short of it);
    the same slide again meets it head-on: pymunk's sweep puts them 2 radii apart, and
    collision.py's impulse (e 0.8) leaves the struck puck 9 times the shooter's speed,
    (1 + e)/(1 - e), their momentum the shooter's at contact."""
    session = Session(Shuffleboard(), 0)
    g = session.game
    assert isinstance(g, Shuffleboard)
    tick(session, [("shoot", None)], 30)
    tick(session, [("shoot", None)])
    v0 = g.v0
    while g.moving:
        tick(session)
    assert g.pucks[0][0] == pytest.approx(newton.slide_exact(0.5, v0).x, abs=1e-9)
    assert g.pucks[0][1] == 0.0 and g.book_x == newton.shuffleboard(0.5, v0).x < g.pucks[0][0]
    tick(session, [("shoot", None)], 30)  # the same slide again: it meets the first puck
    tick(session, [("shoot", None)])
    before = g.pucks[1][2]
    while g.knocks == 0:
        before = g.pucks[1][2]
        tick(session)
    (x0, y0, u0, w0), (x1, y1, u1, w1) = g.pucks
    assert (y0, w0, y1, w1) == (0.0, 0.0, 0.0, 0.0)
    assert x0 - x1 == pytest.approx(2 * newton.PUCK_RADIUS, abs=1e-6)
    assert u0 / u1 == pytest.approx((1 + newton.PUCK_E) / (1 - newton.PUCK_E), rel=1e-9)
    assert before - 0.5 * 9.81 * g.dt <= u0 + u1 <= before


def test_the_bot_reaches_its_goal() -> None:
    session = Session(Shuffleboard(), 1)
    labbot.GOLDENS["shuffleboard"][1](session)
    g = session.game
    assert isinstance(g, Shuffleboard)
    assert g.finished and g.score >= 15, g.summary()
