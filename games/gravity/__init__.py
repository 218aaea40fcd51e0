"""Gravity drop, chapter 3's GravityGame: drop a ball into a moving box on three planets."""

from .model import GravityDrop
from .view import GravityView

GAME = GravityDrop
VIEW = GravityView
