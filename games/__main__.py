"""``python -m games`` (also the ``physics-games`` console script)."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from .registry import GAMES


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m games",
                                     description="The physics game sandbox.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.add_parser("list", help="print one game per line: its name, then a one-line description")
    args = parser.parse_args(argv)
    if args.command == "list":
        for name, description in GAMES.items():
            print(f"{name}\t{description}")
        return 0
    parser.print_help(sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
