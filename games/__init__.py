"""The games: pygame + pymunk front ends on the physics/ models (see README.md)."""

import os

os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
