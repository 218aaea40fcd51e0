"""The install is complete and quiet: every folder of code or assets is a declared package
(a wheel would otherwise leave it out, and setuptools warns about each one)."""

from __future__ import annotations

import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_every_code_and_asset_folder_is_a_declared_package() -> None:
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    declared = set(config["packages"])
    found = {"physics", "games", "games.assets"}
    for top in ("physics", "games"):
        for init in (ROOT / top).rglob("__init__.py"):
            found.add(".".join(init.parent.relative_to(ROOT).parts))
    for folder in (ROOT / "assets").iterdir():
        if folder.is_dir() and not folder.name.startswith(("_", ".")):
            found.add(f"games.assets.{folder.name}")
    assert found == declared, f"declare {sorted(found - declared)}, drop {sorted(declared - found)}"
