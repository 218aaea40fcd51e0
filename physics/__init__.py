"""The book's physics models, ported to Python + numpy (no pygame, no pymunk).

One module a model; each can be copied on its own (with ``ode.py`` at most).
See README.md for the list and ``python -m physics --help`` for the calculator.
"""
