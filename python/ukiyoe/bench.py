"""Per-stage timings on the paper's scenes (``ukiyoe bench``).

The paper (Table 1) renders Boxes (36 triangles), Magnolia (1372), Tower (3676), Teapot
(6320) and Trumpet (23,255) at 720p with a 720p reference image. Boxes and the tower are
procedural here; the others come from the shared test models when they are present. Each
scene reports the median milliseconds of every stage, the frames per second that the median
total gives, and the ratio of that total to a plain render of the same scene (the cost of
the ukiyo-e look over drawing the scene at all). The orbit fps are sustained: as many frames
again, each 1° further round, timed from Python end to end (stroke memory and all; the orbit
reads no `Frame.strokes`, which are made when first read), as the viewer draws them, and the
same orbit again through `Renderer.render_frames`, which draws each next frame's colour
blocks and reference pass while the frame before is analysed (as `ukiyoe turntable` does).

``ukiyoe bench --overhead`` (:func:`run_overhead`) times what a frame costs outside the core
for scenes of many objects.
"""

from __future__ import annotations

import os
import statistics
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .camera import Camera
from .demo import boxes
from .frame import STAGES
from .renderer import Renderer
from .scene import Mesh, Scene
from .styles import Preset

__all__ = [
    "BenchResult",
    "SoakSample",
    "paper_scenes",
    "models_folder",
    "run_bench",
    "format_table",
    "run_soak",
    "format_soak",
    "box_grid",
    "OverheadResult",
    "run_overhead",
    "format_overhead",
    "BatchBench",
    "BatchBenchResult",
    "run_batch_bench",
    "format_batch",
]

PAPER_MODELS = ("magnolia", "teapot", "trumpet")
"""Paper scenes read from the shared models folder."""


@dataclass(frozen=True)
class BenchResult:
    """Median timings of one scene: ``stages`` maps :data:`ukiyoe.STAGES` to milliseconds;
    ``plain_ms`` is the median plain render; ``orbit_fps`` the frames per second sustained
    over an orbit, measured from Python, one :meth:`Renderer.render_frame` a frame, and
    ``ahead_fps`` over the same orbit drawn by :meth:`Renderer.render_frames` (each next
    frame's GPU passes drawn during the analysis of the one before)."""

    name: str
    triangles: int
    stages: dict[str, float] = field(default_factory=dict)
    plain_ms: float = 0.0
    strokes: int = 0
    orbit_fps: float = 0.0
    ahead_fps: float = 0.0

    @property
    def fps(self) -> float:
        """Frames per second at the median total."""
        total = self.stages.get("total", 0.0)
        return 1000.0 / total if total > 0 else float("inf")

    @property
    def plain_ratio(self) -> float:
        """Median total over the median plain render."""
        return self.stages.get("total", 0.0) / self.plain_ms if self.plain_ms > 0 else 0.0


def models_folder() -> Path | None:
    """The shared test models: ``$UKIYOE_MODELS``, else ``shared/models`` beside the working
    directory or beside the source checkout; None when absent."""
    candidates = []
    if os.environ.get("UKIYOE_MODELS"):
        candidates.append(Path(os.environ["UKIYOE_MODELS"]))
    candidates += [
        Path.cwd().parent / "shared" / "models",
        Path.cwd() / "shared" / "models",
        Path(__file__).resolve().parents[2].parent / "shared" / "models",
    ]
    return next((c for c in candidates if c.is_dir()), None)


def _styled(scene: Scene) -> Scene:
    Preset.EDO.apply(scene)
    scene.add_default_light()
    return scene


def _boxes() -> Scene:
    from .demo import boxes

    scene = Scene()
    for (positions, faces), transform in boxes():
        scene.add_mesh(Mesh(positions, faces), transform=transform)
    return _styled(scene)


def _tower() -> Scene:
    from .demo import pagoda

    scene = Scene()
    for part in pagoda():
        scene.add_mesh(part)
    return _styled(scene)


def _model(path: str | os.PathLike[str]) -> Scene:
    return Scene.from_model(path, Preset.EDO)


def paper_scenes() -> list[tuple[str, Scene]]:
    """Boxes, Magnolia, Tower, Teapot and Trumpet, in the paper's order of size, skipping
    models that are not on this machine."""
    folder = models_folder()
    found = {}
    for name in PAPER_MODELS:
        path = folder / f"{name}.obj" if folder is not None else None
        if path is not None and path.is_file():
            found[name] = _model(path)
    scenes = [("boxes", _boxes())]
    if "magnolia" in found:
        scenes.append(("magnolia", found["magnolia"]))
    scenes.append(("tower", _tower()))
    scenes += [(n, found[n]) for n in ("teapot", "trumpet") if n in found]
    return scenes


def _time_scene(
    renderer: Renderer, name: str, scene: Scene, frames: int, warmup: int
) -> BenchResult:
    camera = Camera.fit(scene, 30.0, 20.0, renderer.aspect)
    for _ in range(warmup):
        renderer.render_frame(scene, camera)
        renderer.render_plain(scene, camera)
    samples: dict[str, list[float]] = {stage: [] for stage in STAGES}
    plain = []
    strokes = 0
    for _ in range(frames):
        frame = renderer.render_frame(scene, camera)
        for stage in STAGES:
            samples[stage].append(frame.timings.get(stage, 0.0))
        strokes = len(frame.strokes)
        start = time.perf_counter()
        renderer.render_plain(scene, camera)
        plain.append((time.perf_counter() - start) * 1000.0)
    orbit = [
        Camera.fit(scene, 30.0 + _ORBIT_STEP_DEG * (k + 1), 20.0, renderer.aspect)
        for k in range(frames)
    ]
    start = time.perf_counter()
    for view in orbit:
        renderer.render_frame(scene, view)
    orbit_s = time.perf_counter() - start
    renderer.reset()
    start = time.perf_counter()
    for _ in renderer.render_frames(scene, orbit):
        pass
    ahead_s = time.perf_counter() - start
    return BenchResult(
        name=name,
        triangles=sum(o.mesh.triangle_count for o in scene.objects),
        stages={stage: statistics.median(v) for stage, v in samples.items()},
        plain_ms=statistics.median(plain),
        strokes=strokes,
        orbit_fps=frames / orbit_s if orbit_s > 0 else float("inf"),
        ahead_fps=frames / ahead_s if ahead_s > 0 else float("inf"),
    )


_ORBIT_STEP_DEG = 1.0
"""Azimuth per frame of the sustained orbit: a brisk turn at 60 fps."""


def run_bench(
    models: Sequence[str | os.PathLike[str]] = (),
    *,
    size: tuple[int, int] = (1280, 720),
    frames: int = 30,
    warmup: int = 2,
    reference_scale: float = 1.0,
) -> list[BenchResult]:
    """Times ``models`` (default: :func:`paper_scenes`) at ``size``: ``frames`` timed frames
    after ``warmup`` untimed ones, each followed by a plain render, then ``frames`` frames of
    an orbit."""
    scenes: Iterable[tuple[str, Scene]]
    if models:
        scenes = [(Path(m).stem, _model(m)) for m in models]
    else:
        scenes = paper_scenes()
    width, height = size
    renderer = Renderer(width, height, reference_scale=reference_scale)
    return [_time_scene(renderer, n, s, frames, warmup) for n, s in scenes]


_COLUMNS = (
    ("important_edges", "edges"),
    ("reference", "ref"),
    ("reference_readback", "ref rb"),
    ("scan", "scan"),
    ("trace", "trace"),
    ("link", "link"),
    ("hidden", "hidden"),
    ("strips", "strips"),
    ("colour", "colour"),
    ("strokes", "strokes"),
    ("final_readback", "rb"),
    ("total", "total"),
)


def format_table(results: Sequence[BenchResult]) -> str:
    """A plain-text table: one row per scene, median ms per stage, fps, plain ratio and the
    fps sustained over an orbit."""
    header = [
        "scene",
        "tris",
        *(label for _, label in _COLUMNS),
        "fps",
        "plain",
        "ratio",
        "orbit fps",
        "ahead fps",
    ]
    rows = [header]
    for r in results:
        rows.append(
            [
                r.name,
                str(r.triangles),
                *(f"{r.stages.get(stage, 0.0):.2f}" for stage, _ in _COLUMNS),
                f"{r.fps:.1f}",
                f"{r.plain_ms:.2f}",
                f"{r.plain_ratio:.2f}x",
                f"{r.orbit_fps:.1f}",
                f"{r.ahead_fps:.1f}",
            ]
        )
    widths = [max(len(row[i]) for row in rows) for i in range(len(header))]
    lines = [
        "  ".join(
            cell.ljust(w) if i == 0 else cell.rjust(w)
            for i, (cell, w) in enumerate(zip(row, widths))
        )
        for row in rows
    ]
    lines.insert(1, "-" * len(lines[0]))
    return (
        "\n".join(lines) + "\n(median ms per stage; plain = plain render ms; ratio = total / plain)"
    )


def box_grid(count: int) -> Scene:
    """``count`` boxes sharing one mesh, 1.6 apart on a cubic grid, in the EDO preset with the
    default light: the scenes of many objects that the scaling study and
    :func:`run_overhead` time."""
    (positions, faces), _ = boxes()[0]
    box = Mesh(positions, faces)
    scene = Scene()
    side = int(np.ceil(count ** (1 / 3)))
    for k in range(count):
        i, j, m = k // (side * side), (k // side) % side, k % side
        transform = np.eye(4)
        transform[:3, 3] = (i * 1.6, j * 1.6, m * 1.6)
        scene.add_mesh(box, transform=transform)
    Preset.EDO.apply(scene)
    scene.add_default_light()
    return scene


@dataclass(frozen=True)
class OverheadResult:
    """Median milliseconds of a frame of ``objects`` boxes sharing one mesh, outside the core
    and in it: ``describe`` the scene in Python (``Scene._native``), the ``binding`` (the
    native call less the core's own ``frame`` total: reading the scene, handing the frame
    back), making ``Frame.strokes`` when they are first read (``strokes_ms``, ``strokes``
    of them), and ``render_frame`` as Python sees it with the strokes not read."""

    objects: int
    strokes: int
    describe_ms: float
    binding_ms: float
    frame_ms: float
    strokes_ms: float
    render_frame_ms: float


def run_overhead(
    counts: Sequence[int] = (1, 1000, 5000),
    *,
    size: tuple[int, int] = (1280, 720),
    frames: int = 8,
    warmup: int = 2,
) -> list[OverheadResult]:
    """Times :class:`OverheadResult` for each of ``counts`` boxes of :func:`box_grid`, from
    the same camera each frame."""
    from .renderer import _frame
    from .scene import _native_view

    results = []
    for count in counts:
        scene = box_grid(count)
        renderer = Renderer(*size)
        camera = Camera.fit(scene, 30.0, 20.0, renderer.aspect)
        for _ in range(warmup):
            renderer.render_frame(scene, camera)
        times: dict[str, list[float]] = {k: [] for k in ("describe", "binding", "frame")}
        times.update(strokes=[], render_frame=[])
        strokes = 0
        for _ in range(frames):
            start = time.perf_counter()
            described = _native_view(scene, camera)
            described_at = time.perf_counter()
            native = renderer._native.render_frame(*described, False)
            rendered_at = time.perf_counter()
            frame = _frame(scene, native)
            start_strokes = time.perf_counter()
            strokes = len(frame.strokes)
            end = time.perf_counter()
            times["describe"].append((described_at - start) * 1000.0)
            times["binding"].append((rendered_at - described_at) * 1000.0 - frame.timings["total"])
            times["frame"].append(frame.timings["total"])
            times["strokes"].append((end - start_strokes) * 1000.0)
            start = time.perf_counter()
            renderer.render_frame(scene, camera)
            times["render_frame"].append((time.perf_counter() - start) * 1000.0)
        median = {k: statistics.median(v) for k, v in times.items()}
        results.append(
            OverheadResult(
                objects=count,
                strokes=strokes,
                describe_ms=median["describe"],
                binding_ms=median["binding"],
                frame_ms=median["frame"],
                strokes_ms=median["strokes"],
                render_frame_ms=median["render_frame"],
            )
        )
    return results


def format_overhead(results: Sequence[OverheadResult]) -> str:
    """A plain-text table of :func:`run_overhead`'s results, one row per scene."""
    header = f"{'objects':>8} {'strokes':>8} {'describe':>9} {'binding':>8} {'frame':>8} "
    header += f"{'strokes ms':>10} {'render_frame':>12}"
    lines = [header, "-" * len(header)]
    for r in results:
        lines.append(
            f"{r.objects:>8} {r.strokes:>8} {r.describe_ms:>9.2f} {r.binding_ms:>8.2f} "
            f"{r.frame_ms:>8.2f} {r.strokes_ms:>10.2f} {r.render_frame_ms:>12.2f}"
        )
    lines.append(
        "(median ms: describe = Scene._native in Python; binding = the native call less the "
        "core's frame total;\n strokes ms = making Frame.strokes when first read; "
        "render_frame = as Python sees it, strokes not read)"
    )
    return "\n".join(lines)


@dataclass(frozen=True)
class SoakSample:
    """Resident memory after ``frame`` frames, and the median frame time since the last."""

    frame: int
    resident_mb: float
    median_ms: float


def _resident_mb() -> float:
    """This process's resident memory (MB): ``/proc/self/statm`` where there is one, else the
    peak from ``resource``. On lavapipe GPU memory is host memory, so it is counted here."""
    try:
        pages = int(Path("/proc/self/statm").read_text().split()[1])
        return pages * os.sysconf("SC_PAGE_SIZE") / 1e6
    except (OSError, ValueError, IndexError):
        import resource

        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e3


def run_soak(
    frames: int = 10_000, *, size: tuple[int, int] = (320, 180), every: int = 1000
) -> list[SoakSample]:
    """Renders ``frames`` frames of the boxes scene with a coherent renderer while the camera
    orbits, sampling resident memory every ``every`` frames (the first sample after warm-up,
    at ``every``), to show that neither memory nor frame time grows."""
    scene = _boxes()
    renderer = Renderer(*size)
    samples: list[SoakSample] = []
    times: list[float] = []
    for i in range(1, frames + 1):
        camera = Camera.fit(scene, 30.0 + 0.5 * i, 20.0, renderer.aspect)
        start = time.perf_counter()
        renderer.render_frame(scene, camera)
        times.append((time.perf_counter() - start) * 1000.0)
        if i % every == 0 or i == frames:
            samples.append(SoakSample(i, _resident_mb(), statistics.median(times)))
            times.clear()
    return samples


def format_soak(samples: Sequence[SoakSample]) -> str:
    """A table of :func:`run_soak`'s samples and the growth from the first to the last."""
    lines = [f"{'frames':>8} {'resident MB':>12} {'median ms':>10}", "-" * 32]
    lines += [f"{s.frame:>8} {s.resident_mb:>12.1f} {s.median_ms:>10.2f}" for s in samples]
    if len(samples) > 1:
        growth = samples[-1].resident_mb - samples[0].resident_mb
        lines.append(
            f"resident memory from frame {samples[0].frame} to {samples[-1].frame}: "
            f"{growth:+.1f} MB"
        )
    return "\n".join(lines)


BATCH_MODELS = ("teapot", "magnolia", "spot", "cow", "fandisk")
"""Shared models of the batch benchmark (20 views each: 100 items)."""


@dataclass(frozen=True)
class BatchBenchResult:
    """One back end's run of the batch benchmark: wall ``seconds`` for ``items``, medians
    per item of the worker's ``load`` (reading meshes; 0 once cached), ``render`` and
    ``write`` ms, ``busy`` (the workers' summed item time over wall time x workers) and the
    mean bytes written per item."""

    name: str
    workers: int
    items: int
    seconds: float
    load_ms: float
    load_first_ms: float
    render_ms: float
    write_ms: float
    busy: float
    bytes_per_item: float

    @property
    def items_per_second(self) -> float:
        """Items per second of wall time, the workers' start included."""
        return self.items / self.seconds if self.seconds > 0 else 0.0


def _batch_inputs(folder: Path, items: int) -> tuple[list[str], int]:
    """Model files for the batch benchmark and the views per model: the shared models when
    present, else the procedural boxes and tower written as OBJ into ``folder``."""
    shared = models_folder()
    paths = [shared / f"{n}.obj" for n in BATCH_MODELS] if shared is not None else []
    paths = [p for p in paths if p.is_file()]
    if not paths:
        import trimesh

        for name, scene in (("boxes", _boxes()), ("tower", _tower())):
            meshes = [
                trimesh.Trimesh(o.mesh.positions, o.mesh.triangles, process=False).apply_transform(
                    o.transform
                )
                for o in scene.objects
            ]
            path = folder / f"{name}.obj"
            trimesh.util.concatenate(meshes).export(path)
            paths.append(path)
    return [str(p) for p in paths], max(1, items // len(paths))


def run_batch_bench(
    *, size: tuple[int, int] = (640, 360), items: int = 100, ray: bool | None = None
) -> BatchBench:
    """``items`` items (models x views at ``size``) with 1 and 2 local workers and, when Ray
    is installed (or ``ray`` is True), with 2 Ray actors on a local 2-CPU instance; then the
    1-worker job run again (every item skipped), Ray's start and a bare actor call."""
    import importlib.util
    import tempfile

    from .batching import Job, batch

    if ray is None:
        ray = importlib.util.find_spec("ray") is not None
    runs: list[tuple[str, int]] = [("local", 1), ("local", 2)] + ([("ray", 2)] if ray else [])
    results = []
    bench = BatchBench()
    with tempfile.TemporaryDirectory(prefix="ukiyoe-batch-bench-") as tmp:
        inputs, views = _batch_inputs(Path(tmp), items)
        for name, workers in runs:
            out = Path(tmp) / f"{name}-{workers}"
            job = Job(tuple(inputs), out, views=views, sizes=(size,))
            if name == "ray":
                bench.ray_start_s, bench.ray_call_ms = _start_ray(workers)
            try:
                summary = batch(job, workers=workers, ray=name == "ray" or None, progress=False)
            finally:
                if name == "ray":
                    import ray as ray_module  # type: ignore[import-not-found,unused-ignore]

                    ray_module.shutdown()
            results.append(_batch_result(name, workers, summary, out))
            if name == "local" and workers == 1:
                again = batch(job, workers=1, progress=False)
                bench.skip_ms = 1000 * again.seconds / max(1, again.skipped)
    bench.results = results
    return bench


@dataclass
class BatchBench:
    """:func:`run_batch_bench`'s runs, the time per item of a run that skips everything,
    Ray's start (``ray.init`` of a local instance) and a bare actor call's round trip."""

    results: list[BatchBenchResult] = field(default_factory=list)
    skip_ms: float = 0.0
    ray_start_s: float = 0.0
    ray_call_ms: float = 0.0


def _start_ray(workers: int) -> tuple[float, float]:
    """Starts a local Ray instance (as ``ue.batch(ray=True)`` would) and times it, then the
    median round trip of a call to an actor that does nothing."""
    import ray  # type: ignore[import-not-found,unused-ignore]

    start = time.perf_counter()
    ray.init(
        num_cpus=workers,
        include_dashboard=False,
        log_to_driver=False,
        logging_level="ERROR",
        configure_logging=True,
    )
    started = time.perf_counter() - start

    class Echo:
        def echo(self, value: int) -> int:
            return value

    actor = ray.remote(num_cpus=0)(Echo).remote()
    ray.get(actor.echo.remote(0))
    calls = []
    for i in range(200):
        begin = time.perf_counter()
        ray.get(actor.echo.remote(i))
        calls.append((time.perf_counter() - begin) * 1000.0)
    ray.kill(actor)
    return started, statistics.median(calls)


def _batch_result(name: str, workers: int, summary: Any, out: Path) -> BatchBenchResult:
    rows = [r for r in summary.rows if r["status"] == "ok"]
    loads = [r["timings"]["load"] for r in rows]
    first = [t for t in loads if t > 1.0]
    written = sum((out / r["outputs"]["png"]).stat().st_size for r in rows)
    return BatchBenchResult(
        name=name,
        workers=workers,
        items=len(rows),
        seconds=summary.seconds,
        load_ms=statistics.median(loads) if loads else 0.0,
        load_first_ms=statistics.median(first) if first else 0.0,
        render_ms=statistics.median(r["timings"]["render"] for r in rows),
        write_ms=statistics.median(r["timings"]["write"] for r in rows),
        busy=sum(r["seconds"] for r in rows) / (summary.seconds * workers),
        bytes_per_item=written / max(1, len(rows)),
    )


def format_batch(bench: BatchBench) -> str:
    """A table of :func:`run_batch_bench`'s runs and Ray's overhead over the 2-worker pool."""
    results = bench.results
    header = f"{'back end':<18} {'items':>5} {'wall s':>7} {'items/s':>8} "
    header += f"{'load 1st ms':>11} {'render ms':>9} {'write ms':>8} {'busy':>5} {'KB/item':>7}"
    lines = [header, "-" * len(header)]
    for r in results:
        label = f"{r.name}, {r.workers} worker{'s' if r.workers > 1 else ''}"
        lines.append(
            f"{label:<18} {r.items:>5} {r.seconds:>7.2f} {r.items_per_second:>8.2f} "
            f"{r.load_first_ms:>11.1f} {r.render_ms:>9.1f} {r.write_ms:>8.1f} "
            f"{r.busy:>5.2f} {r.bytes_per_item / 1e3:>7.1f}"
        )
    lines.append(
        "(medians per item; load 1st = reading a model the first time a worker sees it; "
        "busy = item time / (wall x workers))"
    )
    lines.append(f"a rerun with every item done: {bench.skip_ms:.2f} ms per item skipped")
    pool = next((r for r in results if r.name == "local" and r.workers == 2), None)
    on_ray = next((r for r in results if r.name == "ray"), None)
    if pool is not None and on_ray is not None:
        extra = on_ray.seconds - pool.seconds
        lines.append(
            f"Ray: local instance started in {bench.ray_start_s:.2f} s (not in its wall time), "
            f"a bare actor call {bench.ray_call_ms:.2f} ms; against the 2-worker pool "
            f"{extra:+.2f} s wall ({100 * extra / pool.seconds:+.0f} %, "
            f"{1000 * extra / max(1, on_ray.items):+.1f} ms per item)"
        )
    return "\n".join(lines)
