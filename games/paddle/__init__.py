"""Paddle: chapter 6's collisions as a breakout game (and the book's PaddleGame in classic.py)."""

from .classic_game import ClassicPaddleGame, ClassicPaddleView
from .model import PaddleGame
from .view import PaddleView

GAME = PaddleGame
VIEW = PaddleView
CLASSIC_GAME = ClassicPaddleGame
CLASSIC_VIEW = ClassicPaddleView
