"""Replay speed per game: ticks per second and times faster than real time.

Runs each game's golden replays (tests/replays/*.json) headless, without
drawing and with every tick drawn at 1280x720 (``--render``). Prints
measured figures; asserts nothing. Targets (issue 3): >= 500x real time
without drawing, >= 20x with drawing.

    python benchmarks/bench_replay.py [--seconds S]
"""

from __future__ import annotations

import argparse
import os
import time
from collections import defaultdict
from pathlib import Path

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("SDL_AUDIODRIVER", "dummy")

from games.engine import replay as rp
from games.registry import GAMES, lookup

REPLAYS = Path(__file__).resolve().parent.parent / "tests" / "replays"


def measure(replays: list[rp.Replay], render: bool, budget: float) -> tuple[float, float]:
    """(ticks per second, times real time) over repeated runs of the replays."""
    ticks = 0
    game_s = 0.0
    start = time.perf_counter()
    while time.perf_counter() - start < budget:
        for replay in replays:
            result = rp.run(replay, lookup, render=render, size=(1280, 720))
            ticks += result.ticks
            game_s += result.game_seconds
    wall = time.perf_counter() - start
    return ticks / wall, game_s / wall


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=2.0, help="time budget per figure")
    args = parser.parse_args()
    by_game: dict[str, list[rp.Replay]] = defaultdict(list)
    for path in sorted(REPLAYS.glob("*.json")):
        replay = rp.load(path, lookup)
        by_game[replay.game].append(replay)
    for name in GAMES:
        replays = by_game.get(name)
        if not replays:
            print(f"{name}: no golden replay to time")
            continue
        total = sum(r.ticks for r in replays)
        print(f"{name} ({len(replays)} replays, {total} ticks of {GAMES[name][0].dt} s)")
        for render in (False, True):
            tps, realtime = measure(replays, render, args.seconds)
            label = "--render 1280x720" if render else "no drawing"
            print(f"  {label:>18}: {tps:10,.0f} ticks/s  {realtime:8,.0f}x real time")


if __name__ == "__main__":
    main()
