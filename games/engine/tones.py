"""Synthesised sounds as data: a game declares the tone of each of its events.

No pygame here: :func:`samples` turns a :class:`Tone` into 16-bit samples
with numpy; ``assets.Sounds`` plays them when there is an audio device.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SAMPLE_RATE = 22050


@dataclass(frozen=True)
class Tone:
    """A short sound: a sine at ``freq`` Hz (swept by ``sweep`` Hz/s), mixed with ``noise``
    (0-1) of white noise, ``seconds`` long, at ``volume`` (0-1), with a quick attack and an
    exponential decay."""

    freq: float
    seconds: float
    volume: float
    noise: float = 0.0
    sweep: float = 0.0

    def __post_init__(self) -> None:
        if not (self.freq > 0 and 0 < self.seconds <= 5 and 0 <= self.volume <= 1
                and 0 <= self.noise <= 1):
            raise ValueError(f"bad tone {self!r}: freq > 0, seconds in (0, 5], volume and noise"
                             " in [0, 1]")


def samples(tone: Tone) -> np.ndarray:
    """The tone as mono int16 samples at SAMPLE_RATE (the noise seeded by the frequency)."""
    n = int(SAMPLE_RATE * tone.seconds)
    t = np.arange(n) / SAMPLE_RATE
    phase = 2 * np.pi * (tone.freq * t + 0.5 * tone.sweep * t * t)
    rng = np.random.default_rng(int(tone.freq))
    wave = (1 - tone.noise) * np.sin(phase) + tone.noise * rng.uniform(-1, 1, n)
    envelope = np.minimum(1.0, t / 0.005) * np.exp(-t * 6.0 / tone.seconds)
    out: np.ndarray = (wave * envelope * tone.volume * 32767).astype(np.int16)
    return out
