"""Reading input files within a size limit, and writing output files whole, never over what must not be replaced.

Every input file (instance, JSON plan, PDDL plan, routing file, results
file) is read by :func:`read_input` (through :func:`read_text`): at most :data:`~mocct_smt.limits.MAX_INPUT_BYTES` plus one
byte, so ``/dev/zero``, ``/dev/urandom`` or a huge file is refused at once,
never read whole (SPEC Section 7).

Every ``-o`` of the command line goes through :func:`write_atomic` (or
:func:`write_atomic_many`), which applies one set of rules (SPEC Section 7):

* a regular file is written through a temporary file in its folder and
  renamed over it, so it appears whole or not at all, and keeps its mode;
* a symlink is followed: its target is written, the link stays a link;
* a character device or a FIFO (``/dev/null``, ``/dev/stdout``, a named pipe)
  is written through, opened as it is: it is never replaced by a regular
  file (a FIFO waits for its reader, as with ``cat > fifo``);
* any other special file (a block device, a socket) is refused;
* a folder that does not exist is refused, never created;
* a path that is one of the command's input files (the same file, through
  any link) is refused, and so is the empty path.
"""

from __future__ import annotations

import contextlib
import os
import stat
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from .errors import OutputError, UsageError
from .limits import MAX_INPUT_BYTES

__all__ = ["InputTooLarge", "check_output", "read_input", "read_text", "write_atomic", "write_atomic_many"]

PathLike = str | Path

_CHUNK = 2**20


class InputTooLarge(Exception):
    """An input file is larger than the limit; the readers turn it into their own error.

    Attributes
    ----------
    rule
        The rule as a message: ``the file is larger than 256 MiB, ...``.
    """

    def __init__(self, limit: int) -> None:
        self.limit = limit
        self.rule = f"the file is larger than {_size(limit)}, the limit on input files (mocct_smt/limits.py)"
        super().__init__(self.rule)


def _size(n: int) -> str:
    return f"{n // 2**20} MiB" if n % 2**20 == 0 else f"{n} bytes"


def read_input(path: PathLike, limit: int | None = None) -> bytes:
    """The bytes of an input file, read within the size limit.

    A regular file larger than the limit is refused from its size, unread; a
    device, FIFO or pipe is read in chunks up to ``limit + 1`` bytes, so an
    endless stream costs at most that much time and memory.

    Parameters
    ----------
    path
        The file.
    limit
        The most bytes accepted (default :data:`~mocct_smt.limits.MAX_INPUT_BYTES`).

    Raises
    ------
    InputTooLarge
        The file holds more than ``limit`` bytes.
    OSError
        The file cannot be opened or read (``FileNotFoundError`` when missing).
    """
    top = MAX_INPUT_BYTES if limit is None else limit
    with open(path, "rb", buffering=0) as fh:
        st = os.fstat(fh.fileno())
        if stat.S_ISREG(st.st_mode) and st.st_size > top:
            raise InputTooLarge(top)
        data = bytearray()
        while len(data) <= top:
            chunk = fh.read(min(_CHUNK, top + 1 - len(data)))
            if not chunk:
                break
            data += chunk
    if len(data) > top:
        raise InputTooLarge(top)
    return bytes(data)


def read_text(
    path: PathLike,
    fail: Callable[[str], Exception],
    *,
    encoding: str = "utf-8",
    fallback: str | None = None,
    limit: int | None = None,
) -> str:
    """The text of an input file, read by :func:`read_input`; every failure as one rule.

    The one way every reader of the project (instances, plans, routing
    files, results files) opens a file: a missing, unreadable, oversized or
    undecodable file raises ``fail(rule)``, where ``rule`` is one line such
    as ``no such file`` or ``the file is larger than 256 MiB, ...``, and the
    caller names the file in its own error class.

    Parameters
    ----------
    path
        The file.
    fail
        Makes the caller's exception from the rule.
    encoding
        The text's encoding (``utf-8-sig`` skips a byte-order mark).
    fallback
        A second encoding for text the first cannot decode (``latin-1``:
        every byte decodes), or ``None``: such text is refused.
    limit
        As in :func:`read_input`.

    Returns
    -------
    str

    Raises
    ------
    Exception
        What ``fail`` returns.
    """
    try:
        raw = read_input(path, limit)
    except FileNotFoundError:
        raise fail("no such file") from None
    except InputTooLarge as exc:
        raise fail(exc.rule) from None
    except OSError as exc:
        raise fail(f"cannot read the file ({exc.__class__.__name__})") from None
    try:
        return raw.decode(encoding)
    except UnicodeDecodeError as exc:
        if fallback is not None:
            return raw.decode(fallback, "replace")
        raise fail(f"not a text file (byte {exc.start} is not UTF-8)") from None


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _fail(path: str | Path, exc: OSError) -> OutputError:
    return OutputError(f"{path}: cannot write the file ({exc.strerror or exc.__class__.__name__})")


@dataclass(frozen=True)
class _Target:
    """Where an output goes: ``file`` is replaced (a regular or a new file), or written through."""

    file: Path
    through: bool


def _same_file(a: os.stat_result, b: os.stat_result) -> bool:
    return (a.st_dev, a.st_ino) == (b.st_dev, b.st_ino)


def check_output(path: PathLike, inputs: Sequence[PathLike] = ()) -> None:
    """Check that ``path`` may be written by the rules of the module docstring, before any work is done.

    Parameters
    ----------
    path
        The output path (``-o``).
    inputs
        The command's input files (instance, plan): the output may not be one of them.

    Raises
    ------
    UsageError
        The path is empty, or is one of the inputs.
    OutputError
        The path cannot be written: a directory, a missing folder, a block device or socket.
    """
    _target(path, inputs)


def _target(path: PathLike, inputs: Sequence[PathLike] = ()) -> _Target:
    if str(path) == "":
        raise UsageError("-o: the output path is empty")
    p = Path(path)
    try:
        st: os.stat_result | None = p.stat()  # follows symlinks
    except FileNotFoundError:
        st = None
    except OSError as exc:
        raise _fail(path, exc) from None
    if st is not None:
        for inp in inputs:
            try:
                same = _same_file(st, Path(inp).stat())
            except OSError:
                same = False
            if same:
                raise UsageError(f"{path}: is the input file {inp}; mocct-smt never writes over an input")
        if stat.S_ISDIR(st.st_mode):
            raise OutputError(f"{path}: cannot write the file (Is a directory)")
        if stat.S_ISCHR(st.st_mode) or stat.S_ISFIFO(st.st_mode):
            return _Target(p, through=True)
        if not stat.S_ISREG(st.st_mode):
            kind = "a block device" if stat.S_ISBLK(st.st_mode) else "a socket" if stat.S_ISSOCK(st.st_mode) else "a special file"
            raise OutputError(
                f"{path}: is {kind}; mocct-smt writes regular files, character devices and FIFOs only"
            )
    # a regular file or a new one: a symlink's target is what gets replaced
    real = Path(os.path.realpath(p))
    folder = real.parent
    if not folder.is_dir():
        where = "" if real == p.absolute() else f" (the target of {path} is {real})"
        raise OutputError(
            f"{path}: the folder {folder} does not exist{where}; mocct-smt does not create folders"
        )
    return _Target(real, through=False)


def _stage(path: Path, data: str | bytes) -> str:
    """Write ``data`` to a temporary file beside ``path``; return its name."""
    try:
        # mkstemp makes the file private (0600); give it the mode a plain
        # open() would: the existing file's, else the umask's default
        mode = path.stat().st_mode & 0o7777 if path.exists() else 0o666 & ~_umask()
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except OSError as exc:
        raise _fail(path, exc) from None
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(_bytes(data))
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


def _bytes(data: str | bytes) -> bytes:
    return data.encode("utf-8") if isinstance(data, str) else data


def _write_through(path: Path, data: str | bytes) -> None:
    try:
        with open(path, "wb") as fh:
            fh.write(_bytes(data))
    except OSError as exc:
        raise _fail(path, exc) from None


def write_atomic_many(
    files: Sequence[tuple[PathLike, str | bytes]], inputs: Sequence[PathLike] = ()
) -> None:
    """Write several files by the rules of the module docstring.

    Every regular file is staged before any is put in place, so a file that
    cannot be written (a directory in the way, no permission, a full disk)
    leaves all of them as they were.

    Parameters
    ----------
    files
        ``(path, data)`` pairs; data is text (written as UTF-8) or bytes.
    inputs
        The command's input files: no output may be one of them.

    Raises
    ------
    UsageError
        An output path is empty or one of the inputs.
    OutputError
        Naming the path that cannot be written.
    """
    targets = [(_target(path, inputs), path, data) for path, data in files]
    staged: list[tuple[str, Path]] = []
    try:
        for target, _, data in targets:
            if not target.through:
                staged.append((_stage(target.file, data), target.file))
        for target, _, data in targets:
            if target.through:
                _write_through(target.file, data)
        for tmp, p in staged:
            try:
                os.replace(tmp, p)
            except OSError as exc:
                raise _fail(p, exc) from None
    finally:
        for tmp, _ in staged:
            Path(tmp).unlink(missing_ok=True)


def write_atomic(path: PathLike, data: str | bytes, inputs: Sequence[PathLike] = ()) -> None:
    """Write ``data`` to ``path`` by the rules of the module docstring.

    A regular file appears whole or not at all (``os.replace``), so an error
    or an interrupt never leaves a partial plan, figure or benchmark record. A
    new file gets the mode ``open()`` would give it; an existing one keeps its.

    Parameters
    ----------
    path
        The file to write; its folder must exist.
    data
        Text (written as UTF-8) or bytes.
    inputs
        The command's input files: ``path`` may not be one of them.

    Raises
    ------
    UsageError
        The path is empty or one of the inputs.
    OutputError
        When the file cannot be written (a directory in the way, a missing
        folder, a block device, no permission, a full disk), naming the path.
    """
    write_atomic_many([(path, data)], inputs)
