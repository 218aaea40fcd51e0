"""A golf bot for tests and golden replays: it tries shots on copies of the game and
plays the one that ends nearest the pin. Run ``python -m tests.games.golfbot`` to
rewrite the golf golden replays in tests/replays/."""

from __future__ import annotations

import copy
import math
from pathlib import Path

from games.engine import replay as rp
from games.engine.loop import Session
from games.golf.model import ACCURACY_TIME, CLUB_ORDER, DT, Golf
from games.registry import lookup


def swing_commands(power_ticks: int, putt: bool) -> list[list[tuple[str, object]]]:
    """Per-tick commands of a swing: start, set power after ``power_ticks``, hit dead centre."""
    ticks: list[list[tuple[str, object]]] = [[("swing", None)]]
    ticks += [[] for _ in range(power_ticks - 1)]
    ticks.append([("swing", None)])
    if not putt:
        ticks += [[] for _ in range(round(ACCURACY_TIME / 2 / DT) - 1)]
        ticks.append([("swing", None)])
    return ticks


class Bot:
    def __init__(self, session: Session) -> None:
        self.session = session

    @property
    def game(self) -> Golf:
        game = self.session.game
        assert isinstance(game, Golf)
        return game

    def run(self, per_tick: list[list[tuple[str, object]]]) -> None:
        for commands in per_tick:
            self.session.tick(commands)
        while self.game.phase in ("flight", "roll"):
            self.session.tick([])

    def _try(self, setup: list[tuple[str, object]], power_ticks: int) -> tuple[float, bool]:
        trial = copy.deepcopy(self.session)
        game = trial.game
        assert isinstance(game, Golf)
        strokes, penalties = game.strokes, game.penalties
        trial.tick(setup)
        for commands in swing_commands(power_ticks, game.club == "putter"):
            trial.tick(commands)
        while game.phase in ("flight", "roll"):
            trial.tick([])
        holed = game.phase == "holed" and game.strokes == strokes + 1
        bad = game.penalties > penalties
        return (0.0 if holed else game.distance_to_pin + (1000.0 if bad else 0.0)), holed

    def best_shot(self) -> list[list[tuple[str, object]]]:
        g = self.game
        aim = math.degrees(math.atan2(g.hole.pin[1] - g.ball[1], g.hole.pin[0] - g.ball[0]))
        best: tuple[float, list[list[tuple[str, object]]]] | None = None
        clubs: list[str | None] = [None] if g.club == "putter" else list(CLUB_ORDER)
        offsets = (-1.0, -0.5, 0.0, 0.5, 1.0) if g.club == "putter" else (0.0,)
        for club in clubs:
            setup: list[tuple[str, object]] = []
            if club is not None:
                steps = CLUB_ORDER.index(club) - CLUB_ORDER.index(g.club)
                setup = [("club_prev" if steps > 0 else "club_next", None)] * abs(steps)
            for offset in offsets:
                commands = [*setup, ("aim", round(aim + offset, 3))]
                for power_ticks in range(2, 41 if g.club == "putter" else 21):
                    score, holed = self._try(commands, power_ticks)
                    plan = [commands, *swing_commands(power_ticks, g.club == "putter")]
                    if best is None or score < best[0]:
                        best = (score, plan)
                    if holed:
                        return plan
        assert best is not None
        return best[1]

    def play_hole(self, max_shots: int = 10) -> None:
        for _ in range(max_shots):
            if self.game.phase in ("holed", "done"):
                return
            self.run(self.best_shot())


def write(path: Path, session: Session) -> None:
    replay = session.to_replay(expect=False)
    result = rp.run(replay, lookup)
    replay.expect = rp.expect_from(result)
    path.write_text(replay.dumps(), encoding="utf-8")
    print(path, result.summary)


def main() -> None:
    out = Path(__file__).resolve().parent.parent / "replays"
    # 1. the first hole played to the cup
    session = Session(Golf(), 0)
    bot = Bot(session)
    bot.play_hole()
    for _ in range(10):
        session.tick([])
    write(out / "golf_hole1_holed.json", session)
    # 2. hole 2 (the brook): a wedge into the water, the penalty stroke and the drop
    session = Session(Golf(), 0)
    bot = Bot(session)
    bot.play_hole()
    session.tick([("swing", None)])  # on to hole 2
    steps = CLUB_ORDER.index("sand-wedge") - CLUB_ORDER.index(bot.game.club)
    setup = [("club_prev" if steps > 0 else "club_next", None)] * abs(steps)
    for power_ticks in range(10, 21):
        trial = Bot(copy.deepcopy(session))
        trial.run([setup, *swing_commands(power_ticks, putt=False)])
        if trial.game.penalties:
            bot.run([setup, *swing_commands(power_ticks, putt=False)])
            break
    for _ in range(20):
        session.tick([])
    write(out / "golf_water_penalty.json", session)


if __name__ == "__main__":
    main()
