"""Speedboat: chapter 9's planing hull round a buoy course, a time trial against a ghost."""

from .model import Speedboat
from .view import SpeedboatView

GAME = Speedboat
VIEW = SpeedboatView
