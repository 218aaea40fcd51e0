"""Monte Carlo pi, chapter 15's PiEstimator, with its 1/sqrt(N) band."""

from .model import MonteCarloPi
from .view import PiView

GAME = MonteCarloPi
VIEW = PiView
