"""Writing files so that a failure leaves nothing behind."""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Sequence
from pathlib import Path

from .errors import OutputError

__all__ = ["write_atomic", "write_atomic_many"]


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _fail(path: str | Path, exc: OSError) -> OutputError:
    return OutputError(f"{path}: cannot write the file ({exc.strerror or exc.__class__.__name__})")


def _stage(path: str | Path, data: str | bytes) -> str:
    """Write ``data`` to a temporary file beside ``path``; return its name."""
    p = Path(path)
    try:
        p.parent.mkdir(parents=True, exist_ok=True)
        if p.is_dir():
            raise IsADirectoryError(21, "Is a directory")
        # mkstemp makes the file private (0600); give it the mode a plain
        # open() would: the existing file's, else the umask's default
        mode = p.stat().st_mode & 0o7777 if p.exists() else 0o666 & ~_umask()
        fd, tmp = tempfile.mkstemp(dir=p.parent, prefix=f".{p.name}.", suffix=".tmp")
    except OSError as exc:
        raise _fail(path, exc) from None
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data.encode("utf-8") if isinstance(data, str) else data)
            # file systems without modes (vfat, some mounts): keep mkstemp's
            with contextlib.suppress(OSError):
                os.fchmod(fh.fileno(), mode)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        raise _fail(path, exc) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return tmp


def write_atomic_many(files: Sequence[tuple[str | Path, str | bytes]]) -> None:
    """Write several files, each through a temporary file in its folder.

    Every file is staged before any is put in place, so a file that cannot be
    written (a directory in the way, no permission, a full disk) leaves all of
    them as they were.

    Parameters
    ----------
    files
        ``(path, data)`` pairs; data is text (written as UTF-8) or bytes.

    Raises
    ------
    OutputError
        Naming the path that cannot be written.
    """
    staged: list[tuple[str, Path]] = []
    try:
        for path, data in files:
            staged.append((_stage(path, data), Path(path)))
        for tmp, p in staged:
            try:
                os.replace(tmp, p)
            except OSError as exc:
                raise _fail(p, exc) from None
    finally:
        for tmp, _ in staged:
            Path(tmp).unlink(missing_ok=True)


def write_atomic(path: str | Path, data: str | bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder.

    The file appears whole or not at all (``os.replace``), so an error or an
    interrupt never leaves a partial plan, figure or benchmark record. A new
    file gets the mode ``open()`` would give it; an existing one keeps its.

    Parameters
    ----------
    path
        The file to write; its folder is created if needed.
    data
        Text (written as UTF-8) or bytes.

    Raises
    ------
    OutputError
        When the folder cannot be made or the file cannot be written (a
        directory in the way, no permission, a full disk), naming the path.
    """
    write_atomic_many([(path, data)])
