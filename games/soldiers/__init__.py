"""Soldiers, chapter 15's random speeds from an inverse normal."""

from .model import Soldiers
from .view import SoldiersView

GAME = Soldiers
VIEW = SoldiersView
