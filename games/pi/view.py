"""Monte Carlo pi, drawn: the square with its circle and the newest points, and the
estimate against N (log scale) inside its one-standard-error band."""

from __future__ import annotations

import math

import numpy as np
import pygame

from games.engine import layout
from games.engine import widgets as w
from games.engine.game import View
from physics.montecarlo import pi_band

from .model import ROUNDS, MonteCarloPi


class PiView(View):
    game: MonteCarloPi
    _image: tuple[tuple[int, int], pygame.Surface, int] | None = None
    """(size and round, the square with its points, the points drawn on it)"""

    def _square(self, side: int) -> pygame.Surface:
        """The square with every point: a new point is drawn once, onto the kept image."""
        g = self.game
        key = (side, g.seed_round)
        if self._image is None or self._image[0] != key or self._image[2] > g.n:
            image = pygame.Surface((side, side))
            image.fill((240, 240, 235))
            pygame.draw.circle(image, (200, 200, 220), (side / 2, side / 2), side / 2, 2)
            self._image = key, image, 0
        _, image, drawn = self._image
        for x, y, hit in g.points[drawn:]:
            image.fill((220, 50, 50) if hit else (40, 90, 200),
                       (int(x * side), int((1.0 - y) * side), 2, 2))
        self._image = key, image, g.n
        return image

    def draw(self, surface: pygame.Surface, alpha: float = 1.0) -> None:
        g, (width, height) = self.game, surface.get_size()
        surface.fill((25, 25, 35))
        box = w.panel(surface, [f"round {min(g.round + 1, ROUNDS)} of {ROUNDS}   score {g.score}",
                          f"points {g.n}   inside {g.inside}   pi ~ {g.estimate:.5f}",
                          f"standard error {g.band:.5f}   off by {g.estimate - math.pi:+.5f}",
                          f"last: {g.last or '-'}"], (10, 10), title=g.title)
        top = self.banner_under(box, height)
        side = min(width // 2 - 20, height - top - w.px(30))
        surface.blit(self._square(side), (10, top))
        plot = pygame.Rect(width // 2 + 10, top, width // 2 - 30, side)
        layout.claim(surface, plot)
        pygame.draw.rect(surface, (245, 245, 240), plot)
        lo, hi, span = 2.6, 3.7, math.log10(20_000)

        def at(n: float, v: float) -> tuple[float, float]:
            return (plot.left + math.log10(max(n, 1)) / span * plot.width,
                    plot.bottom - (min(max(v, lo), hi) - lo) / (hi - lo) * plot.height)
        ns = np.logspace(0, span, 60)
        band = [at(n, math.pi + pi_band(n)) for n in ns] + [
            at(n, math.pi - pi_band(n)) for n in ns[::-1]]
        pygame.draw.polygon(surface, (200, 220, 240), band)
        pygame.draw.line(surface, (40, 160, 60), at(1, math.pi), at(20_000, math.pi), 2)
        if len(g.path) > 1:
            pygame.draw.lines(surface, (200, 40, 40), False, [at(n, v) for n, v in g.path], 2)
        w.text(surface, "the estimate (red) against N, log scale; band: +-1 standard error",
               (plot.left, plot.bottom + 6), 15)
