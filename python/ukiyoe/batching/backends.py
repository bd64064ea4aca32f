"""Where a batch's workers run: local processes (:class:`LocalPool`) or Ray actors
(:class:`RayPool`). Both hold a fixed number of slots, each a long-lived :class:`Worker`
that renders one item at a time; a slot whose worker died reports a :class:`Crash` and is
started again by :meth:`restart`.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
from multiprocessing.connection import Connection, wait
from typing import Any, Protocol, Union

from .job import Item, Job
from .worker import Worker

__all__ = ["Backend", "Crash", "LocalPool", "RAY_PACKAGE", "RayPool", "Result"]

RAY_PACKAGE = "pip install 'ukiyoe[ray]'"


class Crash(str):
    """Why a slot's worker died (e.g. ``"worker 1 was killed by SIGKILL"``)."""


Result = Union[dict, Crash]


class Backend(Protocol):
    """A pool of workers, one item at a time each."""

    name: str

    @property
    def slots(self) -> int:
        """How many workers."""

    def start(self) -> None:
        """Starts the workers."""

    def submit(self, slot: int, item: Item) -> None:
        """Gives ``item`` to the idle worker ``slot``."""

    def wait(self, timeout: float | None) -> list[tuple[int, Result]]:
        """The slots that finished within ``timeout`` seconds and their results."""

    def restart(self, slot: int) -> None:
        """Replaces the worker of ``slot`` (after a crash)."""

    def close(self, now: bool = False) -> None:
        """Stops the workers: after their current item, or at once with ``now``."""


def _process_main(conn: Connection, job: Job, name: str, worker_class: type[Worker]) -> None:
    """A local worker process: renders the items its connection sends until it sends None."""
    # Ctrl-C reaches the whole process group; the parent decides what stops.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    worker = worker_class(job, name)
    while True:
        try:
            item = conn.recv()
        except EOFError:
            return
        if item is None:
            return
        conn.send(worker.render(item))


class LocalPool:
    """``workers`` processes on this machine, started with ``spawn`` (never ``fork``: a
    forked child would share the parent's GPU device)."""

    name = "local"

    def __init__(self, job: Job, workers: int, worker_class: type[Worker] = Worker) -> None:
        self._job = job
        self._count = workers
        self._worker_class = worker_class
        self._context = multiprocessing.get_context("spawn")
        self._processes: list[Any] = [None] * workers
        self._conns: list[Connection | None] = [None] * workers
        self._busy: set[int] = set()

    @property
    def slots(self) -> int:
        """How many workers."""
        return self._count

    def start(self) -> None:
        """Starts the workers."""
        for slot in range(self._count):
            self._start(slot)

    def _start(self, slot: int) -> None:
        parent, child = self._context.Pipe()
        process = self._context.Process(
            target=_process_main,
            args=(child, self._job, f"local-{slot}", self._worker_class),
            name=f"ukiyoe-batch-{slot}",
            daemon=True,
        )
        process.start()
        child.close()
        self._processes[slot], self._conns[slot] = process, parent

    def submit(self, slot: int, item: Item) -> None:
        """Gives ``item`` to the idle worker ``slot``."""
        conn = self._conns[slot]
        assert conn is not None
        try:
            conn.send(item)
        except OSError:  # the worker died while idle: a fresh one takes the item
            self.restart(slot)
            conn = self._conns[slot]
            assert conn is not None
            conn.send(item)
        self._busy.add(slot)

    def wait(self, timeout: float | None) -> list[tuple[int, Result]]:
        """The slots that finished within ``timeout`` seconds and their results."""
        watched: dict[Any, int] = {}
        for slot in self._busy:
            watched[self._conns[slot]] = slot
            watched[self._processes[slot].sentinel] = slot
        done: dict[int, Result] = {}
        for ready in wait(list(watched), timeout):
            slot = watched[ready]
            if slot in done:
                continue
            conn = self._conns[slot]
            assert conn is not None
            try:
                if conn.poll():
                    done[slot] = conn.recv()
                    continue
            except (EOFError, OSError):
                pass
            process = self._processes[slot]
            process.join(5)
            done[slot] = Crash(f"worker {slot} {_died(process.exitcode)}")
        self._busy -= set(done)
        return list(done.items())

    def restart(self, slot: int) -> None:
        """Replaces the worker of ``slot`` (after a crash)."""
        self._stop(slot, now=True)
        self._start(slot)

    def _stop(self, slot: int, now: bool) -> None:
        process, conn = self._processes[slot], self._conns[slot]
        if process is None:
            return
        if conn is not None:
            if not now:
                try:
                    conn.send(None)
                except OSError:
                    pass
            conn.close()
        process.join(None if not now else 0)
        if process.is_alive():
            process.kill()
            process.join()
        self._processes[slot] = self._conns[slot] = None
        self._busy.discard(slot)

    def close(self, now: bool = False) -> None:
        """Stops the workers: after their current item, or at once with ``now``."""
        for slot in range(self._count):
            self._stop(slot, now)


def _died(exitcode: int | None) -> str:
    if exitcode is not None and exitcode < 0:
        try:
            return f"was killed by {signal.Signals(-exitcode).name}"
        except ValueError:
            return f"was killed by signal {-exitcode}"
    return f"exited with status {exitcode}"


class _RayWorker:
    """A Ray actor holding one :class:`Worker`."""

    def __init__(self, job: Job, name: str, worker_class: type[Worker]) -> None:
        if not os.environ.get("XDG_RUNTIME_DIR"):
            os.environ.setdefault("NODEVICE_SELECT", "1")
        self._worker = worker_class(job, name)

    def render(self, item: Item) -> dict:
        """See :meth:`Worker.render`."""
        return self._worker.render(item)


class RayPool:
    """Ray actors, each holding a :class:`Worker`, on the cluster at ``address`` (``ray.init``
    of a local instance with ``workers`` CPUs when None). One actor per ``workers`` (default:
    one per GPU of the cluster, else per CPU); each asks for a GPU (a share of one when there
    are more actors than GPUs) when the cluster has any."""

    name = "ray"

    def __init__(
        self,
        job: Job,
        workers: int | None,
        address: str | None = None,
        worker_class: type[Worker] = Worker,
    ) -> None:
        self._ray = import_ray()
        self._job = job
        self._workers = workers
        self._address = address
        self._worker_class = worker_class
        self._actors: list[Any] = []
        self._pending: dict[Any, int] = {}
        self._started_ray = False
        self._actor_class: Any = None

    @property
    def slots(self) -> int:
        """How many workers."""
        return len(self._actors)

    def start(self) -> None:
        """Starts the workers."""
        ray = self._ray
        if not ray.is_initialized():
            ray.init(
                address=self._address,
                num_cpus=(self._workers or os.cpu_count() or 1) if self._address is None else None,
                include_dashboard=False,
                log_to_driver=False,
                logging_level="ERROR",
                configure_logging=True,
            )
            self._started_ray = True
        resources = ray.cluster_resources()
        gpus = float(resources.get("GPU", 0.0))
        count = self._workers or int(gpus or resources.get("CPU", 1.0)) or 1
        options: dict[str, Any] = {"num_cpus": 1, "max_restarts": 0}
        if gpus > 0:
            options["num_gpus"] = min(1.0, gpus / count)
        self._actor_class = ray.remote(**options)(_RayWorker)
        self._actors = [self._new_actor(slot) for slot in range(count)]

    def _new_actor(self, slot: int) -> Any:
        return self._actor_class.remote(self._job, f"ray-{slot}", self._worker_class)

    def submit(self, slot: int, item: Item) -> None:
        """Gives ``item`` to the idle worker ``slot``."""
        self._pending[self._actors[slot].render.remote(item)] = slot

    def wait(self, timeout: float | None) -> list[tuple[int, Result]]:
        """The slots that finished within ``timeout`` seconds and their results."""
        ray = self._ray
        if not self._pending:
            return []
        ready, _ = ray.wait(list(self._pending), num_returns=1, timeout=timeout)
        done: list[tuple[int, Result]] = []
        for ref in ready:
            slot = self._pending.pop(ref)
            try:
                done.append((slot, ray.get(ref)))
            except ray.exceptions.RayActorError as error:
                reason = " ".join(str(error).split())[:200]
                done.append((slot, Crash(f"Ray actor {slot} died: {reason}")))
            except ray.exceptions.RayError as error:
                done.append((slot, Crash(f"Ray task on actor {slot} failed: {error}")))
        return done

    def restart(self, slot: int) -> None:
        """Replaces the worker of ``slot`` (after a crash)."""
        self._ray.kill(self._actors[slot], no_restart=True)
        self._actors[slot] = self._new_actor(slot)

    def close(self, now: bool = False) -> None:
        """Stops the workers: after their current item, or at once with ``now``."""
        ray = self._ray
        if not now and self._pending:
            ray.wait(list(self._pending), num_returns=len(self._pending))
        for actor in self._actors:
            ray.kill(actor, no_restart=True)
        self._actors, self._pending = [], {}
        if self._started_ray:
            ray.shutdown()
            self._started_ray = False


def import_ray() -> Any:
    """The ``ray`` module; :class:`MissingPackageError` saying how to install it."""
    from .._files import MissingPackageError

    try:
        import ray  # type: ignore[import-not-found,unused-ignore]
    except ImportError:
        raise MissingPackageError(f"ukiyoe batch --ray needs Ray: {RAY_PACKAGE}") from None
    return ray
