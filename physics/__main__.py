"""``python -m physics``: see physics/cli.py."""

import sys

from .cli import main

sys.exit(main())
