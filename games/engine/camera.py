"""Metres <-> pixels for one viewport: y (or z) up in the world, down on screen.

Only the camera knows that screen y points down. ``center`` is the world
point at the middle of ``rect``; ``scale`` is pixels per metre.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
import pygame

from physics.ode import FloatArray


class Camera:
    def __init__(self, rect: pygame.Rect, scale: float, center: tuple[float, float] = (0.0, 0.0),
                 ) -> None:
        if not scale > 0:
            raise ValueError(f"scale must be > 0 px/m, got {scale!r}")
        self.rect = pygame.Rect(rect)
        self.scale = scale
        self.center = center

    @classmethod
    def fit(cls, rect: pygame.Rect, left: float, bottom: float, right: float, top: float,
            margin: float = 0.05) -> Camera:
        """A camera that shows the world box [left, right] x [bottom, top] whole, aspect kept."""
        w = max(right - left, 1e-9) * (1 + 2 * margin)
        h = max(top - bottom, 1e-9) * (1 + 2 * margin)
        scale = min(rect.width / w, rect.height / h)
        return cls(rect, scale, ((left + right) / 2, (bottom + top) / 2))

    def to_screen(self, x: float, y: float) -> tuple[float, float]:
        cx, cy = self.center
        return (self.rect.centerx + (x - cx) * self.scale,
                self.rect.centery - (y - cy) * self.scale)

    def to_world(self, px: float, py: float) -> tuple[float, float]:
        cx, cy = self.center
        return (cx + (px - self.rect.centerx) / self.scale,
                cy - (py - self.rect.centery) / self.scale)

    def points(self, world: Iterable[tuple[float, float]]) -> list[tuple[float, float]]:
        return [self.to_screen(x, y) for x, y in world]

    def project(self, xs: FloatArray, ys: FloatArray) -> list[list[float]]:
        """Screen points of the world points (``xs[i]``, ``ys[i]``), in one numpy pass:
        for trails and profiles of hundreds of points (``pygame.draw.lines`` takes them)."""
        cx, cy = self.center
        sx = self.rect.centerx + (xs - cx) * self.scale
        sy = self.rect.centery - (ys - cy) * self.scale
        out: list[list[float]] = np.column_stack((sx, sy)).tolist()
        return out

    def zoom(self, factor: float) -> None:
        if not factor > 0:
            raise ValueError(f"zoom factor must be > 0, got {factor!r}")
        self.scale *= factor

    def follow(self, x: float, y: float, keep: float = 0.3) -> None:
        """Move the centre so (x, y) stays within the middle ``1 - 2*keep`` of the view."""
        cx, cy = self.center
        half_w = self.rect.width / self.scale / 2 * (1 - 2 * keep)
        half_h = self.rect.height / self.scale / 2 * (1 - 2 * keep)
        cx = min(max(cx, x - half_w), x + half_w)
        cy = min(max(cy, y - half_h), y + half_h)
        self.center = (cx, cy)

    @property
    def world_left(self) -> float:
        return self.to_world(self.rect.left, 0)[0]

    @property
    def world_right(self) -> float:
        return self.to_world(self.rect.right, 0)[0]
