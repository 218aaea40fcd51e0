"""Fonts, images and sounds, loaded from ``assets/`` (installed as ``games.assets``).

* Fonts: the first ``assets/fonts/*.ttf`` if there is one, else pygame's
  bundled default font; cached per size.
* Images: ``assets/images/NAME.png``, cached.
* Sounds: synthesised at start-up with numpy (short tones and noise bursts),
  played through ``pygame.mixer`` when an audio device opens, silently off
  when none does.
"""

from __future__ import annotations

import importlib.resources
from functools import cache
from pathlib import Path

import numpy as np
import pygame

SAMPLE_RATE = 22050


def asset_dir() -> Path:
    """The folder of the ``games.assets`` package (``assets/`` in a checkout)."""
    return Path(str(importlib.resources.files("games.assets")))


@cache
def font(size: int, bold: bool = False) -> pygame.font.Font:
    if not pygame.font.get_init():
        pygame.font.init()
    fonts = sorted((asset_dir() / "fonts").glob("*.ttf"))
    f = pygame.font.Font(str(fonts[0]) if fonts else None, size)
    f.set_bold(bold)
    return f


@cache
def image(name: str) -> pygame.Surface:
    path = asset_dir() / "images" / f"{name}.png"
    if not path.exists():
        raise FileNotFoundError(f"no image {name!r} in {path.parent}")
    return pygame.image.load(str(path))


def _tone(freq: float, seconds: float, volume: float, noise: float = 0.0,
          sweep: float = 0.0) -> np.ndarray:
    n = int(SAMPLE_RATE * seconds)
    t = np.arange(n) / SAMPLE_RATE
    phase = 2 * np.pi * (freq * t + 0.5 * sweep * t * t)
    rng = np.random.default_rng(int(freq))
    wave = (1 - noise) * np.sin(phase) + noise * rng.uniform(-1, 1, n)
    envelope = np.minimum(1.0, t / 0.005) * np.exp(-t * 6.0 / seconds)
    samples: np.ndarray = (wave * envelope * volume * 32767).astype(np.int16)
    return samples


SOUNDS = {
    "fire": dict(freq=180.0, seconds=0.18, volume=0.5, noise=0.6, sweep=-400.0),
    "land": dict(freq=90.0, seconds=0.25, volume=0.6, noise=0.8),
    "hit": dict(freq=660.0, seconds=0.35, volume=0.4, sweep=600.0),
    "bounce": dict(freq=440.0, seconds=0.08, volume=0.4, noise=0.2),
    "swing": dict(freq=300.0, seconds=0.12, volume=0.4, noise=0.7, sweep=-800.0),
    "holed": dict(freq=520.0, seconds=0.5, volume=0.4, sweep=300.0),
    "water": dict(freq=120.0, seconds=0.4, volume=0.5, noise=0.9),
    "paddle": dict(freq=220.0, seconds=0.07, volume=0.5, noise=0.1),
    "wall": dict(freq=880.0, seconds=0.04, volume=0.25),
    "brick": dict(freq=660.0, seconds=0.06, volume=0.35, noise=0.2),
    "broken": dict(freq=330.0, seconds=0.15, volume=0.4, noise=0.6, sweep=-500.0),
    "power": dict(freq=440.0, seconds=0.3, volume=0.35, sweep=1200.0),
    "lost": dict(freq=300.0, seconds=0.5, volume=0.4, sweep=-400.0),
}


class Sounds:
    """Plays the synthesised sounds by name; does nothing when there is no audio."""

    def __init__(self) -> None:
        self._sounds: dict[str, pygame.mixer.Sound] = {}
        try:
            if not pygame.mixer.get_init():
                pygame.mixer.init(SAMPLE_RATE, -16, 1)
            mixer = pygame.mixer.get_init()
        except pygame.error:
            return
        if mixer is None:
            return
        channels = mixer[2]
        for name, params in SOUNDS.items():
            samples = _tone(**params)
            if channels > 1:
                samples = np.repeat(samples[:, None], channels, axis=1)
            self._sounds[name] = pygame.sndarray.make_sound(np.ascontiguousarray(samples))

    @property
    def enabled(self) -> bool:
        return bool(self._sounds)

    def play(self, name: str) -> None:
        sound = self._sounds.get(name)
        if sound is not None:
            sound.play()
