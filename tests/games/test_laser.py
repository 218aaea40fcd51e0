"""Laser: the book's dwell and hit box, and the Gaussian beam."""

from __future__ import annotations

import math

import pytest

from games.engine.loop import Session
from games.laser.model import Laser
from physics import laser

from . import labbot


def test_the_book_laser_resets_its_dwell_on_a_miss_and_kills_at_6842_ms() -> None:
    session = Session(Laser({"book": True}), 0)
    g = session.game
    assert isinstance(g, Laser)
    assert g.t_kill == pytest.approx(6.842, abs=5e-4)

    def aim(dy: float) -> None:
        x, y = g.drone(ahead=g.dt)
        session.tick([("aim_x", max(x, 0.0)), ("aim_y", y + dy)])
    session.tick([("fire", True)])
    for _ in range(30):
        aim(10.0)  # the hit box's middle, 10 px above the drawn plane
    assert g.dose == pytest.approx(30 * g.dt)
    aim(-8.0)  # on the drawn plane but under the hit box: a miss
    assert g.dose == 0.0
    n = 0
    while g.downed == 0:
        aim(10.0)
        n += 1
    assert n == math.floor(g.t_kill / g.dt) + 1  # the dwell must exceed the kill time


def test_the_gaussian_laser_kills_in_half_the_time_on_centre() -> None:
    session = Session(Laser(), 0)
    g = session.game
    assert isinstance(g, Laser)
    session.tick([("fire", True)])
    n = 0
    while g.downed == 0:
        x, y = g.drone(ahead=g.dt)
        session.tick([("aim_x", max(x, 0.0)), ("aim_y", y)])
        n += 1
    assert n == math.ceil(laser.gaussian_kill_time(absorption=0.75) / g.dt - 1e-9)


def test_the_bot_reaches_its_goal() -> None:
    session = Session(Laser(), 1)
    labbot.GOLDENS["laser"][1](session)
    g = session.game
    assert isinstance(g, Laser)
    assert g.finished and g.downed == 5, g.summary()
