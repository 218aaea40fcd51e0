"""Golf: chapter 7's club impact and golf-ball flight, with bounce, roll and putting."""

from .model import Golf
from .view import GolfView

GAME = Golf
VIEW = GolfView
