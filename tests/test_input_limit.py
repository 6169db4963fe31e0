"""Every reader refuses an input larger than MAX_INPUT_BYTES (issue 23, item 2; SPEC Section 7).

Instance files (``solve``, ``plot``, ``batch``), JSON plans and PDDL plans
(``verify``, ``plot``): a file or stream over the limit exits 1 with one line
naming the file and the limit, writes nothing, and is never read past the
limit plus one byte. Most tests lower the limit (``MAX_INPUT_BYTES`` is read
at call time), so that ``/dev/zero`` and ``/dev/urandom`` cost a few MiB; one
reads ``/dev/zero`` at the real limit.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
from pathlib import Path

import pytest

from mocct_smt import io as mio
from mocct_smt.batch import batch
from mocct_smt.cli import main
from mocct_smt.errors import InstanceError, OutputError, PlanError
from mocct_smt.limits import MAX_INPUT_BYTES, MAX_SITES
from mocct_smt.loader import load_instance
from mocct_smt.plan import load_plan

from .conftest import DOMAINS

TINY = DOMAINS / "tiny" / "one-solo.yaml"
SMALL = 2**20  # the lowered limit: 1 MiB
RULE = "the file is larger than 1 MiB, the limit on input files (mocct_smt/limits.py)"

needs_devices = pytest.mark.skipif(not os.path.exists("/dev/zero"), reason="no /dev/zero")


@pytest.fixture
def small_limit(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(mio, "MAX_INPUT_BYTES", SMALL)


def _run(args: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    code = main(args)
    out, err = capsys.readouterr()
    return code, out, err


def _sparse(path: Path, size: int) -> Path:
    """A regular file of ``size`` bytes that takes no disk space."""
    with open(path, "wb") as fh:
        fh.truncate(size)
    return path


@pytest.mark.slow
def test_the_limit_fits_a_4000_site_matrix(tmp_path: Path) -> None:
    """Tests that the reader takes a real instance file of MAX_SITES sites whose matrix has three decimals (the Euclidean
    distances of random points in a 1000 × 1000 square, about 140 MiB), and that it loads: its distance table 8 bytes an
    entry, sampled rows the exact closure (scipy's Dijkstra over the matrix in thousandths, where every sum is exact)."""
    import numpy as np
    from scipy.sparse.csgraph import dijkstra

    rng = np.random.default_rng(0)
    points = rng.uniform(0, 1000, size=(MAX_SITES, 2))
    path = tmp_path / "limit.yaml"
    with path.open("w") as fh:
        fh.write("goals:\n  - {id: G1}\nobjects:\n")
        fh.writelines(f"  - {{id: o{i}}}\n" for i in range(1, MAX_SITES))
        fh.write("robots:\n  - {id: r1, at: G1}\ndistances:\n")
        fh.write(f"  sites: [{', '.join([*(f'o{i}' for i in range(1, MAX_SITES)), 'G1'])}]\n  matrix:\n")
        row = "    - [" + ", ".join(["%.3f"] * MAX_SITES) + "]"
        for p in points:
            np.savetxt(fh, np.hypot(*(points - p).T)[None], fmt=row)
        fh.write('goal: "true"\n')
    size = path.stat().st_size
    assert 120 * 2**20 < size < MAX_INPUT_BYTES
    assert len(mio.read_text(path, lambda rule: AssertionError(rule))) == size
    assert MAX_INPUT_BYTES == 256 * 2**20
    inst = load_instance(path)
    assert sum(row.itemsize * len(row) for row in inst.dist) == 8 * MAX_SITES**2  # type: ignore[union-attr]
    text = path.read_text()
    rows = [line[7:-1] for line in text.splitlines() if line.startswith("    - [")]
    picked = [MAX_SITES - 1, 0, 1234]  # G1 is the last site of both the matrix and the instance
    thousandths = np.array([np.array(rows[i].split(","), dtype=float) for i in range(MAX_SITES)]) * 1000
    sources = dijkstra(np.rint(thousandths), directed=True, indices=picked) / 1000
    assert np.array_equal(np.asarray([inst.dist[i] for i in picked]), sources)


@needs_devices
def test_solve_dev_zero_at_the_real_limit(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that solve /dev/zero exits 1 naming the file and the 256 MiB limit, and -o writes nothing."""
    out = tmp_path / "plan.json"
    code, stdout, err = _run(["solve", "/dev/zero", "-o", str(out)], capsys)
    assert code == 1 and stdout == ""
    assert err == "mocct-smt: /dev/zero: the file is larger than 256 MiB, the limit on input files (mocct_smt/limits.py)\n"
    assert not out.exists()


@needs_devices
@pytest.mark.parametrize("device", ["/dev/zero", "/dev/urandom"])
def test_solve_refuses_an_endless_device(device: str, small_limit: None, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that an endless stream as the instance is refused with one line, exit 1."""
    code, _, err = _run(["solve", device], capsys)
    assert (code, err) == (1, f"mocct-smt: {device}: {RULE}\n")


@needs_devices
@pytest.mark.parametrize("device", ["/dev/zero", "/dev/urandom"])
def test_verify_refuses_an_endless_plan(
    device: str, small_limit: None, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that verify INSTANCE /dev/zero (or /dev/urandom) is refused with one line, exit 1, nothing written."""
    out = tmp_path / "checked.json"
    code, _, err = _run(["verify", str(TINY), device, "-o", str(out)], capsys)
    assert (code, err) == (1, f"mocct-smt: {device}: {RULE}\n")
    assert not out.exists()


def test_a_large_regular_instance_is_refused_unread(small_limit: None, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that an instance file one byte over the limit is refused (from its size), and one at the limit is read."""
    big = _sparse(tmp_path / "big.yaml", SMALL + 1)
    code, _, err = _run(["solve", str(big)], capsys)
    assert (code, err) == (1, f"mocct-smt: {big}: {RULE}\n")
    at = tmp_path / "at.yaml"
    at.write_bytes(TINY.read_bytes())
    mio.read_input(at, limit=at.stat().st_size)  # exactly at the limit: read whole


def test_a_large_json_plan_is_refused(small_limit: None, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a JSON plan file over the limit is refused by verify and by plot, with one line naming it."""
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps({"steps": [], "pad": "x" * SMALL}))
    out = tmp_path / "fig.png"
    for args in (["verify", str(TINY), str(plan)], ["plot", str(TINY), str(plan), "-o", str(out)]):
        code, _, err = _run(args, capsys)
        assert (code, err) == (1, f"mocct-smt: {plan}: {RULE}\n")
    assert not out.exists()
    with pytest.raises(PlanError, match="larger than 1 MiB"):
        load_plan(plan)


def test_a_large_pddl_plan_is_refused(small_limit: None, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that a planner's plan file over the limit is refused before it is parsed."""
    plan = tmp_path / "sas_plan"
    plan.write_text("(approach r0-r1 s7-r1 s0-o1)\n" * (SMALL // 20))
    code, _, err = _run(["verify", str(TINY), str(plan)], capsys)
    assert (code, err) == (1, f"mocct-smt: {plan}: {RULE}\n")


def test_plot_and_export_refuse_a_large_instance(small_limit: None, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that every command reading an instance refuses one over the limit, and writes nothing."""
    big = _sparse(tmp_path / "big.yaml", SMALL + 1)
    for args in (
        ["plot", str(big), "-o", str(tmp_path / "fig.png")],
        ["export-smt", str(big), "-o", str(tmp_path / "x.smt2")],
        ["export-pddl", str(big), "-o", str(tmp_path / "pddl")],
    ):
        code, _, err = _run(args, capsys)
        assert (code, err) == (1, f"mocct-smt: {big}: {RULE}\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["big.yaml"]


def test_batch_gives_an_error_row_for_a_large_instance(small_limit: None, tmp_path: Path) -> None:
    """Tests that batch records an instance over the limit as an error row naming the limit (no run is started)."""
    big = _sparse(tmp_path / "big.yaml", SMALL + 1)
    out = tmp_path / "out.jsonl"
    summary = batch([str(big)], ["astar"], out, progress=False)
    assert summary.exit_code == 1
    (row,) = map(json.loads, out.read_text().splitlines())
    assert (row["status"], row["message"]) == ("error", f"{big}: {RULE}")


@needs_devices
def test_read_input_reads_at_most_the_limit_plus_one_byte(tmp_path: Path) -> None:
    """Tests the reader itself: a FIFO fed more than the limit is refused after limit + 1 bytes, the writer left blocked, not drained."""
    import threading

    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    written = 0

    def feed() -> None:
        nonlocal written
        try:
            with open(fifo, "wb", buffering=0) as fh:
                for _ in range(64):
                    written += fh.write(b"x" * 4096)
        except BrokenPipeError:
            pass

    t = threading.Thread(target=feed, daemon=True)
    t.start()
    with pytest.raises(mio.InputTooLarge) as info:
        mio.read_input(fifo, limit=10_000)
    t.join(timeout=10)
    assert info.value.limit == 10_000
    assert written < 64 * 4096  # the reader stopped; the writer got a broken pipe
    assert mio.read_input(TINY, limit=TINY.stat().st_size) == TINY.read_bytes()
    with pytest.raises(mio.InputTooLarge):
        mio.read_input(TINY, limit=TINY.stat().st_size - 1)


def test_load_instance_error_names_the_file(small_limit: None, tmp_path: Path) -> None:
    """Tests the Python API: load_instance raises InstanceError naming the file and the limit."""
    big = _sparse(tmp_path / "big.json", SMALL + 1)
    with pytest.raises(InstanceError) as info:
        load_instance(big)
    assert str(info.value) == f"{big}: {RULE}"


# ---------------------------------------------------------------------- every command, every reader (issue 34, item 1)

def _plan_file(tmp_path: Path) -> Path:
    """A valid JSON plan of TINY, written by solve."""
    path = tmp_path / "good-plan.json"
    assert main(["solve", str(TINY), "--engine", "astar", "-q", "-o", str(path)]) == 0
    return path


#: Every command argument that names an input file: (name, the arguments with ``{bad}`` for it).
READERS = [
    ("solve INSTANCE", ["solve", "{bad}"]),
    ("solve --initial", ["solve", "{tiny}", "--initial", "{bad}"]),
    ("import FILE", ["import", "{bad}", "-o", "{out}"]),
    ("verify INSTANCE", ["verify", "{bad}", "{plan}"]),
    ("verify PLAN", ["verify", "{tiny}", "{bad}"]),
    ("export-pddl INSTANCE", ["export-pddl", "{bad}", "-o", "{out}"]),
    ("export-smt INSTANCE", ["export-smt", "{bad}", "-o", "{out}", "--horizon", "1"]),
    ("plot INSTANCE", ["plot", "{bad}", "-o", "{out}"]),
    ("plot PLAN", ["plot", "{tiny}", "{bad}", "-o", "{out}"]),
]


def _feed_fifo(path: Path, size: int) -> None:
    """Make ``path`` a FIFO and start a thread that writes ``size`` bytes into it (stopped by a broken pipe)."""
    import threading

    os.mkfifo(path)

    def feed() -> None:
        try:
            with open(path, "wb", buffering=0) as fh:
                for _ in range(size // 4096 + 1):
                    fh.write(b"x" * 4096)
        except BrokenPipeError:
            pass

    threading.Thread(target=feed, daemon=True).start()


def _unblock(path: Path) -> None:
    """Open a FIFO for reading and close it, so that a writer still waiting for a reader gives up."""
    with contextlib.suppress(OSError):
        os.close(os.open(path, os.O_RDONLY | os.O_NONBLOCK))


@needs_devices
@pytest.mark.parametrize("kind", ["dev-zero", "fifo", "large-file"])
@pytest.mark.parametrize(("reader", "args"), READERS, ids=[r for r, _ in READERS])
def test_every_reader_is_bounded(
    reader: str, args: list[str], kind: str, small_limit: None, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that every command's every input file, as /dev/zero, a FIFO fed past the limit or a file
    over the limit, is refused with one line naming it and the limit, exit 1, and nothing written."""
    plan = _plan_file(tmp_path)
    capsys.readouterr()
    if kind == "dev-zero":
        bad = Path("/dev/zero")
    elif kind == "fifo":
        bad = tmp_path / "fifo"
        _feed_fifo(bad, 2 * SMALL)
    else:
        bad = _sparse(tmp_path / "big.input", SMALL + 1)
    out = tmp_path / "out.file"
    argv = [a.format(bad=bad, tiny=TINY, plan=plan, out=out) for a in args]
    try:
        code, stdout, err = _run(argv, capsys)
    finally:
        if kind == "fifo":
            _unblock(bad)
    assert (code, err) == (1, f"mocct-smt: {bad}: {RULE}\n"), reader
    assert "Traceback" not in stdout
    assert not out.exists()


@needs_devices
@pytest.mark.parametrize("kind", ["dev-zero", "fifo"])
def test_batch_reads_every_instance_bounded(kind: str, small_limit: None, tmp_path: Path) -> None:
    """Tests that batch gives an error row (no run) for /dev/zero or a FIFO fed past the limit."""
    bad = Path("/dev/zero") if kind == "dev-zero" else tmp_path / "fifo"
    if kind == "fifo":
        _feed_fifo(bad, 2 * SMALL)
    out = tmp_path / "out.jsonl"
    try:
        summary = batch([str(bad)], ["astar"], out, progress=False)
    finally:
        if kind == "fifo":
            _unblock(bad)
    assert summary.exit_code == 1
    (row,) = map(json.loads, out.read_text().splitlines())
    assert (row["status"], row["message"]) == ("error", f"{bad}: {RULE}")


def test_batch_resume_reads_its_results_file_bounded(small_limit: None, tmp_path: Path) -> None:
    """Tests that a results file over the limit, to be resumed, is refused with one line, not read whole."""
    out = _sparse(tmp_path / "out.jsonl", SMALL + 1)
    with pytest.raises(OutputError, match=re.escape(f"cannot resume the results file: {RULE}")):
        batch([str(TINY)], ["astar"], out, progress=False)


def test_import_has_the_one_limit(small_limit: None, tmp_path: Path) -> None:
    """Tests that import refuses a routing file by the one limit and its message, as every reader (issue 34, item 13)."""
    from mocct_smt.routing_io import import_routing

    big = _sparse(tmp_path / "big.vrp", SMALL + 1)
    with pytest.raises(InstanceError) as info:
        import_routing(big)
    assert str(info.value) == f"{big}: {RULE}"


#: Files the package reads other than through mocct_smt.io, each with its reason: none is a user's input.
_NOT_USER_INPUT = {
    ("mocct_smt/pddl/planners.py", "log_path.read_text("): "the planner's own log, in a folder of its run",
    ("mocct_smt/pddl/planners.py", "f.read_text("): "the planner's own plan files, in a folder of its run",
    ("mocct_smt/pddl/benchmarks.py", ".read_text()"): "the repository's own scenario files and README",
    ("mocct_smt/batch/results.py", '.open("r+b")'): "opened to cut a torn last row, after the bounded read",
}


def test_no_reader_bypasses_the_bounded_read() -> None:
    """Tests the class: no module of the package reads a file except through mocct_smt.io (or a listed own file)."""
    import re as _re

    root = Path(__file__).resolve().parents[1]
    reads = _re.compile(r"\.read_text\(|\.read_bytes\(|(?<![\w.])open\([^)]*\"r|\bopen\([^,)]*\)")
    found = []
    for path in sorted((root / "mocct_smt").rglob("*.py")):
        rel = path.relative_to(root).as_posix()
        if rel == "mocct_smt/io.py":
            continue
        for lineno, line in enumerate(path.read_text().splitlines(), 1):
            if reads.search(line) and not any(rel == f and key in line for f, key in _NOT_USER_INPUT):
                found.append(f"{rel}:{lineno}: {line.strip()}")
    assert found == []
