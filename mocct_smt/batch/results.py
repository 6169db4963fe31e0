"""The results file: its columns, whole rows appended with ``fsync``, reading it back to resume, and the plans folder."""

from __future__ import annotations

import csv
import hashlib
import io
import json
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from ..errors import OutputError, UsageError

#: The columns of a results file, in order; ``--against`` adds AGAINST_COLUMNS.
RESULT_COLUMNS: tuple[str, ...] = (
    "instance", "engine", "status", "cost", "lower_bound", "time_s", "peak_memory_mb",
    "time_limit_s", "memory_limit_mb", "plan", "message", "stats", "finished",
)
AGAINST_COLUMNS: tuple[str, ...] = ("optimum", "gap_percent")


def _plan_dir(results: Path) -> Path:
    return results.with_name(results.stem + ".plans")


def _plan_name(instance: str, engine: str) -> str:
    digest = hashlib.sha1(instance.encode("utf-8")).hexdigest()[:6]
    safe = "".join(c if c.isalnum() or c in "-_" else "_" for c in engine)
    return f"{Path(instance).stem}-{digest}.{safe}.json"


def _num(x: Any, nd: int = 9) -> Any:
    return round(x, nd) if isinstance(x, float) and math.isfinite(x) else x



def _as_float(x: Any) -> float | None:
    if x is None or x == "":
        return None
    try:
        return float(x)
    except (TypeError, ValueError):
        return None


class ResultsFile:
    """A CSV or JSONL results file that grows by whole rows.

    Each row is one ``os.write`` of a complete line on a file opened for
    appending, then ``fsync``: a crash or an interrupt leaves only whole rows
    (a torn last line, after a power cut, is dropped when the file is read
    again).
    """

    def __init__(self, path: Path, columns: Sequence[str]):
        suffix = path.suffix.lower()
        if suffix not in (".csv", ".jsonl"):
            raise UsageError(f"-o {path}: the results file must end in .csv or .jsonl")
        # a symlink is written through, to its target
        self.path = Path(os.path.realpath(path)) if path.is_symlink() else path
        self.columns = tuple(columns)
        self.csv = suffix == ".csv"
        self._fd: int | None = None

    def read(self) -> list[dict[str, Any]]:
        """The rows already in the file (a torn last line is cut off)."""
        from ..io import InputTooLarge, read_input

        try:
            data = read_input(self.path)
        except FileNotFoundError:
            return []
        except InputTooLarge as exc:
            raise OutputError(f"{self.path}: cannot resume the results file: {exc.rule}") from None
        except OSError as exc:
            raise OutputError(f"{self.path}: cannot read the results file ({exc.strerror})") from None
        if data and not data.endswith(b"\n"):
            data = data[: data.rfind(b"\n") + 1]
            try:
                with self.path.open("r+b") as fh:
                    fh.truncate(len(data))
            except OSError as exc:
                raise OutputError(f"{self.path}: cannot repair the torn last row ({exc.strerror})") from None
        text = data.decode("utf-8", "replace")
        if not text.strip():
            return []
        if self.csv:
            reader = csv.DictReader(io.StringIO(text))
            if tuple(reader.fieldnames or ()) != self.columns:
                raise UsageError(
                    f"{self.path}: its columns are not this batch's ({', '.join(reader.fieldnames or [])}); "
                    "use --no-resume to start it over, or another -o"
                )
            rows: list[dict[str, Any]] = list(reader)
            return rows
        rows = []
        for lineno, line in enumerate(text.splitlines(), 1):
            if not line.strip():
                continue
            try:
                row = json.loads(line)
            except ValueError:
                raise UsageError(f"{self.path}:{lineno}: not a JSON row; use --no-resume or another -o") from None
            if not isinstance(row, dict) or "instance" not in row or "engine" not in row:
                raise UsageError(f"{self.path}:{lineno}: not a results row; use --no-resume or another -o")
            if tuple(row) != self.columns:
                raise UsageError(
                    f"{self.path}:{lineno}: its columns are not this batch's ({', '.join(row)}); "
                    "use --no-resume to start it over, or another -o"
                )
            rows.append(row)
        return rows

    def start(self, fresh: bool, keep: Sequence[Mapping[str, Any]] | None = None) -> None:
        """Open for appending; ``fresh`` (or a new file) starts with just the header, ``keep`` with these rows only.

        ``keep`` rewrites the file at once (:func:`~mocct_smt.io.write_atomic`):
        the rows of an earlier batch that are kept, as they were.
        """
        from ..io import write_atomic

        header = self._line(dict(zip(self.columns, self.columns, strict=True))) if self.csv else ""
        if keep is not None:
            write_atomic(self.path, header + "".join(self._line(r) for r in keep))
        elif fresh or not self.path.exists() or self.path.stat().st_size == 0:
            write_atomic(self.path, header)
        try:
            self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND)
        except OSError as exc:
            raise OutputError(f"{self.path}: cannot write the file ({exc.strerror})") from None

    def _line(self, row: Mapping[str, Any]) -> str:
        if self.csv:
            def cell(v: Any) -> Any:
                if v is None:
                    return ""
                if isinstance(v, dict):
                    return json.dumps(v, separators=(",", ":"))
                # one row, one line: the torn-row repair in read() cuts at a newline
                return " ".join(v.splitlines()) if isinstance(v, str) else v

            buf = io.StringIO()
            csv.writer(buf, lineterminator="\n").writerow([cell(row.get(c)) for c in self.columns])
            return buf.getvalue()
        return json.dumps({c: row.get(c) for c in self.columns}, separators=(",", ":")) + "\n"

    def append(self, row: Mapping[str, Any]) -> None:
        assert self._fd is not None
        data = self._line(row).encode("utf-8")
        try:
            os.write(self._fd, data)
            os.fsync(self._fd)
        except OSError as exc:
            raise OutputError(f"{self.path}: cannot write the file ({exc.strerror})") from None

    def close(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None
