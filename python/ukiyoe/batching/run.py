"""Running a job: skip what an earlier run finished, hand the rest to a backend's workers,
record every item in the manifest, and stop cleanly on Ctrl-C."""

from __future__ import annotations

import os
import sys
import time
from collections import OrderedDict, deque
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from . import manifest
from .backends import Backend, Crash, LocalPool, RayPool
from .job import Item, Job, file_digest, input_hash, load_job
from .worker import failure

__all__ = ["BatchInterrupted", "BatchSummary", "batch", "default_workers", "run_job"]


@dataclass(frozen=True)
class BatchSummary:
    """What a run did: items ``rendered`` (status ok), ``skipped`` (finished by an earlier
    run) and ``failed`` (status error) of ``total``, in ``seconds`` of wall time, on
    ``backend``; ``rows`` are the manifest's, in the job's order."""

    total: int
    rendered: int
    skipped: int
    failed: int
    seconds: float
    backend: str
    manifest: Path
    rows: tuple[dict[str, Any], ...] = ()
    interrupted: bool = False

    @property
    def items_per_second(self) -> float:
        """Items rendered or failed per second of wall time (skipped ones cost nothing)."""
        worked = self.rendered + self.failed
        return worked / self.seconds if self.seconds > 0 else 0.0

    def __str__(self) -> str:
        stopped = " (interrupted)" if self.interrupted else ""
        return (
            f"{self.rendered} rendered, {self.skipped} skipped, {self.failed} failed of "
            f"{self.total} items in {self.seconds:.1f} s ({self.items_per_second:.2f} items/s, "
            f"{self.backend}){stopped}; manifest {self.manifest}"
        )


class BatchInterrupted(KeyboardInterrupt):
    """Ctrl-C stopped the run after its running items finished; ``summary`` says what was
    done (the manifest is written; running the job again resumes it)."""

    def __init__(self, summary: BatchSummary) -> None:
        super().__init__(str(summary))
        self.summary = summary


def default_workers() -> int:
    """Local workers when none are asked for: one per CPU. Most of an item's time is spent
    on one thread (encoding the PNG takes about three quarters of it at 640x360 on
    lavapipe), so a worker per CPU keeps them busy even though lavapipe's rasteriser is
    threaded; each worker holds its own device and meshes, so fewer save memory."""
    return max(1, os.cpu_count() or 1)


def batch(
    job: Job | str | os.PathLike[str],
    *,
    workers: int | None = None,
    ray: bool | str | None = None,
    retries: int = 1,
    progress: bool | None = None,
) -> BatchSummary:
    """Renders every item of ``job`` (a :class:`Job` or a job file, see
    :func:`load_job`) that an earlier run did not finish with the same inputs.

    Locally ``workers`` processes (default :func:`default_workers`) each keep one
    renderer and the meshes they read. With ``ray`` (True for a local Ray instance, or a
    cluster address such as ``"auto"`` or ``"ray://head:10001"``) Ray actors do the work
    instead; it needs ``pip install 'ukiyoe[ray]'``. Both write the same files.

    A model that cannot be read, or a worker that dies (tried again ``retries`` times on a
    fresh worker), becomes an error row and the run goes on. ``progress`` shows a bar
    (default: when stderr is a terminal). Ctrl-C lets the running items finish, writes the
    manifest and raises :class:`BatchInterrupted`.
    """
    if not isinstance(job, Job):
        job = load_job(job)
    if workers is not None and (
        isinstance(workers, bool) or not isinstance(workers, int) or workers < 1
    ):
        raise ValueError(f"workers must be a whole number of at least 1, got {workers!r}")
    if isinstance(retries, bool) or not isinstance(retries, int) or retries < 0:
        raise ValueError(f"retries must be a whole number of at least 0, got {retries!r}")
    backend: Backend
    if ray is None or ray is False:
        backend = LocalPool(job, workers or default_workers())
    else:
        address = None if ray is True else str(ray)
        backend = RayPool(job, workers, address)
    return run_job(job, backend, retries=retries, progress=progress)


def run_job(
    job: Job, backend: Backend, *, retries: int = 1, progress: bool | None = None
) -> BatchSummary:
    """Runs ``job`` on ``backend`` (see :func:`batch`)."""
    from tqdm import tqdm

    start = time.perf_counter()
    run = datetime.now(timezone.utc).isoformat(timespec="seconds")
    job.output.mkdir(parents=True, exist_ok=True)
    items = job.items()
    kinds = list(job.outputs())
    show = sys.stderr.isatty() if progress is None else progress
    with _locked(job.output):
        _remove_partials(job.output)
        previous = manifest.read_latest(job.manifest)
        rows: dict[int, dict[str, Any]] = {}
        journal = manifest.Journal(job.manifest)
        bar = tqdm(total=len(items), desc="batch", unit="item", disable=not show)
        interrupted = False
        try:

            def record(index: int, row: dict[str, Any]) -> None:
                rows[index] = row
                journal.write(row)
                bar.update(1)
                if row["status"] == "error":
                    bar.set_postfix(failed=sum(r["status"] == "error" for r in rows.values()))

            todo = _plan(job, items, previous, kinds, run, record)
            if todo:
                _dispatch(job, backend, todo, retries, run, record)
        except KeyboardInterrupt:
            interrupted = True
        finally:
            bar.close()
            journal.close()
            ordered = [rows.get(i) or previous.get(item.key) for i, item in enumerate(items)]
            final = tuple(r for r in ordered if r is not None)
            manifest.rewrite(job.manifest, final)
            if job.parquet and final:
                manifest.write_parquet(job.output / "manifest.parquet", final)
    this_run = [r for r in rows.values()]
    summary = BatchSummary(
        total=len(items),
        rendered=sum(r["status"] == "ok" for r in this_run),
        skipped=sum(r["status"] == "skipped" for r in this_run),
        failed=sum(r["status"] == "error" for r in this_run),
        seconds=time.perf_counter() - start,
        backend=backend.name,
        manifest=job.manifest,
        rows=final,
        interrupted=interrupted,
    )
    if interrupted:
        raise BatchInterrupted(summary)
    return summary


_Todo = tuple[int, Item, str]


def _plan(
    job: Job,
    items: list[Item],
    previous: dict[str, dict[str, Any]],
    kinds: list[str],
    run: str,
    record: Any,
) -> list[_Todo]:
    """Records the items an earlier run finished (skipped) and those whose model cannot be
    read (errors); returns the others with their input hashes."""
    digests: dict[Path, str | OSError] = {}
    todo = []
    for index, item in enumerate(items):
        if item.model not in digests:
            try:
                digests[item.model] = file_digest(item.model)
            except OSError as error:
                digests[item.model] = error
        digest = digests[item.model]
        if isinstance(digest, OSError):
            message = f"{item.model}: cannot read the file: {digest.strerror or digest}"
            record(index, _row(job, item, "", run, failure(message)))
            continue
        hashed = input_hash(digest, job.settings(item))
        old = previous.get(item.key)
        if (
            old is not None
            and old.get("input_hash") == hashed
            and manifest.intact(old, job.output, kinds)
        ):
            record(index, {**old, "status": "skipped", "run": run})
        else:
            todo.append((index, item, hashed))
    return todo


def _dispatch(
    job: Job, backend: Backend, todo: list[_Todo], retries: int, run: str, record: Any
) -> None:
    """Hands ``todo`` to the backend's workers, a worker's next item preferably of the
    model it drew last (its meshes are loaded), and records each result."""
    queues: OrderedDict[Path, deque[_Todo]] = OrderedDict()
    for entry in todo:
        queues.setdefault(entry[1].model, deque()).append(entry)
    attempts: dict[int, int] = {}
    backend.start()
    running: dict[int, _Todo] = {}
    last: dict[int, Path] = {}
    try:
        while queues or running:
            for slot in range(backend.slots):
                if slot in running or not queues:
                    continue
                busy = {entry[1].model for entry in running.values()}
                model = last.get(slot)
                if model is None or model not in queues:
                    model = next((m for m in queues if m not in busy), next(iter(queues)))
                entry = queues[model].popleft()
                if not queues[model]:
                    del queues[model]
                backend.submit(slot, entry[1])
                running[slot], last[slot] = entry, model
            for slot, result in backend.wait(None):
                index, item, hashed = running.pop(slot)
                if isinstance(result, Crash):
                    backend.restart(slot)
                    attempts[index] = attempts.get(index, 0) + 1
                    if attempts[index] <= retries:
                        queues.setdefault(item.model, deque()).appendleft((index, item, hashed))
                        queues.move_to_end(item.model, last=False)
                        continue
                    tries = "once" if attempts[index] == 1 else f"{attempts[index]} times"
                    result = failure(
                        f"{item.model}: {result} while rendering {item.key} (tried {tries})"
                    )
                record(index, _row(job, item, hashed, run, result))
    except KeyboardInterrupt:
        # Stop handing out items; let the running ones finish (a second Ctrl-C stops them).
        try:
            while running:
                for slot, result in backend.wait(None):
                    index, item, hashed = running.pop(slot)
                    if not isinstance(result, Crash):
                        record(index, _row(job, item, hashed, run, result))
        except KeyboardInterrupt:
            backend.close(now=True)
            raise
        backend.close()
        raise
    backend.close()


def _row(job: Job, item: Item, hashed: str, run: str, result: dict[str, Any]) -> dict[str, Any]:
    settings = job.settings(item)
    return {
        "key": item.key,
        "model": str(item.model),
        "view": settings["view"],
        "style": settings["style"],
        "size": settings["size"],
        **{k: result[k] for k in ("status", "error", "outputs", "sha256")},
        "input_hash": hashed,
        **{k: result[k] for k in ("timings", "worker", "seconds")},
        "run": run,
    }


@contextmanager
def _locked(folder: Path) -> Iterator[None]:
    """Holds ``folder/.ukiyoe-batch.lock``: a second run on the same folder fails at once."""
    try:
        import fcntl
    except ImportError:  # not POSIX: no lock
        yield
        return
    with open(folder / ".ukiyoe-batch.lock", "w") as lock:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            raise RuntimeError(f"another batch is writing to {folder}") from None
        yield


def _remove_partials(folder: Path) -> None:
    """Removes the temporary files of a run that was killed (``.NAME-XXXX.partial.SUFFIX``,
    what :func:`ukiyoe._files.atomic_outputs` makes)."""
    for path in folder.rglob(".*.partial*"):
        if path.is_file():
            path.unlink(missing_ok=True)
