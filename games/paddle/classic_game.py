"""The book's PaddleGame, playable: classic.py's exact rules behind the engine's contract."""

from __future__ import annotations

from collections.abc import Mapping
from typing import ClassVar

import pygame

from games.engine import widgets as w
from games.engine.camera import Camera
from games.engine.commands import Command, CommandSpec, CommandValue
from games.engine.game import Game, Score, SettingSpec, Tone, View

from .classic import DT, HEIGHT, PADDLE_FACE, PADDLE_HALF, PADDLE_RANGE, RADIUS, WIDTH
from .classic import ClassicPaddle as Rules

SLIDER_SPEED = 150.0
"""px/s while paddle_up/paddle_down is held (the book moves a slider)."""
MAX_SPEED = 1000.0
"""px/s: the largest starting ball speed component a setting may ask for (the book's
sliders go to a few hundred; faster balls cross the box in a tick or two)."""


class ClassicPaddleGame(Game):
    name = "paddle-classic"
    title = "PaddleGame (the book's rules)"
    description = "The book's chapter 6 PaddleGame exactly: mirror bounces in a 300 x 200 px box"
    dt = DT
    commands = (
        CommandSpec("paddle_up", "hold", "move the paddle up", ("up", "w")),
        CommandSpec("paddle_down", "hold", "move the paddle down", ("down", "s")),
        CommandSpec("paddle", "value", "paddle centre, px (mouse)", low=PADDLE_RANGE[0],
                    high=PADDLE_RANGE[1]),
    )
    category = "Book programs"
    setting_specs = (
        SettingSpec("vx", 100.0, "the ball's starting x velocity, px/s", low=-MAX_SPEED,
                    high=MAX_SPEED),
        SettingSpec("vz", -80.0, "the ball's starting z velocity, px/s", low=-MAX_SPEED,
                    high=MAX_SPEED),
        SettingSpec("paddle", 100.0, "the paddle's starting centre, px", low=PADDLE_RANGE[0],
                    high=PADDLE_RANGE[1]),
    )
    sounds: ClassVar[Mapping[str, Tone]] = {
        "paddle": Tone(220.0, 0.07, 0.5, noise=0.1),
        "wall": Tone(880.0, 0.04, 0.25),
    }
    demo_ticks = 40

    def setup(self, seed: int) -> None:
        self.rules = Rules(vx=self.setting("vx", float), vz=self.setting("vz", float))
        self.rules.set_paddle(self.setting("paddle", float))

    def command(self, name: str, value: CommandValue) -> None:
        if name == "paddle":
            assert isinstance(value, float)
            self.rules.set_paddle(value)

    def advance(self, dt: float) -> None:
        r = self.rules
        move = ("paddle_up" in self.holds) - ("paddle_down" in self.holds)
        r.set_paddle(r.paddle_z + move * SLIDER_SPEED * dt)
        before = len(r.events)
        r.step()
        self.events = ["paddle" if kind == "paddle" else "wall"
                       for _, kind, _, _ in r.events[before:]]

    def summary(self) -> dict[str, object]:
        r = self.rules
        return {"ticks": r.ticks, "stopped": r.stopped, "x_px": r.x, "z_px": r.z,
                "returns": sum(1 for e in r.events if e[1] == "paddle"),
                "events": [list(e) for e in r.events]}

    def high_score(self) -> Score | None:
        r = self.rules
        if not r.stopped:
            return None
        return Score("paddle-classic", float(sum(1 for e in r.events if e[1] == "paddle")),
                     True, "returns")

    def state_values(self) -> list[float]:
        r = self.rules
        return [float(r.ticks), float(r.stopped), r.x, r.z, r.vx, r.vz, r.paddle_z,
                float(len(r.events))]


def _camera(surface: pygame.Surface) -> Camera:
    """The box, fitted between the status line above and the caption below."""
    area = surface.get_rect().inflate(-40, -110).move(0, 10)
    return Camera.fit(area, 0.0, 0.0, WIDTH, HEIGHT, margin=0.0)


class ClassicPaddleView(View):
    game: ClassicPaddleGame

    def draw(self, surface: pygame.Surface, alpha: float = 1.0) -> None:
        r = self.game.rules
        surface.fill((235, 235, 228))
        cam = _camera(surface)
        box = cam.points([(0, 0), (WIDTH, 0), (WIDTH, HEIGHT), (0, HEIGHT)])
        left, top = cam.to_screen(0.0, HEIGHT)
        surface.fill((255, 255, 255), (round(left), round(top), round(WIDTH * cam.scale),
                                       round(HEIGHT * cam.scale)))
        pygame.draw.lines(surface, (40, 40, 40), False, box[:4], 2)
        x0, y0 = cam.to_screen(PADDLE_FACE - 10, r.paddle_z + PADDLE_HALF)
        pygame.draw.rect(surface, (40, 90, 200),
                         (x0, y0, 10 * cam.scale, 2 * PADDLE_HALF * cam.scale))
        bx, bz = cam.to_screen(r.x, r.z)
        pygame.draw.circle(surface, (200, 40, 40), (bx, bz), RADIUS * cam.scale)
        status = "stopped: the ball got past the paddle (R restarts)" if r.stopped else "playing"
        w.text(surface, f"{self.game.title}   tick {r.ticks}   vx {r.vx:+.0f} vz {r.vz:+.0f}"
               f" px/s   returns {sum(1 for e in r.events if e[1] == 'paddle')}   {status}",
               (12, 12), 18, (30, 30, 30))
        w.text(surface, "Up/Down or the mouse move the paddle; the ball must be wholly inside"
               " it to bounce (the book's rule).", (12, surface.get_height() - 8), 15,
               (60, 60, 60), "bottomleft")

    def mouse_commands(self, event: pygame.event.Event,
                       surface: pygame.Surface) -> list[Command]:
        if event.type != pygame.MOUSEMOTION:
            return []
        cam = _camera(surface)
        _, z = cam.to_world(*event.pos)
        return [("paddle", round(min(max(z, PADDLE_RANGE[0]), PADDLE_RANGE[1]), 3))]
