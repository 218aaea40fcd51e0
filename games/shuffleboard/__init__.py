"""Shuffleboard, chapter 3's sliding friction on a table whose pucks knock each other."""

from .model import Shuffleboard
from .view import ShuffleboardView

GAME = Shuffleboard
VIEW = ShuffleboardView
