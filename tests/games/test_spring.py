"""Spring: RK4 beside the exact solution, and the book's Reset."""

from __future__ import annotations

import numpy as np

from games.engine.loop import Session
from games.spring.model import SpringGame
from physics.ode import rk4_step

from . import labbot
from .labbot import tick


def test_the_spring_is_rk4_beside_the_exact_solution() -> None:
    session = Session(SpringGame(), 4)
    g = session.game
    assert isinstance(g, SpringGame)
    model, x0 = g.model, g.x0
    tick(session, [("release", None)], 40)
    q = np.array([0.0, x0])
    for i in range(40):
        q = rk4_step(model.rhs, i * g.dt, q, g.dt)
    assert g.q is not None and np.array_equal(g.q, q)
    t, x, exact = g.trace[-1]
    assert x == float(q[1]) and exact == model.exact(t, x0)[1]
    assert abs(x - exact) < 1e-4


def test_the_book_springs_reset_puts_x_back_and_keeps_v() -> None:
    """SpringSimulator: 1 kg, 0.5 kg/s, 20 N/m from 0.4 m; Reset sets x only."""
    session = Session(SpringGame({"book": True}), 0)
    g = session.game
    assert isinstance(g, SpringGame)
    assert (g.model.mass, g.model.damping, g.model.stiffness, g.x0) == (1.0, 0.5, 20.0, 0.4)
    tick(session, None, 10)
    assert g.q is not None
    v = float(g.q[0])
    assert v != 0.0
    session.tick([("release", None)])  # Reset, then this tick's step from (v kept, 0.4)
    expected = rk4_step(g.model.rhs, 0.0, np.array([v, 0.4]), g.dt)
    assert np.array_equal(g.q, expected)


def test_the_bot_reaches_its_goal() -> None:
    session = Session(SpringGame(), 1)
    labbot.GOLDENS["spring"][1](session)
    g = session.game
    assert isinstance(g, SpringGame)
    assert g.finished and g.total < 8.0, g.summary()
