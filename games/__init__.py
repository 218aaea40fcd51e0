"""The games: pygame + pymunk front ends on the physics/ models (see README.md)."""
