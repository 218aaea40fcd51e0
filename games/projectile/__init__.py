"""Projectile range: the book's chapter 5 GolfGame 1-4 as one game."""

from .model import ProjectileRange
from .view import ProjectileView

GAME = ProjectileRange
VIEW = ProjectileView
