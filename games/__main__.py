"""``python -m games`` (also the ``physics-games`` console script): see games/cli.py."""

import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main())
