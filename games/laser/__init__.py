"""Laser, chapter 14's dwell time: hold a beam on a drone until it fails."""

from .model import Laser
from .view import LaserView

GAME = Laser
VIEW = LaserView
