"""``-o`` never replaces what it must not touch (issue 10, item 9; SPEC Section 7).

Special files are written through (never replaced by a regular file),
symlinks are followed to their target, an input file of the command is never
an output, ``-o ''`` is a usage error, and a missing folder is refused, never
created. Every command with ``-o`` is checked. Device nodes are tested on a
FIFO and on a symlink to ``/dev/null`` in ``tmp_path``, never on the real
``/dev/null``.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import stat
import threading
from collections.abc import Callable
from pathlib import Path

import pytest

from mocct_smt.cli import main

from .conftest import DOMAINS

TINY = DOMAINS / "tiny" / "one-solo.yaml"


def run(args: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    code = main(args)
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture
def files(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> tuple[Path, Path]:
    """A copy of a tiny instance and a valid plan for it."""
    inst = tmp_path / "inst.yaml"
    shutil.copy(TINY, inst)
    plan = tmp_path / "plan.json"
    assert main(["solve", str(inst), "--engine", "exact", "-o", str(plan)]) == 0
    capsys.readouterr()
    return inst, plan


# each command with -o, as a function of (instance, plan, output)
COMMANDS: dict[str, Callable[[Path, Path, str], list[str]]] = {
    "solve": lambda i, p, o: ["solve", str(i), "--engine", "exact", "-o", o],
    "verify": lambda i, p, o: ["verify", str(i), str(p), "-o", o],
    "export-smt": lambda i, p, o: ["export-smt", str(i), "-o", o],
    "export-pddl": lambda i, p, o: ["export-pddl", str(i), "-o", o],
    "generate": lambda i, p, o: ["generate", "--objects", "2", "--seed", "1", "-o", o],
    "plot": lambda i, p, o: ["plot", str(i), str(p), "-o", o],
}


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_empty_output_path_is_a_usage_error(
    command: str, files: tuple[Path, Path], capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that ``-o ''`` exits 2 with one error line and writes nothing."""
    inst, plan = files
    before = sorted(inst.parent.iterdir())
    with pytest.raises(SystemExit) as exc:
        main(COMMANDS[command](inst, plan, ""))
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1] == "mocct-smt: error: argument -o/--output: must name a file, got ''"
    assert sorted(inst.parent.iterdir()) == before


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_missing_folder_is_refused(command: str, files: tuple[Path, Path], capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that ``-o missing/dir/out`` exits 1 with one line naming the folder, and creates nothing."""
    inst, plan = files
    target = inst.parent / "missing" / "dir" / "out"
    code, _, err = run(COMMANDS[command](inst, plan, str(target)), capsys)
    assert code == 1
    assert err.strip() == (
        f"mocct-smt: {target}: the folder {target.parent} does not exist; mocct-smt does not create folders"
    )
    assert not (inst.parent / "missing").exists()


INPUT_CASES = [
    ("solve", "instance"),
    ("verify", "instance"),
    ("verify", "plan"),
    ("export-smt", "instance"),
    ("export-pddl", "instance"),
    ("plot", "instance"),
    ("plot", "plan"),
]


@pytest.mark.parametrize("how", ["same path", "symlink", "hard link"])
@pytest.mark.parametrize(("command", "which"), INPUT_CASES)
def test_output_onto_an_input_is_refused(
    command: str, which: str, how: str, files: tuple[Path, Path], capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that an output naming an input file (directly or through a link) exits 2, input untouched."""
    inst, plan = files
    victim = inst if which == "instance" else plan
    out = victim
    if how == "symlink":
        out = inst.parent / "link"
        out.symlink_to(victim)
    elif how == "hard link":
        out = inst.parent / "hard"
        os.link(victim, out)
    before = victim.read_bytes()
    code, _, err = run(COMMANDS[command](inst, plan, str(out)), capsys)
    assert code == 2
    assert err.strip() == f"mocct-smt: {out}: is the input file {victim}; mocct-smt never writes over an input"
    assert victim.read_bytes() == before


def test_export_pddl_refuses_an_input_as_domain(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that export-pddl does not overwrite an instance named DIR/problem.pddl."""
    inst = tmp_path / "problem.pddl"
    shutil.copy(TINY, inst)
    before = inst.read_bytes()
    code, _, err = run(["export-pddl", str(inst), "-o", str(tmp_path)], capsys)
    assert code == 2
    assert err.strip() == f"mocct-smt: {inst}: is the input file {inst}; mocct-smt never writes over an input"
    assert inst.read_bytes() == before
    assert not (tmp_path / "domain.pddl").exists()


class FifoReader:
    """Reads a FIFO in a thread; :meth:`close` unblocks it if nobody ever wrote."""

    def __init__(self, path: Path):
        self.path = path
        self.data: bytes | None = None
        self.thread = threading.Thread(target=self._read, daemon=True)
        self.thread.start()

    def _read(self) -> None:
        with open(self.path, "rb") as fh:
            self.data = fh.read()

    def close(self) -> bytes | None:
        self.thread.join(5)
        if self.thread.is_alive():  # never opened for writing: open it, so the reader sees EOF
            with contextlib.suppress(OSError):
                os.close(os.open(self.path, os.O_WRONLY | os.O_NONBLOCK))
            self.thread.join(5)
        return self.data


@pytest.mark.parametrize("command", ["solve", "verify", "export-smt", "generate"])
def test_a_fifo_is_written_through(command: str, files: tuple[Path, Path], capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that ``-o FIFO`` writes into the pipe and leaves the FIFO a FIFO."""
    inst, plan = files
    fifo = inst.parent / "pipe"
    os.mkfifo(fifo)
    reader = FifoReader(fifo)
    try:
        code, _, err = run(COMMANDS[command](inst, plan, str(fifo)), capsys)
    finally:
        data = reader.close()
    assert code == 0, err
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert data
    if command in ("solve", "verify"):
        assert json.loads(data)["steps"]


@pytest.mark.parametrize("command", ["solve", "verify", "export-smt", "generate", "plot"])
def test_a_symlink_to_a_device_stays(command: str, files: tuple[Path, Path], capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that ``-o`` through a symlink to ``/dev/null`` writes to the device and keeps the link."""
    inst, plan = files
    link = inst.parent / "null"
    link.symlink_to(os.devnull)
    code, _, err = run(COMMANDS[command](inst, plan, str(link)), capsys)
    assert code == 0, err
    assert link.is_symlink() and os.readlink(link) == os.devnull


@pytest.mark.parametrize("command", ["solve", "verify", "export-smt", "generate", "plot"])
def test_a_symlink_to_a_file_writes_its_target(
    command: str, files: tuple[Path, Path], capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that ``-o LINK`` replaces the link's target and keeps the link a link."""
    inst, plan = files
    real_dir = inst.parent / "real"
    real_dir.mkdir()
    target = real_dir / "out.png"
    target.write_text("old")
    link = inst.parent / "out.png"
    link.symlink_to(target)
    code, _, err = run(COMMANDS[command](inst, plan, str(link)), capsys)
    assert code == 0, err
    assert link.is_symlink() and link.resolve() == target
    assert target.read_bytes() != b"old"
    assert sorted(p.name for p in real_dir.iterdir()) == ["out.png"]  # no temporary file left


def test_a_dangling_symlink_creates_its_target(files: tuple[Path, Path], capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a symlink to a file not yet made gets the file, and stays a link."""
    inst, _ = files
    target = inst.parent / "new.json"
    link = inst.parent / "link.json"
    link.symlink_to(target)
    code, _, err = run(["solve", str(inst), "--engine", "exact", "-o", str(link)], capsys)
    assert code == 0, err
    assert link.is_symlink() and json.loads(target.read_text())["status"] == "optimal"


def test_a_dangling_symlink_into_a_missing_folder_is_refused(
    files: tuple[Path, Path], capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that a symlink whose target's folder is missing is refused, naming the target."""
    inst, _ = files
    target = inst.parent / "gone" / "new.json"
    link = inst.parent / "link.json"
    link.symlink_to(target)
    code, _, err = run(["solve", str(inst), "--engine", "exact", "-o", str(link)], capsys)
    assert code == 1
    assert err.strip() == (
        f"mocct-smt: {link}: the folder {target.parent} does not exist (the target of {link} is {target}); "
        "mocct-smt does not create folders"
    )
    assert not target.parent.exists()


def test_a_socket_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a special file other than a character device or FIFO is refused, unchanged."""
    import socket

    path = tmp_path / "sock"
    with socket.socket(socket.AF_UNIX) as sock:
        sock.bind(str(path))
        code, _, err = run(["generate", "--objects", "2", "-o", str(path)], capsys)
    assert code == 1
    assert err.strip() == (
        f"mocct-smt: {path}: is a socket; mocct-smt writes regular files, character devices and FIFOs only"
    )
    assert stat.S_ISSOCK(os.lstat(path).st_mode)
