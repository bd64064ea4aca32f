"""The manifest: one JSON row per item in ``manifest.jsonl`` (and ``manifest.parquet``).

While a job runs, each row is appended to ``manifest.jsonl`` as its item finishes and
flushed, so a job killed part way keeps a record of what it finished; the next run reads
the latest row of each item. When a run ends (done or interrupted) the file is rewritten,
atomically, with exactly one row per item of the job, in the job's order.

A row: ``key``, ``model``, ``view``, ``style``, ``size``, ``status`` (``"ok"``,
``"skipped"``: done by an earlier run, or ``"error"``), ``error``, ``outputs`` (paths
relative to the manifest's folder, by kind: ``png``, ``svg``, ``strokes``, ``ids``),
``sha256`` (of each output), ``input_hash``, ``timings`` (ms), ``worker``, ``seconds`` and
``run`` (when the run that made it started, UTC).
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import IO, Any

from .._files import MissingPackageError, atomic_outputs

__all__ = ["PARQUET_PACKAGE", "Journal", "intact", "read_latest", "rewrite", "write_parquet"]

PARQUET_PACKAGE = "pip install 'ukiyoe[parquet]'"


def read_latest(path: Path) -> dict[str, dict[str, Any]]:
    """The latest row of each key in the manifest at ``path`` (none when it is missing);
    lines that are not rows (a row cut short by a kill) are passed over."""
    rows: dict[str, dict[str, Any]] = {}
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return rows
    for line in text.splitlines():
        try:
            row = json.loads(line)
        except ValueError:
            continue
        if isinstance(row, dict) and isinstance(row.get("key"), str):
            rows[row["key"]] = row
    return rows


def intact(row: Mapping[str, Any], folder: Path, kinds: Iterable[str]) -> bool:
    """Whether ``row`` finished every output of ``kinds`` and each file in ``folder`` still
    has the bytes it wrote (by sha256)."""
    if row.get("status") not in ("ok", "skipped"):
        return False
    outputs, digests = row.get("outputs") or {}, row.get("sha256") or {}
    for kind in kinds:
        if kind not in outputs or kind not in digests:
            return False
        try:
            data = (folder / outputs[kind]).read_bytes()
        except OSError:
            return False
        if hashlib.sha256(data).hexdigest() != digests[kind]:
            return False
    return True


class Journal:
    """Rows appended to the manifest as items finish, each flushed at once."""

    def __init__(self, path: Path) -> None:
        self._file: IO[str] | None = open(path, "a+", encoding="utf-8")
        self._file.seek(0, 2)
        if self._file.tell() > 0:
            self._file.seek(self._file.tell() - 1)
            if self._file.read(1) != "\n":  # a row cut short by a kill: end it
                self._file.write("\n")

    def write(self, row: Mapping[str, Any]) -> None:
        """Appends ``row`` and flushes it to the file."""
        assert self._file is not None
        self._file.write(json.dumps(row, separators=(",", ":")) + "\n")
        self._file.flush()

    def close(self) -> None:
        """Closes the file (again: nothing)."""
        if self._file is not None:
            self._file.close()
            self._file = None


def rewrite(path: Path, rows: Iterable[Mapping[str, Any]]) -> None:
    """Replaces the manifest with ``rows``, atomically."""
    with atomic_outputs(path) as (partial,):
        with open(partial, "w", encoding="utf-8") as file:
            for row in rows:
                file.write(json.dumps(row, separators=(",", ":")) + "\n")


def write_parquet(path: Path, rows: Iterable[Mapping[str, Any]]) -> None:
    """``rows`` as a Parquet table at ``path``, atomically: nested fields become dotted
    columns (``outputs.png``, ``timings.total``, ...); the style's line settings a JSON
    string. Needs pyarrow: :class:`MissingPackageError` saying how to install it."""
    pq, pa = import_parquet()
    flat = [_flat(row) for row in rows]
    names: dict[str, None] = {}
    for row in flat:
        names.update(dict.fromkeys(row))
    table = pa.table({name: [row.get(name) for row in flat] for name in names})
    with atomic_outputs(path) as (partial,):
        pq.write_table(table, partial)


def import_parquet() -> tuple[Any, Any]:
    """``(pyarrow.parquet, pyarrow)``; :class:`MissingPackageError` saying how to install."""
    try:
        import pyarrow as pa  # type: ignore[import-not-found,import-untyped,unused-ignore]
        import pyarrow.parquet as pq  # type: ignore[import-not-found,import-untyped,unused-ignore]
    except ImportError:
        raise MissingPackageError(
            f"writing the manifest as Parquet needs pyarrow: {PARQUET_PACKAGE}"
        ) from None
    return pq, pa


def _flat(row: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    flat: dict[str, Any] = {}
    for name, value in row.items():
        column = prefix + name
        if column == "style.lines":
            flat[column] = json.dumps(value, sort_keys=True)
        elif isinstance(value, Mapping):
            flat.update(_flat(value, column + "."))
        else:
            flat[column] = value
    return flat
