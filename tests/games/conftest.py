from pathlib import Path

REPLAYS = Path(__file__).resolve().parent.parent / "replays"
GOLDEN = sorted(REPLAYS.glob("*.json"))
