"""Batch rendering: models × views × styles × sizes, on one machine or a Ray cluster.

::

    import ukiyoe as ue

    job = ue.Job(["models/"], "out", views=8, styles=("edo", "ink-only"), svg=True)
    print(ue.batch(job, workers=2))          # or ue.batch("job.toml", ray=True)

A :class:`Job` expands into :class:`Item` s (:meth:`Job.items`), each written as
``OUT/MODEL/VIEW-STYLE-WxH.png`` (and ``.svg``, ``.strokes.npz`` or ``.strokes.json``,
``.ids.npz`` when asked) with one row in ``OUT/manifest.jsonl`` (see
:mod:`ukiyoe.batching.manifest`). Running a job again skips the items whose files exist with
the same input hash (the model's bytes and the item's settings); every file is written under
a temporary name and renamed into place, so a killed run leaves nothing half written.
"""

from __future__ import annotations

from .backends import LocalPool, RayPool
from .job import CAMERA_FILE_SUFFIX, Item, Job, Style, View, load_job
from .run import BatchInterrupted, BatchSummary, batch, default_workers, run_job
from .worker import Worker

__all__ = [
    "CAMERA_FILE_SUFFIX",
    "BatchInterrupted",
    "BatchSummary",
    "Item",
    "Job",
    "LocalPool",
    "RayPool",
    "Style",
    "View",
    "Worker",
    "batch",
    "default_workers",
    "load_job",
    "run_job",
]
