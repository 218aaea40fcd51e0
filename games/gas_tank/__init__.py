"""Gas tank, chapter 12's heat conducted through a wall until the gasoline ignites."""

from .model import GasTank
from .view import GasTankView

GAME = GasTank
VIEW = GasTankView
