"""Bean bag: the toss is physics/kinematics.py's cornhole."""

from __future__ import annotations

import math

import pytest

from games.beanbag.model import BeanBag
from games.engine.loop import Session
from physics import kinematics

from . import labbot
from .labbot import tick


def test_a_bag_flies_and_slides_as_the_cornhole_model_says() -> None:
    session = Session(BeanBag(), 0)
    g = session.game
    assert isinstance(g, BeanBag)
    tick(session, [("toss", None)], 25)
    tick(session, [("toss", None)])
    bag = g.bag
    assert bag is not None
    v = 6.0 + 25 * g.dt / g.meter.rise_s * 6.0
    a = math.radians(40.0)
    assert (bag.vx, bag.vz) == pytest.approx((v * math.cos(a), v * math.sin(a)))
    assert bag == kinematics.cornhole(bag.vx, bag.vz)
    while g.bag is not None:
        tick(session)
    assert g.points == bag.points and g.rests == [bag.at(math.inf)]


def test_the_bot_reaches_its_goal() -> None:
    session = Session(BeanBag(), 1)
    labbot.GOLDENS["beanbag"][1](session)
    g = session.game
    assert isinstance(g, BeanBag)
    assert g.finished and g.points >= 16, g.summary()
