"""A view that redraws only what changed must draw exactly what a full redraw draws:
every pixel of every frame, through replays with banners, power-ups, the contact overlay,
lost balls, cleared levels and the end screen."""

from __future__ import annotations

import pygame
import pytest

from games.engine import replay as rp
from games.engine.frame import draw_frame
from games.engine.headless import init_headless
from games.engine.loop import Session
from games.registry import GAMES, lookup

from .conftest import REPLAYS


@pytest.mark.parametrize("name, ticks", [("paddle_game_lost.json", 2000),
                                         ("paddle_level_cleared.json", 2600)])
def test_incremental_frames_equal_full_frames(name: str, ticks: int) -> None:
    init_headless()
    replay = rp.load(REPLAYS / name, lookup)
    game_cls, view_cls = GAMES[replay.game]
    game = game_cls(replay.settings)
    session = Session(game, replay.seed)
    fast = view_cls(game)
    kept, fresh = pygame.Surface((640, 360)), pygame.Surface((640, 360))
    by_tick = rp.commands_by_tick(replay)
    for tick in (150, 400, 900):  # the contact overlay on and off along the way
        by_tick.setdefault(tick, []).append(("overlay", None))
    for tick in range(min(ticks, replay.ticks)):
        session.tick(by_tick.get(tick, []))
        draw_frame(fast, kept, 1.0)
        draw_frame(view_cls(game), fresh, 1.0)  # a new view: every layer painted whole
        if pygame.image.tobytes(kept, "RGB") != pygame.image.tobytes(fresh, "RGB"):
            pygame.image.save(kept, "/tmp/retained-incremental.png")
            pygame.image.save(fresh, "/tmp/retained-full.png")
            pytest.fail(f"tick {tick}: the incremental frame differs (see /tmp/retained-*.png)")


def test_a_brick_hit_is_repainted_in_place_as_a_whole_paint_paints_it() -> None:
    init_headless()
    game_cls, view_cls = GAMES["paddle"]
    game = game_cls.new()
    fast = view_cls(game)
    kept, fresh = pygame.Surface((640, 360)), pygame.Surface((640, 360))
    draw_frame(fast, kept, 1.0)
    bricks = game.bricks[:3] + game.bricks[-2:]  # corners of the wall of bricks too
    for hp in (3, 2, 1, 0):  # each change of hit points, down to gone
        for brick in bricks:
            brick.hp = hp
        draw_frame(fast, kept, 1.0)
        draw_frame(view_cls(game), fresh, 1.0)
        assert pygame.image.tobytes(kept, "RGB") == pygame.image.tobytes(fresh, "RGB"), hp
