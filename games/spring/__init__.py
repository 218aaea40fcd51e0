"""Spring, chapter 4's RK4 on a damped spring with gravity, against its exact solution."""

from .model import SpringGame
from .view import SpringView

GAME = SpringGame
VIEW = SpringView
