"""Monte Carlo pi: the estimator's draws and the book's 10 points."""

from __future__ import annotations

import math

from games.engine.loop import Session
from games.pi.model import MonteCarloPi
from physics import montecarlo

from . import labbot
from .labbot import tick


def test_pi_draws_what_the_estimator_draws() -> None:
    session = Session(MonteCarloPi(), 9)
    g = session.game
    assert isinstance(g, MonteCarloPi)
    tick(session, [("rain", None)], 40)
    e = montecarlo.estimate_pi(g.n, g.seed_round)
    assert g.n == 40 * 25 and (g.inside, g.estimate) == (e.inside, e.estimate)
    assert g.band == montecarlo.pi_band(g.n)
    book = Session(MonteCarloPi({"book": True}), 9)
    b = book.game
    assert isinstance(b, MonteCarloPi)
    seed = b.seed_round
    tick(book, [("rain", None)], 12)
    error = abs(montecarlo.estimate_pi(10, seed).estimate - math.pi)
    points = max(0, round(100 - 1000 * error - 10 / 500))
    assert b.round == 1 and b.score == points and b.last is not None
    assert b.last.endswith(f"from 10 points: {points}")


def test_the_bot_reaches_its_goal() -> None:
    session = Session(MonteCarloPi(), 1)
    labbot.GOLDENS["pi"][1](session)
    g = session.game
    assert isinstance(g, MonteCarloPi)
    assert g.finished and g.score >= 200, g.summary()
