"""Files in and out. Out: written so that a failure never leaves half a file (a temporary
file in the same folder, flushed to disk, then renamed over the target, an atomic step on
one file system). In: only regular files of a sane size, and strict JSON (no NaN or
Infinity, no duplicate keys); every problem is one ValueError line naming the file."""

from __future__ import annotations

import json
import os
import stat
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

MAX_READ_BYTES = 16 * 1024 * 1024
"""The largest data file (replay, course, level set) read: 16 MiB."""


def write_with(path: str | Path, write: Callable[[str], None], suffix: str = "") -> None:
    """Call ``write(temporary_path)`` and rename the result to ``path``; on any failure the
    temporary file is removed and ``path`` keeps what it held before."""
    target = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=suffix or ".tmp",
                               dir=target.parent if str(target.parent) else ".")
    os.close(fd)
    try:
        # the mode a plain open() would give (mkstemp's is 0600), or the replaced file's
        mode = target.stat().st_mode & 0o7777 if target.exists() else 0o666 & ~_umask()
        os.chmod(tmp, mode)
        write(tmp)
        with open(tmp, "rb+") as f:
            os.fsync(f.fileno())
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def writable(path: str | Path) -> str | None:
    """Why ``path`` cannot be written (a folder, a missing or read-only folder), or None.

    Checked by creating and removing a temporary file beside it, which is what
    :func:`write_with` will do.
    """
    target = Path(path)
    if target.is_dir():
        return f"{path} is a folder"
    folder = target.parent if str(target.parent) else Path(".")
    if not folder.is_dir():
        return f"no folder {folder}"
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", dir=folder)
        os.close(fd)
        os.unlink(tmp)
    except OSError as exc:
        return f"cannot write in {folder}: {exc.strerror or exc}"
    if target.exists() and not os.access(target, os.W_OK):
        return f"{path} is read-only"
    return None


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_text(path: str | Path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    def write(tmp: str) -> None:
        Path(tmp).write_text(text, encoding="utf-8")

    write_with(path, write)


def save_image(surface: object, path: str | Path) -> None:
    """``pygame.image.save`` to ``path`` atomically (the format from the path's suffix)."""
    import pygame

    assert isinstance(surface, pygame.Surface)
    write_with(path, lambda tmp: pygame.image.save(surface, tmp), Path(path).suffix)


def read_text(path: str | Path) -> str:
    """The UTF-8 text of a regular file of at most MAX_READ_BYTES; ValueError naming ``path``
    and the problem (missing, a directory, a FIFO or device, too big, not UTF-8)."""
    try:
        info = os.stat(path)
        if stat.S_ISDIR(info.st_mode):
            raise ValueError(f"{path}: is a folder, not a file")
        if not stat.S_ISREG(info.st_mode):
            raise ValueError(f"{path}: is not a regular file (a pipe or a device?)")
        if info.st_size > MAX_READ_BYTES:
            raise ValueError(f"{path}: too big ({info.st_size:,} bytes; at most"
                             f" {MAX_READ_BYTES:,})")
        with open(path, "rb") as f:
            data = f.read(MAX_READ_BYTES + 1)
        return data.decode("utf-8")
    except UnicodeDecodeError:
        raise ValueError(f"{path}: cannot read: not UTF-8 text") from None
    except OSError as exc:
        raise ValueError(f"{path}: cannot read: {exc.strerror or exc}") from None


def _reject_constant(name: str) -> None:
    raise ValueError(f"{name} is not valid JSON")


def _no_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            shown = repr(key) if len(key) <= 40 else repr(key[:37]) + "..."
            raise ValueError(f"duplicate key {shown}")
        out[key] = value
    return out


def strict_json(text: str) -> Any:
    """Parse JSON strictly (no NaN/Infinity, no duplicate keys, no absurd nesting);
    ValueError with a one-line message."""
    try:
        return json.loads(text, parse_constant=_reject_constant, object_pairs_hook=_no_duplicates)
    except json.JSONDecodeError as exc:
        raise ValueError(f"not JSON (or truncated): {exc.msg} at line {exc.lineno} column"
                         f" {exc.colno}") from None
    except RecursionError:
        raise ValueError("not valid JSON: nested too deeply") from None
    except ValueError as exc:
        raise ValueError(f"not valid JSON: {exc}") from None


def read_json(path: str | Path) -> Any:
    """A data file read with :func:`read_text` and :func:`strict_json`; ValueError
    ``"PATH: problem"``."""
    text = read_text(path)
    try:
        return strict_json(text)
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None
