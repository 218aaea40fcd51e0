"""Headless pygame: SDL's dummy video and audio drivers, for tests, CI and replays."""

from __future__ import annotations

import os


def init_headless() -> None:
    """Select the dummy drivers (unless already chosen) and initialise pygame's fonts."""
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
    import pygame

    if not pygame.font.get_init():
        pygame.font.init()
