"""The games that `python -m games` knows: name on the command line -> one-line description.

Filled in as the games land (the engine issue brings the first one).
"""

GAMES: dict[str, str] = {}
