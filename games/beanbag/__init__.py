"""Bean bag, chapter 4's toss in closed form, onto a cornhole board."""

from .model import BeanBag
from .view import BeanBagView

GAME = BeanBag
VIEW = BeanBagView
