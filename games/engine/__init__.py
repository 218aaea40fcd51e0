"""The engine every game stands on: commands, the fixed-tick loop, record and
replay, the headless runner, the window and launcher, and drawing helpers."""
